"""CARLA's ``leaderboard.autoagents`` package: ``autonomous_agent.AutonomousAgent``.

A CARLA leaderboard 1.0 agent file starts with
``from leaderboard.autoagents import autonomous_agent`` and subclasses
``autonomous_agent.AutonomousAgent``; that import resolves here unchanged.
"""
