<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town02">
    <waypoint x="37.15" y="-97.93" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-56.89" y="-97.84" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-98.10" y="-87.14" z="0.00" pitch="0.0" roll="0.0" yaw="101.2"/>
  </route>
  <route id="1" town="Town02">
    <waypoint x="38.86" y="-97.94" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-28.19" y="-69.77" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-28.35" y="-58.24" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
  </route>
  <route id="2" town="Town02">
    <waypoint x="-93.67" y="-99.22" z="0.00" pitch="0.0" roll="0.0" yaw="-29.4"/>
    <waypoint x="-1.79" y="-101.23" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="47.03" y="-101.48" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
  </route>
  <route id="3" town="Town02">
    <waypoint x="-100.95" y="-90.10" z="0.00" pitch="0.0" roll="0.0" yaw="-71.2"/>
    <waypoint x="-28.19" y="-69.77" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-28.35" y="-58.24" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
  </route>
  <route id="4" town="Town02">
    <waypoint x="-31.85" y="-58.29" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="21.10" y="-101.34" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="31.99" y="-101.40" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
  </route>
  <route id="5" town="Town02">
    <waypoint x="-31.85" y="-58.29" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-79.02" y="-98.05" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-89.42" y="-97.36" z="0.00" pitch="0.0" roll="0.0" yaw="162.0"/>
  </route>
  <route id="6" town="Town02">
    <waypoint x="82.38" y="-101.66" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="101.23" y="-11.22" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="101.38" y="22.00" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
  </route>
  <route id="7" town="Town02">
    <waypoint x="91.26" y="-100.38" z="0.00" pitch="0.0" roll="0.0" yaw="22.3"/>
    <waypoint x="69.94" y="-38.88" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="58.56" y="-39.01" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
  </route>
  <route id="8" town="Town02">
    <waypoint x="97.88" y="21.71" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="97.89" y="-67.23" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="78.72" y="-98.14" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
  </route>
  <route id="9" town="Town02">
    <waypoint x="97.86" y="17.93" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="69.94" y="-38.88" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="58.56" y="-39.01" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
  </route>
  <route id="10" town="Town02">
    <waypoint x="58.60" y="-42.51" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="96.57" y="-91.06" z="0.00" pitch="0.0" roll="0.0" yaw="-115.8"/>
    <waypoint x="88.21" y="-97.72" z="0.00" pitch="0.0" roll="0.0" yaw="-165.3"/>
  </route>
  <route id="11" town="Town02">
    <waypoint x="58.60" y="-42.51" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="101.34" y="12.74" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="101.39" y="24.42" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
  </route>
  <route id="12" town="Town02">
    <waypoint x="98.96" y="94.26" z="0.00" pitch="0.0" roll="0.0" yaw="122.4"/>
    <waypoint x="13.26" y="101.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-12.13" y="101.42" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
  </route>
  <route id="13" town="Town02">
    <waypoint x="101.68" y="84.19" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="38.17" y="72.16" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="38.35" y="41.02" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="14" town="Town02">
    <waypoint x="-12.07" y="97.92" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="69.33" y="98.53" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="98.08" y="86.74" z="0.00" pitch="0.0" roll="0.0" yaw="-84.3"/>
  </route>
  <route id="15" town="Town02">
    <waypoint x="-12.07" y="97.92" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="38.26" y="57.10" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="38.40" y="31.66" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="16" town="Town02">
    <waypoint x="41.90" y="31.74" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="69.56" y="98.53" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="98.16" y="85.85" z="0.00" pitch="0.0" roll="0.0" yaw="-88.1"/>
  </route>
  <route id="17" town="Town02">
    <waypoint x="41.90" y="31.66" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="13.26" y="101.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-12.13" y="101.42" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
  </route>
  <route id="18" town="Town02">
    <waypoint x="21.72" y="101.99" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-58.92" y="101.37" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="-91.28" y="100.42" z="0.00" pitch="0.0" roll="0.0" yaw="-160.1"/>
  </route>
  <route id="19" town="Town02">
    <waypoint x="21.72" y="101.99" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-31.46" y="70.97" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-31.04" y="39.85" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
  </route>
  <route id="20" town="Town02">
    <waypoint x="-93.31" y="95.24" z="0.00" pitch="0.0" roll="0.0" yaw="38.8"/>
    <waypoint x="-3.61" y="98.06" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="21.78" y="98.49" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
  </route>
  <route id="21" town="Town02">
    <waypoint x="-90.84" y="96.79" z="0.00" pitch="0.0" roll="0.0" yaw="27.5"/>
    <waypoint x="-31.45" y="70.37" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-31.00" y="37.45" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
  </route>
  <route id="22" town="Town02">
    <waypoint x="-27.50" y="37.49" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-3.61" y="98.06" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="21.78" y="98.49" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
  </route>
  <route id="23" town="Town02">
    <waypoint x="-27.50" y="37.49" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-58.81" y="101.37" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="-90.85" y="100.58" z="0.00" pitch="0.0" roll="0.0" yaw="-160.1"/>
  </route>
  <route id="24" town="Town02">
    <waypoint x="-101.86" y="79.97" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-102.08" y="-8.52" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-101.91" y="-56.98" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
  </route>
  <route id="25" town="Town02">
    <waypoint x="-101.84" y="83.36" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-73.57" y="17.54" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-47.00" y="17.65" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
  </route>
  <route id="26" town="Town02">
    <waypoint x="-98.41" y="-56.92" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="-98.53" y="47.85" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-98.36" y="79.92" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
  </route>
  <route id="27" town="Town02">
    <waypoint x="-98.47" y="-40.13" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="-73.57" y="17.54" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-47.00" y="17.65" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
  </route>
  <route id="28" town="Town02">
    <waypoint x="-47.02" y="21.15" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-98.40" y="71.49" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-98.34" y="82.93" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
  </route>
  <route id="29" town="Town02">
    <waypoint x="-47.02" y="21.15" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-102.08" y="-10.13" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-101.95" y="-44.01" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
  </route>
  <route id="30" town="Town02">
    <waypoint x="-28.19" y="-22.31" z="0.00" pitch="0.0" roll="0.0" yaw="88.7"/>
    <waypoint x="-27.95" y="70.41" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-28.10" y="81.39" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
  </route>
  <route id="31" town="Town02">
    <waypoint x="-28.19" y="-22.31" z="0.00" pitch="0.0" roll="0.0" yaw="88.7"/>
    <waypoint x="-73.58" y="21.04" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-82.44" y="21.00" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
  </route>
  <route id="32" town="Town02">
    <waypoint x="-31.60" y="81.34" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-31.43" y="-10.36" z="0.00" pitch="0.0" roll="0.0" yaw="-91.3"/>
    <waypoint x="-31.69" y="-22.23" z="0.00" pitch="0.0" roll="0.0" yaw="-91.3"/>
  </route>
  <route id="33" town="Town02">
    <waypoint x="-31.59" y="80.41" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-55.87" y="21.11" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-82.44" y="21.00" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
  </route>
  <route id="34" town="Town02">
    <waypoint x="-82.43" y="17.50" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-31.69" y="-22.23" z="0.00" pitch="0.0" roll="0.0" yaw="-91.3"/>
  </route>
  <route id="35" town="Town02">
    <waypoint x="-82.43" y="17.50" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-27.65" y="47.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-28.08" y="79.48" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
  </route>
  <route id="36" town="Town02">
    <waypoint x="-28.04" y="-81.31" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-27.66" y="1.44" z="0.00" pitch="0.0" roll="0.0" yaw="88.7"/>
  </route>
  <route id="37" town="Town02">
    <waypoint x="-28.04" y="-81.31" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="13.83" y="-42.45" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="22.56" y="-42.54" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
  </route>
  <route id="38" town="Town02">
    <waypoint x="-31.16" y="1.52" z="0.00" pitch="0.0" roll="0.0" yaw="-91.3"/>
    <waypoint x="-31.54" y="-81.36" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
  </route>
  <route id="39" town="Town02">
    <waypoint x="-31.16" y="1.52" z="0.00" pitch="0.0" roll="0.0" yaw="-91.3"/>
    <waypoint x="13.83" y="-42.45" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="22.56" y="-42.54" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
  </route>
  <route id="40" town="Town02">
    <waypoint x="22.60" y="-39.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-31.69" y="-69.82" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-31.54" y="-81.36" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
  </route>
  <route id="41" town="Town02">
    <waypoint x="22.60" y="-39.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-27.66" y="1.44" z="0.00" pitch="0.0" roll="0.0" yaw="88.7"/>
  </route>
  <route id="42" town="Town02">
    <waypoint x="-12.36" y="-42.19" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="69.98" y="-42.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="81.36" y="-42.25" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
  </route>
  <route id="43" town="Town02">
    <waypoint x="-12.36" y="-42.19" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="42.16" y="-12.35" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="41.98" y="19.45" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="44" town="Town02">
    <waypoint x="81.32" y="-38.75" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-3.60" y="-38.78" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-12.33" y="-38.69" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
  </route>
  <route id="45" town="Town02">
    <waypoint x="81.32" y="-38.75" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="42.07" y="3.29" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="41.92" y="29.54" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="46" town="Town02">
    <waypoint x="38.48" y="18.43" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="13.87" y="-38.95" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-12.33" y="-38.69" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
  </route>
  <route id="47" town="Town02">
    <waypoint x="38.43" y="26.63" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="69.98" y="-42.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="81.36" y="-42.25" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
  </route>
</routes>
