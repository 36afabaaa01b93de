"""`smedirl train` as a process: one writer per run folder, and Ctrl-C keeps every finished epoch
(resumed, the run ends with the bits of an uninterrupted one)."""

from __future__ import annotations

import csv
import signal
import subprocess
import sys

import torch

from cli.cliproc import start_cli, wait_for
from smedirl.cli import main
from smedirl.irl.checkpoint import load_checkpoint
from smedirl.irl.trainer import EPOCHS_DIR, METRICS_FILE

TINY = ["--method", "medirl", "--batch-size", "8", "--lr", "0.01", "--seed", "5", "--channels", "4,8"]


def _train(data, run, *extra) -> list[str]:
    return ["train", "--data", str(data), "--out", str(run), *TINY, "--no-progress", *extra]


def _finished(run) -> int:
    """Epochs in the run's checkpoint, after checking every record of them agrees."""
    ckpt = load_checkpoint(run)
    with open(run / METRICS_FILE) as f:
        assert len(list(csv.DictReader(f))) == len(ckpt.config["history"]) == ckpt.epoch
    assert len(list((run / EPOCHS_DIR).iterdir())) == ckpt.epoch
    return ckpt.epoch


def test_two_trainings_on_one_run_folder_one_wins_the_other_is_refused(dataset_dir, tmp_path):
    run = tmp_path / "run"
    first = subprocess.Popen(
        _signalling_itself(signal.SIGSTOP, 1, *_train(dataset_dir, run, "--epochs", "4")),
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        wait_for(lambda: _stopped(first), first)  # it holds the folder while the others try
        others = [start_cli(*_train(dataset_dir, run, *extra)) for extra in (["--epochs", "2"], ["--resume"])]
        for other in others:
            _, err = other.communicate(timeout=120)
            assert other.returncode == 2 and f"{run}: in use by another smedirl process" in err
        first.send_signal(signal.SIGCONT)
        first.communicate(timeout=300)
    finally:
        first.send_signal(signal.SIGCONT)
        first.kill()
    assert first.returncode == 0 and _finished(run) == 4


def _signalling_itself(signum: int, epoch: int, *args: str) -> list[str]:
    """`smedirl ARGS` in a child that sends itself `signum` right after `epoch` is saved: the
    signal arrives mid-training at a known point, however fast the machine (sent from outside,
    a fast machine can finish every epoch before it arrives)."""
    code = (
        "import os, sys\n"
        "from smedirl.cli import main\n"
        "from smedirl.irl.trainer import Trainer\n"
        "save = Trainer._save\n"
        "def _save(self):\n"
        "    save(self)\n"
        f"    if self.epoch == {epoch}:\n"
        f"        os.kill(os.getpid(), {int(signum)})\n"
        "Trainer._save = _save\n"
        "sys.exit(main(sys.argv[1:]))"
    )
    return [sys.executable, "-c", code, *args]


def _stopped(proc: subprocess.Popen) -> bool:
    """Whether `proc` is stopped (state T in /proc)."""
    with open(f"/proc/{proc.pid}/stat") as f:
        return f.read().rsplit(")", 1)[1].split()[0] == "T"


def test_ctrl_c_keeps_the_finished_epochs_and_resume_ends_bit_identical(dataset_dir, tmp_path):
    run = tmp_path / "run"
    proc = subprocess.run(
        _signalling_itself(signal.SIGINT, 2, *_train(dataset_dir, run, "--epochs", "5")),
        capture_output=True,
        text=True,
        timeout=120,
    )
    err = proc.stderr
    assert proc.returncode == 130 and err == "smedirl: interrupted\n"
    assert _finished(run) == 2 and not (tmp_path / ".run.lock").exists()
    assert main(_train(dataset_dir, run, "--resume")) == 0
    assert main(_train(dataset_dir, tmp_path / "whole", "--epochs", "5")) == 0
    a, b = load_checkpoint(run), load_checkpoint(tmp_path / "whole")
    assert _finished(run) == 5 and torch.equal(a.generator_state, b.generator_state)
    wa, wb = a.net.state_dict(), b.net.state_dict()
    assert all(torch.equal(wa[k], wb[k]) for k in wb)
    sa, sb = a.optimizer_state, b.optimizer_state
    assert sa.keys() == sb.keys() and all(torch.equal(sa[i][k], sb[i][k]) for i in sb for k in sb[i])


def test_train_into_a_file_fails_before_any_work(dataset_dir, tmp_path, capsys):
    file = tmp_path / "run"
    file.write_text("x")
    assert main(_train(dataset_dir, file, "--epochs", "1")) == 2
    assert capsys.readouterr().err == f"smedirl: error: {file}: exists and is not a folder\n"
    assert file.read_text() == "x" and sorted(p.name for p in tmp_path.iterdir()) == ["data", "run"]
