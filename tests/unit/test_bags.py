"""Sample bags written with rosbags (ROS 1, ROS 2 sqlite3 and mcap) and the registry
that turns their messages into EKG observations."""

from __future__ import annotations

from collections import Counter
from pathlib import Path
from typing import Any

import pytest
from pydantic import TypeAdapter
from rosbags.highlevel import AnyReader

from services.bridge.messages import DETECTION, Context, Room, to_observation, typestore
from services.bridge.replay import Replay, inspect_bag
from services.bridge.samplebag import write_bag
from services.contracts.bridge import ReplayRequest
from services.contracts.errors import InvalidInput, SafeplanError
from services.domain.observations import Observation

OBSERVATION = TypeAdapter(Observation)
ROOMS = [Room("kitchen", 0, 0, 4, 4), Room("hallway", 5, 4.5, 6, 1.5)]


def observations(bag: Path, fmt: str) -> tuple[list[dict[str, Any]], Counter[str]]:
    ctx = Context(robot="robot_1", rooms=ROOMS)
    out: list[dict[str, Any]] = []
    skipped: Counter[str] = Counter()
    with AnyReader([bag], default_typestore=typestore(fmt)) as reader:  # type: ignore[arg-type]
        seqs: Counter[str] = Counter()
        for conn, _stamp, raw in reader.messages():
            msg = reader.deserialize(raw, conn.msgtype)
            obs = to_observation(conn.msgtype, msg, conn.topic, seqs[conn.topic], ctx)
            seqs[conn.topic] += 1
            if obs is None:
                skipped[conn.topic] += 1
            else:
                out.append(obs)
    return out, skipped


@pytest.mark.parametrize(
    ("fmt", "storage"), [("ros1", "sqlite3"), ("ros2", "sqlite3"), ("ros2", "mcap")]
)
def test_the_sample_bag_reads_back_as_valid_observations(
    tmp_path: Path, fmt: str, storage: str
) -> None:
    bag = write_bag(tmp_path, "home", fmt, storage, t0=1_800_000_000.0)  # type: ignore[arg-type]
    assert bag.is_file() if fmt == "ros1" else (bag / "metadata.yaml").is_file()
    obs, skipped = observations(bag, fmt)
    for o in obs:
        OBSERVATION.validate_python(o)  # every one is a valid EKG observation
    kinds = Counter(o["kind"] for o in obs)
    assert kinds == {
        "robot_state": 120, "force": 120, "proximity": 60, "temperature": 24,
        "object_state": 3, "human": 2, "obstacle": 1,
    }  # fmt: skip
    assert skipped == {"/chatter": 3}
    person = [o for o in obs if o["kind"] == "human"][-1]
    assert person["entity"] == "person_1" and person["attributes"]["location"] == "hallway"
    chair = next(o for o in obs if o["kind"] == "obstacle")
    assert chair["attributes"]["between"] == ["dining_room", "hallway"]
    assert chair["attributes"]["radius_m"] == 0.3
    temps = [o["attributes"]["value_c"] for o in obs if o["kind"] == "temperature"]
    assert temps[0] == pytest.approx(80.0) and temps == sorted(temps, reverse=True)  # cools
    # sensor_id is the topic, seq counts per topic, stamps come from the headers
    poses = [o for o in obs if o["kind"] == "robot_state"]
    assert {o["sensor_id"] for o in poses} == {"/robot/pose"}
    assert [o["seq"] for o in poses] == list(range(120))
    assert poses[0]["stamp"] == pytest.approx(1_800_000_000.0)
    assert poses[0]["attributes"]["location"] == "kitchen"


def test_detection_is_the_projects_own_message_type() -> None:
    ts = typestore("ros2").types
    fields = set(ts[DETECTION].__dataclass_fields__) - {"__msgtype__"}
    assert {"header", "kind", "entity", "between_a", "between_b", "radius_m", "cleared"} <= fields


def test_a_type_without_a_converter_is_skipped() -> None:
    ts = typestore("ros2").types
    msg = ts["std_msgs/msg/String"](data="hi")
    assert to_observation("std_msgs/msg/String", msg, "/chatter", 0, Context()) is None


def test_a_laser_scan_without_valid_ranges_says_nothing(tmp_path: Path) -> None:
    ts = typestore("ros2").types
    import numpy as np

    header = ts["std_msgs/msg/Header"](
        stamp=ts["builtin_interfaces/msg/Time"](sec=1, nanosec=0), frame_id="laser"
    )
    scan = ts["sensor_msgs/msg/LaserScan"](
        header=header, angle_min=0.0, angle_max=1.0, angle_increment=0.5, time_increment=0.0,
        scan_time=0.1, range_min=0.1, range_max=5.0,
        ranges=np.array([np.inf, 0.01, 9.0], dtype=np.float32),
        intensities=np.zeros(0, dtype=np.float32),
    )  # fmt: skip
    ctx = Context(robot="robot_1")
    assert to_observation("sensor_msgs/msg/LaserScan", scan, "/scan", 0, ctx) is None


def test_inspect_names_what_is_wrong_with_a_bag(tmp_path: Path) -> None:
    with pytest.raises(InvalidInput) as missing:
        inspect_bag(str(tmp_path / "nope.bag"))
    assert "does not exist" in missing.value.message
    assert missing.value.errors[0]["loc"] == ["body", "bag"]
    text = tmp_path / "notes.bag"
    text.write_text("not a bag")
    with pytest.raises(InvalidInput) as bad:
        inspect_bag(str(text))
    assert "not a readable bag" in bad.value.message
    good = write_bag(tmp_path, "home", "ros1")
    corrupt = tmp_path / "corrupt.bag"
    corrupt.write_bytes(good.read_bytes()[:2000])
    with pytest.raises(InvalidInput):
        inspect_bag(str(corrupt))
    info = inspect_bag(str(good))
    assert info.fmt == "ros1" and info.topics["/robot/pose"] == 120
    with pytest.raises(InvalidInput) as outside:
        inspect_bag(str(good), root=tmp_path / "elsewhere")
    assert "outside the bag folder" in outside.value.message


def test_loop_replays_read_the_file_resolved_at_the_start(tmp_path: Path) -> None:
    """A `loop: true` replay used to reopen the bag's path every pass, so a link swapped
    in later was followed: now every pass reads what the path resolved to once, and a
    file changed under the replay stops it."""
    real = write_bag(tmp_path / "bags", "home", "ros1")
    link = tmp_path / "bags" / "current.bag"
    link.symlink_to(real)
    info = inspect_bag(str(link), root=tmp_path / "bags")
    assert info.path == real.resolve()
    replay = Replay(ReplayRequest(bag=str(link), loop=True, rate=0.0), info)
    ctx = Context(robot="robot_1", rooms=[])
    first = sum(1 for _ in replay._read(ctx, 0))
    outside = tmp_path / "secret.bag"
    outside.write_text("not for the bridge")
    link.unlink()
    link.symlink_to(outside)  # swapped while the replay loops
    assert sum(1 for _ in replay._read(ctx, 1)) == first  # still the bag it inspected
    real.write_bytes(real.read_bytes())  # rewritten: no longer what was inspected
    with pytest.raises(SafeplanError, match="changed on disk"):
        next(replay._read(ctx, 2))
