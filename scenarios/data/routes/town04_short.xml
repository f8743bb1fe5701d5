<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town04">
    <waypoint x="-43.04" y="-81.64" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="1.40" y="-24.87" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="1.46" y="49.77" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="46.75" y="78.12" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="76.60" y="105.79" z="0.44" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="1" town="Town04">
    <waypoint x="1.42" y="0.08" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="1.46" y="51.85" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-47.80" y="82.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-104.28" y="81.95" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
  </route>
  <route id="2" town="Town04">
    <waypoint x="1.42" y="-7.69" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="1.46" y="50.56" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="46.75" y="78.12" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="125.31" y="78.14" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
  </route>
  <route id="3" town="Town04">
    <waypoint x="24.67" y="78.28" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="103.89" y="78.05" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="148.10" y="27.09" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="148.16" y="-48.66" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="104.26" y="-78.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="28.95" y="-78.23" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="19.67" y="-78.30" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
  </route>
  <route id="4" town="Town04">
    <waypoint x="47.59" y="-78.10" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-28.06" y="-78.24" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-77.16" y="-117.92" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
  </route>
  <route id="5" town="Town04">
    <waypoint x="-35.56" y="-81.69" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="1.40" y="-24.87" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="1.46" y="49.77" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="46.75" y="78.12" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="76.62" y="122.30" z="1.34" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="6" town="Town04">
    <waypoint x="-76.82" y="171.97" z="4.09" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-76.79" y="109.98" z="0.68" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-28.12" y="78.51" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="46.75" y="78.12" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="76.64" y="131.40" z="1.84" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="76.76" y="220.68" z="6.71" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="76.77" y="231.84" z="6.98" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="7" town="Town04">
    <waypoint x="-30.68" y="-78.22" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-126.43" y="-78.14" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-148.31" y="-26.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-148.28" y="52.36" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="8" town="Town04">
    <waypoint x="93.68" y="-224.99" z="0.00" pitch="0.0" roll="0.0" yaw="163.3"/>
    <waypoint x="76.91" y="-154.06" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="47.01" y="-78.11" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-28.06" y="-78.24" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-77.12" y="-132.84" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-79.78" y="-213.84" z="0.00" pitch="0.0" roll="0.0" yaw="-117.6"/>
  </route>
  <route id="9" town="Town04">
    <waypoint x="-37.30" y="82.02" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-126.90" y="81.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-151.81" y="27.91" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-151.81" y="-24.80" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="10" town="Town04">
    <waypoint x="-76.82" y="171.11" z="4.04" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-76.79" y="109.84" z="0.67" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-28.12" y="78.51" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-2.07" y="6.89" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-2.10" y="-26.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="11" town="Town04">
    <waypoint x="144.21" y="-71.29" z="0.00" pitch="0.0" roll="0.0" yaw="-127.2"/>
    <waypoint x="47.01" y="-78.11" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="1.40" y="-24.87" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="1.46" y="49.77" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-42.00" y="82.03" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="12" town="Town04">
    <waypoint x="28.24" y="78.25" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="103.89" y="78.05" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="148.10" y="27.09" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="148.16" y="-48.66" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="104.26" y="-78.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="24.67" y="-78.26" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
  </route>
  <route id="13" town="Town04">
    <waypoint x="1.40" y="-25.05" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="1.46" y="51.30" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="46.75" y="78.12" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="123.29" y="78.13" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="148.09" y="24.43" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="14" town="Town04">
    <waypoint x="39.61" y="-78.16" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="1.40" y="-24.87" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="1.46" y="49.77" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-47.80" y="82.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-124.44" y="81.86" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-150.50" y="67.41" z="0.00" pitch="0.0" roll="0.0" yaw="-110.9"/>
  </route>
  <route id="15" town="Town04">
    <waypoint x="43.34" y="-78.13" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="1.40" y="-24.87" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="1.46" y="49.77" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-47.80" y="82.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-126.90" y="81.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-151.81" y="27.91" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-151.82" y="-23.92" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="16" town="Town04">
    <waypoint x="-45.04" y="-78.12" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-126.43" y="-78.14" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-148.31" y="-26.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-148.28" y="50.97" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-148.11" y="62.51" z="0.00" pitch="0.0" roll="0.0" yaw="83.3"/>
  </route>
  <route id="17" town="Town04">
    <waypoint x="-119.64" y="78.39" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-28.12" y="78.51" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="36.77" y="78.19" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
  </route>
  <route id="18" town="Town04">
    <waypoint x="-114.60" y="78.41" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-28.12" y="78.51" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-2.08" y="0.01" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-28.06" y="-78.24" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-77.22" y="-98.14" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="19" town="Town04">
    <waypoint x="-41.36" y="82.03" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-126.90" y="81.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-151.81" y="27.91" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-151.79" y="-47.72" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-122.98" y="-81.63" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
  </route>
  <route id="20" town="Town04">
    <waypoint x="42.91" y="81.65" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-47.80" y="82.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-126.90" y="81.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-151.81" y="27.91" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-151.78" y="-52.36" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="21" town="Town04">
    <waypoint x="-2.05" y="37.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-2.11" y="-49.79" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-47.44" y="-78.11" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-126.43" y="-78.14" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-148.31" y="-26.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-148.32" y="17.68" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="22" town="Town04">
    <waypoint x="-148.32" y="17.99" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-124.74" y="78.36" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-47.81" y="78.54" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="40.77" y="78.16" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="48.45" y="78.11" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
  </route>
  <route id="23" town="Town04">
    <waypoint x="1.38" y="-54.20" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="1.44" y="27.29" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-28.11" y="82.01" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-110.72" y="81.93" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
  </route>
</routes>
