"""What decides a training run: `TrainConfig` (stored in every checkpoint's config.json) and
the `METHODS` it names, MEDIRL and S-MEDIRL, by the additions each turns on, and the reward
net's `RewardNetConfig`. Torch-free: parsing the command line needs these."""

from __future__ import annotations

from dataclasses import asdict, dataclass

from smedirl.configs import check_settings, setting


@dataclass(frozen=True)
class RewardNetConfig:
    """Architecture of the reward U-Net; stored in every checkpoint's config.json."""

    in_channels: int = setting(8, "feature channels C (read from the dataset)", within="[1, 256]", flag=False)
    channels: tuple[int, ...] = setting(
        (16, 32, 48, 64, 96), "U-Net width per level; depth = len - 1", within="[1, 1024]"
    )
    convs_per_block: int = setting(1, "3x3 conv + BatchNorm + ReLU layers per block", within="[1, 8]")
    reward_scale: float = setting(3.0, "reward = reward_scale * tanh(head)", within="(0, 100]")

    def __post_init__(self) -> None:
        object.__setattr__(self, "channels", tuple(int(c) for c in self.channels))
        if not 1 <= len(self.channels) <= 8:
            raise ValueError(f"channels: 1 to 8 levels, got {len(self.channels)}")
        check_settings(self)

    def to_dict(self) -> dict:
        """A JSON-ready dict (tuples as lists)."""
        d = asdict(self)
        d["channels"] = list(self.channels)
        return d

    @classmethod
    def from_dict(cls, d: dict) -> RewardNetConfig:
        """The inverse of `to_dict`; unknown keys raise TypeError."""
        return cls(**{**d, "channels": tuple(d.get("channels", cls.channels))})


@dataclass(frozen=True)
class Pieces:
    """Which of S-MEDIRL's three additions to MEDIRL a run uses."""

    extrapolate: bool  # extrapolated demonstrations as extra targets
    counter_stops: bool  # target 0 cut at the next stop
    smoothing: bool  # the bilateral loss on the reward map


#: method -> the additions it turns on (each can be overridden in TrainConfig).
METHODS: dict[str, Pieces] = {
    "medirl": Pieces(extrapolate=False, counter_stops=False, smoothing=False),
    "s-medirl": Pieces(extrapolate=True, counter_stops=True, smoothing=True),
}


@dataclass(frozen=True)
class TrainConfig:
    """Everything that decides a training run; stored in the checkpoint's config.json."""

    method: str = setting("medirl", "MEDIRL or S-MEDIRL (turns on the three additions)", choices=tuple(METHODS))
    epochs: int = setting(16, "total epochs (a resumed run continues up to this)", within="[1, 10000]")
    batch_size: int = setting(8, "frames per step", within="[1, 4096]")
    lr: float = setting(5e-4, "Adam learning rate", within="(0, 1]")
    weight_decay: float = setting(1e-4, "Adam's L2 term: the prior log P(theta)", within="[0, 1]")
    seed: int = setting(0, "seeds the net's initial weights, the shuffling and the split", within="[0, 4294967295]")
    device: str = setting(
        "cpu",
        "torch device for the net and the math",
        pattern=(r"cpu|mps|cuda(:[0-9]{1,2})?", "cpu, cuda, cuda:N or mps"),
    )
    val_fraction: float = setting(
        0.2, "share of demonstrations held out (at least one if >= 2 demos; 0: none)", within="[0, 1)"
    )
    val_demos: tuple[int, ...] | None = setting(
        None, "explicit held-out demo ids (overrides --val-fraction)", within="[0, 1000000]"
    )
    net: RewardNetConfig = setting(help="the reward net", default_factory=RewardNetConfig)
    extrapolate: bool | None = setting(None, "extrapolated demonstrations as extra targets; none: as the method says")
    counter_stops: bool | None = setting(None, "cut targets at the robot's next stop; none: as the method says")
    smoothing: bool | None = setting(None, "the bilateral loss on the reward map; none: as the method says")
    extrapolate_n: int = setting(6, "extrapolated targets per frame", within="[1, 64]")
    extrapolate_radius: float = setting(
        5.0, "cells (0.1 m) around the robot's cell they start in (5: the paper's 0.5 m)", within="(0, 1000]"
    )
    extrapolate_clearance: float = setting(
        0.0,
        "cells (0.1 m); > 0: human-aware extrapolation keeps this far "
        "from the human's path over the frame's window; 0: the "
        "paper's, human-blind",
        within="[0, 1000]",
    )
    stop_threshold: float = setting(3.0, "seconds a stop must last to count (counter-stops, goals)", within="[0, 1000]")
    smoothing_weight: float = setting(10.0, "weight of the bilateral loss, a mean over free pairs", within="[0, 1e6]")
    smoothing_radius: int = setting(2, "the bilateral window is (2 radius + 1)^2 cells", within="[1, 20]")
    sigma_s: float = setting(1.0, "spatial kernel width of the bilateral loss, cells", within="(0, 1000]")
    sigma_c: float = setting(0.5, "range kernel width of the bilateral loss, reward units", within="(0, 1000]")

    def __post_init__(self) -> None:
        check_settings(self)

    def pieces(self) -> Pieces:
        """The additions this run uses: the method's, with the explicit on/off fields applied."""
        base = METHODS[self.method]
        return Pieces(
            **{
                name: getattr(base, name) if getattr(self, name) is None else getattr(self, name)
                for name in ("extrapolate", "counter_stops", "smoothing")
            }
        )

    def to_dict(self) -> dict:
        """A JSON-ready dict."""
        d = asdict(self)
        d["net"] = self.net.to_dict()
        d["val_demos"] = None if self.val_demos is None else list(self.val_demos)
        return d

    @classmethod
    def from_dict(cls, d: dict) -> TrainConfig:
        """The inverse of `to_dict`; unknown keys raise TypeError."""
        d = dict(d)
        d["net"] = RewardNetConfig.from_dict(d.get("net", {}))
        if d.get("val_demos") is not None:
            d["val_demos"] = tuple(d["val_demos"])
        return cls(**d)
