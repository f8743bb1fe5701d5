"""One ``RouteRunner`` over several routes equals a fresh runner per route.

The runner keeps the world and the town's road map between routes (the criteria's
lane index and light geometry are cached per road map object): nothing of one
route may leak into the next one's record.
"""

from leaderboard.jobs import plan_jobs
from leaderboard.runner import RouteRunner
from leaderboard.types import RunConfig
from tests._support.lb_cli import strip_wall


def test_a_reused_runner_gives_each_routes_fresh_record():
    cfg = RunConfig(routes="smoke", agent="constant", agent_process=False)
    runner = RouteRunner(cfg)
    try:
        jobs = plan_jobs(cfg, runner.suite)
        assert len(jobs) == 3
        reused = [runner.run_job(j) for j in jobs]
        rm = runner.road_map("Tiny")
        assert runner.road_map("Tiny") is rm  # one road map per town, loaded once
    finally:
        runner.close()
    fresh = []
    for j in jobs:
        r = RouteRunner(cfg)
        try:
            fresh.append(r.run_job(j))
        finally:
            r.close()
    hashes = [r.state_hash for r in reused]
    assert hashes == [r.state_hash for r in fresh]
    assert len(set(hashes)) == 3 and all(len(h) == 64 for h in hashes)
    assert [r.steps for r in reused] == [r.steps for r in fresh]
    assert all(r.steps > 100 for r in reused)
    assert [strip_wall(r.record) for r in reused] == [
        strip_wall(r.record) for r in fresh
    ]
