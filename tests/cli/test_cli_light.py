"""The command line stays light: parsing and the baseline policies import no torch, Matplotlib,
imageio or Gymnasium (import times are printed by `python -X importtime`, never timed here)."""

from __future__ import annotations

import subprocess
import sys

#: Runs `smedirl ARGS...` as the console script does, then prints which heavy modules it imported.
PROBE = (
    "import sys; from smedirl.cli import main; rc = main(sys.argv[1:]); "
    "print('imported:', *[m for m in ('torch', 'matplotlib', 'imageio', 'gymnasium') if m in sys.modules]); "
    "sys.exit(rc)"
)


def heavy_imports(*args: str) -> list[str]:
    """The heavy modules `smedirl ARGS` imported in its own process (it must succeed)."""
    done = subprocess.run([sys.executable, "-c", PROBE, *args], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    return done.stdout.splitlines()[-1].split()[1:]


def test_help_imports_no_torch_matplotlib_imageio_or_gymnasium():
    assert heavy_imports("--help") == []
    assert heavy_imports("train", "--help") == []
    assert heavy_imports("reproduce", "--help") == []


def test_simulating_a_baseline_imports_no_torch(small_suite, tmp_path):
    out = tmp_path / "sim"
    args = ("simulate", "--policy", "orca", "--policy", "orca-backoff", "--episodes", str(small_suite))
    assert heavy_imports(*args, "--runs", "1", "--workers", "1", "--out", str(out)) == []
    assert (out / "metrics.csv").is_file()


def test_the_env_module_alone_brings_gymnasium():
    code = (
        "import sys, smedirl.sim, smedirl.irl.config, smedirl.study; assert 'gymnasium' not in sys.modules; "
        "assert 'torch' not in sys.modules; import gymnasium, smedirl.sim.env; "
        "assert 'smedirl/DoorCrossing-v0' in gymnasium.registry; assert smedirl.sim.DoorCrossingEnv"
    )
    subprocess.run([sys.executable, "-c", code], check=True, timeout=300)
