<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Tiny">
    <waypoint x="21.60" y="2.33" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-45.53" y="-28.83" z="0.00" pitch="0.0" roll="0.0" yaw="-65.0"/>
    <waypoint x="-15.48" y="-36.71" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="1" town="Tiny">
    <waypoint x="15.01" y="2.28" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-42.12" y="27.08" z="0.00" pitch="0.0" roll="0.0" yaw="61.3"/>
    <waypoint x="1.75" y="33.25" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="2" town="Tiny">
    <waypoint x="21.97" y="2.34" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-73.11" y="1.46" z="0.00" pitch="0.0" roll="0.0" yaw="-169.6"/>
    <waypoint x="-86.75" y="-41.05" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
</routes>
