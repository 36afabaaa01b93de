"""Reading exports back with the libraries that wrote them: messages grouped by topic."""

from __future__ import annotations

import math
from collections import defaultdict
from pathlib import Path

import yaml
from mcap.reader import make_reader
from mcap_protobuf.decoder import DecoderFactory
from rosbags.rosbag2 import Reader
from rosbags.typesys import Stores, get_typestore

TYPESTORE = get_typestore(Stores.ROS2_JAZZY)


def read_mcap(path: Path) -> tuple[dict[str, list], dict[str, dict[str, str]]]:
    """{topic: [(log time ns, decoded protobuf message)]} in time order, and the metadata records."""
    with open(path, "rb") as fh:
        reader = make_reader(fh, decoder_factories=[DecoderFactory()])
        topics = defaultdict(list)
        for _, channel, message, decoded in reader.iter_decoded_messages():
            assert message.publish_time == message.log_time
            topics[channel.topic].append((message.log_time, decoded))
        metadata = {m.name: dict(m.metadata) for m in reader.iter_metadata()}
    return dict(topics), metadata


def read_bag(path: Path) -> tuple[dict[str, list], dict[str, str], dict[str, str]]:
    """{topic: [(time ns, deserialized message)]} in time order, {topic: message type} and the
    bag's custom_data."""
    with Reader(path) as reader:
        topics = defaultdict(list)
        for connection, ns, raw in reader.messages(connections=reader.connections):
            topics[connection.topic].append((ns, TYPESTORE.deserialize_cdr(raw, connection.msgtype)))
        types = {c.topic: c.msgtype for c in reader.connections}
    info = yaml.safe_load((path / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    return dict(topics), types, info["custom_data"] or {}


def agent_arrays(log) -> dict[str, tuple]:
    """Each agent's (position [S, 2], velocity [S, 2], heading [S]) arrays of a log, by the
    export's agent names: "robot", "human0", "human1", ..."""
    out = {"robot": (log.robot_position, log.robot_velocity, log.robot_heading)}
    for k in range(log.humans):
        out[f"human{k}"] = (log.human_position[:, k], log.human_velocity[:, k], log.human_heading[:, k])
    return out


def yaw(q) -> float:
    """The rotation about z of a planar quaternion (x = y = 0)."""
    assert q.x == 0 and q.y == 0
    return 2 * math.atan2(q.z, q.w)


def angle_gap(a: float, b: float) -> float:
    """|a - b| as angles (wrapped)."""
    return abs(math.remainder(a - b, 2 * math.pi))
