<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town02">
    <waypoint x="37.15" y="-97.93" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="5.15" y="-97.76" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-25.85" y="-97.63" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-56.89" y="-97.84" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-79.85" y="-98.06" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-91.55" y="-96.40" z="0.00" pitch="0.0" roll="0.0" yaw="150.6"/>
    <waypoint x="-98.10" y="-87.14" z="0.00" pitch="0.0" roll="0.0" yaw="101.2"/>
  </route>
  <route id="1" town="Town02">
    <waypoint x="38.86" y="-97.94" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-6.14" y="-97.70" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-18.13" y="-97.47" z="0.00" pitch="0.0" roll="0.0" yaw="169.3"/>
    <waypoint x="-26.59" y="-90.93" z="0.00" pitch="0.0" roll="0.0" yaw="121.7"/>
    <waypoint x="-28.19" y="-69.77" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-28.35" y="-58.24" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
  </route>
  <route id="2" town="Town02">
    <waypoint x="-93.67" y="-99.22" z="0.00" pitch="0.0" roll="0.0" yaw="-29.4"/>
    <waypoint x="-63.10" y="-101.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-32.11" y="-101.14" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-1.79" y="-101.23" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="22.89" y="-101.35" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="47.03" y="-101.48" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
  </route>
  <route id="3" town="Town02">
    <waypoint x="-100.95" y="-90.10" z="0.00" pitch="0.0" roll="0.0" yaw="-71.2"/>
    <waypoint x="-88.01" y="-101.34" z="0.00" pitch="0.0" roll="0.0" yaw="-10.4"/>
    <waypoint x="-71.03" y="-101.48" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="-37.26" y="-99.79" z="0.00" pitch="0.0" roll="0.0" yaw="26.7"/>
    <waypoint x="-30.59" y="-93.89" z="0.00" pitch="0.0" roll="0.0" yaw="54.6"/>
    <waypoint x="-27.98" y="-85.45" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-28.19" y="-69.77" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-28.35" y="-58.24" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
  </route>
  <route id="4" town="Town02">
    <waypoint x="-31.85" y="-58.29" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-31.54" y="-81.29" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-29.38" y="-92.88" z="0.00" pitch="0.0" roll="0.0" yaw="-60.0"/>
    <waypoint x="-22.16" y="-99.64" z="0.00" pitch="0.0" roll="0.0" yaw="-26.0"/>
    <waypoint x="21.10" y="-101.34" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="31.99" y="-101.40" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
  </route>
  <route id="5" town="Town02">
    <waypoint x="-31.85" y="-58.29" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-31.57" y="-79.29" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-31.97" y="-89.23" z="0.00" pitch="0.0" roll="0.0" yaw="-111.4"/>
    <waypoint x="-38.43" y="-96.57" z="0.00" pitch="0.0" roll="0.0" yaw="-152.4"/>
    <waypoint x="-79.02" y="-98.05" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-89.42" y="-97.36" z="0.00" pitch="0.0" roll="0.0" yaw="162.0"/>
  </route>
  <route id="6" town="Town02">
    <waypoint x="82.38" y="-101.66" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="98.24" y="-94.95" z="0.00" pitch="0.0" roll="0.0" yaw="52.7"/>
    <waypoint x="101.51" y="-78.68" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
    <waypoint x="101.16" y="-44.68" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="101.23" y="-11.22" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="101.38" y="22.00" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
  </route>
  <route id="7" town="Town02">
    <waypoint x="91.26" y="-100.38" z="0.00" pitch="0.0" roll="0.0" yaw="22.3"/>
    <waypoint x="99.83" y="-92.36" z="0.00" pitch="0.0" roll="0.0" yaw="64.2"/>
    <waypoint x="101.55" y="-81.63" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
    <waypoint x="101.30" y="-59.63" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
    <waypoint x="99.75" y="-47.88" z="0.00" pitch="0.0" roll="0.0" yaw="116.7"/>
    <waypoint x="92.09" y="-40.22" z="0.00" pitch="0.0" roll="0.0" yaw="151.1"/>
    <waypoint x="69.94" y="-38.88" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="58.56" y="-39.01" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
  </route>
  <route id="8" town="Town02">
    <waypoint x="97.88" y="21.71" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="97.67" y="-23.29" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="97.89" y="-67.23" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="97.36" y="-89.21" z="0.00" pitch="0.0" roll="0.0" yaw="-108.3"/>
    <waypoint x="89.19" y="-97.43" z="0.00" pitch="0.0" roll="0.0" yaw="-161.5"/>
    <waypoint x="78.72" y="-98.14" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
  </route>
  <route id="9" town="Town02">
    <waypoint x="97.86" y="17.93" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="97.68" y="-22.07" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="96.35" y="-31.84" z="0.00" pitch="0.0" roll="0.0" yaw="-116.9"/>
    <waypoint x="88.93" y="-38.22" z="0.00" pitch="0.0" roll="0.0" yaw="-162.9"/>
    <waypoint x="69.94" y="-38.88" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="58.56" y="-39.01" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
  </route>
  <route id="10" town="Town02">
    <waypoint x="58.60" y="-42.51" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="79.60" y="-42.27" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="90.44" y="-43.20" z="0.00" pitch="0.0" roll="0.0" yaw="-26.3"/>
    <waypoint x="97.12" y="-50.34" z="0.00" pitch="0.0" roll="0.0" yaw="-67.3"/>
    <waypoint x="96.57" y="-91.06" z="0.00" pitch="0.0" roll="0.0" yaw="-115.8"/>
    <waypoint x="88.21" y="-97.72" z="0.00" pitch="0.0" roll="0.0" yaw="-165.3"/>
  </route>
  <route id="11" town="Town02">
    <waypoint x="58.60" y="-42.51" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="89.54" y="-41.65" z="0.00" pitch="0.0" roll="0.0" yaw="18.5"/>
    <waypoint x="100.54" y="-30.77" z="0.00" pitch="0.0" roll="0.0" yaw="71.9"/>
    <waypoint x="101.20" y="-16.84" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="101.34" y="12.74" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="101.39" y="24.42" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
  </route>
  <route id="12" town="Town02">
    <waypoint x="98.96" y="94.26" z="0.00" pitch="0.0" roll="0.0" yaw="122.4"/>
    <waypoint x="78.58" y="101.94" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="56.58" y="102.14" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="13.26" y="101.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-12.13" y="101.42" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
  </route>
  <route id="13" town="Town02">
    <waypoint x="101.68" y="84.19" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="94.55" y="98.84" z="0.00" pitch="0.0" roll="0.0" yaw="145.2"/>
    <waypoint x="79.18" y="101.94" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="47.41" y="100.81" z="0.00" pitch="0.0" roll="0.0" yaw="-154.1"/>
    <waypoint x="40.69" y="94.95" z="0.00" pitch="0.0" roll="0.0" yaw="-126.2"/>
    <waypoint x="38.08" y="87.52" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="38.17" y="72.16" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="38.35" y="41.02" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="14" town="Town02">
    <waypoint x="-12.07" y="97.92" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="28.92" y="98.61" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="69.33" y="98.53" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="86.91" y="98.23" z="0.00" pitch="0.0" roll="0.0" yaw="-8.2"/>
    <waypoint x="98.08" y="86.74" z="0.00" pitch="0.0" roll="0.0" yaw="-84.3"/>
  </route>
  <route id="15" town="Town02">
    <waypoint x="-12.07" y="97.92" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="30.77" y="97.62" z="0.00" pitch="0.0" roll="0.0" yaw="-26.2"/>
    <waypoint x="37.99" y="88.57" z="0.00" pitch="0.0" roll="0.0" yaw="-78.9"/>
    <waypoint x="38.13" y="78.57" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="38.26" y="57.10" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="38.40" y="31.66" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="16" town="Town02">
    <waypoint x="41.90" y="31.74" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="41.64" y="76.74" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="41.68" y="88.73" z="0.00" pitch="0.0" roll="0.0" yaw="79.5"/>
    <waypoint x="48.03" y="97.30" z="0.00" pitch="0.0" roll="0.0" yaw="31.2"/>
    <waypoint x="69.56" y="98.53" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="87.75" y="98.07" z="0.00" pitch="0.0" roll="0.0" yaw="-12.0"/>
    <waypoint x="95.26" y="93.43" z="0.00" pitch="0.0" roll="0.0" yaw="-50.1"/>
    <waypoint x="98.16" y="85.85" z="0.00" pitch="0.0" roll="0.0" yaw="-88.1"/>
  </route>
  <route id="17" town="Town02">
    <waypoint x="41.90" y="31.66" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="41.72" y="62.66" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="39.89" y="93.36" z="0.00" pitch="0.0" roll="0.0" yaw="120.2"/>
    <waypoint x="27.21" y="102.06" z="0.00" pitch="0.0" roll="0.0" yaw="178.0"/>
    <waypoint x="13.26" y="101.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-12.13" y="101.42" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
  </route>
  <route id="18" town="Town02">
    <waypoint x="21.72" y="101.99" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-19.27" y="101.30" z="0.00" pitch="0.0" roll="0.0" yaw="-179.1"/>
    <waypoint x="-58.92" y="101.37" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="-91.28" y="100.42" z="0.00" pitch="0.0" roll="0.0" yaw="-160.1"/>
  </route>
  <route id="19" town="Town02">
    <waypoint x="21.72" y="101.99" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-17.27" y="101.32" z="0.00" pitch="0.0" roll="0.0" yaw="-176.1"/>
    <waypoint x="-31.38" y="88.86" z="0.00" pitch="0.0" roll="0.0" yaw="-102.7"/>
    <waypoint x="-31.46" y="70.97" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-31.04" y="39.85" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
  </route>
  <route id="20" town="Town02">
    <waypoint x="-93.31" y="95.24" z="0.00" pitch="0.0" roll="0.0" yaw="38.8"/>
    <waypoint x="-47.96" y="97.77" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="-3.61" y="98.06" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="21.78" y="98.49" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
  </route>
  <route id="21" town="Town02">
    <waypoint x="-90.84" y="96.79" z="0.00" pitch="0.0" roll="0.0" yaw="27.5"/>
    <waypoint x="-50.04" y="97.79" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="-39.20" y="96.74" z="0.00" pitch="0.0" roll="0.0" yaw="-27.0"/>
    <waypoint x="-32.42" y="89.67" z="0.00" pitch="0.0" roll="0.0" yaw="-67.5"/>
    <waypoint x="-31.45" y="70.37" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-31.00" y="37.45" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
  </route>
  <route id="22" town="Town02">
    <waypoint x="-27.50" y="37.49" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-28.05" y="77.49" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-27.91" y="88.46" z="0.00" pitch="0.0" roll="0.0" yaw="74.1"/>
    <waypoint x="-21.97" y="96.22" z="0.00" pitch="0.0" roll="0.0" yaw="32.3"/>
    <waypoint x="-3.61" y="98.06" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="21.78" y="98.49" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
  </route>
  <route id="23" town="Town02">
    <waypoint x="-27.50" y="37.49" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-28.11" y="81.49" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-29.84" y="92.19" z="0.00" pitch="0.0" roll="0.0" yaw="119.8"/>
    <waypoint x="-37.60" y="99.76" z="0.00" pitch="0.0" roll="0.0" yaw="153.9"/>
    <waypoint x="-58.81" y="101.37" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="-90.85" y="100.58" z="0.00" pitch="0.0" roll="0.0" yaw="-160.1"/>
  </route>
  <route id="24" town="Town02">
    <waypoint x="-101.86" y="79.97" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-102.09" y="35.97" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-102.08" y="-8.52" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-102.00" y="-32.03" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-101.91" y="-56.98" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
  </route>
  <route id="25" town="Town02">
    <waypoint x="-101.84" y="83.36" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-102.08" y="39.36" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-101.06" y="27.51" z="0.00" pitch="0.0" roll="0.0" yaw="-67.9"/>
    <waypoint x="-94.68" y="19.98" z="0.00" pitch="0.0" roll="0.0" yaw="-32.9"/>
    <waypoint x="-73.57" y="17.54" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-47.00" y="17.65" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
  </route>
  <route id="26" town="Town02">
    <waypoint x="-98.41" y="-56.92" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="-98.54" y="-20.92" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="-98.66" y="14.08" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-98.53" y="47.85" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-98.36" y="79.92" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
  </route>
  <route id="27" town="Town02">
    <waypoint x="-98.47" y="-40.13" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="-98.61" y="-1.13" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="-98.19" y="8.82" z="0.00" pitch="0.0" roll="0.0" yaw="73.5"/>
    <waypoint x="-91.81" y="16.24" z="0.00" pitch="0.0" roll="0.0" yaw="27.2"/>
    <waypoint x="-73.57" y="17.54" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-47.00" y="17.65" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
  </route>
  <route id="28" town="Town02">
    <waypoint x="-47.02" y="21.15" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-80.02" y="21.01" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-95.68" y="25.30" z="0.00" pitch="0.0" roll="0.0" yaw="129.3"/>
    <waypoint x="-98.57" y="39.55" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-98.40" y="71.49" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-98.34" y="82.93" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
  </route>
  <route id="29" town="Town02">
    <waypoint x="-47.02" y="21.15" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-87.02" y="20.98" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-101.68" y="9.22" z="0.00" pitch="0.0" roll="0.0" yaw="-107.8"/>
    <waypoint x="-102.08" y="-10.13" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-101.95" y="-44.01" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
  </route>
  <route id="30" town="Town02">
    <waypoint x="-28.19" y="-22.31" z="0.00" pitch="0.0" roll="0.0" yaw="88.7"/>
    <waypoint x="-27.50" y="8.68" z="0.00" pitch="0.0" roll="0.0" yaw="88.9"/>
    <waypoint x="-27.55" y="40.68" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-27.95" y="70.41" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-28.10" y="81.39" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
  </route>
  <route id="31" town="Town02">
    <waypoint x="-28.19" y="-22.31" z="0.00" pitch="0.0" roll="0.0" yaw="88.7"/>
    <waypoint x="-27.72" y="-1.32" z="0.00" pitch="0.0" roll="0.0" yaw="88.7"/>
    <waypoint x="-28.01" y="9.64" z="0.00" pitch="0.0" roll="0.0" yaw="107.2"/>
    <waypoint x="-33.62" y="17.74" z="0.00" pitch="0.0" roll="0.0" yaw="140.4"/>
    <waypoint x="-73.58" y="21.04" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-82.44" y="21.00" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
  </route>
  <route id="32" town="Town02">
    <waypoint x="-31.60" y="81.34" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-31.18" y="50.34" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-30.88" y="19.34" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-31.43" y="-10.36" z="0.00" pitch="0.0" roll="0.0" yaw="-91.3"/>
    <waypoint x="-31.69" y="-22.23" z="0.00" pitch="0.0" roll="0.0" yaw="-91.3"/>
  </route>
  <route id="33" town="Town02">
    <waypoint x="-31.59" y="80.41" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-31.04" y="40.41" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-31.18" y="30.43" z="0.00" pitch="0.0" roll="0.0" yaw="-106.1"/>
    <waypoint x="-37.15" y="22.71" z="0.00" pitch="0.0" roll="0.0" yaw="-148.1"/>
    <waypoint x="-55.87" y="21.11" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-82.44" y="21.00" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
  </route>
  <route id="34" town="Town02">
    <waypoint x="-82.43" y="17.50" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-39.48" y="17.24" z="0.00" pitch="0.0" roll="0.0" yaw="-16.8"/>
    <waypoint x="-31.73" y="9.88" z="0.00" pitch="0.0" roll="0.0" yaw="-68.7"/>
    <waypoint x="-31.22" y="-1.03" z="0.00" pitch="0.0" roll="0.0" yaw="-91.3"/>
    <waypoint x="-31.69" y="-22.23" z="0.00" pitch="0.0" roll="0.0" yaw="-91.3"/>
  </route>
  <route id="35" town="Town02">
    <waypoint x="-82.43" y="17.50" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-42.43" y="17.67" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-27.85" y="29.50" z="0.00" pitch="0.0" roll="0.0" yaw="72.6"/>
    <waypoint x="-27.65" y="47.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-28.08" y="79.48" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
  </route>
  <route id="36" town="Town02">
    <waypoint x="-28.04" y="-81.31" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-28.48" y="-39.31" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-27.66" y="1.44" z="0.00" pitch="0.0" roll="0.0" yaw="88.7"/>
  </route>
  <route id="37" town="Town02">
    <waypoint x="-28.04" y="-81.31" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-28.30" y="-62.31" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-28.37" y="-52.31" z="0.00" pitch="0.0" roll="0.0" yaw="87.0"/>
    <waypoint x="-23.84" y="-44.78" z="0.00" pitch="0.0" roll="0.0" yaw="39.4"/>
    <waypoint x="13.83" y="-42.45" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="22.56" y="-42.54" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
  </route>
  <route id="38" town="Town02">
    <waypoint x="-31.16" y="1.52" z="0.00" pitch="0.0" roll="0.0" yaw="-91.3"/>
    <waypoint x="-31.98" y="-40.47" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-31.54" y="-81.36" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
  </route>
  <route id="39" town="Town02">
    <waypoint x="-31.16" y="1.52" z="0.00" pitch="0.0" roll="0.0" yaw="-91.3"/>
    <waypoint x="-31.63" y="-19.47" z="0.00" pitch="0.0" roll="0.0" yaw="-91.3"/>
    <waypoint x="-31.35" y="-30.43" z="0.00" pitch="0.0" roll="0.0" yaw="-73.0"/>
    <waypoint x="-25.81" y="-38.58" z="0.00" pitch="0.0" roll="0.0" yaw="-40.0"/>
    <waypoint x="13.83" y="-42.45" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="22.56" y="-42.54" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
  </route>
  <route id="40" town="Town02">
    <waypoint x="22.60" y="-39.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-16.40" y="-38.65" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-26.38" y="-42.55" z="0.00" pitch="0.0" roll="0.0" yaw="-137.8"/>
    <waypoint x="-31.64" y="-50.87" z="0.00" pitch="0.0" roll="0.0" yaw="-103.1"/>
    <waypoint x="-31.69" y="-69.82" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-31.54" y="-81.36" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
  </route>
  <route id="41" town="Town02">
    <waypoint x="22.60" y="-39.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-20.32" y="-38.02" z="0.00" pitch="0.0" roll="0.0" yaw="157.1"/>
    <waypoint x="-28.06" y="-29.38" z="0.00" pitch="0.0" roll="0.0" yaw="105.6"/>
    <waypoint x="-28.13" y="-19.40" z="0.00" pitch="0.0" roll="0.0" yaw="88.7"/>
    <waypoint x="-27.66" y="1.44" z="0.00" pitch="0.0" roll="0.0" yaw="88.7"/>
  </route>
  <route id="42" town="Town02">
    <waypoint x="-12.36" y="-42.19" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="28.64" y="-42.60" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="69.98" y="-42.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="81.36" y="-42.25" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
  </route>
  <route id="43" town="Town02">
    <waypoint x="-12.36" y="-42.19" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="26.64" y="-42.58" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="41.67" y="-31.38" z="0.00" pitch="0.0" roll="0.0" yaw="72.0"/>
    <waypoint x="42.16" y="-12.35" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="41.98" y="19.45" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="44" town="Town02">
    <waypoint x="81.32" y="-38.75" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="38.32" y="-39.14" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-3.60" y="-38.78" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-12.33" y="-38.69" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
  </route>
  <route id="45" town="Town02">
    <waypoint x="81.32" y="-38.75" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="61.32" y="-38.98" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="51.35" y="-38.76" z="0.00" pitch="0.0" roll="0.0" yaw="163.9"/>
    <waypoint x="44.25" y="-33.52" z="0.00" pitch="0.0" roll="0.0" yaw="125.9"/>
    <waypoint x="42.07" y="3.29" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="41.92" y="29.54" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="46" town="Town02">
    <waypoint x="38.48" y="18.43" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="38.71" y="-20.57" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="38.32" y="-30.52" z="0.00" pitch="0.0" roll="0.0" yaw="-106.6"/>
    <waypoint x="31.93" y="-37.91" z="0.00" pitch="0.0" roll="0.0" yaw="-153.3"/>
    <waypoint x="13.87" y="-38.95" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-12.33" y="-38.69" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
  </route>
  <route id="47" town="Town02">
    <waypoint x="38.43" y="26.63" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="38.62" y="-5.37" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="41.67" y="-35.70" z="0.00" pitch="0.0" roll="0.0" yaw="-53.5"/>
    <waypoint x="55.36" y="-42.55" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="69.98" y="-42.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="81.36" y="-42.25" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
  </route>
</routes>
