<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Tiny">
    <waypoint x="21.60" y="2.33" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-9.40" y="2.08" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-39.79" y="-0.85" z="0.00" pitch="0.0" roll="0.0" yaw="-143.5"/>
    <waypoint x="-45.12" y="-6.74" z="0.00" pitch="0.0" roll="0.0" yaw="-119.1"/>
    <waypoint x="-46.91" y="-14.41" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="-45.53" y="-28.83" z="0.00" pitch="0.0" roll="0.0" yaw="-65.0"/>
    <waypoint x="-39.06" y="-35.37" z="0.00" pitch="0.0" roll="0.0" yaw="-27.3"/>
    <waypoint x="-31.27" y="-36.73" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-15.48" y="-36.71" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="1" town="Tiny">
    <waypoint x="15.01" y="2.28" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-24.99" y="1.96" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-34.94" y="2.35" z="0.00" pitch="0.0" roll="0.0" yaw="163.5"/>
    <waypoint x="-42.29" y="8.78" z="0.00" pitch="0.0" roll="0.0" yaw="116.9"/>
    <waypoint x="-42.12" y="27.08" z="0.00" pitch="0.0" roll="0.0" yaw="61.3"/>
    <waypoint x="-32.16" y="33.24" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="-21.16" y="33.25" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="1.75" y="33.25" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="2" town="Tiny">
    <waypoint x="21.97" y="2.34" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-10.03" y="2.08" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-42.03" y="1.83" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-73.11" y="1.46" z="0.00" pitch="0.0" roll="0.0" yaw="-169.6"/>
    <waypoint x="-83.69" y="-5.34" z="0.00" pitch="0.0" roll="0.0" yaw="-124.0"/>
    <waypoint x="-86.75" y="-16.71" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-86.75" y="-41.05" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
</routes>
