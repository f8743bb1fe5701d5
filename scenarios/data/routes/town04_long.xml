<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town04">
    <waypoint x="-148.29" y="-49.59" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-148.30" y="34.71" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-110.53" y="78.43" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-37.96" y="78.52" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="37.07" y="78.19" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="111.19" y="78.08" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="148.12" y="34.39" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="148.12" y="-34.08" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="111.55" y="-78.08" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="37.20" y="-78.18" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-37.75" y="-78.18" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-77.16" y="-119.30" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-77.04" y="-204.84" z="0.00" pitch="0.0" roll="0.0" yaw="-94.8"/>
    <waypoint x="-193.66" y="-229.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-277.87" y="-198.72" z="0.00" pitch="0.0" roll="0.0" yaw="123.8"/>
    <waypoint x="-289.62" y="-106.41" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-289.62" y="-11.76" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-289.62" y="82.89" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-287.43" y="177.35" z="0.00" pitch="0.0" roll="0.0" yaw="75.3"/>
    <waypoint x="-217.18" y="229.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-122.54" y="229.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-27.89" y="229.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-4.23" y="229.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="1" town="Town04">
    <waypoint x="141.82" y="-73.76" z="0.00" pitch="0.0" roll="0.0" yaw="-138.5"/>
    <waypoint x="37.20" y="-78.18" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-37.75" y="-78.18" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-111.86" y="-78.08" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-148.30" y="-33.89" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-148.30" y="34.71" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-110.53" y="78.43" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-37.96" y="78.52" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="37.07" y="78.19" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="76.62" y="121.46" z="1.30" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="76.75" y="215.65" z="6.47" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="88.94" y="305.33" z="7.00" pitch="0.0" roll="0.0" yaw="27.5"/>
    <waypoint x="182.66" y="308.12" z="6.74" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="193.55" y="254.12" z="1.30" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="112.50" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="42.50" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-33.12" y="246.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-110.62" y="246.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-192.68" y="246.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-277.88" y="224.45" z="0.00" pitch="0.0" roll="0.0" yaw="-137.9"/>
    <waypoint x="-306.62" y="141.98" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-306.62" y="51.27" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-306.62" y="-16.76" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="2" town="Town04">
    <waypoint x="23.43" y="78.29" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="111.19" y="78.08" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="148.12" y="34.39" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="148.12" y="-34.08" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="111.55" y="-78.08" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="37.20" y="-78.18" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="1.39" y="-41.46" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="1.45" y="41.48" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-37.96" y="82.02" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-111.46" y="81.92" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-151.80" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-151.80" y="-34.81" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-112.76" y="-81.58" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-77.16" y="-119.30" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-77.04" y="-204.84" z="0.00" pitch="0.0" roll="0.0" yaw="-94.8"/>
    <waypoint x="-193.88" y="-229.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-278.45" y="-197.83" z="0.00" pitch="0.0" roll="0.0" yaw="123.1"/>
    <waypoint x="-289.62" y="-104.49" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-289.62" y="-8.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-289.62" y="86.51" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-286.17" y="181.65" z="0.00" pitch="0.0" roll="0.0" yaw="71.7"/>
    <waypoint x="-211.85" y="229.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-116.35" y="229.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-44.73" y="229.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="3" town="Town04">
    <waypoint x="47.03" y="-78.11" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="1.39" y="-41.46" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="1.45" y="41.48" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-37.96" y="82.02" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-111.46" y="81.92" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-151.80" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-151.80" y="-34.81" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-112.76" y="-81.58" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-77.16" y="-119.30" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-77.04" y="-204.84" z="0.00" pitch="0.0" roll="0.0" yaw="-94.8"/>
    <waypoint x="-194.40" y="-229.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-279.83" y="-195.61" z="0.00" pitch="0.0" roll="0.0" yaw="120.9"/>
    <waypoint x="-289.62" y="-99.79" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-289.62" y="-26.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="4" town="Town04">
    <waypoint x="-10.29" y="242.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-110.05" y="242.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-193.56" y="254.12" z="1.30" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-182.58" y="308.12" z="6.75" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-88.81" y="305.24" z="7.00" pitch="0.0" roll="0.0" yaw="-27.9"/>
    <waypoint x="-76.83" y="215.40" z="6.48" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-76.80" y="121.15" z="1.30" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-37.96" y="78.52" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-2.05" y="41.48" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-2.11" y="-41.45" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="37.23" y="-81.68" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="112.45" y="-81.58" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="151.62" y="-34.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="151.62" y="35.30" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="112.09" y="81.58" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="76.62" y="116.51" z="1.02" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="76.69" y="172.30" z="4.09" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="5" town="Town04">
    <waypoint x="151.67" y="-53.21" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="151.62" y="35.30" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="112.09" y="81.58" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="37.10" y="81.69" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-37.96" y="82.02" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-111.46" y="81.92" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-151.80" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-151.80" y="-34.81" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-112.76" y="-81.58" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-77.16" y="-119.30" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-77.04" y="-204.84" z="0.00" pitch="0.0" roll="0.0" yaw="-94.8"/>
    <waypoint x="-194.72" y="-229.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-280.63" y="-194.22" z="0.00" pitch="0.0" roll="0.0" yaw="119.4"/>
    <waypoint x="-289.62" y="-96.90" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-289.62" y="1.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-289.62" y="100.85" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-289.62" y="125.57" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="6" town="Town04">
    <waypoint x="-27.42" y="-81.75" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="37.23" y="-81.68" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="112.45" y="-81.58" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="151.62" y="-34.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="151.62" y="35.30" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="112.09" y="81.58" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="37.10" y="81.69" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-37.96" y="82.02" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-111.46" y="81.92" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-151.80" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-151.80" y="-34.81" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-112.76" y="-81.58" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-77.16" y="-119.30" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-77.04" y="-204.84" z="0.00" pitch="0.0" roll="0.0" yaw="-94.8"/>
    <waypoint x="-193.58" y="-229.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-277.64" y="-199.05" z="0.00" pitch="0.0" roll="0.0" yaw="123.8"/>
    <waypoint x="-289.62" y="-107.12" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-289.62" y="-12.79" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-289.62" y="81.54" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-287.82" y="175.73" z="0.00" pitch="0.0" roll="0.0" yaw="76.7"/>
    <waypoint x="-219.17" y="229.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-124.84" y="229.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-30.51" y="229.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-6.93" y="229.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="7" town="Town04">
    <waypoint x="98.74" y="-81.52" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="151.62" y="-34.09" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="151.62" y="35.30" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="112.09" y="81.58" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="37.10" y="81.69" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-2.05" y="41.48" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-2.11" y="-41.45" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-37.75" y="-78.18" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-77.16" y="-119.30" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-77.04" y="-204.84" z="0.00" pitch="0.0" roll="0.0" yaw="-94.8"/>
    <waypoint x="-191.16" y="-229.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-270.01" y="-208.44" z="0.00" pitch="0.0" roll="0.0" yaw="134.0"/>
    <waypoint x="-289.62" y="-128.94" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-289.62" y="-107.78" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="8" town="Town04">
    <waypoint x="1.40" y="-24.41" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="1.45" y="40.55" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-37.96" y="82.02" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-111.46" y="81.92" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-151.80" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-151.80" y="-34.81" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-112.76" y="-81.58" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-37.78" y="-81.67" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="37.23" y="-81.68" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="112.45" y="-81.58" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="151.62" y="-34.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="151.62" y="35.30" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="112.09" y="81.58" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="76.62" y="121.46" z="1.30" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="76.75" y="215.65" z="6.47" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="88.94" y="305.33" z="7.00" pitch="0.0" roll="0.0" yaw="27.5"/>
    <waypoint x="182.66" y="308.12" z="6.74" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="193.55" y="254.12" z="1.30" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="108.33" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="21.67" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-65.00" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-193.19" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-261.17" y="240.45" z="0.00" pitch="0.0" roll="0.0" yaw="-152.7"/>
  </route>
  <route id="9" town="Town04">
    <waypoint x="-41.26" y="82.03" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-111.46" y="81.92" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-151.80" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-151.80" y="-34.81" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-112.76" y="-81.58" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-37.78" y="-81.67" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="37.23" y="-81.68" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="112.45" y="-81.58" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="151.62" y="-34.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="151.62" y="35.30" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="112.09" y="81.58" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="76.62" y="121.46" z="1.30" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="76.75" y="215.65" z="6.47" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="88.94" y="305.33" z="7.00" pitch="0.0" roll="0.0" yaw="27.5"/>
    <waypoint x="182.66" y="308.12" z="6.74" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="193.55" y="254.12" z="1.30" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="108.33" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="21.67" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-65.00" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-192.63" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-278.15" y="229.18" z="0.00" pitch="0.0" roll="0.0" yaw="-140.0"/>
    <waypoint x="-310.38" y="148.26" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-310.38" y="125.62" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="10" town="Town04">
    <waypoint x="-151.81" y="-30.65" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-118.58" y="-81.61" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-37.78" y="-81.67" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="1.39" y="-41.46" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="1.45" y="41.48" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="37.07" y="78.19" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="76.62" y="121.46" z="1.30" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="76.75" y="215.65" z="6.47" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="88.94" y="305.33" z="7.00" pitch="0.0" roll="0.0" yaw="27.5"/>
    <waypoint x="182.66" y="308.12" z="6.74" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="193.55" y="254.12" z="1.30" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="109.38" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="26.88" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-58.75" y="246.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-184.12" y="246.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-226.48" y="246.38" z="0.00" pitch="0.0" roll="0.0" yaw="-175.4"/>
  </route>
  <route id="11" town="Town04">
    <waypoint x="-148.31" y="28.18" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-116.76" y="78.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-37.96" y="78.52" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-2.05" y="41.48" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-2.11" y="-41.45" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="37.23" y="-81.68" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="112.45" y="-81.58" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="151.62" y="-34.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="151.62" y="35.30" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="112.09" y="81.58" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="76.62" y="121.46" z="1.30" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="76.75" y="215.65" z="6.47" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="88.94" y="305.33" z="7.00" pitch="0.0" roll="0.0" yaw="27.5"/>
    <waypoint x="182.66" y="308.12" z="6.74" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="193.55" y="254.12" z="1.30" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="110.80" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="34.00" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-23.60" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="12" town="Town04">
    <waypoint x="-2.06" y="18.83" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-2.11" y="-41.93" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-37.75" y="-78.18" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-111.86" y="-78.08" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-148.30" y="-33.89" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-148.30" y="34.71" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-110.53" y="78.43" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-37.96" y="78.52" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="37.07" y="78.19" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="76.62" y="121.46" z="1.30" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="76.75" y="215.65" z="6.47" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="88.94" y="305.33" z="7.00" pitch="0.0" roll="0.0" yaw="27.5"/>
    <waypoint x="182.66" y="308.12" z="6.74" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="193.55" y="254.12" z="1.30" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="105.72" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="8.60" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-88.51" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-112.79" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="13" town="Town04">
    <waypoint x="38.79" y="-81.67" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="112.45" y="-81.58" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="151.62" y="-34.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="151.62" y="35.30" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="112.09" y="81.58" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="37.10" y="81.69" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-37.96" y="82.02" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-111.46" y="81.92" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-151.80" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-151.80" y="-34.81" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-112.76" y="-81.58" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-77.16" y="-119.30" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-77.04" y="-204.84" z="0.00" pitch="0.0" roll="0.0" yaw="-94.8"/>
    <waypoint x="-194.32" y="-229.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-279.63" y="-195.94" z="0.00" pitch="0.0" roll="0.0" yaw="120.9"/>
    <waypoint x="-289.62" y="-100.47" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-289.62" y="-3.19" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-289.62" y="94.09" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-282.67" y="190.33" z="0.00" pitch="0.0" roll="0.0" yaw="64.5"/>
    <waypoint x="-200.70" y="229.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-127.74" y="229.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="14" town="Town04">
    <waypoint x="76.89" y="-186.44" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="76.93" y="-120.04" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="112.45" y="-81.58" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="151.62" y="-34.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="151.62" y="35.30" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="112.09" y="81.58" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="37.10" y="81.69" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-2.05" y="41.48" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-2.11" y="-41.45" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-37.75" y="-78.18" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-77.16" y="-119.30" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-77.04" y="-204.84" z="0.00" pitch="0.0" roll="0.0" yaw="-94.8"/>
    <waypoint x="-192.76" y="-229.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-275.24" y="-202.38" z="0.00" pitch="0.0" roll="0.0" yaw="127.5"/>
    <waypoint x="-289.62" y="-114.52" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-289.62" y="-23.48" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-289.62" y="67.56" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-289.62" y="90.32" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="15" town="Town04">
    <waypoint x="1.40" y="-34.76" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="1.45" y="37.97" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="37.07" y="78.19" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="111.19" y="78.08" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="148.12" y="34.39" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="148.12" y="-34.08" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="111.55" y="-78.08" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="37.20" y="-78.18" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-37.75" y="-78.18" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-77.16" y="-119.30" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-77.04" y="-204.84" z="0.00" pitch="0.0" roll="0.0" yaw="-94.8"/>
    <waypoint x="-193.27" y="-229.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-276.75" y="-200.34" z="0.00" pitch="0.0" roll="0.0" yaw="125.3"/>
    <waypoint x="-289.62" y="-109.96" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-289.62" y="-16.89" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-289.62" y="76.18" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-289.01" y="169.23" z="0.00" pitch="0.0" roll="0.0" yaw="82.6"/>
    <waypoint x="-282.17" y="191.35" z="0.00" pitch="0.0" roll="0.0" yaw="63.0"/>
  </route>
  <route id="16" town="Town04">
    <waypoint x="-148.29" y="47.83" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-111.84" y="78.42" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-37.96" y="78.52" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-2.05" y="41.48" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-2.11" y="-41.45" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="37.23" y="-81.68" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="112.45" y="-81.58" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="151.62" y="-34.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="151.62" y="35.30" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="112.09" y="81.58" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="76.62" y="121.46" z="1.30" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="76.75" y="215.65" z="6.47" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="88.94" y="305.33" z="7.00" pitch="0.0" roll="0.0" yaw="27.5"/>
    <waypoint x="182.66" y="308.12" z="6.74" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="193.55" y="254.12" z="1.30" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="106.25" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="14.38" y="246.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-68.12" y="246.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-174.49" y="246.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-178.97" y="246.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="17" town="Town04">
    <waypoint x="52.23" y="-78.07" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-37.75" y="-78.18" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-111.86" y="-78.08" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-148.30" y="-33.89" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-148.30" y="34.71" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-110.53" y="78.43" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-37.96" y="78.52" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="37.07" y="78.19" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="76.62" y="121.46" z="1.30" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="76.75" y="215.65" z="6.47" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="88.94" y="305.33" z="7.00" pitch="0.0" roll="0.0" yaw="27.5"/>
    <waypoint x="182.66" y="308.12" z="6.74" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="193.55" y="254.12" z="1.30" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="113.78" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="97.56" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="18" town="Town04">
    <waypoint x="-148.30" y="40.17" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-113.76" y="78.41" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-37.96" y="78.52" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-2.05" y="41.48" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-2.11" y="-41.45" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="37.23" y="-81.68" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="112.45" y="-81.58" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="151.62" y="-34.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="151.62" y="35.30" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="112.09" y="81.58" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="76.62" y="121.46" z="1.30" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="76.75" y="215.65" z="6.47" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="88.94" y="305.33" z="7.00" pitch="0.0" roll="0.0" yaw="27.5"/>
    <waypoint x="182.66" y="308.12" z="6.74" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="193.55" y="254.12" z="1.30" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="108.70" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="23.50" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="2.20" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="19" town="Town04">
    <waypoint x="-139.83" y="75.47" z="0.00" pitch="0.0" roll="0.0" yaw="32.1"/>
    <waypoint x="-37.96" y="78.52" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-2.05" y="41.48" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-2.11" y="-41.45" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="37.23" y="-81.68" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="112.45" y="-81.58" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="151.62" y="-34.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="151.62" y="35.30" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="112.09" y="81.58" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="76.62" y="121.46" z="1.30" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="76.75" y="215.65" z="6.47" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="88.94" y="305.33" z="7.00" pitch="0.0" roll="0.0" yaw="27.5"/>
    <waypoint x="182.66" y="308.12" z="6.74" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="193.55" y="254.12" z="1.30" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="113.75" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="40.62" y="246.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-56.88" y="246.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-194.03" y="246.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-282.74" y="219.73" z="0.00" pitch="0.0" roll="0.0" yaw="-133.6"/>
    <waypoint x="-296.70" y="200.26" z="0.00" pitch="0.0" roll="0.0" yaw="-117.4"/>
  </route>
</routes>
