<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town07">
    <waypoint x="-53.71" y="-11.93" z="0.00" pitch="0.0" roll="0.0" yaw="-11.8"/>
    <waypoint x="43.26" y="13.68" z="0.00" pitch="0.0" roll="0.0" yaw="20.0"/>
    <waypoint x="54.42" y="17.74" z="0.00" pitch="0.0" roll="0.0" yaw="19.9"/>
  </route>
  <route id="1" town="Town07">
    <waypoint x="-53.61" y="-11.95" z="0.00" pitch="0.0" roll="0.0" yaw="-11.8"/>
    <waypoint x="-9.11" y="-52.70" z="0.00" pitch="0.0" roll="0.0" yaw="-97.9"/>
  </route>
  <route id="2" town="Town07">
    <waypoint x="-57.51" y="-10.90" z="0.00" pitch="0.0" roll="0.0" yaw="-19.5"/>
    <waypoint x="11.59" y="40.60" z="0.00" pitch="0.0" roll="0.0" yaw="75.8"/>
    <waypoint x="13.76" y="49.17" z="0.00" pitch="0.0" roll="0.0" yaw="75.9"/>
  </route>
  <route id="3" town="Town07">
    <waypoint x="50.18" y="19.39" z="0.00" pitch="0.0" roll="0.0" yaw="-160.0"/>
    <waypoint x="-45.70" y="-9.53" z="0.00" pitch="0.0" roll="0.0" yaw="-176.6"/>
    <waypoint x="-57.65" y="-7.65" z="0.00" pitch="0.0" roll="0.0" yaw="158.6"/>
  </route>
  <route id="4" town="Town07">
    <waypoint x="50.97" y="19.68" z="0.00" pitch="0.0" roll="0.0" yaw="-160.0"/>
    <waypoint x="-8.23" y="-46.36" z="0.00" pitch="0.0" roll="0.0" yaw="-97.9"/>
    <waypoint x="-9.94" y="-58.67" z="0.00" pitch="0.0" roll="0.0" yaw="-97.9"/>
  </route>
  <route id="5" town="Town07">
    <waypoint x="53.07" y="20.44" z="0.00" pitch="0.0" roll="0.0" yaw="-160.0"/>
    <waypoint x="15.23" y="55.01" z="0.00" pitch="0.0" roll="0.0" yaw="75.9"/>
  </route>
  <route id="6" town="Town07">
    <waypoint x="-6.25" y="-53.89" z="0.00" pitch="0.0" roll="0.0" yaw="82.1"/>
    <waypoint x="-44.24" y="-9.41" z="0.00" pitch="0.0" roll="0.0" yaw="-172.8"/>
    <waypoint x="-54.87" y="-8.57" z="0.00" pitch="0.0" roll="0.0" yaw="164.4"/>
  </route>
  <route id="7" town="Town07">
    <waypoint x="-6.74" y="-57.41" z="0.00" pitch="0.0" roll="0.0" yaw="82.1"/>
    <waypoint x="40.30" y="12.61" z="0.00" pitch="0.0" roll="0.0" yaw="19.9"/>
    <waypoint x="48.49" y="15.59" z="0.00" pitch="0.0" roll="0.0" yaw="20.0"/>
  </route>
  <route id="8" town="Town07">
    <waypoint x="-5.69" y="-49.88" z="0.00" pitch="0.0" roll="0.0" yaw="82.1"/>
    <waypoint x="12.20" y="43.03" z="0.00" pitch="0.0" roll="0.0" yaw="75.8"/>
    <waypoint x="14.99" y="54.05" z="0.00" pitch="0.0" roll="0.0" yaw="75.8"/>
  </route>
  <route id="9" town="Town07">
    <waypoint x="10.67" y="49.22" z="0.00" pitch="0.0" roll="0.0" yaw="-104.2"/>
    <waypoint x="-41.60" y="-8.99" z="0.00" pitch="0.0" roll="0.0" yaw="-169.0"/>
    <waypoint x="-49.62" y="-9.49" z="0.00" pitch="0.0" roll="0.0" yaw="175.8"/>
  </route>
  <route id="10" town="Town07">
    <waypoint x="10.96" y="50.37" z="0.00" pitch="0.0" roll="0.0" yaw="-104.2"/>
    <waypoint x="48.75" y="15.68" z="0.00" pitch="0.0" roll="0.0" yaw="20.0"/>
  </route>
  <route id="11" town="Town07">
    <waypoint x="12.10" y="54.88" z="0.00" pitch="0.0" roll="0.0" yaw="-104.2"/>
    <waypoint x="-7.85" y="-43.58" z="0.00" pitch="0.0" roll="0.0" yaw="-97.9"/>
    <waypoint x="-9.17" y="-53.10" z="0.00" pitch="0.0" roll="0.0" yaw="-97.9"/>
  </route>
  <route id="12" town="Town07">
    <waypoint x="-115.82" y="56.23" z="0.00" pitch="0.0" roll="0.0" yaw="160.0"/>
    <waypoint x="-143.67" y="94.38" z="0.00" pitch="0.0" roll="0.0" yaw="84.7"/>
  </route>
  <route id="13" town="Town07">
    <waypoint x="-112.89" y="54.99" z="0.00" pitch="0.0" roll="0.0" yaw="154.4"/>
    <waypoint x="-177.20" y="29.61" z="0.00" pitch="0.0" roll="0.0" yaw="-132.1"/>
  </route>
  <route id="14" town="Town07">
    <waypoint x="-146.17" y="99.82" z="0.00" pitch="0.0" roll="0.0" yaw="-95.3"/>
    <waypoint x="-111.87" y="51.02" z="0.00" pitch="0.0" roll="0.0" yaw="-31.4"/>
  </route>
  <route id="15" town="Town07">
    <waypoint x="-146.70" y="94.17" z="0.00" pitch="0.0" roll="0.0" yaw="-95.3"/>
    <waypoint x="-173.52" y="33.68" z="0.00" pitch="0.0" roll="0.0" yaw="-132.1"/>
  </route>
  <route id="16" town="Town07">
    <waypoint x="-172.20" y="30.67" z="0.00" pitch="0.0" roll="0.0" yaw="47.9"/>
    <waypoint x="-116.57" y="53.31" z="0.00" pitch="0.0" roll="0.0" yaw="-20.0"/>
  </route>
  <route id="17" town="Town07">
    <waypoint x="-170.86" y="32.15" z="0.00" pitch="0.0" roll="0.0" yaw="47.9"/>
    <waypoint x="-143.57" y="95.40" z="0.00" pitch="0.0" roll="0.0" yaw="84.7"/>
  </route>
  <route id="18" town="Town07">
    <waypoint x="130.60" y="24.11" z="0.00" pitch="0.0" roll="0.0" yaw="28.7"/>
    <waypoint x="166.16" y="83.93" z="0.00" pitch="0.0" roll="0.0" yaw="83.4"/>
  </route>
  <route id="19" town="Town07">
    <waypoint x="129.34" y="23.42" z="0.00" pitch="0.0" roll="0.0" yaw="28.8"/>
    <waypoint x="173.08" y="7.73" z="0.00" pitch="0.0" roll="0.0" yaw="-66.3"/>
  </route>
  <route id="20" town="Town07">
    <waypoint x="163.29" y="85.18" z="0.00" pitch="0.0" roll="0.0" yaw="-96.6"/>
    <waypoint x="128.34" y="26.29" z="0.00" pitch="0.0" roll="0.0" yaw="-151.2"/>
  </route>
  <route id="21" town="Town07">
    <waypoint x="163.23" y="84.64" z="0.00" pitch="0.0" roll="0.0" yaw="-96.6"/>
    <waypoint x="172.85" y="8.26" z="0.00" pitch="0.0" roll="0.0" yaw="-66.3"/>
  </route>
  <route id="22" town="Town07">
    <waypoint x="176.06" y="8.40" z="0.00" pitch="0.0" roll="0.0" yaw="113.6"/>
    <waypoint x="120.26" y="23.04" z="0.00" pitch="0.0" roll="0.0" yaw="-167.1"/>
  </route>
  <route id="23" town="Town07">
    <waypoint x="175.58" y="9.49" z="0.00" pitch="0.0" roll="0.0" yaw="113.7"/>
    <waypoint x="165.58" y="78.86" z="0.00" pitch="0.0" roll="0.0" yaw="83.4"/>
  </route>
  <route id="24" town="Town07">
    <waypoint x="-28.71" y="-113.70" z="0.00" pitch="0.0" roll="0.0" yaw="-111.4"/>
    <waypoint x="-7.83" y="-163.19" z="0.00" pitch="0.0" roll="0.0" yaw="-21.1"/>
  </route>
  <route id="25" town="Town07">
    <waypoint x="-27.69" y="-111.07" z="0.00" pitch="0.0" roll="0.0" yaw="-111.4"/>
    <waypoint x="-78.57" y="-157.38" z="0.00" pitch="0.0" roll="0.0" yaw="-165.0"/>
  </route>
  <route id="26" town="Town07">
    <waypoint x="-8.59" y="-159.68" z="0.00" pitch="0.0" roll="0.0" yaw="158.9"/>
    <waypoint x="-25.98" y="-114.93" z="0.00" pitch="0.0" roll="0.0" yaw="68.6"/>
  </route>
  <route id="27" town="Town07">
    <waypoint x="-2.30" y="-162.11" z="0.00" pitch="0.0" roll="0.0" yaw="158.9"/>
    <waypoint x="-72.28" y="-155.70" z="0.00" pitch="0.0" roll="0.0" yaw="-165.0"/>
  </route>
  <route id="28" town="Town07">
    <waypoint x="-76.66" y="-159.98" z="0.00" pitch="0.0" roll="0.0" yaw="15.0"/>
    <waypoint x="-27.42" y="-118.63" z="0.00" pitch="0.0" roll="0.0" yaw="68.6"/>
  </route>
  <route id="29" town="Town07">
    <waypoint x="-75.99" y="-159.80" z="0.00" pitch="0.0" roll="0.0" yaw="15.0"/>
    <waypoint x="-9.58" y="-162.52" z="0.00" pitch="0.0" roll="0.0" yaw="-21.1"/>
  </route>
  <route id="30" town="Town07">
    <waypoint x="144.58" y="-110.28" z="0.00" pitch="0.0" roll="0.0" yaw="-131.5"/>
    <waypoint x="81.26" y="-158.08" z="0.00" pitch="0.0" roll="0.0" yaw="-153.8"/>
  </route>
  <route id="31" town="Town07">
    <waypoint x="148.09" y="-106.33" z="0.00" pitch="0.0" roll="0.0" yaw="-131.5"/>
    <waypoint x="122.12" y="-177.15" z="0.00" pitch="0.0" roll="0.0" yaw="-83.1"/>
    <waypoint x="123.58" y="-189.20" z="0.00" pitch="0.0" roll="0.0" yaw="-83.1"/>
  </route>
  <route id="32" town="Town07">
    <waypoint x="81.13" y="-161.48" z="0.00" pitch="0.0" roll="0.0" yaw="26.1"/>
    <waypoint x="144.20" y="-115.23" z="0.00" pitch="0.0" roll="0.0" yaw="48.5"/>
    <waypoint x="152.08" y="-106.34" z="0.00" pitch="0.0" roll="0.0" yaw="48.5"/>
  </route>
  <route id="33" town="Town07">
    <waypoint x="80.55" y="-161.77" z="0.00" pitch="0.0" roll="0.0" yaw="26.1"/>
    <waypoint x="123.33" y="-187.13" z="0.00" pitch="0.0" roll="0.0" yaw="-83.1"/>
  </route>
  <route id="34" town="Town07">
    <waypoint x="125.69" y="-181.67" z="0.00" pitch="0.0" roll="0.0" yaw="96.8"/>
    <waypoint x="149.62" y="-109.11" z="0.00" pitch="0.0" roll="0.0" yaw="48.5"/>
  </route>
  <route id="35" town="Town07">
    <waypoint x="125.72" y="-181.94" z="0.00" pitch="0.0" roll="0.0" yaw="96.8"/>
    <waypoint x="82.25" y="-157.60" z="0.00" pitch="0.0" roll="0.0" yaw="-153.8"/>
  </route>
  <route id="36" town="Town07">
    <waypoint x="-152.08" y="-147.47" z="0.00" pitch="0.0" roll="0.0" yaw="147.2"/>
    <waypoint x="-208.15" y="-71.36" z="0.00" pitch="0.0" roll="0.0" yaw="101.3"/>
    <waypoint x="-210.59" y="-59.24" z="0.00" pitch="0.0" roll="0.0" yaw="101.4"/>
  </route>
  <route id="37" town="Town07">
    <waypoint x="-153.63" y="-146.47" z="0.00" pitch="0.0" roll="0.0" yaw="147.1"/>
    <waypoint x="-199.07" y="-173.06" z="0.00" pitch="0.0" roll="0.0" yaw="-87.2"/>
  </route>
  <route id="38" town="Town07">
    <waypoint x="-212.97" y="-62.59" z="0.00" pitch="0.0" roll="0.0" yaw="-78.7"/>
    <waypoint x="-163.92" y="-143.38" z="0.00" pitch="0.0" roll="0.0" yaw="-32.9"/>
    <waypoint x="-156.13" y="-148.42" z="0.00" pitch="0.0" roll="0.0" yaw="-32.9"/>
  </route>
  <route id="39" town="Town07">
    <waypoint x="-211.62" y="-69.33" z="0.00" pitch="0.0" roll="0.0" yaw="-78.6"/>
    <waypoint x="-199.68" y="-160.75" z="0.00" pitch="0.0" roll="0.0" yaw="-87.2"/>
    <waypoint x="-199.31" y="-168.39" z="0.00" pitch="0.0" roll="0.0" yaw="-87.2"/>
  </route>
  <route id="40" town="Town07">
    <waypoint x="-195.99" y="-174.78" z="0.00" pitch="0.0" roll="0.0" yaw="92.9"/>
    <waypoint x="-151.13" y="-151.65" z="0.00" pitch="0.0" roll="0.0" yaw="-32.9"/>
  </route>
  <route id="41" town="Town07">
    <waypoint x="-196.15" y="-171.48" z="0.00" pitch="0.0" roll="0.0" yaw="92.9"/>
    <waypoint x="-207.23" y="-75.97" z="0.00" pitch="0.0" roll="0.0" yaw="101.3"/>
    <waypoint x="-208.73" y="-68.47" z="0.00" pitch="0.0" roll="0.0" yaw="101.4"/>
  </route>
  <route id="42" town="Town07">
    <waypoint x="0.05" y="134.35" z="0.00" pitch="0.0" roll="0.0" yaw="73.7"/>
    <waypoint x="-25.53" y="184.14" z="0.00" pitch="0.0" roll="0.0" yaw="167.9"/>
  </route>
  <route id="43" town="Town07">
    <waypoint x="-0.90" y="130.03" z="0.00" pitch="0.0" roll="0.0" yaw="81.3"/>
    <waypoint x="69.34" y="180.38" z="0.00" pitch="0.0" roll="0.0" yaw="14.7"/>
    <waypoint x="80.16" y="183.23" z="0.00" pitch="0.0" roll="0.0" yaw="14.7"/>
  </route>
  <route id="44" town="Town07">
    <waypoint x="-18.82" y="179.64" z="0.00" pitch="0.0" roll="0.0" yaw="-12.1"/>
    <waypoint x="-4.07" y="128.63" z="0.00" pitch="0.0" roll="0.0" yaw="-94.8"/>
  </route>
  <route id="45" town="Town07">
    <waypoint x="-23.86" y="180.72" z="0.00" pitch="0.0" roll="0.0" yaw="-12.1"/>
    <waypoint x="68.48" y="180.15" z="0.00" pitch="0.0" roll="0.0" yaw="14.8"/>
    <waypoint x="78.44" y="182.77" z="0.00" pitch="0.0" roll="0.0" yaw="14.7"/>
  </route>
  <route id="46" town="Town07">
    <waypoint x="78.92" y="186.00" z="0.00" pitch="0.0" roll="0.0" yaw="-165.3"/>
    <waypoint x="-0.54" y="140.78" z="0.00" pitch="0.0" roll="0.0" yaw="-117.7"/>
    <waypoint x="-3.86" y="130.51" z="0.00" pitch="0.0" roll="0.0" yaw="-98.7"/>
  </route>
  <route id="47" town="Town07">
    <waypoint x="77.32" y="185.58" z="0.00" pitch="0.0" roll="0.0" yaw="-165.2"/>
    <waypoint x="-12.32" y="181.31" z="0.00" pitch="0.0" roll="0.0" yaw="167.9"/>
    <waypoint x="-22.81" y="183.56" z="0.00" pitch="0.0" roll="0.0" yaw="167.9"/>
  </route>
</routes>
