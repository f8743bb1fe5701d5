"""Semantic classes (CARLA 0.9.10 tags), their palette, and the geom conventions.

Every geom in an mjtown model carries its semantic class in ``geom_user[:, 0]``
(MJCF ``<geom user="7"/>`` with ``<size nuser_geom="1"/>``), so segmentation and
LiDAR labels are a table lookup and nothing semantic is parsed out of names.

Geom groups (rendering shows groups 0-2; LiDAR rays see groups 0 and 3):

| group | what | rendered | LiDAR | contacts |
| --- | --- | --- | --- | --- |
| 0 | ground plane, NPC and pedestrian geoms | yes | yes | yes |
| 1 | merged static visual meshes (roads, buildings, ...) | yes | no | no |
| 2 | vehicle visual geoms (ego body shell, wheels) | yes | no | no |
| 3 | static collision primitives, ego chassis collision box | no | yes | yes |
| 4 | ego wheel collision geoms | no | no | yes |

Contact bits: ``GROUND_BIT`` (ground plane, bridge decks, wheels, chassis) and
``OBSTACLE_BIT`` (buildings, poles, NPCs, pedestrians, chassis).
"""

from __future__ import annotations

import enum

import numpy as np


class SemanticClass(enum.IntEnum):
    """The 23 semantic tags of CARLA 0.9.10, with their CARLA ids (0-22)."""

    UNLABELED = 0
    BUILDING = 1
    FENCE = 2
    OTHER = 3
    PEDESTRIAN = 4
    POLE = 5
    ROAD_LINE = 6
    ROAD = 7
    SIDEWALK = 8
    VEGETATION = 9
    VEHICLE = 10
    WALL = 11
    TRAFFIC_SIGN = 12
    SKY = 13
    GROUND = 14
    BRIDGE = 15
    RAIL_TRACK = 16
    GUARD_RAIL = 17
    TRAFFIC_LIGHT = 18
    STATIC = 19
    DYNAMIC = 20
    WATER = 21
    TERRAIN = 22


NUM_CLASSES = len(SemanticClass)

# CARLA 0.9.10 CityScapes palette, indexed by class id: (23, 3) uint8 RGB.
PALETTE = np.array(
    [
        (0, 0, 0),  # Unlabeled
        (70, 70, 70),  # Building
        (100, 40, 40),  # Fence
        (55, 90, 80),  # Other
        (220, 20, 60),  # Pedestrian
        (153, 153, 153),  # Pole
        (157, 234, 50),  # RoadLine
        (128, 64, 128),  # Road
        (244, 35, 232),  # Sidewalk
        (107, 142, 35),  # Vegetation
        (0, 0, 142),  # Vehicle
        (102, 102, 156),  # Wall
        (220, 220, 0),  # TrafficSign
        (70, 130, 180),  # Sky
        (81, 0, 81),  # Ground
        (150, 100, 100),  # Bridge
        (230, 150, 140),  # RailTrack
        (180, 165, 180),  # GuardRail
        (250, 170, 30),  # TrafficLight
        (110, 190, 160),  # Static
        (170, 120, 50),  # Dynamic
        (45, 60, 150),  # Water
        (145, 170, 100),  # Terrain
    ],
    dtype=np.uint8,
)

# Geom groups (see the module docstring).
GROUP_DYNAMIC = 0
GROUP_STATIC_VISUAL = 1
GROUP_VEHICLE_VISUAL = 2
GROUP_STATIC_COLLISION = 3
GROUP_WHEEL_COLLISION = 4

# What cameras draw and what LiDAR rays see, as MuJoCo geomgroup masks (6 groups).
RENDER_GEOMGROUP = (1, 1, 1, 0, 0, 0)
LIDAR_GEOMGROUP = (1, 0, 0, 1, 0, 0)

# Contact bits for contype / conaffinity.
GROUND_BIT = 1
OBSTACLE_BIT = 2


def colorize(classes: np.ndarray) -> np.ndarray:
    """Map class ids to CARLA palette colours.

    Args:
        classes: integer class ids of any shape ``S``.

    Returns:
        ``S + (3,)`` uint8 RGB image.
    """
    return PALETTE[np.clip(classes, 0, NUM_CLASSES - 1)]
