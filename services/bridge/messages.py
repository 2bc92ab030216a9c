"""ROS messages to EKG observations: one registry, for every bag format.

Each supported message type has one converter. `sensor_id` is the topic, `seq` the
message's index on its topic (the replay offsets it by the bag's start time, so two
recordings do not collide) and `stamp` its header stamp, so replaying a bag twice
changes nothing the second time. Messages of types without a converter are skipped
and counted by the replay.

What each type means to the EKG:

| message type | observation | entity |
| --- | --- | --- |
| `geometry_msgs/msg/PoseStamped` | `robot_state` (x, y, yaw, its room) | the scene's robot |
| `sensor_msgs/msg/LaserScan` | `proximity` (the nearest valid range) | the scene's robot |
| `sensor_msgs/msg/Temperature` | `temperature` | `header.frame_id` |
| `geometry_msgs/msg/WrenchStamped` | `force` (the force vector's norm) | `header.frame_id` |
| `safeplan_msgs/msg/Detection` | `human`, `obstacle`, `object_pose` or `object_state` | `entity` |
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path
from typing import Any, Literal

from rosbags.typesys import Stores, get_types_from_msg, get_typestore
from rosbags.typesys.store import Typestore

DETECTION = "safeplan_msgs/msg/Detection"
DETECTION_MSG = (Path(__file__).parent / "msg" / "Detection.msg").read_text(encoding="utf-8")
BagFormat = Literal["ros1", "ros2"]


@cache
def typestore(fmt: BagFormat) -> Typestore:
    """The standard types of ROS 1 Noetic or ROS 2 Humble, plus safeplan's Detection."""
    store = get_typestore(Stores.ROS1_NOETIC if fmt == "ros1" else Stores.ROS2_HUMBLE)
    store.register(get_types_from_msg(DETECTION_MSG, DETECTION))
    return store


@dataclass(frozen=True)
class Room:
    """A room's floor rectangle (centre and size, metres), to say where a pose is."""

    name: str
    x: float
    y: float
    size_x: float
    size_y: float

    def contains(self, x: float, y: float) -> bool:
        return abs(x - self.x) <= self.size_x / 2 and abs(y - self.y) <= self.size_y / 2


@dataclass
class Context:
    """What converters need to know of the world: the robot's name and the rooms."""

    robot: str | None = None
    rooms: list[Room] = field(default_factory=list)

    def room_at(self, x: float, y: float) -> str | None:
        inside = [r for r in self.rooms if r.contains(x, y)]
        # the smallest room that contains the point (a hallway inside a bigger bound)
        return min(inside, key=lambda r: r.size_x * r.size_y).name if inside else None


def stamp_of(msg: Any) -> float:
    """Header stamp in seconds since the epoch (ROS 1 and ROS 2 spell it differently)."""
    stamp = msg.header.stamp
    nanos = getattr(stamp, "nanosec", None)
    if nanos is None:
        nanos = stamp.nsec
    return float(stamp.sec) + float(nanos) * 1e-9


Converter = Callable[[Any, Context], "dict[str, Any] | None"]
"""A message to `{kind, entity, attributes, relations?}`, or None when it says nothing."""


def _yaw_deg(q: Any) -> float:
    return math.degrees(math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z)))


def _pose(msg: Any, ctx: Context) -> dict[str, Any] | None:
    if ctx.robot is None:
        return None
    p = msg.pose.position
    attributes: dict[str, Any] = {"x": p.x, "y": p.y, "yaw_deg": _yaw_deg(msg.pose.orientation)}
    room = ctx.room_at(p.x, p.y)
    if room is not None:
        attributes["location"] = room
    return {"kind": "robot_state", "entity": ctx.robot, "attributes": attributes}


def _scan(msg: Any, ctx: Context) -> dict[str, Any] | None:
    if ctx.robot is None:
        return None
    valid = [
        float(r) for r in msg.ranges if math.isfinite(r) and msg.range_min <= r <= msg.range_max
    ]
    if not valid:
        return None
    return {"kind": "proximity", "entity": ctx.robot, "attributes": {"distance_m": min(valid)}}


def _temperature(msg: Any, ctx: Context) -> dict[str, Any] | None:
    entity = msg.header.frame_id
    if not entity:
        return None
    return {"kind": "temperature", "entity": entity, "attributes": {"value_c": msg.temperature}}


def _wrench(msg: Any, ctx: Context) -> dict[str, Any] | None:
    entity = msg.header.frame_id
    if not entity:
        return None
    f = msg.wrench.force
    value = math.sqrt(f.x * f.x + f.y * f.y + f.z * f.z)
    return {"kind": "force", "entity": entity, "attributes": {"value_n": value}}


def _detection(msg: Any, ctx: Context) -> dict[str, Any] | None:
    kind, entity = msg.kind, msg.entity
    attributes: dict[str, Any]
    if kind == "human":
        attributes = {"cleared": True} if msg.cleared else {"location": msg.location}
        if not msg.cleared:
            attributes.update(x=msg.x, y=msg.y)
    elif kind == "obstacle":
        if msg.cleared:
            attributes = {"cleared": True}
        else:
            attributes = {"radius_m": msg.radius_m, "x": msg.x, "y": msg.y}
            if msg.between_a and msg.between_b:
                attributes["between"] = [msg.between_a, msg.between_b]
            else:
                attributes["location"] = msg.location
    elif kind == "object" and msg.state:
        kind = "object_state"
        attributes = {"state": msg.state}
        if msg.fill_level >= 0:
            attributes["fill_level"] = msg.fill_level
    elif kind == "object":
        kind = "object_pose"
        attributes = {"x": msg.x, "y": msg.y}
        if msg.location:
            attributes["location"] = msg.location
    else:
        return None
    return {"kind": kind, "entity": entity, "attributes": attributes}


CONVERTERS: dict[str, Converter] = {
    "geometry_msgs/msg/PoseStamped": _pose,
    "sensor_msgs/msg/LaserScan": _scan,
    "sensor_msgs/msg/Temperature": _temperature,
    "geometry_msgs/msg/WrenchStamped": _wrench,
    DETECTION: _detection,
}
"""The registry: message type -> converter. Add a type here and nowhere else."""


def to_observation(
    msgtype: str, msg: Any, topic: str, seq: int, ctx: Context, stamp: float | None = None
) -> dict[str, Any] | None:
    """The observation a message means (a JSON body for `POST /ekg/observations`), or
    None when its type has no converter or it carries nothing the EKG keeps."""
    converter = CONVERTERS.get(msgtype)
    if converter is None:
        return None
    body = converter(msg, ctx)
    if body is None:
        return None
    return {
        "sensor_id": topic,
        "seq": seq,
        "stamp": stamp if stamp is not None else stamp_of(msg),
        **body,
    }
