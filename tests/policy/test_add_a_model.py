"""docs/extending.md "Add a model", followed: a toy model registered with one
``ModelSpec`` is built, counted, checkpointed and driven as a learned agent."""

import math
from dataclasses import dataclass

import numpy as np
import pytest

torch = pytest.importorskip("torch")
from torch import nn  # noqa: E402

from leaderboard.agents import GpsPoint  # noqa: E402
from policy import models  # noqa: E402
from policy.agents.learned import agent_class  # noqa: E402
from policy.control import control_for_model  # noqa: E402
from policy.models import (  # noqa: E402
    MODELS,
    ModelSpec,
    build_model,
    count_parameters,
    register_model,
)
from policy.models.waypoints import WaypointBaseline, WaypointConfig  # noqa: E402
from policy.train.checkpoint import load_checkpoint, save_checkpoint  # noqa: E402
from scenarios.routes.planner import RoadOption  # noqa: E402
from worlds.roadmap import GeoReference  # noqa: E402

# join MLP 512-256-128-64 (172,480) + GRUCell(4, 64) (13,440) + Linear(64, 2) (130)
# + Conv2d(3, 8, 3) (224) + Linear(8, 512) (4,608)
TOY_PARAMETERS = 190_882


@dataclass(frozen=True)
class ToyConfig(WaypointConfig):
    """The waypoint baselines' fields (presets "paper" and "cpu" come with them)."""


class Toy(WaypointBaseline):
    """A 3x3 conv, global pooling and a linear layer to the 512-d features."""

    name = "toy"
    INPUTS = ("rgb", "target_point")

    def __init__(self, config: ToyConfig | None = None) -> None:
        super().__init__()
        self.config = config or ToyConfig()
        self.conv = nn.Conv2d(3, 8, 3)
        self.lift = nn.Linear(8, 512)
        self._build_decoder(self.config)

    def features(self, batch):
        """(B, 512) features of batch["rgb"] (0..255)."""
        x = torch.relu(self.conv(batch["rgb"] / 255.0)).mean((2, 3))
        return self.lift(x)


def _plan(points_xy):
    """A route plan through ``points_xy`` [m] (GNSS and world, lane following)."""
    xyz = np.c_[np.asarray(points_xy, float), np.zeros(len(points_xy))]
    gps = GeoReference().to_geodetic(xyz)
    opt = RoadOption.LANEFOLLOW
    return (
        [(GpsPoint(*map(float, g)), opt) for g in gps],
        [((float(x), float(y), 0.0, 0.0), opt) for x, y, _ in xyz],
    )


def _inputs(seed=0):
    """Sensor data of one tick: a random 400 x 300 image, the ego at the origin
    facing north at 3 m/s."""
    rng = np.random.default_rng(seed)
    return {
        "rgb": (0, rng.integers(0, 255, (300, 400, 3), dtype=np.uint8)),
        "gps": (0, GeoReference().to_geodetic(np.zeros(3))),
        "imu": (0, np.zeros(7)),
        "speed": (0, {"speed": 3.0}),
    }


@pytest.fixture()
def toy():
    spec = register_model(
        ModelSpec(
            name="toy",
            target=f"{__name__}:Toy:ToyConfig",
            title="toy",
            parameters=TOY_PARAMETERS,
            brake_speed=0.2,
        )
    )
    yield spec
    del MODELS["toy"]


def test_toy_model_is_built_counted_and_controlled(toy):
    model = build_model("toy", "cpu")
    assert isinstance(model, Toy) and model.config.image_size == 128
    assert count_parameters(model) == toy.parameters == 190_882
    out = model({"rgb": torch.zeros(2, 3, 64, 64), "target_point": torch.zeros(2, 2)})
    assert tuple(out["waypoints"].shape) == (2, 4, 2)
    ctl = control_for_model("toy")
    assert (ctl.variant, ctl.brake_speed) == ("tf21", 0.2)


def test_toy_model_drives_as_a_learned_agent(toy, tmp_path):
    torch.manual_seed(0)
    path = save_checkpoint(
        tmp_path / "toy.pth", build_model("toy", "cpu", image_size=64),
        loss_weights=None, epoch=0,
    )  # fmt: skip
    net, _ = load_checkpoint(path)
    assert isinstance(net, Toy) and count_parameters(net) == 190_882
    cls = agent_class("toy")
    assert cls.__name__ == "TOYAgent" and cls is agent_class("toy")
    agent = cls(str(path))
    assert agent.pid is not None and agent.cw is None  # waypoints -> the PID agent
    gps, world = _plan([(0.0, 0.0), (0.0, 30.0), (0.0, 60.0), (0.0, 90.0)])
    agent.set_global_plan(gps, world)
    c = agent.run_step(_inputs(), 0.0)
    assert all(math.isfinite(v) for v in (c.steer, c.throttle, c.brake))
    assert agent.last_out["waypoints"].shape == (4, 2)
    assert agent.debug["target"] == pytest.approx([0.0, 90.0], abs=0.05)


def test_register_model_refuses_a_taken_name_and_bad_fields():
    with pytest.raises(ValueError, match="expected a new model name"):
        register_model(ModelSpec(name="tf", target="a.b:C:D", title="x"))
    with pytest.raises(ValueError, match="field target: expected"):
        ModelSpec(name="mine", target="a.b.C", title="x")
    with pytest.raises(ValueError, match="field outputs"):
        ModelSpec(name="mine", target="a:C:D", title="x", outputs=("speed",))
    assert "mine" not in models.MODELS


def test_every_builtin_count_is_pinned():
    """The table's counts are the numbers the model tests assert exactly."""
    got = {n: s.parameters for n, s in MODELS.items()}
    assert got == {
        "x13": 20_985_934, "s13": 13_975_470, "cilrs": 12_693_331,
        "aim": 21_470_722, "lf": 32_644_098, "gf": 40_919_554, "tf": 66_293_634,
    }  # fmt: skip
    assert [n for n, s in MODELS.items() if not s.paper_count] == ["s13"]
    assert {n: s.outputs for n, s in MODELS.items() if s.outputs != ("waypoints",)} == {
        "x13": ("mlp", "waypoints"),
        "s13": ("mlp", "waypoints"),
        "cilrs": ("controls",),
    }
    assert np.isclose(MODELS["tf"].brake_speed, 0.1)


def test_every_registered_model_is_a_builtin_agent():
    """``--agent NAME`` of every model in the table is its learned agent class."""
    from leaderboard.agents import load_agent

    for name in MODELS:
        assert load_agent(name) is agent_class(name), name
