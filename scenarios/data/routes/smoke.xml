<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Tiny">
    <waypoint x="-7.85" y="2.09" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-41.85" y="-33.58" z="0.00" pitch="0.0" roll="0.0" yaw="-41.4"/>
  </route>
  <route id="1" town="Tiny">
    <waypoint x="-11.14" y="2.07" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-30.99" y="33.25" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="2" town="Tiny">
    <waypoint x="-7.66" y="2.10" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-84.64" y="-6.87" z="0.00" pitch="0.0" roll="0.0" yaw="-120.2"/>
  </route>
</routes>
