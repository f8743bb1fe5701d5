"""The mjtown leaderboard: episode records, CARLA 1.0 criteria, scoring and results."""
