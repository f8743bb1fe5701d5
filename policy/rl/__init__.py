"""PPO on the leaderboard's routes (``policy rl-train``) and its leaderboard agent.

Needs the ``rl`` extra (stable-baselines3 on the policy extra's torch).
"""
