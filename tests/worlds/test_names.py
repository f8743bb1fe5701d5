import worlds
from worlds import towns


def test_catalogue_names_match_the_generator():
    assert worlds.TOWN_NAMES == towns.TOWN_NAMES
    assert len(worlds.TOWN_NAMES) == 9
