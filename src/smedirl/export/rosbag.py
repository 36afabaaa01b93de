"""rosbag2 export: standard ROS 2 messages (CDR, Jazzy's definitions) written with `rosbags`.

Topics, frames and times: docs/formats.md, "Export: MCAP and rosbag2". The storage is SQLite
(``NAME/NAME.db3``), which ROS 2 reads without a storage plugin; all transforms go on ``/tf``, the
one topic tf2 listens to, with per-run child frames. Agents are named as `Run.agents` says:
"robot", "human0", "human1", ...
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from pathlib import Path
from typing import Any, Final

import numpy as np
from rosbags.rosbag2 import Writer
from rosbags.typesys import Stores, get_typestore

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

TYPESTORE = get_typestore(Stores.ROS2_JAZZY)
T = TYPESTORE.types
BAG_VERSION: Final = 9  # rosbag2's metadata version: Jazzy's


def write_rosbag2(runs: list[Run], path: Path) -> None:
    """Write every run's messages as the rosbag2 folder `path` (which must not exist); its
    metadata.yaml's custom_data lists the runs (`smedirl.runs`: namespace -> episode summary)."""
    writer = Writer(path, version=BAG_VERSION)
    writer.set_custom_data("smedirl.runs", json.dumps({r.namespace: episode_info(r) for r in runs}))
    writer.open()
    connections: dict[str, Any] = {}
    try:
        for topic, ns, message in merged(runs, run_messages):
            if topic not in connections:
                connections[topic] = writer.add_connection(topic, message.__msgtype__, typestore=TYPESTORE)
            writer.write(connections[topic], ns, TYPESTORE.serialize_cdr(message, message.__msgtype__))
    finally:
        writer.close()


def run_messages(run: Run) -> Iterator[Message]:
    """(topic, time ns, message) of one run in time order."""
    t0 = stamp(run.log.time[0])
    yield run.topic("map"), t0, occupancy_grid(t0, run.scene.grid, occupancy_cells(run.scene))
    info = episode_info(run) | {"meta": run.log.meta}
    yield run.topic("episode"), t0, T["std_msgs/msg/String"](data=json.dumps(info))
    for kind, index in timeline(run):
        yield from _step(run, index) if kind == "row" else _plan(run, index)


def _step(run: Run, i: int) -> list[Message]:
    """Row `i`: every agent's transform (on /tf), pose and velocity, and the robot's waypoint."""
    log = run.log
    ns = stamp(log.time[i])
    agents = run.states(i)
    transforms = [
        T["geometry_msgs/msg/TransformStamped"](
            header=header(ns),
            child_frame_id=run.frame(agent),
            transform=T["geometry_msgs/msg/Transform"](translation=vector(p), rotation=quaternion(h)),
        )
        for agent, (p, _, h) in agents.items()
    ]
    out: list[Message] = [("/tf", ns, T["tf2_msgs/msg/TFMessage"](transforms=transforms))]
    for agent, (p, v, h) in agents.items():
        out.append((run.topic(f"{agent}/pose"), ns, pose_stamped(ns, p, h)))
        twist = T["geometry_msgs/msg/Twist"](linear=vector(v), angular=vector((0.0, 0.0)))
        out.append(
            (run.topic(f"{agent}/velocity"), ns, T["geometry_msgs/msg/TwistStamped"](header=header(ns), twist=twist))
        )
    point = T["geometry_msgs/msg/Point"](x=float(log.waypoint[i, 0]), y=float(log.waypoint[i, 1]), z=0.0)
    out.append((run.topic("waypoint"), ns, T["geometry_msgs/msg/PointStamped"](header=header(ns), point=point)))
    return out


def _plan(run: Run, k: int) -> list[Message]:
    """Replan `k`: its path, its reward map scaled for display and the reward's exact values."""
    plans = run.log.plans
    assert plans is not None
    ns = stamp(plans.time[k])
    path = T["nav_msgs/msg/Path"](header=header(ns), poses=[pose_stamped(ns, p, 0.0) for p in plans.path[k]])
    reward = plans.reward[k]
    low, span = float(reward.min()), float(reward.max() - reward.min())
    scaled = np.zeros(reward.shape) if span == 0 else (reward - low) / span * 100
    dims = [
        T["std_msgs/msg/MultiArrayDimension"](label="rows", size=reward.shape[0], stride=reward.size),
        T["std_msgs/msg/MultiArrayDimension"](label="cols", size=reward.shape[1], stride=reward.shape[1]),
    ]
    values = T["std_msgs/msg/Float32MultiArray"](
        layout=T["std_msgs/msg/MultiArrayLayout"](dim=dims, data_offset=0),
        data=np.ascontiguousarray(reward, dtype=np.float32).ravel(),
    )
    return [
        (run.topic("plan"), ns, path),
        (run.topic("reward"), ns, occupancy_grid(ns, plans.grid_at(k), np.rint(scaled).astype(np.int8))),
        (run.topic("reward/values"), ns, values),
    ]


def occupancy_grid(ns: int, grid: Grid, cells: np.ndarray) -> Any:
    """A nav_msgs/OccupancyGrid of int8 `cells` [rows, cols] on `grid` (rows along +y)."""
    info = T["nav_msgs/msg/MapMetaData"](
        map_load_time=time(ns),
        resolution=grid.resolution,
        width=grid.cols,
        height=grid.rows,
        origin=pose((grid.x0, grid.y0), 0.0),
    )
    return T["nav_msgs/msg/OccupancyGrid"](
        header=header(ns), info=info, data=np.ascontiguousarray(cells, np.int8).ravel()
    )


def pose_stamped(ns: int, point, yaw: float) -> Any:
    """A geometry_msgs/PoseStamped in the world frame."""
    return T["geometry_msgs/msg/PoseStamped"](header=header(ns), pose=pose(point, yaw))


def pose(point, yaw: float) -> Any:
    """A geometry_msgs/Pose at (x, y, 0) turned by `yaw` about z."""
    return T["geometry_msgs/msg/Pose"](
        position=T["geometry_msgs/msg/Point"](x=float(point[0]), y=float(point[1]), z=0.0), orientation=quaternion(yaw)
    )


def vector(v) -> Any:
    """A geometry_msgs/Vector3 (x, y, 0)."""
    return T["geometry_msgs/msg/Vector3"](x=float(v[0]), y=float(v[1]), z=0.0)


def quaternion(yaw: float) -> Any:
    """The geometry_msgs/Quaternion of a rotation by `yaw` rad about z."""
    x, y, z, w = yaw_quaternion(float(yaw))
    return T["geometry_msgs/msg/Quaternion"](x=x, y=y, z=z, w=w)


def header(ns: int) -> Any:
    """A std_msgs/Header at `ns` in the world frame."""
    return T["std_msgs/msg/Header"](stamp=time(ns), frame_id=WORLD_FRAME)


def time(ns: int) -> Any:
    """A builtin_interfaces/Time of `ns` nanoseconds."""
    return T["builtin_interfaces/msg/Time"](sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)
