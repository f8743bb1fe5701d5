<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town01">
    <waypoint x="197.07" y="13.32" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="197.47" y="-69.43" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="186.24" y="-161.91" z="0.00" pitch="0.0" roll="0.0" yaw="-160.2"/>
    <waypoint x="88.86" y="-162.31" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="60.93" y="-124.18" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="-16.00" y="-97.66" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-93.01" y="-124.98" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="-143.91" y="-162.86" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-198.65" y="-116.46" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-199.14" y="-9.97" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-198.64" y="87.55" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-168.92" y="163.61" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="-61.62" y="164.41" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="21.45" y="164.04" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="31.83" y="164.00" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
  </route>
  <route id="1" town="Town01">
    <waypoint x="131.59" y="62.95" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="30.45" y="62.56" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-59.50" y="61.71" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-91.80" y="10.30" z="0.00" pitch="0.0" roll="0.0" yaw="-91.5"/>
    <waypoint x="-146.22" y="-37.91" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-202.54" y="-70.17" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="-192.23" y="-162.96" z="0.00" pitch="0.0" roll="0.0" yaw="-34.3"/>
    <waypoint x="-120.90" y="-166.21" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="-89.51" y="-124.95" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-15.97" y="-101.16" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="61.16" y="-69.19" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="129.14" y="-41.09" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="200.64" y="-10.47" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="200.81" y="91.01" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="174.21" y="166.86" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="80.42" y="167.28" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-13.37" y="167.70" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-119.05" y="167.70" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-200.76" y="152.01" z="0.00" pitch="0.0" roll="0.0" yaw="-107.4"/>
    <waypoint x="-202.21" y="74.84" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
  </route>
  <route id="2" town="Town01">
    <waypoint x="102.05" y="-37.63" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="61.25" y="10.81" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="30.45" y="62.56" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-59.50" y="61.71" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-87.89" y="136.54" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="-34.91" y="164.30" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="64.00" y="163.85" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="162.90" y="163.42" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="197.32" y="91.69" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="197.08" y="11.03" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="197.47" y="-69.43" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="186.24" y="-161.91" z="0.00" pitch="0.0" roll="0.0" yaw="-160.2"/>
    <waypoint x="88.86" y="-162.31" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="10.03" y="-162.20" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
  </route>
  <route id="3" town="Town01">
    <waypoint x="57.65" y="-65.39" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="57.24" y="-138.57" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="114.14" y="-166.02" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="201.58" y="-144.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.4"/>
    <waypoint x="200.97" y="-69.71" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="200.58" y="11.04" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="200.81" y="91.01" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="174.21" y="166.86" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="80.42" y="167.28" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-13.37" y="167.70" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-120.45" y="167.68" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-201.88" y="139.55" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-202.38" y="40.04" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-202.54" y="-70.17" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="-192.23" y="-162.96" z="0.00" pitch="0.0" roll="0.0" yaw="-34.3"/>
    <waypoint x="-120.90" y="-166.21" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="-89.51" y="-124.95" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-89.68" y="-69.53" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-88.30" y="10.21" z="0.00" pitch="0.0" roll="0.0" yaw="88.5"/>
    <waypoint x="-36.98" y="58.42" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="30.48" y="59.06" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="106.16" y="59.41" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="153.57" y="59.49" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="4" town="Town01">
    <waypoint x="-193.97" y="-156.79" z="0.00" pitch="0.0" roll="0.0" yaw="131.4"/>
    <waypoint x="-199.04" y="-70.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-199.01" y="14.41" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-198.52" y="111.93" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-144.54" y="163.90" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="-59.64" y="164.41" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="39.27" y="163.96" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="138.18" y="163.53" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="197.63" y="116.42" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="197.01" y="32.55" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="197.47" y="-69.43" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="186.24" y="-161.91" z="0.00" pitch="0.0" roll="0.0" yaw="-160.2"/>
    <waypoint x="88.86" y="-162.31" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="6.58" y="-162.21" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-61.55" y="-162.41" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-89.51" y="-124.95" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-89.68" y="-69.53" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-88.30" y="10.21" z="0.00" pitch="0.0" roll="0.0" yaw="88.5"/>
    <waypoint x="-36.98" y="58.42" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="30.48" y="59.06" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="57.67" y="-10.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="57.66" y="-69.20" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-9.71" y="-97.62" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-40.44" y="-97.81" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
  </route>
  <route id="5" town="Town01">
    <waypoint x="8.64" y="62.35" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-60.82" y="61.70" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-87.89" y="136.54" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="-145.32" y="167.39" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-202.00" y="114.67" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-202.51" y="15.17" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-170.75" y="-41.63" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-93.18" y="-69.52" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-38.98" y="-101.30" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="30.03" y="-100.87" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="61.16" y="-69.19" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="61.25" y="10.81" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="108.60" y="59.41" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="170.38" y="59.51" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="197.14" y="-10.48" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="197.67" y="-93.81" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="162.00" y="-162.93" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="88.86" y="-162.31" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="6.58" y="-162.21" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-61.55" y="-162.41" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-145.94" y="-162.88" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-198.72" y="-109.03" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-199.02" y="-72.01" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
  </route>
  <route id="6" town="Town01">
    <waypoint x="162.38" y="59.50" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="197.08" y="11.03" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="197.47" y="-69.43" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="186.24" y="-161.91" z="0.00" pitch="0.0" roll="0.0" yaw="-160.2"/>
    <waypoint x="88.86" y="-162.31" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="6.58" y="-162.21" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-61.55" y="-162.41" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-143.91" y="-162.86" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-198.65" y="-116.46" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-170.75" y="-41.63" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-88.86" y="-10.75" z="0.00" pitch="0.0" roll="0.0" yaw="88.5"/>
    <waypoint x="-59.46" y="58.21" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="30.48" y="59.06" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="57.67" y="-10.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="57.66" y="-69.20" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-12.45" y="-97.64" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-66.40" y="-97.97" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
  </route>
  <route id="7" town="Town01">
    <waypoint x="-93.17" y="-64.51" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-92.88" y="-139.17" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="-16.12" y="-165.78" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="89.14" y="-165.81" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="188.85" y="-164.62" z="0.00" pitch="0.0" roll="0.0" yaw="25.6"/>
    <waypoint x="200.97" y="-69.71" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="200.58" y="11.04" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="200.81" y="91.01" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="174.21" y="166.86" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="80.42" y="167.28" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-13.37" y="167.70" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-120.45" y="167.68" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-201.88" y="139.55" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-202.38" y="40.04" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-170.75" y="-41.63" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-88.86" y="-10.75" z="0.00" pitch="0.0" roll="0.0" yaw="88.5"/>
    <waypoint x="-59.46" y="58.21" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="30.48" y="59.06" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="57.67" y="-10.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="57.66" y="-69.20" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-11.36" y="-97.63" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-43.08" y="-97.83" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
  </route>
  <route id="8" town="Town01">
    <waypoint x="61.18" y="-74.42" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="108.41" y="-41.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="170.61" y="-41.02" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="197.87" y="-118.19" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="137.62" y="-162.72" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="60.74" y="-138.61" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="7.01" y="-97.52" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-62.00" y="-97.94" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-92.88" y="-139.17" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="-167.24" y="-163.03" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-198.85" y="-93.13" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-199.14" y="-10.92" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-198.69" y="79.04" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-198.52" y="112.78" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
  </route>
  <route id="9" town="Town01">
    <waypoint x="-89.67" y="-64.31" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-146.22" y="-37.91" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-199.14" y="-9.97" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-198.64" y="87.55" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-168.92" y="163.61" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="-59.64" y="164.41" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="39.27" y="163.96" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="138.18" y="163.53" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="197.63" y="116.42" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="149.78" y="62.98" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="88.00" y="62.88" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="57.75" y="10.83" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="87.67" y="-41.15" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="170.61" y="-41.02" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="197.87" y="-118.19" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="137.62" y="-162.72" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="60.74" y="-138.61" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="12.77" y="-97.48" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-15.96" y="-97.66" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
  </route>
</routes>
