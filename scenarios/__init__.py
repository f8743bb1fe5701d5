"""Scenarios: what happens on a route of a town.

Routes and suites (``routes``), scripted events (``events``), scenario JSON files
(``scenario_file``), authored MJCF scenarios (``authoring``) and CARLA's weather
presets (``weather``).
"""
