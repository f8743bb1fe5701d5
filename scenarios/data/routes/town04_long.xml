<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town04">
    <waypoint x="-148.29" y="-49.59" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-148.31" y="27.35" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-103.18" y="78.46" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-28.12" y="78.51" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="46.75" y="78.12" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="125.77" y="78.14" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="148.10" y="27.09" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="148.16" y="-48.66" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="104.26" y="-78.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="27.40" y="-78.24" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-47.44" y="-78.11" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-77.12" y="-134.58" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-93.43" y="-224.90" z="0.00" pitch="0.0" roll="0.0" yaw="-163.2"/>
    <waypoint x="-182.19" y="-229.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-272.65" y="-205.56" z="0.00" pitch="0.0" roll="0.0" yaw="131.1"/>
    <waypoint x="-289.62" y="-112.14" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-289.62" y="-14.63" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-289.62" y="82.89" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-286.66" y="180.11" z="0.00" pitch="0.0" roll="0.0" yaw="73.2"/>
    <waypoint x="-211.45" y="229.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-113.93" y="229.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-16.42" y="229.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-4.23" y="229.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="1" town="Town04">
    <waypoint x="141.82" y="-73.76" z="0.00" pitch="0.0" roll="0.0" yaw="-138.5"/>
    <waypoint x="47.01" y="-78.11" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-28.06" y="-78.24" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-104.57" y="-78.04" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-148.31" y="-26.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-148.29" y="49.42" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-103.18" y="78.46" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-28.12" y="78.51" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="46.75" y="78.12" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="76.64" y="135.31" z="2.06" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="76.78" y="235.04" z="7.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="113.41" y="308.12" z="7.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="211.33" y="301.37" z="5.04" pitch="0.0" roll="0.0" yaw="-45.5"/>
    <waypoint x="182.47" y="254.12" z="0.69" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="98.50" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="13.93" y="246.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-74.64" y="246.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-182.09" y="246.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-274.42" y="227.39" z="0.00" pitch="0.0" roll="0.0" yaw="-140.7"/>
    <waypoint x="-306.62" y="140.47" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-306.62" y="43.72" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-306.62" y="-16.76" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="2" town="Town04">
    <waypoint x="23.43" y="78.29" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="103.89" y="78.05" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="148.10" y="27.09" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="148.16" y="-48.66" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="104.26" y="-78.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="27.40" y="-78.24" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="1.42" y="0.01" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-28.11" y="82.01" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-103.74" y="81.96" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-151.81" y="27.91" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-151.79" y="-50.11" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-105.11" y="-81.55" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-77.12" y="-134.58" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-93.43" y="-224.90" z="0.00" pitch="0.0" roll="0.0" yaw="-163.2"/>
    <waypoint x="-182.32" y="-229.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-273.43" y="-204.64" z="0.00" pitch="0.0" roll="0.0" yaw="129.6"/>
    <waypoint x="-289.62" y="-109.88" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-289.62" y="-11.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-289.62" y="87.28" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-284.88" y="185.27" z="0.00" pitch="0.0" roll="0.0" yaw="68.8"/>
    <waypoint x="-204.92" y="229.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-106.34" y="229.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-44.73" y="229.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="3" town="Town04">
    <waypoint x="47.03" y="-78.11" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="1.40" y="-24.87" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="1.46" y="49.77" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-47.80" y="82.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-126.90" y="81.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-151.81" y="27.91" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-151.79" y="-50.11" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-105.11" y="-81.55" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-77.12" y="-134.58" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-93.43" y="-224.90" z="0.00" pitch="0.0" roll="0.0" yaw="-163.2"/>
    <waypoint x="-182.20" y="-229.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-272.70" y="-205.49" z="0.00" pitch="0.0" roll="0.0" yaw="131.1"/>
    <waypoint x="-289.62" y="-111.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-289.62" y="-26.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="4" town="Town04">
    <waypoint x="-10.29" y="242.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-94.09" y="242.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-182.47" y="254.12" z="0.69" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-188.12" y="308.12" z="6.50" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-88.81" y="305.24" z="7.00" pitch="0.0" roll="0.0" yaw="-27.9"/>
    <waypoint x="-76.83" y="209.86" z="6.18" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-76.79" y="110.06" z="0.69" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-28.12" y="78.51" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-2.08" y="0.01" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="27.43" y="-81.74" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="104.80" y="-81.55" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="151.60" y="-27.33" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="151.67" y="50.62" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="104.43" y="81.55" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="76.64" y="135.11" z="2.05" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="76.69" y="172.30" z="4.09" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="5" town="Town04">
    <waypoint x="151.67" y="-53.21" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="151.60" y="27.64" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="104.43" y="81.55" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="27.42" y="81.76" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-47.80" y="82.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-126.90" y="81.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-151.81" y="27.91" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-151.79" y="-50.11" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-105.11" y="-81.55" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-77.12" y="-134.58" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-93.43" y="-224.90" z="0.00" pitch="0.0" roll="0.0" yaw="-163.2"/>
    <waypoint x="-182.36" y="-229.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-273.64" y="-204.39" z="0.00" pitch="0.0" roll="0.0" yaw="129.6"/>
    <waypoint x="-289.62" y="-109.26" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-289.62" y="-10.38" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-289.62" y="88.50" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-289.62" y="125.57" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="6" town="Town04">
    <waypoint x="-27.42" y="-81.75" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="47.03" y="-81.61" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="127.77" y="-81.65" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="151.60" y="-27.33" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="151.67" y="50.62" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="104.43" y="81.55" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="27.42" y="81.76" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-47.80" y="82.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-126.90" y="81.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-151.81" y="27.91" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-151.79" y="-50.11" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-105.11" y="-81.55" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-77.12" y="-134.58" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-93.43" y="-224.90" z="0.00" pitch="0.0" roll="0.0" yaw="-163.2"/>
    <waypoint x="-182.15" y="-229.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-272.41" y="-205.83" z="0.00" pitch="0.0" roll="0.0" yaw="131.1"/>
    <waypoint x="-289.62" y="-112.84" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-289.62" y="-15.65" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-289.62" y="81.54" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-287.12" y="178.50" z="0.00" pitch="0.0" roll="0.0" yaw="74.7"/>
    <waypoint x="-213.45" y="229.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-116.26" y="229.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-19.08" y="229.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-6.93" y="229.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="7" town="Town04">
    <waypoint x="98.74" y="-81.52" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="151.66" y="-48.68" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="151.60" y="27.64" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="104.43" y="81.55" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="27.42" y="81.76" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-2.06" y="24.89" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-2.11" y="-49.75" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-47.44" y="-78.11" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-77.12" y="-134.58" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-93.43" y="-224.90" z="0.00" pitch="0.0" roll="0.0" yaw="-163.2"/>
    <waypoint x="-181.75" y="-229.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-270.01" y="-208.44" z="0.00" pitch="0.0" roll="0.0" yaw="134.0"/>
    <waypoint x="-289.62" y="-119.54" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-289.62" y="-107.78" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="8" town="Town04">
    <waypoint x="1.40" y="-24.41" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="1.46" y="51.38" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-47.80" y="82.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-126.90" y="81.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-151.81" y="27.91" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-151.79" y="-50.11" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-105.11" y="-81.55" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-28.09" y="-81.74" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="47.03" y="-81.61" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="127.77" y="-81.65" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="151.60" y="-27.33" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="151.67" y="50.62" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="104.43" y="81.55" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="76.64" y="135.31" z="2.06" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="76.78" y="235.04" z="7.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="113.41" y="308.12" z="7.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="211.33" y="301.37" z="5.04" pitch="0.0" roll="0.0" yaw="-45.5"/>
    <waypoint x="182.47" y="254.12" z="0.69" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="94.55" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="0.00" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-94.55" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-181.59" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-261.17" y="240.45" z="0.00" pitch="0.0" roll="0.0" yaw="-152.7"/>
  </route>
  <route id="9" town="Town04">
    <waypoint x="-41.26" y="82.03" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-126.90" y="81.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-151.81" y="27.91" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-151.79" y="-50.11" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-105.11" y="-81.55" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-28.09" y="-81.74" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="47.03" y="-81.61" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="127.77" y="-81.65" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="151.60" y="-27.33" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="151.67" y="50.62" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="104.43" y="81.55" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="76.64" y="135.31" z="2.06" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="76.78" y="235.04" z="7.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="113.41" y="308.12" z="7.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="211.33" y="301.37" z="5.04" pitch="0.0" roll="0.0" yaw="-45.5"/>
    <waypoint x="182.47" y="254.12" z="0.69" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="94.55" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="0.00" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-94.55" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-181.32" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-269.05" y="235.90" z="0.00" pitch="0.0" roll="0.0" yaw="-147.1"/>
    <waypoint x="-310.38" y="159.57" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-310.38" y="125.62" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="10" town="Town04">
    <waypoint x="-151.81" y="-30.65" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-106.11" y="-81.55" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-28.09" y="-81.74" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="1.40" y="-24.87" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="1.46" y="49.77" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="46.75" y="78.12" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="76.64" y="135.31" z="2.06" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="76.78" y="235.04" z="7.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="113.41" y="308.12" z="7.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="211.33" y="301.37" z="5.04" pitch="0.0" roll="0.0" yaw="-45.5"/>
    <waypoint x="182.47" y="254.12" z="0.69" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="94.64" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="0.36" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-94.38" y="246.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-179.41" y="246.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-226.48" y="246.38" z="0.00" pitch="0.0" roll="0.0" yaw="-175.4"/>
  </route>
  <route id="11" town="Town04">
    <waypoint x="-148.31" y="28.18" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-104.45" y="78.45" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-28.12" y="78.51" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-2.08" y="0.01" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="27.43" y="-81.74" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="104.80" y="-81.55" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="151.60" y="-27.33" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="151.67" y="50.62" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="104.43" y="81.55" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="76.64" y="135.31" z="2.06" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="76.78" y="235.04" z="7.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="113.41" y="308.12" z="7.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="211.33" y="301.37" z="5.04" pitch="0.0" roll="0.0" yaw="-45.5"/>
    <waypoint x="182.47" y="254.12" z="0.69" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="97.09" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="9.31" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-23.60" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="12" town="Town04">
    <waypoint x="-2.06" y="18.83" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-2.12" y="-52.06" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-47.44" y="-78.11" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-126.43" y="-78.14" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-148.31" y="-26.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-148.29" y="49.42" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-103.18" y="78.46" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-28.12" y="78.51" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="46.75" y="78.12" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="76.64" y="135.31" z="2.06" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="76.78" y="235.04" z="7.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="113.41" y="308.12" z="7.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="211.33" y="301.37" z="5.04" pitch="0.0" roll="0.0" yaw="-45.5"/>
    <waypoint x="182.47" y="254.12" z="0.69" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="93.58" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-3.54" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-100.65" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-112.79" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="13" town="Town04">
    <waypoint x="38.79" y="-81.67" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="127.77" y="-81.65" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="151.60" y="-27.33" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="151.67" y="50.62" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="104.43" y="81.55" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="27.42" y="81.76" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-47.80" y="82.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-126.90" y="81.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-151.81" y="27.91" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-151.79" y="-50.11" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-105.11" y="-81.55" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-77.12" y="-134.58" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-93.43" y="-224.90" z="0.00" pitch="0.0" roll="0.0" yaw="-163.2"/>
    <waypoint x="-182.16" y="-229.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-272.48" y="-205.75" z="0.00" pitch="0.0" roll="0.0" yaw="131.1"/>
    <waypoint x="-289.62" y="-112.64" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-289.62" y="-15.35" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-289.62" y="81.93" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-286.99" y="178.98" z="0.00" pitch="0.0" roll="0.0" yaw="73.9"/>
    <waypoint x="-212.86" y="229.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-127.74" y="229.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="14" town="Town04">
    <waypoint x="76.89" y="-186.44" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="76.93" y="-108.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="147.71" y="-72.45" z="0.00" pitch="0.0" roll="0.0" yaw="55.7"/>
    <waypoint x="151.60" y="27.64" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="104.43" y="81.55" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="27.42" y="81.76" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-2.06" y="24.89" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-2.11" y="-49.75" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-47.44" y="-78.11" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-77.12" y="-134.58" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-93.43" y="-224.90" z="0.00" pitch="0.0" roll="0.0" yaw="-163.2"/>
    <waypoint x="-182.05" y="-229.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-271.82" y="-206.50" z="0.00" pitch="0.0" roll="0.0" yaw="131.8"/>
    <waypoint x="-289.62" y="-114.52" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-289.62" y="-18.13" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-289.62" y="78.27" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-289.62" y="90.32" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="15" town="Town04">
    <waypoint x="1.40" y="-34.76" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="1.46" y="50.09" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="46.75" y="78.12" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="125.77" y="78.14" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="148.10" y="27.09" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="148.16" y="-48.66" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="104.26" y="-78.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="27.40" y="-78.24" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-47.44" y="-78.11" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-77.12" y="-134.58" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-93.43" y="-224.90" z="0.00" pitch="0.0" roll="0.0" yaw="-163.2"/>
    <waypoint x="-182.19" y="-229.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-272.64" y="-205.57" z="0.00" pitch="0.0" roll="0.0" yaw="131.1"/>
    <waypoint x="-289.62" y="-112.17" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-289.62" y="-14.67" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-289.62" y="82.83" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-286.68" y="180.04" z="0.00" pitch="0.0" roll="0.0" yaw="73.2"/>
    <waypoint x="-282.17" y="191.35" z="0.00" pitch="0.0" roll="0.0" yaw="63.0"/>
  </route>
  <route id="16" town="Town04">
    <waypoint x="-148.29" y="47.83" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-102.00" y="78.46" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-28.12" y="78.51" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-2.08" y="0.01" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="27.43" y="-81.74" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="104.80" y="-81.55" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="151.60" y="-27.33" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="151.67" y="50.62" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="104.43" y="81.55" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="76.64" y="135.31" z="2.06" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="76.78" y="235.04" z="7.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="113.41" y="308.12" z="7.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="211.33" y="301.37" z="5.04" pitch="0.0" roll="0.0" yaw="-45.5"/>
    <waypoint x="182.47" y="254.12" z="0.69" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="94.38" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-0.36" y="246.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-94.64" y="246.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-174.49" y="246.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-178.97" y="246.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="17" town="Town04">
    <waypoint x="52.23" y="-78.07" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-28.06" y="-78.24" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-104.57" y="-78.04" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-148.31" y="-26.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-148.29" y="49.42" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-103.18" y="78.46" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-28.12" y="78.51" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="46.75" y="78.12" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="76.64" y="135.31" z="2.06" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="76.78" y="235.04" z="7.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="113.41" y="308.12" z="7.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="211.33" y="301.37" z="5.04" pitch="0.0" roll="0.0" yaw="-45.5"/>
    <waypoint x="182.47" y="254.12" z="0.69" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="105.67" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="97.56" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="18" town="Town04">
    <waypoint x="-148.30" y="40.17" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-102.95" y="78.46" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-28.12" y="78.51" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-2.08" y="0.01" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="27.43" y="-81.74" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="104.80" y="-81.55" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="151.60" y="-27.33" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="151.67" y="50.62" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="104.43" y="81.55" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="76.64" y="135.31" z="2.06" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="76.78" y="235.04" z="7.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="113.41" y="308.12" z="7.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="211.33" y="301.37" z="5.04" pitch="0.0" roll="0.0" yaw="-45.5"/>
    <waypoint x="182.47" y="254.12" z="0.69" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="98.05" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="12.85" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="2.20" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="19" town="Town04">
    <waypoint x="-139.83" y="75.47" z="0.00" pitch="0.0" roll="0.0" yaw="32.1"/>
    <waypoint x="-47.81" y="78.54" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-2.06" y="24.89" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-2.11" y="-49.75" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="47.03" y="-81.61" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="127.77" y="-81.65" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="151.60" y="-27.33" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="151.67" y="50.62" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="104.43" y="81.55" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="76.64" y="135.31" z="2.06" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="76.78" y="235.04" z="7.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="113.41" y="308.12" z="7.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="211.33" y="301.37" z="5.04" pitch="0.0" roll="0.0" yaw="-45.5"/>
    <waypoint x="182.47" y="254.12" z="0.69" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="97.50" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="4.06" y="246.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-93.44" y="246.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-182.02" y="246.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-273.88" y="227.83" z="0.00" pitch="0.0" roll="0.0" yaw="-141.5"/>
    <waypoint x="-296.70" y="200.26" z="0.00" pitch="0.0" roll="0.0" yaw="-117.4"/>
  </route>
</routes>
