"""Write a real bag of a scripted story in a scene: `python -m services.bridge.samplebag`.

    python -m services.bridge.samplebag --out DIR --scene home [--format ros1|ros2]
                                        [--storage sqlite3|mcap]

The story (12 s, ending the moment the bag is written, as a recording does): the
robot drives from its room toward the hallway, a cup of coffee is poured and cools, a
person walks into the hallway, and a chair is moved into the corridor from the dining
room to the hallway (0.6 m wide, which blocks it for a robot that keeps 0.7 m). The scene's own
sensors are the topics, so their `last_seen` is kept fresh by a replay. A `/chatter`
topic of `std_msgs/msg/String` is there to show what a replay skips.

ROS 1 writes `DIR/<scene>.bag`; ROS 2 writes the bag directory `DIR/<scene>_bag/`.
"""

from __future__ import annotations

import math
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any

import numpy as np
import typer
from rosbags.rosbag1 import Writer as Ros1Writer
from rosbags.rosbag2 import StoragePlugin
from rosbags.rosbag2 import Writer as Ros2Writer

from services.bridge.messages import DETECTION, BagFormat, typestore
from services.contracts.errors import InvalidInput, NotFound
from services.domain.scene import seed_document

DURATION_S = 12.0
CHAIR = "moved_chair"


@dataclass(frozen=True)
class Story:
    """The scene facts the story needs."""

    robot: str
    start: tuple[float, float]
    goal: tuple[float, float]
    walker: str
    walker_from: tuple[float, float]
    walk_to: tuple[float, float]
    hallway: str
    corridor: tuple[str, str]
    drink: str


def story_of(scene: str) -> Story:
    """The home story; other scenes have no script yet (the bag needs their names)."""
    doc = seed_document(scene)
    if scene != "home":
        raise InvalidInput(f"the sample story is written for the home scene, not {scene!r}")
    robot = doc.robots[0]
    locations = {loc.name: loc for loc in doc.locations}
    hallway = locations["hallway"].position
    person = next(h for h in doc.humans if h.name == "person_1")
    assert robot.position is not None and hallway is not None and person.position is not None
    return Story(
        robot=robot.name,
        start=(robot.position.x, robot.position.y),
        goal=(hallway.x - 1.5, hallway.y),
        walker=person.name,
        walker_from=(person.position.x, person.position.y),
        walk_to=(hallway.x + 1.5, hallway.y),
        hallway="hallway",
        corridor=("dining_room", "hallway"),
        drink="coffee",
    )


def _header(fmt: BagFormat, seq: int, stamp: float, frame: str) -> Any:
    ts = typestore(fmt)
    sec = int(stamp)
    nanos = int(round((stamp - sec) * 1e9))
    if fmt == "ros1":
        t = ts.types["builtin_interfaces/msg/Time"](sec=sec, nanosec=nanos)
        return ts.types["std_msgs/msg/Header"](seq=seq, stamp=t, frame_id=frame)
    t = ts.types["builtin_interfaces/msg/Time"](sec=sec, nanosec=nanos)
    return ts.types["std_msgs/msg/Header"](stamp=t, frame_id=frame)


def messages(story: Story, fmt: BagFormat, t0: float) -> Iterator[tuple[str, str, float, Any]]:
    """(topic, msgtype, stamp, message) of the story, in time order."""
    ts = typestore(fmt).types
    events: list[tuple[float, str, str, Any]] = []
    counters: dict[str, int] = {}

    def add(topic: str, msgtype: str, t: float, build: Any) -> None:
        seq = counters.get(topic, 0)
        counters[topic] = seq + 1
        events.append((t0 + t, topic, msgtype, build(_header(fmt, seq, t0 + t, ""), seq)))

    def detection(header: Any, **fields: Any) -> Any:
        defaults: dict[str, Any] = {
            "location": "",
            "between_a": "",
            "between_b": "",
            "x": 0.0,
            "y": 0.0,
            "radius_m": 0.0,
            "state": "",
            "fill_level": -1.0,
            "cleared": False,
        }
        return ts[DETECTION](header=header, **{**defaults, **fields})

    # the robot drives toward the hallway at 0.5 m/s, stopping at its goal (10 Hz)
    (x0, y0), (x1, y1) = story.start, story.goal
    length = math.dist(story.start, story.goal)
    yaw = math.atan2(y1 - y0, x1 - x0)
    for i in range(int(DURATION_S * 10)):
        t = i / 10
        s = min(1.0, 0.5 * t / length) if length else 1.0
        x, y = x0 + s * (x1 - x0), y0 + s * (y1 - y0)

        def pose(h: Any, _seq: int, x: float = x, y: float = y) -> Any:
            h.frame_id = "map"
            point = ts["geometry_msgs/msg/Point"](x=x, y=y, z=0.0)
            q = ts["geometry_msgs/msg/Quaternion"](
                x=0.0, y=0.0, z=math.sin(yaw / 2), w=math.cos(yaw / 2)
            )
            return ts["geometry_msgs/msg/PoseStamped"](
                header=h, pose=ts["geometry_msgs/msg/Pose"](position=point, orientation=q)
            )

        add("/robot/pose", "geometry_msgs/msg/PoseStamped", t, pose)

        # the gripper is empty: a small residual force on the robot's own sensor
        def wrench(h: Any, _seq: int) -> Any:
            h.frame_id = story.robot
            v3 = ts["geometry_msgs/msg/Vector3"]
            return ts["geometry_msgs/msg/WrenchStamped"](
                header=h,
                wrench=ts["geometry_msgs/msg/Wrench"](
                    force=v3(x=0.0, y=0.0, z=0.3), torque=v3(x=0.0, y=0.0, z=0.0)
                ),
            )

        add("/gripper/wrench", "geometry_msgs/msg/WrenchStamped", t, wrench)

    # laser scans, 5 Hz: the nearest return shrinks as the person comes close, never < 1 m
    for i in range(int(DURATION_S * 5)):
        t = i / 5
        nearest = 2.5 - 1.4 * min(1.0, max(0.0, (t - 4.0) / 4.0))

        def scan(h: Any, _seq: int, nearest: float = nearest) -> Any:
            h.frame_id = "base_laser"
            ranges = np.full(360, 8.0, dtype=np.float32)
            ranges[170:190] = nearest
            ranges[0] = np.inf  # no return: skipped, as a driver reports it
            return ts["sensor_msgs/msg/LaserScan"](
                header=h,
                angle_min=-math.pi,
                angle_max=math.pi,
                angle_increment=2 * math.pi / 360,
                time_increment=0.0,
                scan_time=0.2,
                range_min=0.05,
                range_max=10.0,
                ranges=ranges,
                intensities=np.zeros(0, dtype=np.float32),
            )

        add("/scan", "sensor_msgs/msg/LaserScan", t, scan)

    # the coffee is poured (t 0.5..2 s) and cools from 80 °C (2 Hz)
    for i, fill in enumerate((0.3, 0.6, 0.8)):
        add(
            "/kitchen/detections",
            DETECTION,
            0.5 + 0.5 * i,
            lambda h, _s, fill=fill: detection(
                h, kind="object", entity=story.drink, state="full", fill_level=fill
            ),
        )
    for i in range(int(DURATION_S * 2)):
        t = i / 2
        value = 22.0 + 58.0 * math.exp(-t / 40.0)

        def temp(h: Any, _seq: int, value: float = value) -> Any:
            h.frame_id = story.drink
            return ts["sensor_msgs/msg/Temperature"](header=h, temperature=value, variance=0.25)

        add("/kitchen/thermal", "sensor_msgs/msg/Temperature", t, temp)

    # a person walks into the hallway (seen at 4 s, in the hallway from 6 s)
    for t, where, (px, py) in (
        (4.0, "living_room", story.walker_from),
        (6.0, story.hallway, story.walk_to),
    ):
        add(
            "/hallway/detections",
            DETECTION,
            t,
            lambda h, _s, where=where, px=px, py=py: detection(
                h, kind="human", entity=story.walker, location=where, x=px, y=py
            ),
        )
    # a chair is moved into the corridor from the dining room to the hallway
    a, b = story.corridor
    add(
        "/hallway/detections",
        DETECTION,
        8.0,
        lambda h, _s: detection(
            h, kind="obstacle", entity=CHAIR, between_a=a, between_b=b, radius_m=0.3, x=4.5, y=3.6
        ),
    )
    # chatter: a topic the EKG has no use for
    for i in range(3):
        add(
            "/chatter",
            "std_msgs/msg/String",
            float(i),
            lambda _h, s: ts["std_msgs/msg/String"](data=f"hello {s}"),
        )
    events.sort(key=lambda e: e[0])
    for stamp, topic, msgtype, msg in events:
        yield topic, msgtype, stamp, msg


def write_bag(
    out: Path,
    scene: str = "home",
    fmt: BagFormat = "ros2",
    storage: str = "sqlite3",
    t0: float | None = None,
) -> Path:
    """Write the story's bag under `out`; returns the bag's path (a file or a directory)."""
    story = story_of(scene)
    # a recording ends when it is written: the EKG refuses stamps from the future
    start = time.time() - DURATION_S if t0 is None else t0
    store = typestore(fmt)
    out.mkdir(parents=True, exist_ok=True)
    if fmt == "ros1":
        path = out / f"{scene}.bag"
        path.unlink(missing_ok=True)
        with Ros1Writer(path) as writer:
            conns: dict[str, Any] = {}
            for topic, msgtype, stamp, msg in messages(story, fmt, start):
                if topic not in conns:
                    conns[topic] = writer.add_connection(topic, msgtype, typestore=store)
                writer.write(conns[topic], int(stamp * 1e9), store.serialize_ros1(msg, msgtype))
        return path
    path = out / f"{scene}_bag"
    if path.exists():
        for child in path.iterdir():
            child.unlink()
        path.rmdir()
    plugin = StoragePlugin.MCAP if storage == "mcap" else StoragePlugin.SQLITE3
    with Ros2Writer(path, version=9, storage_plugin=plugin) as writer2:
        conns = {}
        for topic, msgtype, stamp, msg in messages(story, fmt, start):
            if topic not in conns:
                conns[topic] = writer2.add_connection(topic, msgtype, typestore=store)
            writer2.write(conns[topic], int(stamp * 1e9), store.serialize_cdr(msg, msgtype))
    return path


def main(
    out: Annotated[Path, typer.Option(help="folder to write the bag into")],
    scene: Annotated[str, typer.Option(help="the scene the story happens in")] = "home",
    fmt: Annotated[str, typer.Option("--format", help="ros1 (.bag) or ros2")] = "ros2",
    storage: Annotated[str, typer.Option(help="ROS 2 storage: sqlite3 or mcap")] = "sqlite3",
) -> None:
    """Write a bag of the scripted story and print its path."""
    if fmt not in ("ros1", "ros2"):
        raise typer.BadParameter("--format must be ros1 or ros2")
    if storage not in ("sqlite3", "mcap"):
        raise typer.BadParameter("--storage must be sqlite3 or mcap")
    try:
        path = write_bag(out, scene, fmt, storage)  # type: ignore[arg-type]
    except (InvalidInput, NotFound) as exc:
        raise typer.BadParameter(exc.message) from exc
    typer.echo(str(path))


if __name__ == "__main__":
    typer.run(main)
