<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town02">
    <waypoint x="17.77" y="-38.99" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-27.93" y="-10.44" z="0.00" pitch="0.0" roll="0.0" yaw="88.7"/>
    <waypoint x="-73.58" y="21.04" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-101.98" y="-36.30" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-60.01" y="-101.37" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-28.19" y="-69.77" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="13.83" y="-42.45" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="41.92" y="29.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="13.26" y="101.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-31.15" y="48.42" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-73.58" y="21.04" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-101.98" y="-36.30" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-60.01" y="-101.37" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-28.19" y="-69.77" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="13.83" y="-42.45" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="69.98" y="-42.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="72.34" y="-98.11" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="0.45" y="-97.74" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-28.19" y="-69.77" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-27.67" y="1.27" z="0.00" pitch="0.0" roll="0.0" yaw="88.7"/>
  </route>
  <route id="1" town="Town02">
    <waypoint x="35.46" y="-101.42" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="101.40" y="-68.50" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
    <waypoint x="69.94" y="-38.88" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-3.60" y="-38.78" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-55.87" y="21.11" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-101.98" y="-36.30" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-60.01" y="-101.37" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-28.19" y="-69.77" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-27.93" y="-10.44" z="0.00" pitch="0.0" roll="0.0" yaw="88.7"/>
    <waypoint x="-27.95" y="70.41" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-81.38" y="101.58" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="-102.03" y="48.28" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-55.86" y="17.61" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-31.69" y="-69.82" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="22.69" y="-101.35" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="101.55" y="-82.05" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
    <waypoint x="101.43" y="-70.64" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
  </route>
  <route id="2" town="Town02">
    <waypoint x="95.56" y="-97.78" z="0.00" pitch="0.0" roll="0.0" yaw="41.3"/>
    <waypoint x="69.94" y="-38.88" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="41.92" y="29.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="13.26" y="101.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-31.15" y="48.42" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-73.58" y="21.04" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-97.38" y="89.78" z="0.00" pitch="0.0" roll="0.0" yaw="69.3"/>
    <waypoint x="-3.61" y="98.06" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="90.82" y="97.00" z="0.00" pitch="0.0" roll="0.0" yaw="-27.2"/>
    <waypoint x="97.83" y="11.02" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="97.92" y="-70.29" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="24.41" y="-97.86" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-28.19" y="-69.77" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-27.93" y="-10.44" z="0.00" pitch="0.0" roll="0.0" yaw="88.7"/>
    <waypoint x="-27.95" y="70.41" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="13.32" y="98.35" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="38.42" y="29.78" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="16.82" y="-38.98" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="11.04" y="-38.92" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
  </route>
  <route id="3" town="Town02">
    <waypoint x="-66.24" y="-97.93" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-98.50" y="-30.24" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="-98.53" y="47.71" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-58.66" y="97.87" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="13.32" y="98.35" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="38.42" y="29.78" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="69.98" y="-42.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="72.34" y="-98.11" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="0.45" y="-97.74" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-83.64" y="-98.10" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-98.57" y="-10.85" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="-55.86" y="17.61" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-27.95" y="70.41" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="13.32" y="98.35" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="38.42" y="29.78" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="69.98" y="-42.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="101.34" y="12.18" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="92.01" y="100.31" z="0.00" pitch="0.0" roll="0.0" yaw="156.6"/>
    <waypoint x="38.17" y="71.99" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="38.66" y="-12.42" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-3.60" y="-38.78" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-55.87" y="21.11" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-101.98" y="-36.30" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-60.01" y="-101.37" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-28.09" y="-77.17" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
  </route>
  <route id="4" town="Town02">
    <waypoint x="-31.34" y="62.11" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-73.58" y="21.04" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-97.38" y="89.78" z="0.00" pitch="0.0" roll="0.0" yaw="69.3"/>
    <waypoint x="-3.61" y="98.06" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="90.82" y="97.00" z="0.00" pitch="0.0" roll="0.0" yaw="-27.2"/>
    <waypoint x="97.83" y="11.02" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="69.94" y="-38.88" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="41.92" y="29.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="13.26" y="101.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-31.15" y="48.42" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-31.43" y="-10.36" z="0.00" pitch="0.0" roll="0.0" yaw="-91.3"/>
    <waypoint x="13.83" y="-42.45" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="41.92" y="29.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="68.84" y="98.53" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="97.94" y="33.23" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="72.43" y="-38.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="63.55" y="-38.95" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
  </route>
  <route id="5" town="Town02">
    <waypoint x="38.58" y="1.92" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="69.98" y="-42.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="101.34" y="12.18" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="92.01" y="100.31" z="0.00" pitch="0.0" roll="0.0" yaw="156.6"/>
    <waypoint x="13.26" y="101.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-81.38" y="101.58" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="-102.03" y="48.28" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-55.86" y="17.61" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-31.69" y="-69.82" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="25.78" y="-101.37" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="101.43" y="-70.71" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
    <waypoint x="69.94" y="-38.88" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="41.92" y="29.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="13.26" y="101.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-81.38" y="101.58" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="-102.03" y="48.28" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-55.86" y="17.61" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-27.95" y="70.41" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-81.38" y="101.58" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="-102.03" y="48.28" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-55.86" y="17.61" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-3.63" y="-42.28" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="42.07" y="4.06" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="41.91" y="31.07" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
</routes>
