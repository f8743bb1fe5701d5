<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town10">
    <waypoint x="-131.36" y="51.83" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-173.05" y="103.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-119.71" y="148.22" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-92.76" y="83.05" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-67.45" y="48.95" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="1" town="Town10">
    <waypoint x="115.99" y="52.45" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="88.10" y="-19.05" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
    <waypoint x="143.13" y="-52.08" z="0.00" pitch="0.0" roll="0.0" yaw="0.9"/>
    <waypoint x="176.82" y="0.96" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="176.37" y="82.33" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="175.40" y="132.97" z="0.00" pitch="0.0" roll="0.0" yaw="107.3"/>
  </route>
  <route id="2" town="Town10">
    <waypoint x="-135.51" y="-54.96" z="0.00" pitch="0.0" roll="0.0" yaw="1.5"/>
    <waypoint x="-91.03" y="-101.33" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="-46.50" y="-151.59" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="30.30" y="-151.57" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="116.42" y="-151.35" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="144.06" y="-151.54" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
  </route>
  <route id="3" town="Town10">
    <waypoint x="-176.59" y="-93.92" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-142.25" y="-151.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-87.70" y="-121.57" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="-123.88" y="-47.66" z="0.00" pitch="0.0" roll="0.0" yaw="-178.5"/>
    <waypoint x="-172.89" y="-0.19" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-172.96" y="82.41" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-173.01" y="93.97" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
  </route>
  <route id="4" town="Town10">
    <waypoint x="-135.30" y="51.76" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-176.39" y="-0.18" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-176.57" y="-85.51" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-132.87" y="-151.59" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-120.56" y="-151.54" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
  </route>
  <route id="5" town="Town10">
    <waypoint x="-142.73" y="-51.64" z="0.00" pitch="0.0" roll="0.0" yaw="1.5"/>
    <waypoint x="-87.82" y="-16.93" z="0.00" pitch="0.0" roll="0.0" yaw="91.3"/>
    <waypoint x="-56.79" y="45.42" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="30.57" y="45.34" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="91.09" y="83.51" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="91.23" y="94.83" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
  </route>
  <route id="6" town="Town10">
    <waypoint x="176.87" y="-3.07" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="142.31" y="52.45" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="56.02" y="52.39" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-1.63" y="20.29" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-23.87" y="-43.41" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-25.92" y="-43.41" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="7" town="Town10">
    <waypoint x="135.90" y="-151.49" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="177.07" y="-104.96" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="143.08" y="-48.58" z="0.00" pitch="0.0" roll="0.0" yaw="-179.1"/>
    <waypoint x="56.18" y="-48.50" z="0.00" pitch="0.0" roll="0.0" yaw="178.4"/>
    <waypoint x="-32.95" y="-46.89" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-90.80" y="-73.23" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="-90.82" y="-75.47" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
  </route>
  <route id="8" town="Town10">
    <waypoint x="146.33" y="55.94" z="0.00" pitch="0.0" roll="0.0" yaw="180.0"/>
    <waypoint x="91.07" y="82.18" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="119.26" y="148.36" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="170.23" y="136.24" z="0.00" pitch="0.0" roll="0.0" yaw="-61.2"/>
  </route>
</routes>
