"""Reinforcement learning on the leaderboard's routes.

``route_env.RouteEnv`` (``mjtown/Route-v0``) and ``multi_env.MultiRouteEnv`` (its
PettingZoo counterpart): a route per episode, the leaderboard's online monitor and
criteria as reward and termination (``task``, ``online``), a BEV observation
(``observation``, ``sim.bev``).
"""
