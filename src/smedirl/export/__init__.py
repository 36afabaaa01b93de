"""Export trajectory logs to MCAP (Foxglove) and rosbag2 (ROS 2): `export_logs`.

One log, or every log of a simulate / evaluate / demos folder, goes into one output: an
``.mcap`` file of Foxglove protobuf messages, or a rosbag2 folder of standard ROS 2 messages.
Each run gets its own topic namespace (`smedirl.export.runs`); the topics, frames and times
are listed in docs/formats.md ("Export: MCAP and rosbag2"). Importing this module is cheap:
the logs' readers and the writers' libraries (the `export` extra) are imported when called.
"""

from __future__ import annotations

import os
from pathlib import Path

from smedirl.errors import InputError

#: The output formats: name -> what `--out` is.
FORMATS = {"mcap": "an .mcap file", "rosbag2": "a rosbag2 folder (metadata.yaml + .db3)"}


def export_logs(source: str | Path, to: str, out: str | Path, overwrite: bool = False) -> int:
    """Write the run(s) at `source` as `to` ("mcap" or "rosbag2") at `out`; the number of runs.

    `out` is written atomically: nothing of it exists until it is complete, and an existing
    `out` is refused unless `overwrite`.
    """
    if to not in FORMATS:
        raise InputError(None, "--to", f"unknown format {to!r} (known: {', '.join(FORMATS)})")
    from smedirl.export.runs import find_runs
    from smedirl.export.target import published

    if os.path.realpath(out) == os.path.realpath(source):
        raise InputError(out, "--out", "is the input PATH itself: choose another --out")
    write = _writer(to)
    runs = find_runs(Path(source))
    with published(Path(out), overwrite, folder=to == "rosbag2") as staged:
        write(runs, staged)
    return len(runs)


def _writer(to: str):
    """The writer function of format `to`, its library imported now."""
    try:
        if to == "mcap":
            from smedirl.export.mcap_file import write_mcap

            return write_mcap
        from smedirl.export.rosbag import write_rosbag2

        return write_rosbag2
    except ImportError as err:
        raise InputError(
            None,
            "--to",
            f"the {to} export needs the package {(err.name or '?').split('.')[0]}: install smedirl[export]",
        ) from None
