<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town10">
    <waypoint x="-131.36" y="51.83" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-173.00" y="92.82" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="-130.69" y="148.23" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-92.74" y="87.94" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-67.45" y="48.95" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="1" town="Town10">
    <waypoint x="115.99" y="52.45" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="88.04" y="-14.23" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
    <waypoint x="133.02" y="-52.24" z="0.00" pitch="0.0" roll="0.0" yaw="0.9"/>
    <waypoint x="177.00" y="-13.17" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="176.39" y="87.41" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="175.40" y="132.97" z="0.00" pitch="0.0" roll="0.0" yaw="107.3"/>
  </route>
  <route id="2" town="Town10">
    <waypoint x="-135.51" y="-54.96" z="0.00" pitch="0.0" roll="0.0" yaw="1.5"/>
    <waypoint x="-90.91" y="-86.16" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="-59.10" y="-151.54" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="34.60" y="-151.54" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="125.63" y="-151.42" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="144.06" y="-151.54" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
  </route>
  <route id="3" town="Town10">
    <waypoint x="-176.59" y="-93.92" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-126.89" y="-151.56" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-87.41" y="-86.19" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="-144.41" y="-44.68" z="0.00" pitch="0.0" roll="0.0" yaw="-178.5"/>
    <waypoint x="-172.87" y="13.83" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-173.01" y="93.97" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
  </route>
  <route id="4" town="Town10">
    <waypoint x="-135.30" y="51.76" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-176.41" y="-14.19" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-176.59" y="-93.72" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-141.07" y="-151.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-120.56" y="-151.54" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
  </route>
  <route id="5" town="Town10">
    <waypoint x="-142.73" y="-51.64" z="0.00" pitch="0.0" roll="0.0" yaw="1.5"/>
    <waypoint x="-87.93" y="-12.41" z="0.00" pitch="0.0" roll="0.0" yaw="91.4"/>
    <waypoint x="-44.93" y="45.39" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="39.32" y="45.36" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="91.09" y="83.51" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="91.23" y="94.83" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
  </route>
  <route id="6" town="Town10">
    <waypoint x="176.87" y="-3.07" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="131.68" y="52.45" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="44.61" y="52.37" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-1.69" y="11.54" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-25.92" y="-43.41" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="7" town="Town10">
    <waypoint x="135.90" y="-151.49" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="177.17" y="-90.46" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="132.97" y="-48.74" z="0.00" pitch="0.0" roll="0.0" yaw="-179.1"/>
    <waypoint x="44.52" y="-48.19" z="0.00" pitch="0.0" roll="0.0" yaw="178.5"/>
    <waypoint x="-44.08" y="-46.87" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-90.82" y="-75.47" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
  </route>
  <route id="8" town="Town10">
    <waypoint x="146.33" y="55.94" z="0.00" pitch="0.0" roll="0.0" yaw="180.0"/>
    <waypoint x="91.13" y="87.18" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="124.81" y="148.35" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="170.23" y="136.24" z="0.00" pitch="0.0" roll="0.0" yaw="-61.2"/>
  </route>
</routes>
