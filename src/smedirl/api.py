"""The library's one training entry point for scripts: `train`, what `smedirl train` does.

Everything else a script needs is already a library function (`record_demos`, `build_dataset`,
`evaluate`, `read_metrics`, ...); `smedirl` re-exports them all, see docs/api.md.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from smedirl.configs import updated
from smedirl.io_utils import folder_lock

if TYPE_CHECKING:
    from smedirl.irl.config import TrainConfig


def train(
    data: str | Path, out: str | Path, config: TrainConfig | None = None, *, progress: bool = False
) -> list[dict]:
    """Train a reward net on the dataset folder `data` (`build_dataset`'s output) into the new
    run folder `out`, locked meanwhile; returns the per-epoch history (`out/metrics.csv`).

    `config` defaults to `TrainConfig()`; its net takes the dataset's channels whatever it says.
    Torch runs with the threads it is set to (`torch.set_num_threads`; one is fastest on shared
    cores). `irl:OUT` / `irl-sample:OUT` then name the trained policy.
    """
    from smedirl.irl.config import TrainConfig
    from smedirl.irl.data import read_dataset
    from smedirl.irl.trainer import Trainer

    dataset = read_dataset(Path(data))
    base = TrainConfig() if config is None else config
    config = updated(base, {"net": {"in_channels": dataset.samples.features.shape[1]}})
    with folder_lock(out):
        return Trainer(dataset, config, out, progress=progress).fit()
