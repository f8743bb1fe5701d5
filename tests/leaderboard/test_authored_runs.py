"""`leaderboard run --scenarios` with authored MJCF scenarios: attached and recorded.

And refused when no route of the run is in their town.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from tests._support.lb_cli import lb, records

# A walker on a timer, 12 m to the side of Tiny's lane 0 (off every smoke route):
# it starts walking at t = 1.0 s whatever the ego does.
WALKER = """<mujoco model="tinywalk">
  <custom><text name="mjtown" data='{
    "name": "tinywalk", "description": "A walker on a timer, off the road.",
    "town": "Tiny",
    "placement": {"lane": 0, "s": 20.0},
    "actors": [{"body": "w", "path": [[0, -14], [0, -12]], "speed": 1.0,
                "trigger": {"time": 1.0}}]
  }'/></custom>
  <worldbody>
    <body name="w" childclass="pedestrian">
      <geom type="capsule" size="0.2 0.5" pos="0 0 1"/>
    </body>
  </worldbody>
</mujoco>
"""


def test_an_authored_scenario_is_attached_and_its_trigger_recorded(tmp_path):
    scen = tmp_path / "scen"
    scen.mkdir()
    (scen / "tinywalk.xml").write_text(WALKER)
    ckpt = tmp_path / "r.json"
    p = lb(
        "run", "--routes", "smoke", "--routes-subset", "0", "--agent", "expert",
        "--scenarios", str(scen), "--checkpoint", str(ckpt), "-q",
    )  # fmt: skip
    assert p.returncode == 0, p.stderr
    (rec,) = records(ckpt)
    assert rec["status"] == "Completed"
    assert rec["authored_scenarios"] == [
        {
            "name": "tinywalk",
            "file": str(scen / "tinywalk.xml"),
            "town": "Tiny",
            "actors": ["w"],
            # Row 20 is the step from t = 1.00 s (20 control steps of 0.05 s).
            "triggers": [{"actor": "w", "step": 20, "t": 1.0}],
        }
    ]
    assert "scenario_events" not in rec  # no scenario events were built
    assert sum(map(len, rec["infractions"].values())) == 0


# A van parked across smoke route 0's first straight, 16.6 m ahead of its start.
VAN = """<mujoco model="tinybox">
  <custom><text name="mjtown" data='{
    "name": "tinybox", "description": "A parked van across the lane.",
    "town": "Tiny",
    "placement": {"lane": "nearest", "x": 5.0, "y": 2.2, "s": 0.0}
  }'/></custom>
  <worldbody>
    <body name="van" childclass="vehicle">
      <geom type="box" size="2.4 1.0 1.0" pos="0 0 1.0"/>
    </body>
  </worldbody>
</mujoco>
"""


def test_a_collision_names_the_authored_prop_it_hit(tmp_path):
    (tmp_path / "van.xml").write_text(VAN)
    ckpt = tmp_path / "r.json"
    p = lb(
        "run", "--routes", "smoke", "--routes-subset", "0", "--agent", "constant",
        "--scenarios", str(tmp_path / "van.xml"), "--checkpoint", str(ckpt), "-q",
    )  # fmt: skip
    assert p.returncode == 0, p.stderr
    (rec,) = records(ckpt)
    (hit,) = rec["collisions"]
    assert hit["t"] == pytest.approx(4.5, abs=0.06)
    del hit["t"]
    assert hit == {
        "step": 89,
        "type": "COLLISION_VEHICLE",
        "other": "authored/tinybox/van",
        "owner": "authored",
        "class": 10,
    }
    # CARLA's message names the van by its snapshot id
    (msg,) = rec["infractions"]["collisions_vehicle"]
    assert msg.startswith(
        "Agent collided against object with type=vehicle and id=authored/tinybox/van "
    )
    assert rec["scores"]["score_penalty"] == 0.6


def test_an_authored_scenario_of_another_town_is_refused_before_any_route(tmp_path):
    ckpt = tmp_path / "r.json"
    p = lb(
        "run", "--routes", "smoke", "--scenarios",
        "scenarios/examples/broken_truck.xml", "--checkpoint", str(ckpt),
    )  # fmt: skip
    assert p.returncode == 2
    line = p.stderr.strip().splitlines()[-1]
    truck = Path(__file__).resolve().parents[2] / "scenarios/examples/broken_truck.xml"
    text = truck.read_text().splitlines()
    at = 1 + next(i for i, s in enumerate(text) if '"placement"' in s)
    assert line.startswith(
        f"leaderboard: error: scenarios/examples/broken_truck.xml:{at}: metadata "
        "town: the scenario is written for Town05: the run's routes are in Tiny; "
        "to fix, run it on routes in Town05"
    ), line
    assert not ckpt.exists()


def test_an_empty_scenario_directory_is_refused(tmp_path):
    p = lb(
        "run", "--routes", "smoke", "--scenarios", str(tmp_path),
        "--checkpoint", str(tmp_path / "r.json"),
    )  # fmt: skip
    assert p.returncode == 2
    line = p.stderr.strip().splitlines()[-1]
    assert "expected authored MJCF scenario .xml files in the directory" in line
