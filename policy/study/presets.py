"""The study's presets: ``tiny`` (CI), ``cpu`` (this 2-core machine), ``paper``.

A preset fixes everything that changes a number of the study: the data (suites,
route subsets, frame caps), the training (model preset, input size, epochs,
batches), the closed-loop protocol (evaluation routes, the 1W runs and the AW
weathers, traffic, how often the network runs) and the task-wise drives. What
only changes the speed (``--workers``, ``--backend``) is not part of it.

Every way a preset departs from the paper's protocol is listed in its
``reductions`` (written to study.json and the README), so nothing is silently
different. The paper preset's only entry is the brake fix of training
(``policy.train.brake``), which every preset shares.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
from dataclasses import dataclass, field

from scenarios import weather as wx

PRESET_NAMES = ("tiny", "cpu", "paper")
MODELS = ("x13", "s13", "cilrs", "aim", "lf", "gf", "tf")
DATASETS = ("1W", "AW")
SCENARIOS = ("1W-N", "1W-A", "AW-N", "AW-A")
ABLATION_POLICIES = ("mlp_only", "pid_only", "both_must")  # one_of = x13's cell
# A short stretch of the smoke suite's route 1 in Tiny (16 m, through the
# Scenario4 trigger at x = -14.3 m; route timeout 17 s), for the tiny preset.
TINY_ROUTE_XML = """<?xml version="1.0" encoding="utf-8"?>
<routes>
  <route id="0" town="Tiny">
    <waypoint x="-4.00" y="2.13" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-20.00" y="2.00" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
  </route>
</routes>
"""


@dataclass(frozen=True)
class StudyPreset:
    """Everything that determines the study's numbers (module docstring).

    Attributes:
        name: "tiny", "cpu" or "paper".
        seed: base seed of collection, training and evaluation.
        train_suite, train_subset, train_frames: the training data (suite, CARLA
            route subset or None, frame cap per data set or None).
        val_suite, val_subset, val_frames: the validation data.
        train_route_frames, val_route_frames: frames of one route at most (None:
            whole routes); set, the routes run round-robin over the towns so
            the frame budget covers every town of the split.
        model_preset: the models' config preset ("cpu": 128 px, "paper": 256 px).
        image_size: input side override [px] (None: the preset's).
        epochs: training epochs (None: until early stop).
        max_batches: batches per epoch cap (None: all).
        batch_size: None (the preset's: 8 cpu, 20 paper) or an override.
        stationary_keep: 1 in N frames of stationary waits kept in training.
        eval_routes: suite name or routes XML ("tiny": the preset's own file).
        eval_subset: CARLA route subset of ``eval_routes`` (None: all).
        runs_1w: 1W runs (ClearNoon, seeds S, S+1, ...; the paper: 3).
        weathers_aw: AW weathers, one run each with seed S (the paper: all 14).
        traffic: background traffic in the closed loop.
        model_every: learned agents run their network every n-th tick.
        taskwise_frames: frame cap of each task-wise expert drive (None: all).
        brake_loss: x13 / s13 brake training ("bce": the fix; "l1": the paper's).
        reductions: every departure from the paper's protocol, in words.
    """

    name: str
    seed: int = 0
    train_suite: str = "training"
    train_subset: str | None = None
    train_frames: int | None = None
    val_suite: str = "validation"
    val_subset: str | None = None
    val_frames: int | None = None
    train_route_frames: int | None = None
    val_route_frames: int | None = None
    model_preset: str = "paper"
    image_size: int | None = None
    epochs: int | None = None
    max_batches: int | None = None
    batch_size: int | None = None
    stationary_keep: int = 1
    eval_routes: str = "town05_long"
    eval_subset: str | None = None
    runs_1w: int = 3
    weathers_aw: tuple[str, ...] = tuple(wx.PRESET_NAMES)
    traffic: bool = True
    model_every: int = 1
    taskwise_frames: int | None = None
    brake_loss: str = "bce"
    reductions: tuple[str, ...] = field(default_factory=tuple)

    def to_dict(self) -> dict:
        """JSON-able fields."""
        d = dataclasses.asdict(self)
        d["weathers_aw"] = list(self.weathers_aw)
        d["reductions"] = list(self.reductions)
        return d

    def digest(self) -> str:
        """sha256 of the preset's fields (a changed preset is refused)."""
        text = json.dumps(self.to_dict(), sort_keys=True)
        return hashlib.sha256(text.encode()).hexdigest()[:16]

    def conditions(self, scenario: str) -> list[tuple[str, int]]:
        """(weather, base seed) of each run of a scenario.

        ``leaderboard run --protocol`` semantics, reduced to ``runs_1w`` /
        ``weathers_aw``: 1W = ClearNoon with seeds S, S+1, ...; AW = one run per
        weather with seed S.
        """
        if scenario.startswith("1W"):
            return [("ClearNoon", self.seed + k) for k in range(self.runs_1w)]
        return [(w, self.seed) for w in self.weathers_aw]


TINY = StudyPreset(
    name="tiny",
    train_suite="smoke",
    train_subset="0",
    train_frames=8,
    val_suite="smoke",
    val_subset="1",
    val_frames=6,
    model_preset="cpu",
    image_size=32,
    epochs=1,
    max_batches=1,
    batch_size=2,
    stationary_keep=5,
    eval_routes="tiny",
    runs_1w=1,
    weathers_aw=("WetSunset",),
    traffic=False,
    model_every=10,
    taskwise_frames=6,
    reductions=(
        "data: smoke route 0 (train, 8 frames per data set) and route 1 "
        "(validation, 6 frames) in Tiny instead of the paper's towns",
        "models at 32 px (SDC 32 cells), 1 epoch of 1 batch of 2",
        "closed loop on one 16 m stretch of smoke route 1, no background traffic",
        "1W: 1 run (seed S) instead of 3; AW: 1 weather (WetSunset) instead of 14",
        "learned agents run the network every 10th tick (paper: every tick)",
        "task-wise: 6 expert frames per condition (2 samples: 4 future frames each)",
    ),
)

CPU = StudyPreset(
    name="cpu",
    train_frames=2000,
    val_frames=300,
    train_route_frames=100,
    val_route_frames=50,
    model_preset="cpu",
    epochs=6,
    stationary_keep=5,
    eval_subset="0,5",
    runs_1w=3,
    weathers_aw=("CloudySunset", "WetNoon", "HardRainNoon", "SoftRainSunset"),
    model_every=2,
    taskwise_frames=200,
    reductions=(
        "data: the paper's split (train: every town but Town05; validation: "
        "Town05 short + tiny) capped at 2,000 training and 300 validation frames "
        "per data set (1W, AW), at most 100 (training) / 50 (validation) frames "
        "a route, routes taken round-robin over the towns (20 training routes "
        "over all 7 training towns, 6 validation routes)",
        "models at the cpu preset: 128 px input, 128-cell SDC, batch 8",
        "6 epochs (the paper: until 15 epochs without improvement)",
        "stationary waits thinned to 1 in 5 frames in training",
        "closed loop on 2 of the 10 town05_long routes (positions 0 and 5)",
        "AW: 4 of the 14 weathers (CloudySunset, WetNoon, HardRainNoon, "
        "SoftRainSunset), one run each; 1W: 3 runs as the paper",
        "learned agents run the network every 2nd tick (TF21's agents' cadence; "
        "x13 in the paper: every tick)",
        "task-wise: the first 200 expert frames of each condition",
    ),
)

BRAKE = (
    "x13 / s13 brake unit trained as a class-balanced logit (policy.train.brake); "
    "the paper code's L1 collapses it to 0"
)
TINY = dataclasses.replace(TINY, reductions=(*TINY.reductions, BRAKE))
CPU = dataclasses.replace(CPU, reductions=(*CPU.reductions, BRAKE))
PAPER = StudyPreset(name="paper", stationary_keep=1, reductions=(BRAKE,))

PRESETS: dict[str, StudyPreset] = {"tiny": TINY, "cpu": CPU, "paper": PAPER}


def get_preset(name: str) -> StudyPreset:
    """The preset called ``name``.

    Raises:
        ValueError: an unknown name.
    """
    if name not in PRESETS:
        raise ValueError(
            f"--preset: expected one of {list(PRESET_NAMES)}: got {name!r}; to fix, "
            "pass tiny, cpu or paper"
        )
    return PRESETS[name]
