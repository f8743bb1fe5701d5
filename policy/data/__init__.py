"""Expert data: the on-disk layout, geometry, preprocessing, LiDAR BEV and the dataset.

numpy-only modules: ``layout`` (paths, names, measurement keys), ``geometry`` (GNSS
-> metres, compass -> theta, ``to_ego``, ``RoutePlanner``), ``preprocess``
(``prepare_camera``), ``lidar_bev`` (TF21's histogram). ``dataset``
(``DrivingDataset``) is the only torch module; import it explicitly::

    from policy.data.dataset import DrivingDataset
"""
