<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town02">
    <waypoint x="-28.04" y="-15.50" z="0.00" pitch="0.0" roll="0.0" yaw="88.7"/>
    <waypoint x="-73.58" y="21.04" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-98.20" y="86.71" z="0.00" pitch="0.0" roll="0.0" yaw="80.6"/>
    <waypoint x="-74.30" y="98.02" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
  </route>
  <route id="1" town="Town02">
    <waypoint x="-101.84" y="82.82" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-102.07" y="-11.32" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-84.99" y="-101.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-28.19" y="-69.77" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="13.83" y="-42.45" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="41.95" y="24.71" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="41.89" y="34.24" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="2" town="Town02">
    <waypoint x="-31.24" y="-1.88" z="0.00" pitch="0.0" roll="0.0" yaw="-91.3"/>
    <waypoint x="13.83" y="-42.45" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="69.98" y="-42.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="82.95" y="-98.16" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="73.09" y="-98.11" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
  </route>
  <route id="3" town="Town02">
    <waypoint x="-27.56" y="41.52" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-3.61" y="98.06" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="87.21" y="98.19" z="0.00" pitch="0.0" roll="0.0" yaw="-8.2"/>
    <waypoint x="98.13" y="74.16" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
  </route>
  <route id="4" town="Town02">
    <waypoint x="-3.35" y="101.57" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-31.15" y="48.42" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-31.43" y="-10.36" z="0.00" pitch="0.0" roll="0.0" yaw="-91.3"/>
    <waypoint x="8.91" y="-42.40" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
  </route>
  <route id="5" town="Town02">
    <waypoint x="-27.96" y="-11.84" z="0.00" pitch="0.0" roll="0.0" yaw="88.7"/>
    <waypoint x="-27.95" y="70.41" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-81.38" y="101.58" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="-102.03" y="48.28" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-101.98" y="-35.80" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-97.31" y="-96.27" z="0.00" pitch="0.0" roll="0.0" yaw="-48.4"/>
  </route>
  <route id="6" town="Town02">
    <waypoint x="15.28" y="98.38" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="38.42" y="29.78" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="69.98" y="-42.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="72.34" y="-98.11" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="0.45" y="-97.74" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-58.08" y="-97.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
  </route>
  <route id="7" town="Town02">
    <waypoint x="-28.15" y="-72.75" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="13.83" y="-42.45" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="41.92" y="28.76" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="41.62" y="80.48" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="8" town="Town02">
    <waypoint x="-27.80" y="-4.55" z="0.00" pitch="0.0" roll="0.0" yaw="88.7"/>
    <waypoint x="-73.58" y="21.04" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-97.38" y="89.78" z="0.00" pitch="0.0" roll="0.0" yaw="69.3"/>
    <waypoint x="-0.78" y="98.11" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="10.52" y="98.30" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
  </route>
  <route id="9" town="Town02">
    <waypoint x="-31.09" y="43.78" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-31.43" y="-10.36" z="0.00" pitch="0.0" roll="0.0" yaw="-91.3"/>
    <waypoint x="13.83" y="-42.45" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="42.21" y="-21.24" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="10" town="Town02">
    <waypoint x="61.20" y="-42.48" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="101.34" y="12.18" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="92.01" y="100.31" z="0.00" pitch="0.0" roll="0.0" yaw="156.6"/>
    <waypoint x="13.26" y="101.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-61.68" y="101.40" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
  </route>
  <route id="11" town="Town02">
    <waypoint x="-27.96" y="-12.08" z="0.00" pitch="0.0" roll="0.0" yaw="88.7"/>
    <waypoint x="-27.95" y="70.41" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="13.32" y="98.35" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="38.30" y="49.51" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="12" town="Town02">
    <waypoint x="-98.32" y="-81.69" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="-98.58" y="-9.18" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="-98.42" y="68.81" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-58.66" y="97.87" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="13.32" y="98.35" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="38.47" y="20.14" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="38.69" y="-17.30" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="13" town="Town02">
    <waypoint x="-27.67" y="49.56" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="13.32" y="98.35" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="98.18" y="84.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="98.13" y="75.13" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
  </route>
  <route id="14" town="Town02">
    <waypoint x="98.04" y="55.01" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="97.72" y="-12.62" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="42.17" y="-12.87" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="41.87" y="37.53" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
</routes>
