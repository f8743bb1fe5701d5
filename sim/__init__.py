"""mjtown simulator: the ego vehicle, its sensors, traffic and the World API on MuJoCo.

Importing ``sim`` registers the Gymnasium environments ``mjtown/<Town>-v0``.
"""


def _register_envs() -> None:
    from gymnasium.envs.registration import register, registry

    from worlds import TOWN_NAMES

    for town in TOWN_NAMES:
        env_id = f"mjtown/{town}-v0"
        if env_id not in registry:
            register(
                id=env_id,
                entry_point="sim.gym_env:DrivingEnv",
                kwargs={"town": town},
                max_episode_steps=None,
            )


_register_envs()
