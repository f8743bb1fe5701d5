<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town07">
    <waypoint x="-152.39" y="-147.27" z="0.00" pitch="0.0" roll="0.0" yaw="147.2"/>
    <waypoint x="-179.88" y="-129.03" z="0.00" pitch="0.0" roll="0.0" yaw="141.2"/>
    <waypoint x="-199.43" y="-104.02" z="0.00" pitch="0.0" roll="0.0" yaw="115.4"/>
    <waypoint x="-207.85" y="-72.88" z="0.00" pitch="0.0" roll="0.0" yaw="101.4"/>
    <waypoint x="-216.09" y="-30.05" z="0.00" pitch="0.0" roll="0.0" yaw="93.0"/>
    <waypoint x="-194.92" y="5.53" z="0.00" pitch="0.0" roll="0.0" yaw="47.9"/>
    <waypoint x="-172.62" y="30.21" z="0.00" pitch="0.0" roll="0.0" yaw="47.9"/>
    <waypoint x="-151.60" y="54.30" z="0.00" pitch="0.0" roll="0.0" yaw="57.8"/>
    <waypoint x="-144.50" y="85.43" z="0.00" pitch="0.0" roll="0.0" yaw="84.7"/>
    <waypoint x="-141.87" y="113.73" z="0.00" pitch="0.0" roll="0.0" yaw="84.7"/>
  </route>
  <route id="1" town="Town07">
    <waypoint x="-172.48" y="30.36" z="0.00" pitch="0.0" roll="0.0" yaw="47.9"/>
    <waypoint x="-146.80" y="65.47" z="0.00" pitch="0.0" roll="0.0" yaw="76.3"/>
    <waypoint x="-142.38" y="108.25" z="0.00" pitch="0.0" roll="0.0" yaw="84.7"/>
    <waypoint x="-136.06" y="145.36" z="0.00" pitch="0.0" roll="0.0" yaw="58.5"/>
    <waypoint x="-105.12" y="165.76" z="0.00" pitch="0.0" roll="0.0" yaw="26.5"/>
  </route>
  <route id="2" town="Town07">
    <waypoint x="-31.82" y="-129.87" z="0.00" pitch="0.0" roll="0.0" yaw="68.6"/>
    <waypoint x="-15.42" y="-87.96" z="0.00" pitch="0.0" roll="0.0" yaw="68.6"/>
    <waypoint x="-4.93" y="-44.38" z="0.00" pitch="0.0" roll="0.0" yaw="82.0"/>
    <waypoint x="7.91" y="-6.32" z="0.00" pitch="0.0" roll="0.0" yaw="50.0"/>
    <waypoint x="43.09" y="13.62" z="0.00" pitch="0.0" roll="0.0" yaw="20.0"/>
    <waypoint x="73.44" y="22.96" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="104.29" y="20.06" z="0.00" pitch="0.0" roll="0.0" yaw="-5.7"/>
    <waypoint x="133.59" y="25.76" z="0.00" pitch="0.0" roll="0.0" yaw="28.8"/>
    <waypoint x="153.71" y="34.75" z="0.00" pitch="0.0" roll="0.0" yaw="-3.5"/>
    <waypoint x="163.20" y="29.82" z="0.00" pitch="0.0" roll="0.0" yaw="-55.4"/>
    <waypoint x="167.38" y="20.75" z="0.00" pitch="0.0" roll="0.0" yaw="-66.3"/>
    <waypoint x="183.67" y="-16.44" z="0.00" pitch="0.0" roll="0.0" yaw="-66.4"/>
    <waypoint x="187.20" y="-24.50" z="0.00" pitch="0.0" roll="0.0" yaw="-66.3"/>
  </route>
  <route id="3" town="Town07">
    <waypoint x="-93.01" y="171.82" z="0.00" pitch="0.0" roll="0.0" yaw="26.5"/>
    <waypoint x="-54.34" y="186.91" z="0.00" pitch="0.0" roll="0.0" yaw="-3.3"/>
    <waypoint x="-14.07" y="178.62" z="0.00" pitch="0.0" roll="0.0" yaw="-12.1"/>
    <waypoint x="28.25" y="172.70" z="0.00" pitch="0.0" roll="0.0" yaw="1.6"/>
    <waypoint x="70.45" y="180.67" z="0.00" pitch="0.0" roll="0.0" yaw="14.8"/>
    <waypoint x="103.49" y="183.24" z="0.00" pitch="0.0" roll="0.0" yaw="-23.0"/>
    <waypoint x="129.33" y="162.89" z="0.00" pitch="0.0" roll="0.0" yaw="-40.6"/>
    <waypoint x="153.38" y="142.27" z="0.00" pitch="0.0" roll="0.0" yaw="-40.6"/>
    <waypoint x="166.00" y="108.55" z="0.00" pitch="0.0" roll="0.0" yaw="-96.6"/>
    <waypoint x="161.89" y="73.15" z="0.00" pitch="0.0" roll="0.0" yaw="-96.6"/>
    <waypoint x="157.17" y="47.38" z="0.00" pitch="0.0" roll="0.0" yaw="-118.0"/>
    <waypoint x="138.18" y="31.71" z="0.00" pitch="0.0" roll="0.0" yaw="-151.2"/>
  </route>
  <route id="4" town="Town07">
    <waypoint x="-140.94" y="-158.25" z="0.00" pitch="0.0" roll="0.0" yaw="-32.9"/>
    <waypoint x="-123.51" y="-167.87" z="0.00" pitch="0.0" roll="0.0" yaw="-15.4"/>
    <waypoint x="-104.78" y="-167.49" z="0.00" pitch="0.0" roll="0.0" yaw="15.0"/>
    <waypoint x="-67.60" y="-157.56" z="0.00" pitch="0.0" roll="0.0" yaw="15.0"/>
    <waypoint x="-48.83" y="-152.26" z="0.00" pitch="0.0" roll="0.0" yaw="23.8"/>
    <waypoint x="-35.53" y="-139.25" z="0.00" pitch="0.0" roll="0.0" yaw="64.7"/>
    <waypoint x="-21.89" y="-104.50" z="0.00" pitch="0.0" roll="0.0" yaw="68.6"/>
    <waypoint x="-10.35" y="-75.01" z="0.00" pitch="0.0" roll="0.0" yaw="68.6"/>
    <waypoint x="-4.98" y="-44.77" z="0.00" pitch="0.0" roll="0.0" yaw="82.0"/>
    <waypoint x="-8.29" y="-15.15" z="0.00" pitch="0.0" roll="0.0" yaw="131.5"/>
    <waypoint x="-20.42" y="-6.61" z="0.00" pitch="0.0" roll="0.0" yaw="161.6"/>
    <waypoint x="-35.10" y="-7.44" z="0.00" pitch="0.0" roll="0.0" yaw="-166.4"/>
    <waypoint x="-63.83" y="-4.34" z="0.00" pitch="0.0" roll="0.0" yaw="145.3"/>
    <waypoint x="-86.49" y="24.67" z="0.00" pitch="0.0" roll="0.0" yaw="125.5"/>
    <waypoint x="-109.15" y="52.85" z="0.00" pitch="0.0" roll="0.0" yaw="146.7"/>
  </route>
  <route id="5" town="Town07">
    <waypoint x="90.51" y="21.44" z="0.00" pitch="0.0" roll="0.0" yaw="-5.7"/>
    <waypoint x="122.30" y="20.47" z="0.00" pitch="0.0" roll="0.0" yaw="16.6"/>
    <waypoint x="150.87" y="34.67" z="0.00" pitch="0.0" roll="0.0" yaw="11.5"/>
    <waypoint x="164.63" y="27.03" z="0.00" pitch="0.0" roll="0.0" yaw="-66.3"/>
    <waypoint x="170.46" y="13.71" z="0.00" pitch="0.0" roll="0.0" yaw="-66.3"/>
    <waypoint x="181.48" y="-11.45" z="0.00" pitch="0.0" roll="0.0" yaw="-66.4"/>
    <waypoint x="192.36" y="-37.12" z="0.00" pitch="0.0" roll="0.0" yaw="-74.5"/>
  </route>
  <route id="6" town="Town07">
    <waypoint x="-29.56" y="-124.09" z="0.00" pitch="0.0" roll="0.0" yaw="68.6"/>
    <waypoint x="-14.62" y="-85.91" z="0.00" pitch="0.0" roll="0.0" yaw="68.7"/>
    <waypoint x="-5.17" y="-46.09" z="0.00" pitch="0.0" roll="0.0" yaw="82.1"/>
    <waypoint x="7.41" y="-6.94" z="0.00" pitch="0.0" roll="0.0" yaw="51.0"/>
    <waypoint x="43.09" y="13.62" z="0.00" pitch="0.0" roll="0.0" yaw="20.0"/>
    <waypoint x="72.64" y="22.94" z="0.00" pitch="0.0" roll="0.0" yaw="2.1"/>
    <waypoint x="103.50" y="20.14" z="0.00" pitch="0.0" roll="0.0" yaw="-5.7"/>
    <waypoint x="133.59" y="25.76" z="0.00" pitch="0.0" roll="0.0" yaw="28.8"/>
    <waypoint x="151.44" y="35.91" z="0.00" pitch="0.0" roll="0.0" yaw="36.6"/>
    <waypoint x="162.49" y="53.29" z="0.00" pitch="0.0" roll="0.0" yaw="77.8"/>
    <waypoint x="167.21" y="92.97" z="0.00" pitch="0.0" roll="0.0" yaw="83.4"/>
    <waypoint x="164.16" y="135.68" z="0.00" pitch="0.0" roll="0.0" yaw="124.3"/>
    <waypoint x="132.23" y="164.35" z="0.00" pitch="0.0" roll="0.0" yaw="139.4"/>
    <waypoint x="123.97" y="171.43" z="0.00" pitch="0.0" roll="0.0" yaw="139.4"/>
  </route>
  <route id="7" town="Town07">
    <waypoint x="-109.28" y="163.68" z="0.00" pitch="0.0" roll="0.0" yaw="26.5"/>
    <waypoint x="-73.50" y="181.57" z="0.00" pitch="0.0" roll="0.0" yaw="26.5"/>
    <waypoint x="-54.53" y="186.92" z="0.00" pitch="0.0" roll="0.0" yaw="-3.3"/>
    <waypoint x="-35.67" y="183.25" z="0.00" pitch="0.0" roll="0.0" yaw="-12.1"/>
    <waypoint x="3.20" y="174.85" z="0.00" pitch="0.0" roll="0.0" yaw="-16.3"/>
    <waypoint x="10.24" y="166.84" z="0.00" pitch="0.0" roll="0.0" yaw="-69.8"/>
    <waypoint x="11.48" y="158.01" z="0.00" pitch="0.0" roll="0.0" yaw="-98.0"/>
    <waypoint x="0.13" y="142.00" z="0.00" pitch="0.0" roll="0.0" yaw="-119.6"/>
    <waypoint x="-2.02" y="114.66" z="0.00" pitch="0.0" roll="0.0" yaw="-68.2"/>
  </route>
  <route id="8" town="Town07">
    <waypoint x="-214.11" y="-18.43" z="0.00" pitch="0.0" roll="0.0" yaw="68.2"/>
    <waypoint x="-190.13" y="10.82" z="0.00" pitch="0.0" roll="0.0" yaw="47.9"/>
    <waypoint x="-165.84" y="37.71" z="0.00" pitch="0.0" roll="0.0" yaw="47.9"/>
    <waypoint x="-145.74" y="72.05" z="0.00" pitch="0.0" roll="0.0" yaw="84.7"/>
    <waypoint x="-142.04" y="111.86" z="0.00" pitch="0.0" roll="0.0" yaw="84.7"/>
    <waypoint x="-140.93" y="123.82" z="0.00" pitch="0.0" roll="0.0" yaw="84.7"/>
  </route>
  <route id="9" town="Town07">
    <waypoint x="-206.41" y="-80.01" z="0.00" pitch="0.0" roll="0.0" yaw="101.3"/>
    <waypoint x="-214.88" y="-37.85" z="0.00" pitch="0.0" roll="0.0" yaw="101.3"/>
    <waypoint x="-213.22" y="-16.40" z="0.00" pitch="0.0" roll="0.0" yaw="64.4"/>
    <waypoint x="-199.96" y="-0.06" z="0.00" pitch="0.0" roll="0.0" yaw="47.9"/>
    <waypoint x="-178.59" y="23.60" z="0.00" pitch="0.0" roll="0.0" yaw="47.9"/>
    <waypoint x="-157.81" y="46.60" z="0.00" pitch="0.0" roll="0.0" yaw="47.9"/>
    <waypoint x="-144.92" y="55.61" z="0.00" pitch="0.0" roll="0.0" yaw="16.2"/>
    <waypoint x="-129.84" y="55.66" z="0.00" pitch="0.0" roll="0.0" yaw="-6.2"/>
    <waypoint x="-127.97" y="55.46" z="0.00" pitch="0.0" roll="0.0" yaw="-6.2"/>
  </route>
  <route id="10" town="Town07">
    <waypoint x="-109.05" y="52.79" z="0.00" pitch="0.0" roll="0.0" yaw="146.7"/>
    <waypoint x="-130.95" y="58.80" z="0.00" pitch="0.0" roll="0.0" yaw="173.7"/>
    <waypoint x="-152.21" y="55.68" z="0.00" pitch="0.0" roll="0.0" yaw="-149.9"/>
    <waypoint x="-182.71" y="23.51" z="0.00" pitch="0.0" roll="0.0" yaw="-132.1"/>
    <waypoint x="-207.90" y="-4.37" z="0.00" pitch="0.0" roll="0.0" yaw="-132.1"/>
    <waypoint x="-217.90" y="-20.27" z="0.00" pitch="0.0" roll="0.0" yaw="-106.1"/>
    <waypoint x="-217.68" y="-39.18" z="0.00" pitch="0.0" roll="0.0" yaw="-78.6"/>
  </route>
  <route id="11" town="Town07">
    <waypoint x="-185.81" y="15.60" z="0.00" pitch="0.0" roll="0.0" yaw="47.9"/>
    <waypoint x="-156.32" y="48.25" z="0.00" pitch="0.0" roll="0.0" yaw="47.9"/>
    <waypoint x="-144.25" y="88.05" z="0.00" pitch="0.0" roll="0.0" yaw="84.7"/>
    <waypoint x="-140.33" y="130.24" z="0.00" pitch="0.0" roll="0.0" yaw="84.6"/>
    <waypoint x="-132.37" y="150.22" z="0.00" pitch="0.0" roll="0.0" yaw="47.2"/>
    <waypoint x="-115.06" y="160.79" z="0.00" pitch="0.0" roll="0.0" yaw="26.5"/>
  </route>
  <route id="12" town="Town07">
    <waypoint x="-105.78" y="-164.65" z="0.00" pitch="0.0" roll="0.0" yaw="-165.0"/>
    <waypoint x="-121.57" y="-165.28" z="0.00" pitch="0.0" roll="0.0" yaw="166.5"/>
    <waypoint x="-134.89" y="-158.59" z="0.00" pitch="0.0" roll="0.0" yaw="147.1"/>
    <waypoint x="-159.88" y="-142.42" z="0.00" pitch="0.0" roll="0.0" yaw="147.1"/>
    <waypoint x="-193.48" y="-114.25" z="0.00" pitch="0.0" roll="0.0" yaw="124.7"/>
    <waypoint x="-207.85" y="-72.88" z="0.00" pitch="0.0" roll="0.0" yaw="101.4"/>
    <waypoint x="-216.10" y="-29.89" z="0.00" pitch="0.0" roll="0.0" yaw="91.0"/>
    <waypoint x="-208.71" y="-9.74" z="0.00" pitch="0.0" roll="0.0" yaw="48.0"/>
    <waypoint x="-194.92" y="5.53" z="0.00" pitch="0.0" roll="0.0" yaw="47.9"/>
    <waypoint x="-173.18" y="29.58" z="0.00" pitch="0.0" roll="0.0" yaw="47.9"/>
    <waypoint x="-151.22" y="52.77" z="0.00" pitch="0.0" roll="0.0" yaw="32.7"/>
    <waypoint x="-120.56" y="54.48" z="0.00" pitch="0.0" roll="0.0" yaw="-12.4"/>
    <waypoint x="-89.17" y="23.26" z="0.00" pitch="0.0" roll="0.0" yaw="-54.4"/>
    <waypoint x="-60.31" y="-9.80" z="0.00" pitch="0.0" roll="0.0" yaw="-25.2"/>
    <waypoint x="-49.46" y="-12.51" z="0.00" pitch="0.0" roll="0.0" yaw="-4.2"/>
  </route>
  <route id="13" town="Town07">
    <waypoint x="-125.89" y="158.73" z="0.00" pitch="0.0" roll="0.0" yaw="-153.3"/>
    <waypoint x="-140.23" y="143.92" z="0.00" pitch="0.0" roll="0.0" yaw="-115.7"/>
    <waypoint x="-143.80" y="125.38" z="0.00" pitch="0.0" roll="0.0" yaw="-95.3"/>
    <waypoint x="-147.33" y="87.39" z="0.00" pitch="0.0" roll="0.0" yaw="-95.4"/>
    <waypoint x="-148.47" y="67.65" z="0.00" pitch="0.0" roll="0.0" yaw="-76.1"/>
    <waypoint x="-143.08" y="59.41" z="0.00" pitch="0.0" roll="0.0" yaw="-41.0"/>
    <waypoint x="-134.86" y="56.21" z="0.00" pitch="0.0" roll="0.0" yaw="-6.3"/>
    <waypoint x="-116.17" y="53.15" z="0.00" pitch="0.0" roll="0.0" yaw="-21.9"/>
    <waypoint x="-102.07" y="41.32" z="0.00" pitch="0.0" roll="0.0" yaw="-54.5"/>
    <waypoint x="-95.38" y="31.95" z="0.00" pitch="0.0" roll="0.0" yaw="-54.5"/>
  </route>
</routes>
