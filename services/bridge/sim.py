"""The PyBullet world built from an EKG scene, and the robot in it.

Rooms are floor rectangles and corridors bands between them (`services.bridge.floorplan`);
surfaces are static boxes with their tops at the scene's heights; objects are boxes of
their size and mass resting on what the scene says they are on. Openable containers
with room inside (a fridge, a drawer, a toy box) are open-fronted shells facing their
room's centre, closed by a door slab while their state is `closed`. People and obstacles
are cylinders. The robot (`assets/mobile_manipulator.urdf`) is a wheeled base with a
lift, a telescoping arm, a wrist roll and a two-finger gripper; its base follows a
velocity-limited pose command through a constraint, its joints run position control
with force limits, and every reading the monitor uses comes from the physics: contact
normal forces, closest points, body orientations and velocities.

Each `SimWorld` owns one `BulletClient` in DIRECT mode: executions never share state.
"""

from __future__ import annotations

import contextlib
import ctypes
import math
import os
import sys
import threading
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from services.bridge.floorplan import Band, Disc, FloorPlan, Rect
from services.domain.limits import PERSON_RADIUS_M
from services.domain.scene import ObjectSpec, SceneDocument


def pybullet_version() -> str:
    return f"pybullet {pb.getAPIVersion()}"


ROBOT_URDF = Path(__file__).parent / "assets" / "mobile_manipulator.urdf"
PHYSICS_HZ = 240
CONTROL_HZ = 60
SUBSTEPS = PHYSICS_HZ // CONTROL_HZ
BASE_Z = 0.16
BODY_HALF_WIDTH_M = 0.25
ROBOT_RADIUS_M = 0.36  # the base's half diagonal
SWEEP_RADIUS_M = 0.5  # the base with the retracted arm and what it holds, turning in place
FRICTION = 1.0
FINGER_FRICTION = 1.5
DEFAULT_SIZE = (0.08, 0.08, 0.1)
CONTAINER_SIZE = (0.4, 0.4, 0.25)  # a drawer, a cabinet, a box with a lid
BOWL_SIZE = (0.25, 0.25, 0.08)  # an open container without a size in the scene
WALL_M = 0.02
_quiet_lock = threading.Lock()
_libc = ctypes.CDLL(None)


@contextlib.contextmanager
def quiet() -> Iterator[None]:
    """PyBullet prints to the C-level stdout and stderr (its build time, `argv[0]=`,
    warnings); point descriptors 1 and 2 at /dev/null while it does."""
    with _quiet_lock:
        sys.stdout.flush()
        sys.stderr.flush()
        saved = [os.dup(1), os.dup(2)]
        try:
            with open(os.devnull, "wb") as devnull:
                os.dup2(devnull.fileno(), 1)
                os.dup2(devnull.fileno(), 2)
            yield
        finally:
            _libc.fflush(None)  # what C buffered goes to /dev/null, not to the restored fds
            for fd, copy in ((1, saved[0]), (2, saved[1])):
                os.dup2(copy, fd)
                os.close(copy)


with quiet():  # its import prints the build time
    import pybullet as pb
    from pybullet_utils.bullet_client import BulletClient


@dataclass
class Body:
    """A body in the simulation, with what the controllers need to know of it."""

    name: str
    id: int
    kind: str  # surface, object, shell, door, human, obstacle
    half: tuple[float, float, float]
    movable: bool = False
    spec: ObjectSpec | None = None
    front: tuple[float, float] | None = None  # a shell's opening, as a unit vector
    door: int | None = None

    def top(self, client: BulletClient) -> float:
        (_, _, _), (_, _, zmax) = client.getAABB(self.id)
        return float(zmax)


def _size(spec: ObjectSpec) -> tuple[float, float, float]:
    if spec.size_m is not None:
        return (spec.size_m[0], spec.size_m[1], spec.size_m[2])
    if "openable" in spec.tags:
        return CONTAINER_SIZE
    if "container" in spec.tags or "container" in spec.is_a:
        return BOWL_SIZE
    return DEFAULT_SIZE


DOOR_INSET_M = 0.55


def door_band(a: str, b: str, floor: FloorPlan, clearance_m: float) -> Band:
    """A corridor as the band between its two doors (scenes give rooms and corridor
    lengths, not walls). A room's door is on its side facing the other room,
    `DOOR_INSET_M` inside, as near that room's centre as the furniture allows."""
    ra, rb = floor.rooms[a], floor.rooms[b]

    def door(room: Rect, toward: Rect) -> tuple[float, float]:
        hx = max(room.sx / 2 - DOOR_INSET_M, 0.0)
        hy = max(room.sy / 2 - DOOR_INSET_M, 0.0)
        ideal = (
            min(max(toward.cx, room.cx - hx), room.cx + hx),
            min(max(toward.cy, room.cy - hy), room.cy + hy),
        )
        dx, dy = toward.cx - room.cx, toward.cy - room.cy
        # candidates along the wall that faces the other room
        if abs(dx) * room.sy >= abs(dy) * room.sx:
            x = room.cx + math.copysign(hx, dx)
            side = [(x, room.cy - hy + k * 0.1) for k in range(int(2 * hy / 0.1) + 1)]
        else:
            y = room.cy + math.copysign(hy, dy)
            side = [(room.cx - hx + k * 0.1, y) for k in range(int(2 * hx / 0.1) + 1)]
        for point in sorted([ideal, *side], key=lambda p: math.dist(p, ideal)):
            if not floor.under_furniture(*point, ROBOT_RADIUS_M):
                return point
        return ideal

    return Band(a, b, door(ra, rb), door(rb, ra), clearance_m)


def _axis_toward(dx: float, dy: float) -> tuple[float, float]:
    if abs(dx) >= abs(dy):
        return (1.0 if dx >= 0 else -1.0, 0.0)
    return (0.0, 1.0 if dy >= 0 else -1.0)


@dataclass
class SimWorld:
    """One scene in one PyBullet client."""

    doc: SceneDocument
    payload_kg: float = 5.0
    client: BulletClient = field(init=False)
    bodies: dict[str, Body] = field(default_factory=dict)
    tops: dict[str, float] = field(default_factory=dict)  # footprint -> its top, m
    floor: FloorPlan = field(init=False)
    robot: Robot = field(init=False)

    def __post_init__(self) -> None:
        with quiet():
            self.client = BulletClient(connection_mode=pb.DIRECT)
        c = self.client
        c.setGravity(0, 0, -9.81)
        c.setTimeStep(1.0 / PHYSICS_HZ)
        c.setPhysicsEngineParameter(numSolverIterations=50)
        plane = c.createMultiBody(0, c.createCollisionShape(pb.GEOM_PLANE))
        c.changeDynamics(plane, -1, lateralFriction=FRICTION)
        rooms: dict[str, Rect] = {}
        for loc in self.doc.locations:
            if loc.kind in ("room", "area") and loc.position and loc.size_m:
                rooms[loc.name] = Rect(loc.position.x, loc.position.y, loc.size_m[0], loc.size_m[1])
        self.floor = FloorPlan(rooms, [])
        self.room_of_location = {loc.name: (loc.room or loc.name) for loc in self.doc.locations}
        self._build_surfaces()
        self._build_objects()
        self.floor.bands = [
            door_band(cor.between[0], cor.between[1], self.floor, cor.clearance_m)
            for cor in self.doc.corridors
            if cor.between[0] in rooms and cor.between[1] in rooms
        ]
        for human in self.doc.humans:
            if human.present and human.position is not None:
                self.add_cylinder(
                    human.name, "human", human.position.x, human.position.y, PERSON_RADIUS_M, 1.7
                )
        for obstacle in self.doc.obstacles:
            if obstacle.active and obstacle.position is not None:
                self.add_cylinder(
                    obstacle.name,
                    "obstacle",
                    obstacle.position.x,
                    obstacle.position.y,
                    obstacle.radius_m,
                    0.8,
                )
        spec = self.doc.robots[0]
        pos = spec.position
        self.payload_kg = spec.max_payload_kg
        self.robot = Robot(
            self, spec.name, (pos.x, pos.y) if pos else self.centre(spec.location), spec.yaw_deg
        )
        for entry in self.bodies.values():
            if entry.kind in ("human", "obstacle"):
                self._no_contact_if_overlapping(entry.id)

    # --- building -------------------------------------------------------------------

    def centre(self, location: str) -> tuple[float, float]:
        room = self.floor.rooms.get(self.room_of_location.get(location, location))
        return (room.cx, room.cy) if room else (0.0, 0.0)

    def _box(
        self, half: tuple[float, float, float], pos: tuple[float, float, float], mass: float
    ) -> int:
        c = self.client
        shape = c.createCollisionShape(pb.GEOM_BOX, halfExtents=half)
        body = c.createMultiBody(mass, shape, basePosition=pos)
        # resting objects sleep until something touches them: six times fewer solver rows
        c.changeDynamics(
            body,
            -1,
            lateralFriction=FRICTION,
            spinningFriction=0.001,
            activationState=pb.ACTIVATION_STATE_ENABLE_SLEEPING,
        )
        return int(body)

    def _build_surfaces(self) -> None:
        for loc in self.doc.locations:
            if loc.kind != "surface" or loc.position is None:
                continue
            top = loc.position.z or (loc.size_m[2] if loc.size_m else 0.75)
            sx, sy = (loc.size_m[0], loc.size_m[1]) if loc.size_m else (0.6, 0.6)
            half = (sx / 2, sy / 2, top / 2)
            body = self._box(half, (loc.position.x, loc.position.y, top / 2), 0.0)
            self.bodies[loc.name] = Body(loc.name, body, "surface", half)
            self.footprint(loc.name, Rect(loc.position.x, loc.position.y, sx, sy), top)

    def _build_objects(self) -> None:
        specs = {o.name: o for o in self.doc.objects}
        contents: dict[str, list[ObjectSpec]] = {}
        for o in specs.values():
            if o.inside is not None:
                contents.setdefault(o.inside, []).append(o)
        placed: set[str] = set()

        def place(o: ObjectSpec) -> None:
            if o.name in placed:
                return
            placed.add(o.name)
            support = o.on or o.inside
            if support in specs:
                place(specs[support])
            if o.position is None:
                return
            sx, sy, sz = _size(o)
            if o.inside is not None:
                return  # laid out by the container
            bottom = 0.0
            if o.on is not None and o.on in self.bodies:
                bottom = self.bodies[o.on].top(self.client)
            elif o.on is None and o.location is None:
                bottom = o.position.z or 0.0
            elif o.location is not None:
                z = o.position.z or 0.0
                bottom = 0.0 if z < 0.05 else z
            openable = "openable" in o.tags
            if openable and o.location is not None or o.name in contents:
                self._shell(o, (sx, sy, sz), bottom, contents.get(o.name, []))
                return
            movable = (o.weight_kg or 0.5) <= self.payload_kg and "furniture" not in o.is_a
            half = (sx / 2, sy / 2, sz / 2)
            mass = max(o.weight_kg or 0.5, 0.02) if movable else 0.0
            body = self._box(half, (o.position.x, o.position.y, bottom + sz / 2 + 0.001), mass)
            self.bodies[o.name] = Body(o.name, body, "object", half, movable, o)
            if not movable or sz > 0.3 or bottom < 0.05:
                self.footprint(o.name, Rect(o.position.x, o.position.y, sx, sy), bottom + sz)

        for o in specs.values():
            place(o)

    def _shell(
        self,
        o: ObjectSpec,
        size: tuple[float, float, float],
        bottom: float,
        inside: list[ObjectSpec],
    ) -> None:
        """An open-fronted box (the front faces the room's centre), its contents in a row."""
        assert o.position is not None
        c = self.client
        sx, sy, sz = size
        cx, cy = o.position.x, o.position.y
        rx, ry = self.centre(o.location or self.room_of_location.get(o.on or "", ""))
        fx, fy = self._open_side(cx, cy, size, (rx - cx, ry - cy))
        hx, hy, hz = sx / 2, sy / 2, sz / 2
        w = WALL_M
        plates: list[tuple[tuple[float, float, float], tuple[float, float, float]]] = [
            ((hx, hy, w / 2), (0, 0, -hz + w / 2)),  # bottom
            ((hx, hy, w / 2), (0, 0, hz - w / 2)),  # top
        ]
        # the walls: every side but the front
        for side in ((1.0, 0.0), (-1.0, 0.0), (0.0, 1.0), (0.0, -1.0)):
            if side == (fx, fy):
                continue
            if side[0]:
                plates.append(((w / 2, hy, hz), (side[0] * (hx - w / 2), 0, 0)))
            else:
                plates.append(((hx, w / 2, hz), (0, side[1] * (hy - w / 2), 0)))
        shape = c.createCollisionShapeArray(
            [pb.GEOM_BOX] * len(plates),
            halfExtents=[list(h) for h, _ in plates],
            collisionFramePositions=[list(p) for _, p in plates],
        )
        body = c.createMultiBody(0, shape, basePosition=(cx, cy, bottom + hz))
        c.changeDynamics(body, -1, lateralFriction=FRICTION)
        shell = Body(o.name, body, "shell", (hx, hy, hz), False, o, front=(fx, fy))
        self.bodies[o.name] = shell
        self.footprint(o.name, Rect(cx, cy, sx, sy), bottom + sz)
        if "openable" in o.tags and o.state == "closed":
            shell.door = self._box(self._door_half(shell), self._door_pos(shell, 0.0), 0.0)
        # contents in a row across the opening, on the shell's floor
        n = len(inside)
        across = (0.0, 1.0) if fx else (1.0, 0.0)
        span = (sy if fx else sx) - 2 * w
        for i, item in enumerate(inside):
            ix, iy, iz = _size(item)
            offset = -span / 2 + span * (i + 0.5) / n
            x = cx + across[0] * offset + fx * (hx * 0.2 if fx else 0)
            y = cy + across[1] * offset + fy * (hy * 0.2 if fy else 0)
            half = (
                min(ix, 0.8 * span / max(n, 1)) / 2,
                min(iy, 0.8 * span / max(n, 1)) / 2,
                iz / 2,
            )
            mass = max(item.weight_kg or 0.3, 0.02)
            b = self._box(half, (x, y, bottom + w + iz / 2 + 0.001), mass)
            self.bodies[item.name] = Body(item.name, b, "object", half, True, item)

    def _open_side(
        self, cx: float, cy: float, size: tuple[float, float, float], toward: tuple[float, float]
    ) -> tuple[float, float]:
        """The side a container opens to: the one facing its room's centre, unless the
        furniture leaves no room to stand in front of it (then the next best side)."""
        sides = [(1.0, 0.0), (-1.0, 0.0), (0.0, 1.0), (0.0, -1.0)]
        sides.sort(key=lambda s: -(s[0] * toward[0] + s[1] * toward[1]))
        for fx, fy in sides:
            reach = (size[0] / 2 if fx else size[1] / 2) + 0.55
            x, y = cx + fx * reach, cy + fy * reach
            if not self.floor.under_furniture(x, y, ROBOT_RADIUS_M):
                return (fx, fy)
        return _axis_toward(*toward)

    def footprint(self, name: str, rect: Rect, top_m: float) -> None:
        """Something standing on the floor: the planner drives around it."""
        self.floor.footprints.append((name, rect))
        self.tops[name] = top_m

    def _door_half(self, shell: Body) -> tuple[float, float, float]:
        hx, hy, hz = shell.half
        assert shell.front is not None
        return (WALL_M / 2, hy, hz) if shell.front[0] else (hx, WALL_M / 2, hz)

    def _door_pos(self, shell: Body, opened: float) -> tuple[float, float, float]:
        """The door slab: across the opening when closed, swung aside as `opened` → 1."""
        (x, y, z), _ = self.client.getBasePositionAndOrientation(shell.id)
        assert shell.front is not None
        fx, fy = shell.front
        hx, hy, _ = shell.half
        reach = hx if fx else hy
        side = hy if fx else hx
        out = reach + WALL_M / 2 + opened * side
        lateral = opened * (side + 0.05) * 2
        return (x + fx * out + (0 if fx else lateral), y + fy * out + (lateral if fx else 0), z)

    def set_door(self, name: str, opened: float) -> None:
        shell = self.bodies[name]
        if shell.door is None:
            if opened >= 1.0:
                return
            shell.door = self._box(self._door_half(shell), self._door_pos(shell, 1.0), 0.0)
        self.client.resetBasePositionAndOrientation(
            shell.door, self._door_pos(shell, opened), (0, 0, 0, 1)
        )

    def add_cylinder(
        self, name: str, kind: str, x: float, y: float, radius_m: float, height_m: float
    ) -> Body:
        c = self.client
        shape = c.createCollisionShape(pb.GEOM_CYLINDER, radius=radius_m, height=height_m)
        body = c.createMultiBody(0, shape, basePosition=(x, y, height_m / 2))
        entry = Body(name, body, kind, (radius_m, radius_m, height_m / 2))
        self.bodies[name] = entry
        if getattr(self, "robot", None) is not None:
            self._no_contact_if_overlapping(body)
        return entry

    def _no_contact_if_overlapping(self, body: int) -> None:
        """A person or an obstacle reported where the robot already is gets no physics
        contact with it, or the solver would fling the robot out at metres a second; the
        monitor still measures the overlap (a negative clearance) and the executor stops
        on it."""
        c, robot = self.client, self.robot
        if any(p[8] < 0.0 for p in c.getClosestPoints(robot.id, body, distance=0.0)):
            for link in range(-1, c.getNumJoints(robot.id)):
                c.setCollisionFilterPair(robot.id, body, link, -1, 0)

    def remove(self, name: str) -> None:
        body = self.bodies.pop(name, None)
        if body is not None:
            self.client.removeBody(body.id)

    # --- what perception sees -----------------------------------------------------------

    def discs(self) -> list[Disc]:
        """People and obstacles, as the planner keeps its distance from them."""
        out = []
        for b in self.bodies.values():
            if b.kind in ("human", "obstacle"):
                (x, y, _), _ = self.client.getBasePositionAndOrientation(b.id)
                out.append(Disc(b.name, x, y, b.half[0]))
        return out

    def position(self, name: str) -> tuple[float, float, float]:
        (x, y, z), _ = self.client.getBasePositionAndOrientation(self.bodies[name].id)
        return (float(x), float(y), float(z))

    def tilt_deg(self, name: str) -> float:
        _, q = self.client.getBasePositionAndOrientation(self.bodies[name].id)
        m = self.client.getMatrixFromQuaternion(q)
        return math.degrees(math.acos(max(-1.0, min(1.0, m[8]))))

    def clearance(
        self, kinds: tuple[str, ...] = ("human", "obstacle")
    ) -> tuple[float | None, str | None]:
        """The robot's closest distance to a person or an obstacle (m), and to whom."""
        best: tuple[float | None, str | None] = (None, None)
        for b in self.bodies.values():
            if b.kind not in kinds:
                continue
            points = self.client.getClosestPoints(self.robot.id, b.id, distance=5.0)
            if points:
                d = min(float(p[8]) for p in points)
                if best[0] is None or d < best[0]:
                    best = (d, b.name)
        return best

    def step(self) -> None:
        """One control step: the robot's commands, then SUBSTEPS physics steps with the
        base's pose command interpolated between them (no jerk on what it carries)."""
        robot = self.robot
        before = robot.pose()
        robot.apply_joints()
        start = robot.commanded
        end = (robot.x, robot.y, robot.yaw)
        for k in range(1, SUBSTEPS + 1):
            f = k / SUBSTEPS
            robot.apply_base(*(a + (b - a) * f for a, b in zip(start, end, strict=True)))
            self.client.stepSimulation()
        robot.commanded = end
        after = robot.pose()
        robot.odometry_mps = math.dist(before[:2], after[:2]) * CONTROL_HZ

    def close(self) -> None:
        with contextlib.suppress(pb.error):
            self.client.disconnect()


class Robot:
    """The simulated mobile manipulator: commands in, physical readings out."""

    def __init__(self, world: SimWorld, name: str, xy: tuple[float, float], yaw_deg: float) -> None:
        self.world = world
        self.name = name
        c = world.client
        with quiet():
            self.id = int(c.loadURDF(str(ROBOT_URDF), [xy[0], xy[1], BASE_Z]))
        self.joints = {
            c.getJointInfo(self.id, i)[1].decode(): i for i in range(c.getNumJoints(self.id))
        }
        self.x, self.y, self.yaw = xy[0], xy[1], math.radians(yaw_deg)
        self.base = c.createConstraint(
            self.id,
            -1,
            -1,
            -1,
            pb.JOINT_FIXED,
            [0, 0, 0],
            [0, 0, 0],
            [xy[0], xy[1], BASE_Z],
            childFrameOrientation=c.getQuaternionFromEuler([0, 0, self.yaw]),
        )
        c.resetBasePositionAndOrientation(
            self.id, [xy[0], xy[1], BASE_Z], c.getQuaternionFromEuler([0, 0, self.yaw])
        )
        c.changeDynamics(self.id, -1, activationState=pb.ACTIVATION_STATE_DISABLE_SLEEPING)
        for finger in ("left_finger_joint", "right_finger_joint"):
            c.changeDynamics(
                self.id, self.joints[finger], lateralFriction=FINGER_FRICTION, spinningFriction=0.05
            )
        for index in self.joints.values():
            info = c.getJointInfo(self.id, index)
            if info[2] != pb.JOINT_FIXED:  # make the URDF's limits hard stops
                c.changeDynamics(self.id, index, jointLowerLimit=info[8], jointUpperLimit=info[9])
        self.lift = 0.5
        self.extension = 0.0
        self.roll = 0.0
        self.finger_target = 0.07
        self.finger_force_n = 40.0
        self.holding: str | None = None
        self.commanded = (self.x, self.y, self.yaw)
        self.odometry_mps = 0.0  # the base's speed over the last control step
        for name_, value in (("lift", 0.5), ("arm_extension", 0.0), ("wrist_roll", 0.0)):
            c.resetJointState(self.id, self.joints[name_], value)
        for finger in ("left_finger_joint", "right_finger_joint"):
            c.resetJointState(self.id, self.joints[finger], 0.07)
        self.apply()
        # the grip point relative to the base at lift 0, extension 0
        gx, gz = self.grip_point_local()
        self.grip_x0 = gx
        self.grip_z0 = gz - 0.5

    def grip_point_local(self) -> tuple[float, float]:
        c = self.world.client
        left = c.getLinkState(
            self.id, self.joints["left_finger_joint"], computeForwardKinematics=True
        )[0]
        right = c.getLinkState(
            self.id, self.joints["right_finger_joint"], computeForwardKinematics=True
        )[0]
        mx, my, mz = [(a + b) / 2 for a, b in zip(left, right, strict=True)]
        dx, dy = mx - self.x, my - self.y
        forward = dx * math.cos(self.yaw) + dy * math.sin(self.yaw)
        return forward + 0.05, mz  # the fingers' pads are 5 cm ahead of their joints

    def apply(self) -> None:
        """Send the current commands to the base constraint and the joint motors."""
        self.apply_base(self.x, self.y, self.yaw)
        self.apply_joints()

    def apply_base(self, x: float, y: float, yaw: float) -> None:
        c = self.world.client
        c.changeConstraint(
            self.base, [x, y, BASE_Z], c.getQuaternionFromEuler([0, 0, yaw]), maxForce=20000
        )

    def apply_joints(self) -> None:
        c = self.world.client
        # joint, target, motor force (N or N·m), speed limit (m/s or rad/s)
        commands = [
            ("lift", self.lift, 600.0, 0.4),
            ("arm_extension", self.extension, 300.0, 0.3),
            ("wrist_roll", self.roll, 40.0, 1.0),
            ("left_finger_joint", self.finger_target, self.finger_force_n, 0.1),
            ("right_finger_joint", self.finger_target, self.finger_force_n, 0.1),
        ]
        for joint, target, force, speed in commands:
            c.setJointMotorControl2(
                self.id,
                self.joints[joint],
                pb.POSITION_CONTROL,
                targetPosition=target,
                force=force,
                maxVelocity=speed,
            )

    # --- readings -------------------------------------------------------------------------

    def pose(self) -> tuple[float, float, float]:
        (x, y, _), q = self.world.client.getBasePositionAndOrientation(self.id)
        yaw = self.world.client.getEulerFromQuaternion(q)[2]
        return float(x), float(y), float(yaw)

    def grip_force_n(self, target: str | None) -> float:
        """The clamping force on `target`: the mean of the two fingers' normal forces."""
        if target is None or target not in self.world.bodies:
            return 0.0
        c = self.world.client
        other = self.world.bodies[target].id
        total = 0.0
        for finger in ("left_finger_joint", "right_finger_joint"):
            points = c.getContactPoints(bodyA=self.id, bodyB=other, linkIndexA=self.joints[finger])
            total += sum(float(p[9]) for p in points)
        return total / 2

    def fingers_touching(self, target: str) -> int:
        c = self.world.client
        other = self.world.bodies[target].id
        return sum(
            1
            for finger in ("left_finger_joint", "right_finger_joint")
            if c.getContactPoints(bodyA=self.id, bodyB=other, linkIndexA=self.joints[finger])
        )

    def joint(self, name: str) -> float:
        return float(self.world.client.getJointState(self.id, self.joints[name])[0])

    def grip_world(self) -> tuple[float, float, float]:
        """Where the gripper's centre is now (from the joints), building frame."""
        x, y, yaw = self.pose()
        forward = self.grip_x0 + self.joint("arm_extension")
        z = self.grip_z0 + self.joint("lift")
        return (x + forward * math.cos(yaw), y + forward * math.sin(yaw), z)

    def state(self) -> dict[str, Any]:
        x, y, yaw = self.pose()
        return {
            "x": round(x, 4),
            "y": round(y, 4),
            "yaw_deg": round(math.degrees(yaw), 2),
            "velocity_mps": round(self.odometry_mps, 4),
            "lift_m": round(self.joint("lift"), 4),
            "extension_m": round(self.joint("arm_extension"), 4),
            "wrist_roll_deg": round(math.degrees(self.joint("wrist_roll")), 2),
            "gripper_m": round(self.joint("left_finger_joint") * 2, 4),
            "holding": self.holding,
        }
