"""mjtown worlds: procedurally generated MJCF towns modelled on CARLA's."""
