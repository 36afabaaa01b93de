"""MCAP export: Foxglove protobuf messages (`foxglove-schemas-protobuf`), one namespace per run.

Topics, frames and times: docs/formats.md, "Export: MCAP and rosbag2". Foxglove's 3D panel
draws the map and reward `Grid`s, the robot and every human (`SceneUpdate` cylinders locked to
their frames, moved by `FrameTransforms`; human k in `HUMAN_COLORS[k]`), the poses
(`PoseInFrame`) and the plan (a `SceneUpdate` line); its Plot panel reads the velocities off
the `Odometry` topics and its Log panel the episode. Agents are named as `Run.agents` says:
"robot", "human0", "human1", ...
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterator
from pathlib import Path

import numpy as np
from foxglove_schemas_protobuf.Color_pb2 import Color
from foxglove_schemas_protobuf.CylinderPrimitive_pb2 import CylinderPrimitive
from foxglove_schemas_protobuf.FrameTransform_pb2 import FrameTransform
from foxglove_schemas_protobuf.FrameTransforms_pb2 import FrameTransforms
from foxglove_schemas_protobuf.Grid_pb2 import Grid as GridMessage
from foxglove_schemas_protobuf.LinePrimitive_pb2 import LinePrimitive
from foxglove_schemas_protobuf.Log_pb2 import Log
from foxglove_schemas_protobuf.Odometry_pb2 import Odometry
from foxglove_schemas_protobuf.PackedElementField_pb2 import PackedElementField
from foxglove_schemas_protobuf.Point3_pb2 import Point3
from foxglove_schemas_protobuf.Pose_pb2 import Pose
from foxglove_schemas_protobuf.PoseInFrame_pb2 import PoseInFrame
from foxglove_schemas_protobuf.Quaternion_pb2 import Quaternion
from foxglove_schemas_protobuf.SceneEntity_pb2 import SceneEntity
from foxglove_schemas_protobuf.SceneUpdate_pb2 import SceneUpdate
from foxglove_schemas_protobuf.SpherePrimitive_pb2 import SpherePrimitive
from foxglove_schemas_protobuf.Vector2_pb2 import Vector2
from foxglove_schemas_protobuf.Vector3_pb2 import Vector3
from google.protobuf.timestamp_pb2 import Timestamp
from mcap_protobuf.writer import Writer

from smedirl.export.runs import (
    WORLD_FRAME,
    Message,
    Run,
    episode_info,
    merged,
    occupancy_cells,
    stamp,
    timeline,
    yaw_quaternion,
)
from smedirl.scene import Grid

ROBOT_COLOR = Color(r=0.12, g=0.47, b=0.71, a=0.9)
#: Human k's colour (the animations' hues: orange, magenta, violet, gold).
HUMAN_COLORS = (
    Color(r=1.0, g=0.5, b=0.05, a=0.9),
    Color(r=0.85, g=0.1, b=0.55, a=0.9),
    Color(r=0.55, g=0.25, b=0.85, a=0.9),
    Color(r=0.9, g=0.75, b=0.0, a=0.9),
)
PLAN_COLOR = Color(r=0.17, g=0.63, b=0.17, a=1.0)
AGENT_HEIGHT = 0.3  # m, of the agents' cylinders


def write_mcap(runs: list[Run], path: Path) -> None:
    """Write every run's messages (each run's in time order) and one metadata record per run
    (`smedirl.run/<namespace>`) to the MCAP file `path`."""
    with open(path, "wb") as fh:
        writer = Writer(fh)
        for topic, ns, message in merged(runs, run_messages):
            writer.write_message(topic, message, log_time=ns, publish_time=ns)
        for run in runs:
            info = episode_info(run) | {"meta": run.log.meta}
            writer.add_metadata(f"smedirl.run/{run.namespace}", {k: json.dumps(v) for k, v in info.items()})
        writer.finish()


def run_messages(run: Run) -> Iterator[Message]:
    """(topic, time ns, message) of one run in time order."""
    yield from _static(run)
    for kind, index in timeline(run):
        yield from _step(run, index) if kind == "row" else _plan(run, index)
    outcome, t1 = run.log.meta["outcome"], stamp(run.log.time[-1])
    text = f"{outcome['status']} after {outcome['duration']:g} s ({outcome['steps']} steps)"
    yield run.topic("episode"), t1, Log(timestamp=timestamp(t1), level=Log.INFO, message=text, name=run.namespace)


def _static(run: Run) -> Iterator[Message]:
    """The map, the agents' shapes and goals, and the episode's metadata, at the first row."""
    log, scene = run.log, run.scene
    t0 = stamp(log.time[0])
    cells = occupancy_cells(scene).astype(np.uint8)
    yield run.topic("map"), t0, grid_message(t0, scene.grid, cells.tobytes(), "occupancy", PackedElementField.UINT8, 1)
    radii = log.meta["radii"]
    looks = [(radii["robot"], ROBOT_COLOR), *((radii["human"], color) for color in HUMAN_COLORS[: log.humans])]
    goals = run.goals()
    entities = [_disk(t0, agent, run.frame(agent), radius, color) for agent, (radius, color) in zip(run.agents, looks)]
    entities += [_goal(t0, f"{agent}_goal", goals[agent], color) for agent, (_, color) in zip(run.agents, looks)]
    yield run.topic("scene"), t0, SceneUpdate(entities=entities)
    info = json.dumps(episode_info(run))
    yield run.topic("episode"), t0, Log(timestamp=timestamp(t0), level=Log.INFO, message=info, name=run.namespace)


def _step(run: Run, i: int) -> list[Message]:
    """Row `i`: every agent's transform, pose and odometry, and the robot's waypoint."""
    log = run.log
    ns = stamp(log.time[i])
    agents = run.states(i)
    transforms = [
        FrameTransform(
            timestamp=timestamp(ns),
            parent_frame_id=WORLD_FRAME,
            child_frame_id=run.frame(agent),
            translation=Vector3(x=p[0], y=p[1], z=0.0),
            rotation=quaternion(h),
        )
        for agent, (p, _, h) in agents.items()
    ]
    out: list[Message] = [(run.topic("tf"), ns, FrameTransforms(transforms=transforms))]
    for agent, (p, v, h) in agents.items():
        out.append(
            (
                run.topic(f"{agent}/pose"),
                ns,
                PoseInFrame(timestamp=timestamp(ns), frame_id=WORLD_FRAME, pose=pose(p, h)),
            )
        )
        c, s = math.cos(h), math.sin(h)  # the velocity in the body frame: rotated by -heading
        odometry = Odometry(
            timestamp=timestamp(ns),
            frame_id=WORLD_FRAME,
            body_frame_id=run.frame(agent),
            pose=pose(p, h),
            linear_velocity=Vector3(x=c * v[0] + s * v[1], y=-s * v[0] + c * v[1], z=0.0),
        )
        out.append((run.topic(f"{agent}/odometry"), ns, odometry))
    waypoint = PoseInFrame(timestamp=timestamp(ns), frame_id=WORLD_FRAME, pose=pose(log.waypoint[i], 0.0))
    out.append((run.topic("waypoint"), ns, waypoint))
    return out


def _plan(run: Run, k: int) -> list[Message]:
    """Replan `k`: its path as a line (entity "plan", replacing the last) and its reward map."""
    plans = run.log.plans
    assert plans is not None
    ns = stamp(plans.time[k])
    line = LinePrimitive(
        type=LinePrimitive.LINE_STRIP,
        pose=pose((0.0, 0.0), 0.0),
        thickness=0.05,
        points=[Point3(x=x, y=y, z=0.05) for x, y in plans.path[k]],
        color=PLAN_COLOR,
    )
    update = SceneUpdate(entities=[SceneEntity(timestamp=timestamp(ns), frame_id=WORLD_FRAME, id="plan", lines=[line])])
    reward = np.ascontiguousarray(plans.reward[k], dtype="<f4").tobytes()
    grid = grid_message(ns, plans.grid_at(k), reward, "reward", PackedElementField.FLOAT32, 4)
    return [(run.topic("plan"), ns, update), (run.topic("reward"), ns, grid)]


def grid_message(
    ns: int, grid: Grid, data: bytes, field: str, kind: PackedElementField.NumericType.ValueType, size: int
) -> GridMessage:
    """A one-field foxglove.Grid on `grid` (cell (0, 0) at its lower-left corner, rows along +y)."""
    return GridMessage(
        timestamp=timestamp(ns),
        frame_id=WORLD_FRAME,
        pose=pose((grid.x0, grid.y0), 0.0),
        column_count=grid.cols,
        cell_size=Vector2(x=grid.resolution, y=grid.resolution),
        row_stride=grid.cols * size,
        cell_stride=size,
        fields=[PackedElementField(name=field, offset=0, type=kind)],
        data=data,
    )


def _disk(ns: int, name: str, frame: str, radius: float, color: Color) -> SceneEntity:
    """An agent's disk, locked to its frame (moved by the transforms)."""
    cylinder = CylinderPrimitive(
        pose=Pose(position=Vector3(x=0.0, y=0.0, z=AGENT_HEIGHT / 2), orientation=Quaternion(w=1.0)),
        size=Vector3(x=2 * radius, y=2 * radius, z=AGENT_HEIGHT),
        bottom_scale=1.0,
        top_scale=1.0,
        color=color,
    )
    return SceneEntity(timestamp=timestamp(ns), frame_id=frame, id=name, frame_locked=True, cylinders=[cylinder])


def _goal(ns: int, name: str, point, color: Color) -> SceneEntity:
    """A small sphere at a goal, in the world frame."""
    sphere = SpherePrimitive(pose=pose(point, 0.0), size=Vector3(x=0.2, y=0.2, z=0.2), color=color)
    return SceneEntity(timestamp=timestamp(ns), frame_id=WORLD_FRAME, id=name, spheres=[sphere])


def pose(point, yaw: float) -> Pose:
    """A Pose at (x, y, 0) turned by `yaw` about z."""
    return Pose(position=Vector3(x=float(point[0]), y=float(point[1]), z=0.0), orientation=quaternion(yaw))


def quaternion(yaw: float) -> Quaternion:
    """The Quaternion of a rotation by `yaw` rad about z."""
    x, y, z, w = yaw_quaternion(float(yaw))
    return Quaternion(x=x, y=y, z=z, w=w)


def timestamp(ns: int) -> Timestamp:
    """A protobuf Timestamp of `ns` nanoseconds."""
    return Timestamp(seconds=ns // 1_000_000_000, nanos=ns % 1_000_000_000)
