"""One writer per folder: an OS lock (flock), refused at once for a second writer, freed by a kill."""

from __future__ import annotations

import signal
import subprocess
import sys
import textwrap

import pytest

from smedirl.errors import InputError
from smedirl.io_utils import folder_lock, staged_output

HOLD = textwrap.dedent(
    """
    import sys
    from smedirl.io_utils import folder_lock
    with folder_lock(sys.argv[1]):
        print("locked", flush=True)
        sys.stdin.read()
    """
)


def test_a_second_writer_is_refused_while_the_first_holds_the_folder(tmp_path):
    out = tmp_path / "out"
    with folder_lock(out) as folder:
        assert folder == out and (tmp_path / ".out.lock").exists()
        for attempt in (lambda: folder_lock(out), lambda: staged_output(out, "simulate")):
            with pytest.raises(InputError, match="in use by another smedirl process") as err:
                with attempt():
                    pass
            assert err.value.source == str(out)
        with folder_lock(tmp_path / "other"):  # other folders are free
            pass
    assert not (tmp_path / ".out.lock").exists()
    with folder_lock(out):  # free again
        pass


def test_another_process_holding_the_lock_refuses_us_and_a_kill_frees_it(tmp_path):
    out = tmp_path / "out"
    holder = subprocess.Popen(
        [sys.executable, "-c", HOLD, str(out)], stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True
    )
    try:
        assert holder.stdout.readline() == "locked\n"
        with pytest.raises(InputError, match="in use by another smedirl process"):
            with staged_output(out, "simulate"):
                pass
        holder.send_signal(signal.SIGKILL)
        holder.wait(timeout=30)
    finally:
        holder.kill()
    assert (tmp_path / ".out.lock").exists()  # left by the kill, but no longer held
    with staged_output(out, "simulate") as tmp:
        (tmp / "a").write_text("1")
    assert (out / "a").read_text() == "1" and not (tmp_path / ".out.lock").exists()
