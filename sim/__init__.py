"""mjtown simulator: the ego vehicle, its sensors and the World API on MuJoCo."""
