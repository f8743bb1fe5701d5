"""The `leaderboard` CLI end to end: results, list, bad input, compare, report."""

import json

import pytest

from leaderboard.jobs import plan_jobs
from leaderboard.types import RunConfig
from scenarios.routes import suites
from scenarios.weather import PRESET_NAMES
from tests._support.lb_cli import lb, load, records, run_smoke, write_agent

RECORD_KEYS = {
    "route_id",
    "index",
    "status",
    "infractions",
    "scores",
    "meta",
    "state_hash",
    "seed",
    "town",
    "weather",
}
INFRACTION_KEYS = {
    "collisions_pedestrian",
    "collisions_vehicle",
    "collisions_layout",
    "red_light",
    "stop_infraction",
    "outside_route_lanes",
    "route_dev",
    "route_timeout",
    "vehicle_blocked",
}


@pytest.fixture(scope="module")
def smoke_results(tmp_path_factory):
    ckpt = tmp_path_factory.mktemp("run") / "results.json"
    p = run_smoke(ckpt, "--record", str(ckpt.parent / "rec"))
    assert p.returncode == 0, p.stderr
    return ckpt, p


def test_run_writes_carla_shaped_results(smoke_results):
    ckpt, p = smoke_results
    d = load(ckpt)
    # CARLA's rule: any route status naming the agent gives "with agent errors".
    statuses = [r["status"] for r in d["_checkpoint"]["records"]]
    agent_errors = any("Agent" in s for s in statuses)
    assert d["entry_status"] == (
        "Finished with agent errors" if agent_errors else "Finished"
    )
    assert d["eligible"] is True
    assert d["_checkpoint"]["progress"] == [3, 3]
    assert len(d["values"]) == len(d["labels"]) == 12
    assert d["labels"][0] == "Avg. driving score"
    assert d["sensors"] == ["carla_speedometer"]
    assert d["seed"] == 0 and d["mujoco_version"] and d["scoring_version"] == "paper-v2"
    recs = d["_checkpoint"]["records"]
    assert [r["route_id"] for r in recs] == [f"RouteScenario_{i}" for i in range(3)]
    for r in recs:
        assert RECORD_KEYS <= set(r)
        assert set(r["infractions"]) == INFRACTION_KEYS
        s = r["scores"]
        assert s["score_composed"] == pytest.approx(
            s["score_route"] * s["score_penalty"]
        )
        assert len(r["state_hash"]) == 64
    g = d["_checkpoint"]["global_record"]
    ds = [r["scores"]["score_composed"] for r in recs]
    assert g["scores"]["score_composed"] == pytest.approx(sum(ds) / 3)
    assert float(d["values"][0]) == pytest.approx(sum(ds) / 3, abs=1e-3)
    # The summary table, in the paper's columns.
    for col in ("DS", "RC", "IP", "Coll. ped", "Coll. veh", "Red", "Stop", "Offroad"):
        assert col in p.stdout
    assert f"{sum(ds) / 3:.2f}" in p.stdout
    # JSON as CARLA writes it: indent 4, sorted keys.
    text = ckpt.read_text()
    assert text == json.dumps(d, indent=4, sort_keys=True) + "\n"


def test_record_saves_logs_and_videos(smoke_results):
    ckpt, _ = smoke_results
    rec = ckpt.parent / "rec"
    npz = sorted(rec.glob("*.npz"))
    mp4 = sorted(rec.glob("*.mp4"))
    assert [f.name for f in npz] == [f"route_{i:03d}_{i}.npz" for i in range(3)]
    assert len(mp4) == 3 and all(f.stat().st_size > 1000 for f in mp4)
    from leaderboard.record import EpisodeLog

    log = EpisodeLog.load(npz[0])
    assert log.state_hash() == records(ckpt)[0]["state_hash"]
    import cv2

    cap = cv2.VideoCapture(str(mp4[0]))
    ok, frame = cap.read()
    n = int(cap.get(cv2.CAP_PROP_FRAME_COUNT))
    cap.release()
    assert ok and frame.shape[0] == 240 and frame.shape[1] >= 3 * 240
    assert abs(n - len(log) // 2) <= 1  # one frame every 2nd step


def test_report_writes_html_with_plots_and_video_links(smoke_results, tmp_path):
    ckpt, _ = smoke_results
    out = tmp_path / "report"
    p = lb("report", str(ckpt), "--out", str(out), "--logs", str(ckpt.parent / "rec"))
    assert p.returncode == 0, p.stderr
    html = (out / "index.html").read_text()
    assert html.count("<tr") >= 4  # header + 3 routes
    pngs = sorted(out.glob("*.png"))
    assert len(pngs) >= 4  # 3 trajectories + the score chart
    assert "route_000_0.mp4" in html
    import cv2

    img = cv2.imread(str(out / "route_000.png"))
    assert img is not None and img.shape[0] > 100


def test_list_shows_the_suites():
    p = lb("list")
    assert p.returncode == 0
    assert "smoke" in p.stdout and "town05_long" in p.stdout
    line = next(x for x in p.stdout.splitlines() if x.startswith("smoke "))
    assert " 3 routes" in line


@pytest.mark.parametrize(
    "args, needle",
    [
        (["--routes", "nosuch"], "suite: expected one of"),
        (["--agent", "nosuchagent"], "agent 'nosuchagent'"),
        (["--agent", "x/missing.py:A"], "existing agent file"),
        (["--weather", "Sunny"], "weather preset"),
        (["--scenarios", "missing.json"], "--scenarios"),
        (["--agent-config", "missing.json"], "--agent-config"),
        (["--backend", "ray", "--ray-address", "nohost"], "--ray-address"),
        (["--routes-subset", "7"], "--routes-subset"),
        ([], "expected a new results file: it exists; to fix, pass --resume"),
        (["--resume"], "expected a readable results file"),
    ],
)
def test_bad_input_is_one_line_exit_2_and_keeps_the_results(tmp_path, args, needle):
    ckpt = tmp_path / "results.json"
    ckpt.write_text('{"keep": true}\n')
    base = ["run", "--routes", "smoke", "--agent", "dummy", "--checkpoint", str(ckpt)]
    p = lb(*base, *args)
    assert p.returncode == 2, (p.stdout, p.stderr)
    lines = [x for x in p.stderr.splitlines() if x.strip()]
    assert len(lines) == 1 and lines[0].startswith("leaderboard: error:")
    assert needle in lines[0]
    assert ckpt.read_text() == '{"keep": true}\n'


def test_agent_that_throws_at_import_names_the_file(tmp_path):
    f = write_agent(tmp_path / "broken.py", "raise RuntimeError('no CUDA')\n")
    ckpt = tmp_path / "r.json"
    p = lb("run", "--routes", "smoke", "--agent", f"{f}:X", "--checkpoint", str(ckpt))
    assert p.returncode == 2
    assert "broken.py" in p.stderr and "no CUDA" in p.stderr
    assert len(p.stderr.strip().splitlines()) == 1
    assert not ckpt.exists()


def test_malformed_results_file_for_compare_and_report(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text("{not json")
    for p in (lb("compare", str(bad), str(bad)), lb("report", str(bad))):
        assert p.returncode == 2
        assert p.stderr.startswith("leaderboard: error:") and "bad.json" in p.stderr


def test_protocols_plan_the_paper_conditions():
    suite = suites.load("smoke")
    jobs = plan_jobs(RunConfig(routes="smoke", protocol="1W-N", seed=7), suite)
    assert len(jobs) == 9
    assert {j.weather for j in jobs} == {"ClearNoon"}
    assert sorted({j.base_seed for j in jobs}) == [7, 8, 9]
    assert [j.index for j in jobs] == list(range(9))
    jobs = plan_jobs(RunConfig(routes="smoke", protocol="AW-A"), suite)
    assert len(jobs) == 3 * 14
    assert [j.weather for j in jobs[:14]] == list(PRESET_NAMES)
    assert RunConfig(protocol="AW-A").scenario_set == "all"
    assert RunConfig(protocol="1W-N", scenarios="all").scenario_set == "none"
    cyc = plan_jobs(RunConfig(routes="smoke", weather="all", repetitions=2), suite)
    assert [j.weather for j in cyc] == list(PRESET_NAMES[:6])
    # Seeds depend on (base seed, route, repetition) only.
    assert cyc[0].seed != cyc[1].seed and cyc[0].seed == jobs[0].seed


def test_protocol_run_reports_mean_and_std_over_its_runs(tmp_path):
    ckpt = tmp_path / "r.json"
    p = run_smoke(ckpt, "--protocol", "1W-N", "--routes-subset", "2", "--seed", "3")
    assert p.returncode == 0, p.stderr
    recs = records(ckpt)
    assert [r["seed"] for r in recs] == [
        j.seed
        for j in plan_jobs(
            RunConfig(routes="smoke", protocol="1W-N", routes_subset="2", seed=3),
            suites.load("smoke"),
        )
    ]
    assert [r["condition"] for r in recs] == [0, 1, 2]
    assert {r["weather"] for r in recs} == {"ClearNoon"}
    for s in (3, 4, 5):
        assert f"ClearNoon s{s}" in p.stdout
    assert "mean of 3 runs" in p.stdout
    ds = [r["scores"]["score_composed"] for r in recs]
    assert f"{sum(ds) / 3:.2f}" in p.stdout


def test_run_renders_from_a_shell_without_mujoco_gl(tmp_path):
    """No MUJOCO_GL / PYOPENGL_PLATFORM: egl by default, no dm_control log noise."""
    import subprocess

    from tests._support.lb_cli import REPO, cmd
    from tests._support.lb_cli import env as lb_env

    cfg = tmp_path / "camera.json"
    cam = {"type": "sensor.camera.rgb", "id": "rgb", "x": 1.3, "z": 2.3,
           "width": 64, "height": 48, "fov": 100}  # fmt: skip
    cfg.write_text(json.dumps({"sensors": [cam], "throttle": 0.5}))
    gl_vars = ("MUJOCO_GL", "PYOPENGL_PLATFORM")
    env = {k: v for k, v in lb_env().items() if k not in gl_vars}
    ckpt = tmp_path / "r.json"
    args = ["-v", "run", "--routes", "smoke", "--routes-subset", "0", "--agent",
            "constant", "--agent-config", str(cfg), "--checkpoint", str(ckpt),
            "-q"]  # fmt: skip
    p = subprocess.run(cmd(*args), cwd=REPO, env=env, capture_output=True, text=True,
                       timeout=240)  # fmt: skip
    assert p.returncode == 0, p.stderr
    (rec,) = records(ckpt)
    assert rec["status"] != "Failed - Simulation crashed", rec.get("message")
    assert rec["steps"] > 20 and rec["scores"]["score_route"] > 0.0  # it drove
    assert load(ckpt)["sensors"] == ["carla_camera"]
    assert "attempting to import" not in p.stderr
    assert "MuJoCo library version" not in p.stderr
