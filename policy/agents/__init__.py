"""Learned leaderboard agents: ``leaderboard run --agent x13 --agent-config CKPT``.

Importing this package imports nothing heavy; ``policy.agents.learned`` imports torch
only inside the agent's ``setup``.
"""
