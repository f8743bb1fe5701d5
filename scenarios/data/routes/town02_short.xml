<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town02">
    <waypoint x="-28.04" y="-15.50" z="0.00" pitch="0.0" roll="0.0" yaw="88.7"/>
    <waypoint x="-27.59" y="4.50" z="0.00" pitch="0.0" roll="0.0" yaw="88.7"/>
    <waypoint x="-30.12" y="13.94" z="0.00" pitch="0.0" roll="0.0" yaw="125.5"/>
    <waypoint x="-36.81" y="19.82" z="0.00" pitch="0.0" roll="0.0" yaw="153.6"/>
    <waypoint x="-73.58" y="21.04" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-85.59" y="20.98" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-95.39" y="24.99" z="0.00" pitch="0.0" roll="0.0" yaw="133.1"/>
    <waypoint x="-98.54" y="45.11" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-98.20" y="86.71" z="0.00" pitch="0.0" roll="0.0" yaw="80.6"/>
    <waypoint x="-94.55" y="94.12" z="0.00" pitch="0.0" roll="0.0" yaw="46.5"/>
    <waypoint x="-88.59" y="97.63" z="0.00" pitch="0.0" roll="0.0" yaw="16.1"/>
    <waypoint x="-74.30" y="98.02" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
  </route>
  <route id="1" town="Town02">
    <waypoint x="-101.84" y="82.82" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-102.01" y="50.82" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-102.15" y="19.82" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-102.07" y="-11.32" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-101.95" y="-45.18" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-101.83" y="-78.18" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-98.72" y="-94.54" z="0.00" pitch="0.0" roll="0.0" yaw="-56.0"/>
    <waypoint x="-84.99" y="-101.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-44.04" y="-101.22" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-28.42" y="-89.42" z="0.00" pitch="0.0" roll="0.0" yaw="72.6"/>
    <waypoint x="-28.19" y="-69.77" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-28.38" y="-52.47" z="0.00" pitch="0.0" roll="0.0" yaw="87.0"/>
    <waypoint x="-17.65" y="-42.16" z="0.00" pitch="0.0" roll="0.0" yaw="3.3"/>
    <waypoint x="13.83" y="-42.45" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="35.63" y="-39.53" z="0.00" pitch="0.0" roll="0.0" yaw="35.9"/>
    <waypoint x="42.21" y="-19.73" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="41.95" y="24.71" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="41.89" y="34.24" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="2" town="Town02">
    <waypoint x="-31.24" y="-1.88" z="0.00" pitch="0.0" roll="0.0" yaw="-91.3"/>
    <waypoint x="-31.69" y="-21.88" z="0.00" pitch="0.0" roll="0.0" yaw="-91.3"/>
    <waypoint x="-30.49" y="-32.66" z="0.00" pitch="0.0" roll="0.0" yaw="-64.9"/>
    <waypoint x="-24.70" y="-39.44" z="0.00" pitch="0.0" roll="0.0" yaw="-37.0"/>
    <waypoint x="13.83" y="-42.45" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="42.69" y="-42.64" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="69.98" y="-42.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="92.24" y="-44.26" z="0.00" pitch="0.0" roll="0.0" yaw="-34.9"/>
    <waypoint x="97.75" y="-54.35" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="97.86" y="-64.35" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="98.00" y="-86.35" z="0.00" pitch="0.0" roll="0.0" yaw="-96.8"/>
    <waypoint x="92.66" y="-95.60" z="0.00" pitch="0.0" roll="0.0" yaw="-142.5"/>
    <waypoint x="82.95" y="-98.16" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="73.09" y="-98.11" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
  </route>
  <route id="3" town="Town02">
    <waypoint x="-27.56" y="41.52" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-28.08" y="79.52" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-27.61" y="89.45" z="0.00" pitch="0.0" roll="0.0" yaw="68.7"/>
    <waypoint x="-21.08" y="96.73" z="0.00" pitch="0.0" roll="0.0" yaw="27.8"/>
    <waypoint x="-3.61" y="98.06" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="41.73" y="98.72" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="87.21" y="98.19" z="0.00" pitch="0.0" roll="0.0" yaw="-8.2"/>
    <waypoint x="97.57" y="89.08" z="0.00" pitch="0.0" roll="0.0" yaw="-72.9"/>
    <waypoint x="98.13" y="74.16" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
  </route>
  <route id="4" town="Town02">
    <waypoint x="-3.35" y="101.57" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-22.14" y="100.02" z="0.00" pitch="0.0" roll="0.0" yaw="-153.0"/>
    <waypoint x="-31.65" y="84.81" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-31.15" y="48.42" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-30.88" y="18.82" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-31.43" y="-10.36" z="0.00" pitch="0.0" roll="0.0" yaw="-91.3"/>
    <waypoint x="-31.80" y="-27.17" z="0.00" pitch="0.0" roll="0.0" yaw="-91.3"/>
    <waypoint x="-23.62" y="-40.16" z="0.00" pitch="0.0" roll="0.0" yaw="-30.5"/>
    <waypoint x="8.91" y="-42.40" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
  </route>
  <route id="5" town="Town02">
    <waypoint x="-27.96" y="-11.84" z="0.00" pitch="0.0" roll="0.0" yaw="88.7"/>
    <waypoint x="-27.41" y="30.15" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
    <waypoint x="-27.95" y="70.41" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-28.58" y="89.11" z="0.00" pitch="0.0" roll="0.0" yaw="104.0"/>
    <waypoint x="-42.03" y="101.16" z="0.00" pitch="0.0" roll="0.0" yaw="171.2"/>
    <waypoint x="-81.38" y="101.58" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="-96.77" y="96.85" z="0.00" pitch="0.0" roll="0.0" yaw="-137.3"/>
    <waypoint x="-101.85" y="81.23" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-102.03" y="48.28" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-102.13" y="5.23" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-101.98" y="-35.80" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-101.87" y="-66.77" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-97.31" y="-96.27" z="0.00" pitch="0.0" roll="0.0" yaw="-48.4"/>
  </route>
  <route id="6" town="Town02">
    <waypoint x="15.28" y="98.38" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="27.28" y="98.55" z="0.00" pitch="0.0" roll="0.0" yaw="-2.8"/>
    <waypoint x="36.25" y="92.84" z="0.00" pitch="0.0" roll="0.0" yaw="-58.0"/>
    <waypoint x="38.17" y="72.22" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="38.42" y="29.78" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="38.61" y="-2.78" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="40.78" y="-34.39" z="0.00" pitch="0.0" roll="0.0" yaw="-59.9"/>
    <waypoint x="54.77" y="-42.55" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="69.98" y="-42.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="86.77" y="-42.21" z="0.00" pitch="0.0" roll="0.0" yaw="-3.0"/>
    <waypoint x="97.74" y="-53.43" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="98.07" y="-85.43" z="0.00" pitch="0.0" roll="0.0" yaw="-93.0"/>
    <waypoint x="88.10" y="-97.75" z="0.00" pitch="0.0" roll="0.0" yaw="-165.3"/>
    <waypoint x="72.34" y="-98.11" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="36.14" y="-97.92" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="0.45" y="-97.74" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-29.86" y="-97.63" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-58.08" y="-97.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
  </route>
  <route id="7" town="Town02">
    <waypoint x="-28.15" y="-72.75" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-28.40" y="-54.75" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-18.92" y="-42.31" z="0.00" pitch="0.0" roll="0.0" yaw="10.3"/>
    <waypoint x="13.83" y="-42.45" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="30.04" y="-42.28" z="0.00" pitch="0.0" roll="0.0" yaw="13.2"/>
    <waypoint x="41.48" y="-31.92" z="0.00" pitch="0.0" roll="0.0" yaw="67.8"/>
    <waypoint x="42.10" y="-1.02" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="41.92" y="28.76" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="41.77" y="54.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="41.62" y="80.48" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="8" town="Town02">
    <waypoint x="-27.80" y="-4.55" z="0.00" pitch="0.0" roll="0.0" yaw="88.7"/>
    <waypoint x="-29.05" y="12.19" z="0.00" pitch="0.0" roll="0.0" yaw="119.0"/>
    <waypoint x="-41.54" y="21.14" z="0.00" pitch="0.0" roll="0.0" yaw="177.2"/>
    <waypoint x="-73.58" y="21.04" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-95.36" y="24.95" z="0.00" pitch="0.0" roll="0.0" yaw="133.1"/>
    <waypoint x="-98.54" y="46.07" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-97.38" y="89.78" z="0.00" pitch="0.0" roll="0.0" yaw="69.3"/>
    <waypoint x="-90.52" y="96.94" z="0.00" pitch="0.0" roll="0.0" yaw="23.6"/>
    <waypoint x="-82.69" y="98.09" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="-66.69" y="97.95" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="-33.69" y="97.69" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-0.78" y="98.11" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="10.52" y="98.30" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
  </route>
  <route id="9" town="Town02">
    <waypoint x="-31.09" y="43.78" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-30.90" y="15.78" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="-31.43" y="-10.36" z="0.00" pitch="0.0" roll="0.0" yaw="-91.3"/>
    <waypoint x="-31.78" y="-28.21" z="0.00" pitch="0.0" roll="0.0" yaw="-82.7"/>
    <waypoint x="-20.89" y="-41.47" z="0.00" pitch="0.0" roll="0.0" yaw="-18.9"/>
    <waypoint x="13.83" y="-42.45" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="35.38" y="-39.72" z="0.00" pitch="0.0" roll="0.0" yaw="35.9"/>
    <waypoint x="41.79" y="-31.01" z="0.00" pitch="0.0" roll="0.0" yaw="72.0"/>
    <waypoint x="42.21" y="-21.24" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="10" town="Town02">
    <waypoint x="61.20" y="-42.48" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="83.20" y="-42.23" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="100.41" y="-31.15" z="0.00" pitch="0.0" roll="0.0" yaw="71.9"/>
    <waypoint x="101.34" y="12.18" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="101.48" y="42.76" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="101.63" y="73.76" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="92.01" y="100.31" z="0.00" pitch="0.0" roll="0.0" yaw="156.6"/>
    <waypoint x="52.61" y="102.18" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="13.26" y="101.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-24.38" y="101.24" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-61.68" y="101.40" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
  </route>
  <route id="11" town="Town02">
    <waypoint x="-27.96" y="-12.08" z="0.00" pitch="0.0" roll="0.0" yaw="88.7"/>
    <waypoint x="-27.41" y="29.91" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
    <waypoint x="-27.95" y="70.41" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-28.14" y="86.91" z="0.00" pitch="0.0" roll="0.0" yaw="87.0"/>
    <waypoint x="-17.87" y="97.77" z="0.00" pitch="0.0" roll="0.0" yaw="4.7"/>
    <waypoint x="13.32" y="98.35" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="30.95" y="97.53" z="0.00" pitch="0.0" roll="0.0" yaw="-26.2"/>
    <waypoint x="38.10" y="83.37" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="38.30" y="49.51" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="12" town="Town02">
    <waypoint x="-98.32" y="-81.69" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="-98.45" y="-44.69" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="-98.58" y="-9.18" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="-98.62" y="30.31" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-98.42" y="68.81" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-89.36" y="97.40" z="0.00" pitch="0.0" roll="0.0" yaw="19.9"/>
    <waypoint x="-58.66" y="97.87" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="-21.45" y="97.77" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="13.32" y="98.35" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="30.43" y="97.78" z="0.00" pitch="0.0" roll="0.0" yaw="-21.4"/>
    <waypoint x="38.09" y="84.95" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="38.29" y="51.95" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="38.47" y="20.14" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="38.69" y="-17.30" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="13" town="Town02">
    <waypoint x="-27.67" y="49.56" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-26.21" y="92.14" z="0.00" pitch="0.0" roll="0.0" yaw="55.4"/>
    <waypoint x="-16.22" y="97.85" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="-6.22" y="98.02" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="13.32" y="98.35" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="44.77" y="98.72" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="75.77" y="98.47" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="90.58" y="97.12" z="0.00" pitch="0.0" roll="0.0" yaw="-23.4"/>
    <waypoint x="98.18" y="84.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="98.13" y="75.13" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
  </route>
  <route id="14" town="Town02">
    <waypoint x="98.04" y="55.01" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="97.88" y="21.01" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="97.72" y="-12.62" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="97.18" y="-29.94" z="0.00" pitch="0.0" roll="0.0" yaw="-106.7"/>
    <waypoint x="85.06" y="-38.70" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="53.06" y="-39.04" z="0.00" pitch="0.0" roll="0.0" yaw="176.9"/>
    <waypoint x="42.25" y="-27.69" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="42.17" y="-12.87" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="42.02" y="12.31" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="41.87" y="37.53" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
</routes>
