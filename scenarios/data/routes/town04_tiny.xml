<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town04">
    <waypoint x="187.01" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="108.35" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="1" town="Town04">
    <waypoint x="194.96" y="246.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="117.76" y="246.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="105.52" y="246.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="2" town="Town04">
    <waypoint x="187.13" y="242.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="109.89" y="242.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="3" town="Town04">
    <waypoint x="190.90" y="254.12" z="1.15" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="107.16" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="4" town="Town04">
    <waypoint x="-113.10" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-189.56" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="5" town="Town04">
    <waypoint x="-108.20" y="246.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-185.70" y="246.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="6" town="Town04">
    <waypoint x="-109.31" y="242.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-193.53" y="242.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="7" town="Town04">
    <waypoint x="-110.78" y="242.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-193.24" y="254.12" z="1.28" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="8" town="Town04">
    <waypoint x="193.77" y="-229.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="113.21" y="-229.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="9" town="Town04">
    <waypoint x="191.81" y="-233.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="107.83" y="-233.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="10" town="Town04">
    <waypoint x="190.93" y="-237.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="112.74" y="-237.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="11" town="Town04">
    <waypoint x="185.34" y="-237.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="108.45" y="-225.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="12" town="Town04">
    <waypoint x="-105.53" y="-229.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-181.52" y="-229.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-193.03" y="-229.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="13" town="Town04">
    <waypoint x="-111.91" y="-233.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-191.66" y="-233.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="14" town="Town04">
    <waypoint x="-107.88" y="-237.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-186.94" y="-237.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="15" town="Town04">
    <waypoint x="-113.27" y="-225.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-189.30" y="-229.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="16" town="Town04">
    <waypoint x="-32.55" y="-78.21" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-115.31" y="-78.09" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
  </route>
  <route id="17" town="Town04">
    <waypoint x="-35.00" y="-78.19" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-77.15" y="-121.67" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="18" town="Town04">
    <waypoint x="-116.96" y="-81.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-33.61" y="-81.70" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
  </route>
  <route id="19" town="Town04">
    <waypoint x="-118.09" y="-81.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-77.16" y="-121.14" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="20" town="Town04">
    <waypoint x="-35.62" y="-81.69" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="41.64" y="-81.65" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
  </route>
  <route id="21" town="Town04">
    <waypoint x="-41.61" y="-81.65" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="1.39" y="-40.29" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="22" town="Town04">
    <waypoint x="34.17" y="-78.20" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-42.57" y="-78.14" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
  </route>
  <route id="23" town="Town04">
    <waypoint x="40.00" y="-78.16" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="1.39" y="-37.83" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="24" town="Town04">
    <waypoint x="-2.11" y="-38.74" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-41.89" y="-78.15" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
  </route>
  <route id="25" town="Town04">
    <waypoint x="-2.11" y="-42.58" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="39.00" y="-81.66" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
  </route>
  <route id="26" town="Town04">
    <waypoint x="32.23" y="-81.71" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="110.04" y="-81.57" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
  </route>
  <route id="27" town="Town04">
    <waypoint x="110.89" y="-78.07" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="33.68" y="-78.20" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
  </route>
  <route id="28" town="Town04">
    <waypoint x="76.93" y="-122.21" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="39.70" y="-78.16" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
  </route>
  <route id="29" town="Town04">
    <waypoint x="76.93" y="-115.81" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="109.64" y="-81.57" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
  </route>
  <route id="30" town="Town04">
    <waypoint x="-148.30" y="-38.51" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-148.30" y="33.36" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="31" town="Town04">
    <waypoint x="-151.80" y="40.99" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-151.80" y="-34.59" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="32" town="Town04">
    <waypoint x="151.62" y="-34.94" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="151.62" y="33.88" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
  </route>
  <route id="33" town="Town04">
    <waypoint x="148.13" y="37.89" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="148.12" y="-35.10" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="34" town="Town04">
    <waypoint x="-33.31" y="82.02" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-108.61" y="81.93" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
  </route>
  <route id="35" town="Town04">
    <waypoint x="-110.26" y="78.43" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-34.40" y="78.52" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="36" town="Town04">
    <waypoint x="-76.79" y="118.20" z="1.13" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-35.21" y="78.52" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="37" town="Town04">
    <waypoint x="-76.79" y="115.13" z="0.97" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-114.47" y="81.91" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
  </route>
  <route id="38" town="Town04">
    <waypoint x="-33.85" y="78.52" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="40.78" y="78.16" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
  </route>
  <route id="39" town="Town04">
    <waypoint x="-38.30" y="78.52" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-2.05" y="37.44" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="40" town="Town04">
    <waypoint x="32.87" y="81.72" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-35.00" y="82.02" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="41" town="Town04">
    <waypoint x="42.40" y="81.65" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-2.05" y="38.14" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="42" town="Town04">
    <waypoint x="1.45" y="41.28" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-37.67" y="82.02" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="43" town="Town04">
    <waypoint x="1.46" y="46.06" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="38.74" y="78.18" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
  </route>
  <route id="44" town="Town04">
    <waypoint x="31.51" y="78.23" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="117.36" y="78.11" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
  </route>
  <route id="45" town="Town04">
    <waypoint x="40.42" y="78.17" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="76.62" y="119.29" z="1.18" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="46" town="Town04">
    <waypoint x="110.18" y="81.57" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="40.40" y="81.67" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
  </route>
  <route id="47" town="Town04">
    <waypoint x="110.71" y="81.58" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="76.61" y="114.88" z="0.93" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
</routes>
