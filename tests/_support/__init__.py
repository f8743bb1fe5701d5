"""Helpers shared by the tests (and the benches): small worlds, CLI runners, logs.

* ``flat_world``: a ground plane with optional boxes, to attach cars to.
* ``sensor_worlds``: tiny scenes with known geometry for camera and LiDAR checks.
* ``lb_cli``: run ``python -m leaderboard`` for real and read its results files.
* ``lb_episodes``: episode logs built from the JSON fixtures of tests/leaderboard.
* ``lb_report``: a hand-built recorded run (results, log, video) for the reports.
* ``traffic_run``: NPC traffic stepped without the ego, with per-step checks.
* ``carla_stats``: CARLA leaderboard 1.0's statistics, restated for re-scoring.
"""
