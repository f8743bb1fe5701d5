<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town07">
    <waypoint x="-152.39" y="-147.27" z="0.00" pitch="0.0" roll="0.0" yaw="147.2"/>
    <waypoint x="-207.85" y="-72.88" z="0.00" pitch="0.0" roll="0.0" yaw="101.4"/>
    <waypoint x="-194.92" y="5.53" z="0.00" pitch="0.0" roll="0.0" yaw="47.9"/>
    <waypoint x="-144.50" y="85.43" z="0.00" pitch="0.0" roll="0.0" yaw="84.7"/>
    <waypoint x="-141.87" y="113.73" z="0.00" pitch="0.0" roll="0.0" yaw="84.7"/>
  </route>
  <route id="1" town="Town07">
    <waypoint x="-172.48" y="30.36" z="0.00" pitch="0.0" roll="0.0" yaw="47.9"/>
    <waypoint x="-142.38" y="108.25" z="0.00" pitch="0.0" roll="0.0" yaw="84.7"/>
    <waypoint x="-105.12" y="165.76" z="0.00" pitch="0.0" roll="0.0" yaw="26.5"/>
  </route>
  <route id="2" town="Town07">
    <waypoint x="-31.82" y="-129.87" z="0.00" pitch="0.0" roll="0.0" yaw="68.6"/>
    <waypoint x="-4.93" y="-44.38" z="0.00" pitch="0.0" roll="0.0" yaw="82.0"/>
    <waypoint x="43.09" y="13.62" z="0.00" pitch="0.0" roll="0.0" yaw="20.0"/>
    <waypoint x="133.59" y="25.76" z="0.00" pitch="0.0" roll="0.0" yaw="28.8"/>
    <waypoint x="183.67" y="-16.44" z="0.00" pitch="0.0" roll="0.0" yaw="-66.4"/>
    <waypoint x="187.20" y="-24.50" z="0.00" pitch="0.0" roll="0.0" yaw="-66.3"/>
  </route>
  <route id="3" town="Town07">
    <waypoint x="-93.01" y="171.82" z="0.00" pitch="0.0" roll="0.0" yaw="26.5"/>
    <waypoint x="-14.07" y="178.62" z="0.00" pitch="0.0" roll="0.0" yaw="-12.1"/>
    <waypoint x="70.45" y="180.67" z="0.00" pitch="0.0" roll="0.0" yaw="14.8"/>
    <waypoint x="153.38" y="142.27" z="0.00" pitch="0.0" roll="0.0" yaw="-40.6"/>
    <waypoint x="161.89" y="73.15" z="0.00" pitch="0.0" roll="0.0" yaw="-96.6"/>
    <waypoint x="138.18" y="31.71" z="0.00" pitch="0.0" roll="0.0" yaw="-151.2"/>
  </route>
  <route id="4" town="Town07">
    <waypoint x="-140.94" y="-158.25" z="0.00" pitch="0.0" roll="0.0" yaw="-32.9"/>
    <waypoint x="-67.60" y="-157.56" z="0.00" pitch="0.0" roll="0.0" yaw="15.0"/>
    <waypoint x="-21.89" y="-104.50" z="0.00" pitch="0.0" roll="0.0" yaw="68.6"/>
    <waypoint x="-4.98" y="-44.77" z="0.00" pitch="0.0" roll="0.0" yaw="82.0"/>
    <waypoint x="-63.83" y="-4.34" z="0.00" pitch="0.0" roll="0.0" yaw="145.3"/>
    <waypoint x="-109.15" y="52.85" z="0.00" pitch="0.0" roll="0.0" yaw="146.7"/>
  </route>
  <route id="5" town="Town07">
    <waypoint x="90.51" y="21.44" z="0.00" pitch="0.0" roll="0.0" yaw="-5.7"/>
    <waypoint x="170.46" y="13.71" z="0.00" pitch="0.0" roll="0.0" yaw="-66.3"/>
    <waypoint x="192.36" y="-37.12" z="0.00" pitch="0.0" roll="0.0" yaw="-74.5"/>
  </route>
  <route id="6" town="Town07">
    <waypoint x="-29.56" y="-124.09" z="0.00" pitch="0.0" roll="0.0" yaw="68.6"/>
    <waypoint x="-5.17" y="-46.09" z="0.00" pitch="0.0" roll="0.0" yaw="82.1"/>
    <waypoint x="43.09" y="13.62" z="0.00" pitch="0.0" roll="0.0" yaw="20.0"/>
    <waypoint x="133.59" y="25.76" z="0.00" pitch="0.0" roll="0.0" yaw="28.8"/>
    <waypoint x="167.21" y="92.97" z="0.00" pitch="0.0" roll="0.0" yaw="83.4"/>
    <waypoint x="132.23" y="164.35" z="0.00" pitch="0.0" roll="0.0" yaw="139.4"/>
    <waypoint x="123.97" y="171.43" z="0.00" pitch="0.0" roll="0.0" yaw="139.4"/>
  </route>
  <route id="7" town="Town07">
    <waypoint x="-109.28" y="163.68" z="0.00" pitch="0.0" roll="0.0" yaw="26.5"/>
    <waypoint x="-35.67" y="183.25" z="0.00" pitch="0.0" roll="0.0" yaw="-12.1"/>
    <waypoint x="0.13" y="142.00" z="0.00" pitch="0.0" roll="0.0" yaw="-119.6"/>
    <waypoint x="-2.02" y="114.66" z="0.00" pitch="0.0" roll="0.0" yaw="-68.2"/>
  </route>
  <route id="8" town="Town07">
    <waypoint x="-214.11" y="-18.43" z="0.00" pitch="0.0" roll="0.0" yaw="68.2"/>
    <waypoint x="-165.84" y="37.71" z="0.00" pitch="0.0" roll="0.0" yaw="47.9"/>
    <waypoint x="-142.04" y="111.86" z="0.00" pitch="0.0" roll="0.0" yaw="84.7"/>
    <waypoint x="-140.93" y="123.82" z="0.00" pitch="0.0" roll="0.0" yaw="84.7"/>
  </route>
  <route id="9" town="Town07">
    <waypoint x="-206.41" y="-80.01" z="0.00" pitch="0.0" roll="0.0" yaw="101.3"/>
    <waypoint x="-199.96" y="-0.06" z="0.00" pitch="0.0" roll="0.0" yaw="47.9"/>
    <waypoint x="-129.84" y="55.66" z="0.00" pitch="0.0" roll="0.0" yaw="-6.2"/>
    <waypoint x="-127.97" y="55.46" z="0.00" pitch="0.0" roll="0.0" yaw="-6.2"/>
  </route>
  <route id="10" town="Town07">
    <waypoint x="-109.05" y="52.79" z="0.00" pitch="0.0" roll="0.0" yaw="146.7"/>
    <waypoint x="-182.71" y="23.51" z="0.00" pitch="0.0" roll="0.0" yaw="-132.1"/>
    <waypoint x="-217.68" y="-39.18" z="0.00" pitch="0.0" roll="0.0" yaw="-78.6"/>
  </route>
  <route id="11" town="Town07">
    <waypoint x="-185.81" y="15.60" z="0.00" pitch="0.0" roll="0.0" yaw="47.9"/>
    <waypoint x="-144.25" y="88.05" z="0.00" pitch="0.0" roll="0.0" yaw="84.7"/>
    <waypoint x="-115.06" y="160.79" z="0.00" pitch="0.0" roll="0.0" yaw="26.5"/>
  </route>
  <route id="12" town="Town07">
    <waypoint x="-105.78" y="-164.65" z="0.00" pitch="0.0" roll="0.0" yaw="-165.0"/>
    <waypoint x="-159.88" y="-142.42" z="0.00" pitch="0.0" roll="0.0" yaw="147.1"/>
    <waypoint x="-207.85" y="-72.88" z="0.00" pitch="0.0" roll="0.0" yaw="101.4"/>
    <waypoint x="-194.92" y="5.53" z="0.00" pitch="0.0" roll="0.0" yaw="47.9"/>
    <waypoint x="-120.56" y="54.48" z="0.00" pitch="0.0" roll="0.0" yaw="-12.4"/>
    <waypoint x="-60.31" y="-9.80" z="0.00" pitch="0.0" roll="0.0" yaw="-25.2"/>
    <waypoint x="-49.46" y="-12.51" z="0.00" pitch="0.0" roll="0.0" yaw="-4.2"/>
  </route>
  <route id="13" town="Town07">
    <waypoint x="-125.89" y="158.73" z="0.00" pitch="0.0" roll="0.0" yaw="-153.3"/>
    <waypoint x="-147.33" y="87.39" z="0.00" pitch="0.0" roll="0.0" yaw="-95.4"/>
    <waypoint x="-102.07" y="41.32" z="0.00" pitch="0.0" roll="0.0" yaw="-54.5"/>
    <waypoint x="-95.38" y="31.95" z="0.00" pitch="0.0" roll="0.0" yaw="-54.5"/>
  </route>
</routes>
