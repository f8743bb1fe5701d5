"""mjtown simulator: the ego vehicle, its sensors, traffic and the World API on MuJoCo.

The Gymnasium ids ``mjtown/<Town>-v0`` are registered when gymnasium is imported
(the installed ``mjtown-gymnasium.pth``, see ``mjtown_gym_autoload.py``) and on
``import sim.gym_env``; importing ``sim`` itself registers nothing.
"""
