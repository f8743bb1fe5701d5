"""mjtown worlds: procedurally generated MJCF towns modelled on CARLA's."""

# The towns, in catalogue order (``worlds.towns`` generates them). Kept here, free of
# imports, so that ``sim`` can register its environments without import cycles.
TOWN_NAMES: tuple[str, ...] = (
    "Town01",
    "Town02",
    "Town03",
    "Town04",
    "Town05",
    "Town06",
    "Town07",
    "Town10",
    "Tiny",
)
