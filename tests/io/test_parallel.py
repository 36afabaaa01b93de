"""parallel_map: a worker's error reaches the caller intact and never hangs it; interrupts are prompt."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from smedirl.parallel import parallel_map

HERE = Path(__file__).parent

RAISE = textwrap.dedent(
    """
    import sys
    sys.path.insert(0, sys.argv[1])
    from workers import fail_at_three
    from smedirl.parallel import parallel_map
    try:
        parallel_map(fail_at_three, [(i, sys.argv[2]) for i in range(8)], workers=2)
    except Exception as err:
        print(type(err).__name__ + "|" + str(err))
    """
)

INTERRUPT = textwrap.dedent(
    """
    import signal, sys
    signal.signal(signal.SIGINT, signal.default_int_handler)  # even if started with SIGINT ignored
    sys.path.insert(0, sys.argv[1])
    from workers import slow
    from smedirl.parallel import parallel_map
    print("started", flush=True)
    try:
        parallel_map(slow, list(range(4)), workers=2)
    except KeyboardInterrupt:
        print("interrupted", flush=True)
    """
)


def _run(script: str, *args: str) -> subprocess.CompletedProcess:
    """Run `script` in a fresh interpreter; a hang fails the test after 120 s."""
    return subprocess.run([sys.executable, "-c", script, str(HERE), *args], capture_output=True, text=True, timeout=120)


def test_results_come_back_in_order_inline_and_in_workers():
    sys.path.insert(0, str(HERE))
    from workers import square

    jobs = list(range(7))
    assert parallel_map(square, jobs, workers=1) == parallel_map(square, jobs, workers=3) == [x * x for x in jobs]
    assert parallel_map(square, [], workers=2) == []


@pytest.mark.parametrize(
    "kind, types, message",
    [
        ("smedirl", {"SmedirlError"}, "episode.yaml: field 'speed': must be positive"),
        ("input", {"InputError", "SmedirlError"}, "episode.yaml: field 'speed': must be positive"),
        ("unloadable", {"SmedirlError"}, "episode.yaml: must be positive"),
        ("unpicklable", {"RuntimeError"}, "Unpicklable in a worker process: a bug"),
    ],
)
def test_a_workers_error_reaches_the_caller_without_a_hang(kind, types, message):
    done = _run(RAISE, kind)
    assert done.returncode == 0, done.stderr
    name, text = done.stdout.strip().split("|", 1)
    assert name in types and text == message


def test_an_interrupt_terminates_the_pool_promptly_without_worker_tracebacks():
    proc = subprocess.Popen(
        [sys.executable, "-c", INTERRUPT, str(HERE)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,  # Ctrl-C reaches the whole group: parent, forkserver and workers
    )
    try:
        assert proc.stdout.readline() == "started\n"
        jobs = 0
        while jobs < 2:  # both workers are sleeping in their jobs (however slowly they started)
            line = proc.stdout.readline()
            assert line, "the script ended before its jobs started"
            jobs += line.startswith("job ")
        start = time.monotonic()
        os.killpg(proc.pid, signal.SIGINT)
        out, err = proc.communicate(timeout=60)
    finally:
        proc.kill()
    assert out.strip().splitlines()[-1:] == ["interrupted"] and time.monotonic() - start < 20
    assert "Traceback" not in err, err


def test_the_ray_backend_without_ray_installed_is_one_clear_line(tmp_path, monkeypatch, capsys):
    from smedirl.cli import main
    from smedirl.errors import InputError
    from smedirl.parallel import Backend

    monkeypatch.setitem(sys.modules, "ray", None)  # `import ray` now fails as if it were absent
    sys.path.insert(0, str(HERE))
    from workers import square

    with pytest.raises(InputError, match=r"install smedirl\[ray\]"):
        parallel_map(square, [1, 2], backend=Backend("ray"))
    space = tmp_path / "space.yaml"
    space.write_text("plan_horizon: {choice: [10, 20]}\n")
    for argv in (
        ["simulate", "--episodes", "val", "--policy", "orca", "--backend", "ray", "--out", str(tmp_path / "s")],
        ["tune", "--space", str(space), "--out", str(tmp_path / "t")],
    ):
        assert main(argv) == 2
        err = capsys.readouterr().err
        assert err == "smedirl: error: <input>: field '--backend': ray is not installed: install smedirl[ray]\n"
    assert not (tmp_path / "s").exists() and not (tmp_path / "t").exists()


def test_no_command_imports_ray_unless_asked_for():
    script = (
        "import sys; from smedirl.cli import build_parser; import smedirl.tune, smedirl.study;"
        " build_parser(); print('ray' in sys.modules)"
    )
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120)
    assert done.stdout == "False\n", done.stderr


def test_a_ray_address_needs_the_ray_backend(tmp_path, capsys):
    from smedirl.cli import main

    assert main(["simulate", "--policy", "orca", "--ray-address", "auto", "--out", str(tmp_path / "x")]) == 2
    assert "field '--ray-address': needs --backend ray" in capsys.readouterr().err


def test_pool_workers_compute_on_one_thread(monkeypatch):
    """Two workers with two threads each would oversubscribe two cores."""
    from workers import torch_threads

    monkeypatch.delenv("OMP_NUM_THREADS", raising=False)
    assert parallel_map(torch_threads, [0, 1, 2, 3], workers=2) == [1, 1, 1, 1]
