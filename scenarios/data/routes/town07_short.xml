<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town07">
    <waypoint x="-152.39" y="-147.27" z="0.00" pitch="0.0" roll="0.0" yaw="147.2"/>
    <waypoint x="-209.44" y="-64.95" z="0.00" pitch="0.0" roll="0.0" yaw="101.3"/>
    <waypoint x="-196.73" y="3.52" z="0.00" pitch="0.0" roll="0.0" yaw="47.9"/>
    <waypoint x="-143.62" y="94.86" z="0.00" pitch="0.0" roll="0.0" yaw="84.7"/>
    <waypoint x="-141.87" y="113.73" z="0.00" pitch="0.0" roll="0.0" yaw="84.7"/>
  </route>
  <route id="1" town="Town07">
    <waypoint x="-172.48" y="30.36" z="0.00" pitch="0.0" roll="0.0" yaw="47.9"/>
    <waypoint x="-143.71" y="93.91" z="0.00" pitch="0.0" roll="0.0" yaw="84.7"/>
    <waypoint x="-105.12" y="165.76" z="0.00" pitch="0.0" roll="0.0" yaw="26.5"/>
  </route>
  <route id="2" town="Town07">
    <waypoint x="-31.82" y="-129.87" z="0.00" pitch="0.0" roll="0.0" yaw="68.6"/>
    <waypoint x="-5.85" y="-50.99" z="0.00" pitch="0.0" roll="0.0" yaw="82.0"/>
    <waypoint x="50.42" y="16.29" z="0.00" pitch="0.0" roll="0.0" yaw="20.0"/>
    <waypoint x="126.72" y="22.09" z="0.00" pitch="0.0" roll="0.0" yaw="24.2"/>
    <waypoint x="181.90" y="-12.41" z="0.00" pitch="0.0" roll="0.0" yaw="-66.3"/>
    <waypoint x="187.20" y="-24.50" z="0.00" pitch="0.0" roll="0.0" yaw="-66.3"/>
  </route>
  <route id="3" town="Town07">
    <waypoint x="-93.01" y="171.82" z="0.00" pitch="0.0" roll="0.0" yaw="26.5"/>
    <waypoint x="-25.69" y="181.11" z="0.00" pitch="0.0" roll="0.0" yaw="-12.1"/>
    <waypoint x="82.37" y="183.81" z="0.00" pitch="0.0" roll="0.0" yaw="14.7"/>
    <waypoint x="162.00" y="133.52" z="0.00" pitch="0.0" roll="0.0" yaw="-55.8"/>
    <waypoint x="140.29" y="32.86" z="0.00" pitch="0.0" roll="0.0" yaw="-151.2"/>
    <waypoint x="138.18" y="31.71" z="0.00" pitch="0.0" roll="0.0" yaw="-151.2"/>
  </route>
  <route id="4" town="Town07">
    <waypoint x="-140.94" y="-158.25" z="0.00" pitch="0.0" roll="0.0" yaw="-32.9"/>
    <waypoint x="-78.30" y="-160.41" z="0.00" pitch="0.0" roll="0.0" yaw="15.0"/>
    <waypoint x="-26.95" y="-117.42" z="0.00" pitch="0.0" roll="0.0" yaw="68.6"/>
    <waypoint x="-5.94" y="-51.65" z="0.00" pitch="0.0" roll="0.0" yaw="82.1"/>
    <waypoint x="-50.95" y="-9.35" z="0.00" pitch="0.0" roll="0.0" yaw="171.9"/>
    <waypoint x="-109.15" y="52.85" z="0.00" pitch="0.0" roll="0.0" yaw="146.7"/>
  </route>
  <route id="5" town="Town07">
    <waypoint x="90.51" y="21.44" z="0.00" pitch="0.0" roll="0.0" yaw="-5.7"/>
    <waypoint x="172.68" y="8.64" z="0.00" pitch="0.0" roll="0.0" yaw="-66.3"/>
    <waypoint x="192.36" y="-37.12" z="0.00" pitch="0.0" roll="0.0" yaw="-74.5"/>
  </route>
  <route id="6" town="Town07">
    <waypoint x="-29.56" y="-124.09" z="0.00" pitch="0.0" roll="0.0" yaw="68.6"/>
    <waypoint x="-6.78" y="-57.72" z="0.00" pitch="0.0" roll="0.0" yaw="82.1"/>
    <waypoint x="50.42" y="16.29" z="0.00" pitch="0.0" roll="0.0" yaw="20.0"/>
    <waypoint x="126.72" y="22.09" z="0.00" pitch="0.0" roll="0.0" yaw="24.2"/>
    <waypoint x="165.96" y="82.17" z="0.00" pitch="0.0" roll="0.0" yaw="83.4"/>
    <waypoint x="140.49" y="157.27" z="0.00" pitch="0.0" roll="0.0" yaw="139.4"/>
    <waypoint x="123.97" y="171.43" z="0.00" pitch="0.0" roll="0.0" yaw="139.4"/>
  </route>
  <route id="7" town="Town07">
    <waypoint x="-109.28" y="163.68" z="0.00" pitch="0.0" roll="0.0" yaw="26.5"/>
    <waypoint x="-20.91" y="180.08" z="0.00" pitch="0.0" roll="0.0" yaw="-12.1"/>
    <waypoint x="-2.02" y="114.66" z="0.00" pitch="0.0" roll="0.0" yaw="-68.2"/>
  </route>
  <route id="8" town="Town07">
    <waypoint x="-214.11" y="-18.43" z="0.00" pitch="0.0" roll="0.0" yaw="68.2"/>
    <waypoint x="-172.95" y="29.84" z="0.00" pitch="0.0" roll="0.0" yaw="47.9"/>
    <waypoint x="-143.15" y="99.90" z="0.00" pitch="0.0" roll="0.0" yaw="84.6"/>
    <waypoint x="-140.93" y="123.82" z="0.00" pitch="0.0" roll="0.0" yaw="84.7"/>
  </route>
  <route id="9" town="Town07">
    <waypoint x="-206.41" y="-80.01" z="0.00" pitch="0.0" roll="0.0" yaw="101.3"/>
    <waypoint x="-208.21" y="-9.19" z="0.00" pitch="0.0" roll="0.0" yaw="48.0"/>
    <waypoint x="-129.84" y="55.66" z="0.00" pitch="0.0" roll="0.0" yaw="-6.2"/>
    <waypoint x="-127.97" y="55.46" z="0.00" pitch="0.0" roll="0.0" yaw="-6.2"/>
  </route>
  <route id="10" town="Town07">
    <waypoint x="-109.05" y="52.79" z="0.00" pitch="0.0" roll="0.0" yaw="146.7"/>
    <waypoint x="-173.04" y="34.22" z="0.00" pitch="0.0" roll="0.0" yaw="-132.1"/>
    <waypoint x="-217.68" y="-39.18" z="0.00" pitch="0.0" roll="0.0" yaw="-78.6"/>
  </route>
  <route id="11" town="Town07">
    <waypoint x="-185.81" y="15.60" z="0.00" pitch="0.0" roll="0.0" yaw="47.9"/>
    <waypoint x="-143.13" y="100.11" z="0.00" pitch="0.0" roll="0.0" yaw="84.6"/>
    <waypoint x="-115.06" y="160.79" z="0.00" pitch="0.0" roll="0.0" yaw="26.5"/>
  </route>
  <route id="12" town="Town07">
    <waypoint x="-105.78" y="-164.65" z="0.00" pitch="0.0" roll="0.0" yaw="-165.0"/>
    <waypoint x="-154.78" y="-145.72" z="0.00" pitch="0.0" roll="0.0" yaw="147.1"/>
    <waypoint x="-209.44" y="-64.95" z="0.00" pitch="0.0" roll="0.0" yaw="101.3"/>
    <waypoint x="-196.73" y="3.52" z="0.00" pitch="0.0" roll="0.0" yaw="47.9"/>
    <waypoint x="-113.53" y="51.95" z="0.00" pitch="0.0" roll="0.0" yaw="-27.6"/>
    <waypoint x="-49.46" y="-12.51" z="0.00" pitch="0.0" roll="0.0" yaw="-4.2"/>
  </route>
  <route id="13" town="Town07">
    <waypoint x="-125.89" y="158.73" z="0.00" pitch="0.0" roll="0.0" yaw="-153.3"/>
    <waypoint x="-146.30" y="98.50" z="0.00" pitch="0.0" roll="0.0" yaw="-95.3"/>
    <waypoint x="-109.87" y="49.70" z="0.00" pitch="0.0" roll="0.0" yaw="-35.2"/>
    <waypoint x="-95.38" y="31.95" z="0.00" pitch="0.0" roll="0.0" yaw="-54.5"/>
  </route>
</routes>
