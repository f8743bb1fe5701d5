<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town01">
    <waypoint x="-148.06" y="-41.43" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-109.06" y="-41.08" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-98.53" y="-43.13" z="0.00" pitch="0.0" roll="0.0" yaw="-35.2"/>
    <waypoint x="-93.38" y="-50.30" z="0.00" pitch="0.0" roll="0.0" yaw="-79.4"/>
    <waypoint x="-93.18" y="-69.52" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-93.18" y="-105.28" z="0.00" pitch="0.0" roll="0.0" yaw="-89.6"/>
    <waypoint x="-92.88" y="-139.17" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="-93.70" y="-155.14" z="0.00" pitch="0.0" roll="0.0" yaw="-116.5"/>
    <waypoint x="-106.66" y="-162.61" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-137.66" y="-162.82" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-168.11" y="-163.03" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-188.36" y="-161.17" z="0.00" pitch="0.0" roll="0.0" yaw="154.3"/>
    <waypoint x="-198.42" y="-144.03" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-198.77" y="-102.71" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
  </route>
  <route id="1" town="Town01">
    <waypoint x="-138.14" y="-41.34" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-104.14" y="-41.05" z="0.00" pitch="0.0" roll="0.0" yaw="-3.2"/>
    <waypoint x="-93.15" y="-53.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-93.18" y="-69.52" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-93.18" y="-105.20" z="0.00" pitch="0.0" roll="0.0" yaw="-89.6"/>
    <waypoint x="-92.88" y="-139.17" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="-93.66" y="-155.07" z="0.00" pitch="0.0" roll="0.0" yaw="-116.5"/>
    <waypoint x="-106.58" y="-162.61" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-137.58" y="-162.82" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-167.77" y="-163.03" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-183.56" y="-162.79" z="0.00" pitch="0.0" roll="0.0" yaw="168.6"/>
    <waypoint x="-196.12" y="-153.72" z="0.00" pitch="0.0" roll="0.0" yaw="120.0"/>
    <waypoint x="-198.60" y="-123.11" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-198.86" y="-91.75" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-198.96" y="-79.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
  </route>
  <route id="2" town="Town01">
    <waypoint x="-66.18" y="-101.47" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-28.18" y="-101.23" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="9.22" y="-101.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="49.73" y="-101.44" z="0.00" pitch="0.0" roll="0.0" yaw="-22.1"/>
    <waypoint x="57.12" y="-109.16" z="0.00" pitch="0.0" roll="0.0" yaw="-73.7"/>
    <waypoint x="57.50" y="-119.11" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="57.24" y="-138.57" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="55.46" y="-155.79" z="0.00" pitch="0.0" roll="0.0" yaw="-121.7"/>
    <waypoint x="40.77" y="-162.11" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="6.39" y="-162.21" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
  </route>
  <route id="3" town="Town01">
    <waypoint x="-178.40" y="-41.70" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-148.40" y="-41.43" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-120.87" y="-41.18" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-101.44" y="-40.60" z="0.00" pitch="0.0" roll="0.0" yaw="13.6"/>
    <waypoint x="-89.35" y="-27.17" z="0.00" pitch="0.0" roll="0.0" yaw="85.6"/>
    <waypoint x="-88.30" y="10.21" z="0.00" pitch="0.0" roll="0.0" yaw="88.5"/>
    <waypoint x="-87.45" y="41.81" z="0.00" pitch="0.0" roll="0.0" yaw="88.5"/>
    <waypoint x="-81.70" y="55.86" z="0.00" pitch="0.0" roll="0.0" yaw="35.1"/>
    <waypoint x="-67.18" y="58.14" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-35.85" y="58.43" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="-7.19" y="58.70" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="22.25" y="58.98" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
  </route>
  <route id="4" town="Town01">
    <waypoint x="-24.01" y="62.04" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-67.01" y="61.64" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-77.98" y="61.87" z="0.00" pitch="0.0" roll="0.0" yaw="163.9"/>
    <waypoint x="-86.11" y="68.82" z="0.00" pitch="0.0" roll="0.0" yaw="117.6"/>
    <waypoint x="-87.33" y="89.47" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="-87.70" y="120.66" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="-88.07" y="151.66" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="-79.73" y="164.00" z="0.00" pitch="0.0" roll="0.0" yaw="16.7"/>
    <waypoint x="-66.07" y="164.43" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="-60.13" y="164.41" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
  </route>
  <route id="5" town="Town01">
    <waypoint x="-202.64" y="-10.04" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-202.01" y="-30.96" z="0.00" pitch="0.0" roll="0.0" yaw="-72.0"/>
    <waypoint x="-185.70" y="-41.77" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-146.19" y="-41.41" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-107.71" y="-41.07" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-98.24" y="-43.34" z="0.00" pitch="0.0" roll="0.0" yaw="-35.2"/>
    <waypoint x="-93.18" y="-51.64" z="0.00" pitch="0.0" roll="0.0" yaw="-86.3"/>
    <waypoint x="-93.18" y="-69.52" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-93.18" y="-104.64" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-92.88" y="-139.17" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="-94.34" y="-156.33" z="0.00" pitch="0.0" roll="0.0" yaw="-120.9"/>
    <waypoint x="-107.02" y="-162.61" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-138.02" y="-162.82" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-167.81" y="-163.03" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-188.67" y="-161.01" z="0.00" pitch="0.0" roll="0.0" yaw="151.3"/>
    <waypoint x="-198.43" y="-143.68" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-198.76" y="-103.44" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
  </route>
  <route id="6" town="Town01">
    <waypoint x="27.92" y="-162.15" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-3.08" y="-162.24" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-33.08" y="-162.33" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-62.83" y="-162.42" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-88.94" y="-153.38" z="0.00" pitch="0.0" roll="0.0" yaw="107.1"/>
    <waypoint x="-89.51" y="-124.95" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-89.71" y="-96.42" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-89.68" y="-69.53" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-89.33" y="-28.42" z="0.00" pitch="0.0" roll="0.0" yaw="88.6"/>
    <waypoint x="-88.30" y="10.21" z="0.00" pitch="0.0" roll="0.0" yaw="88.5"/>
    <waypoint x="-83.43" y="54.43" z="0.00" pitch="0.0" roll="0.0" yaw="42.6"/>
    <waypoint x="-40.16" y="58.39" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="-14.44" y="58.64" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="10.75" y="58.87" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
  </route>
  <route id="7" town="Town01">
    <waypoint x="104.22" y="167.18" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="65.22" y="167.35" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="27.13" y="167.52" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-17.78" y="167.72" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-60.97" y="167.91" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-80.70" y="167.30" z="0.00" pitch="0.0" roll="0.0" yaw="-161.9"/>
    <waypoint x="-91.57" y="152.04" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
    <waypoint x="-91.11" y="112.97" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
    <waypoint x="-90.63" y="73.04" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
    <waypoint x="-78.73" y="58.49" z="0.00" pitch="0.0" roll="0.0" yaw="-17.5"/>
    <waypoint x="-59.85" y="58.21" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="-32.77" y="58.46" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="-5.59" y="58.72" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
  </route>
  <route id="8" town="Town01">
    <waypoint x="115.74" y="-41.11" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="143.74" y="-41.06" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="170.10" y="-41.02" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="189.66" y="-40.31" z="0.00" pitch="0.0" roll="0.0" yaw="18.2"/>
    <waypoint x="200.68" y="-26.12" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="200.58" y="11.04" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="200.44" y="48.88" z="0.00" pitch="0.0" roll="0.0" yaw="93.1"/>
    <waypoint x="188.74" y="62.57" z="0.00" pitch="0.0" roll="0.0" yaw="162.0"/>
    <waypoint x="170.38" y="63.01" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="128.79" y="62.95" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="88.00" y="62.88" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="67.95" y="61.76" z="0.00" pitch="0.0" roll="0.0" yaw="-157.8"/>
    <waypoint x="57.89" y="45.88" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="57.74" y="7.26" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="57.69" y="-4.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
  </route>
  <route id="9" town="Town01">
    <waypoint x="57.84" y="32.92" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="57.71" y="-0.08" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="59.01" y="-31.85" z="0.00" pitch="0.0" roll="0.0" yaw="-64.1"/>
    <waypoint x="87.67" y="-41.15" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="129.32" y="-41.09" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="170.61" y="-41.02" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="190.20" y="-40.11" z="0.00" pitch="0.0" roll="0.0" yaw="22.3"/>
    <waypoint x="200.68" y="-25.54" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="200.58" y="11.04" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="200.46" y="50.46" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="200.79" y="89.45" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="201.11" y="114.45" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="201.44" y="140.28" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
  </route>
  <route id="10" town="Town01">
    <waypoint x="12.68" y="58.89" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="55.22" y="54.62" z="0.00" pitch="0.0" roll="0.0" yaw="-50.5"/>
    <waypoint x="57.75" y="10.83" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="57.60" y="-27.71" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="57.65" y="-65.68" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="57.68" y="-73.90" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
  </route>
  <route id="11" town="Town01">
    <waypoint x="-88.65" y="-3.05" z="0.00" pitch="0.0" roll="0.0" yaw="88.5"/>
    <waypoint x="-87.53" y="38.93" z="0.00" pitch="0.0" roll="0.0" yaw="88.5"/>
    <waypoint x="-78.96" y="57.37" z="0.00" pitch="0.0" roll="0.0" yaw="22.0"/>
    <waypoint x="-59.46" y="58.21" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="-14.06" y="58.64" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="30.48" y="59.06" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="70.94" y="59.35" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="108.60" y="59.41" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="139.94" y="59.46" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="170.38" y="59.51" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="187.92" y="59.80" z="0.00" pitch="0.0" roll="0.0" yaw="13.4"/>
    <waypoint x="200.25" y="71.81" z="0.00" pitch="0.0" roll="0.0" yaw="76.0"/>
    <waypoint x="201.00" y="106.49" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
  </route>
  <route id="12" town="Town01">
    <waypoint x="8.06" y="-101.01" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="49.02" y="-101.18" z="0.00" pitch="0.0" roll="0.0" yaw="-16.6"/>
    <waypoint x="56.85" y="-108.46" z="0.00" pitch="0.0" roll="0.0" yaw="-68.3"/>
    <waypoint x="57.51" y="-118.35" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="57.24" y="-138.57" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="60.56" y="-159.49" z="0.00" pitch="0.0" roll="0.0" yaw="-51.5"/>
    <waypoint x="78.58" y="-165.72" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="119.24" y="-166.07" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="127.76" y="-166.14" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
  </route>
  <route id="13" town="Town01">
    <waypoint x="201.13" y="-88.67" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="200.81" y="-49.67" z="0.00" pitch="0.0" roll="0.0" yaw="90.4"/>
    <waypoint x="200.64" y="-10.47" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="200.54" y="23.33" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="200.47" y="57.33" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="200.80" y="90.66" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="201.19" y="121.32" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="200.60" y="151.24" z="0.00" pitch="0.0" roll="0.0" yaw="106.4"/>
    <waypoint x="177.30" y="166.85" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="165.92" y="166.90" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
  </route>
  <route id="14" town="Town01">
    <waypoint x="150.68" y="-41.05" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="182.68" y="-41.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="196.06" y="-47.82" z="0.00" pitch="0.0" roll="0.0" yaw="-62.7"/>
    <waypoint x="197.41" y="-62.59" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="197.67" y="-93.81" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="197.94" y="-126.59" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="192.43" y="-158.03" z="0.00" pitch="0.0" roll="0.0" yaw="-137.4"/>
    <waypoint x="162.00" y="-162.93" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="124.74" y="-162.61" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="88.86" y="-162.31" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="46.74" y="-162.09" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="5.09" y="-162.21" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
  </route>
  <route id="15" town="Town01">
    <waypoint x="4.48" y="58.81" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="46.48" y="59.21" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="88.01" y="59.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="129.48" y="59.45" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="170.38" y="59.51" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="191.23" y="61.01" z="0.00" pitch="0.0" roll="0.0" yaw="25.9"/>
    <waypoint x="200.62" y="76.31" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="201.12" y="115.49" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="201.25" y="148.30" z="0.00" pitch="0.0" roll="0.0" yaw="97.7"/>
    <waypoint x="178.69" y="166.85" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="146.94" y="166.99" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="134.87" y="167.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
  </route>
  <route id="16" town="Town01">
    <waypoint x="86.20" y="59.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="128.20" y="59.44" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="168.87" y="59.51" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="185.20" y="59.54" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="196.75" y="50.07" z="0.00" pitch="0.0" roll="0.0" yaw="-79.2"/>
    <waypoint x="197.05" y="19.09" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="197.14" y="-10.48" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="194.22" y="-33.15" z="0.00" pitch="0.0" roll="0.0" yaw="-133.0"/>
    <waypoint x="173.56" y="-37.52" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="129.13" y="-37.59" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="89.56" y="-37.65" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="69.62" y="-37.20" z="0.00" pitch="0.0" roll="0.0" yaw="163.2"/>
    <waypoint x="61.13" y="-21.27" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
  </route>
  <route id="17" town="Town01">
    <waypoint x="-170.40" y="-38.13" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-190.36" y="-37.94" z="0.00" pitch="0.0" roll="0.0" yaw="163.6"/>
    <waypoint x="-199.20" y="-22.97" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-199.01" y="14.41" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-198.85" y="47.03" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-198.68" y="80.03" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-198.52" y="111.93" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-198.35" y="145.03" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="-191.15" y="159.76" z="0.00" pitch="0.0" roll="0.0" yaw="38.3"/>
    <waypoint x="-176.96" y="163.52" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="-144.54" y="163.90" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="-104.97" y="164.36" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="-65.33" y="164.43" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-58.67" y="164.40" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
  </route>
  <route id="18" town="Town01">
    <waypoint x="-89.05" y="-17.89" z="0.00" pitch="0.0" roll="0.0" yaw="88.5"/>
    <waypoint x="-88.09" y="18.10" z="0.00" pitch="0.0" roll="0.0" yaw="88.5"/>
    <waypoint x="-87.16" y="54.09" z="0.00" pitch="0.0" roll="0.0" yaw="89.1"/>
    <waypoint x="-87.33" y="89.47" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="-87.71" y="122.08" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="-87.89" y="155.06" z="0.00" pitch="0.0" roll="0.0" yaw="79.9"/>
    <waypoint x="-75.36" y="164.48" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="-59.97" y="164.41" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-47.94" y="164.35" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
  </route>
  <route id="19" town="Town01">
    <waypoint x="85.17" y="-41.15" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="127.17" y="-41.09" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="169.00" y="-41.02" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="189.12" y="-40.49" z="0.00" pitch="0.0" roll="0.0" yaw="18.2"/>
    <waypoint x="200.66" y="-26.69" z="0.00" pitch="0.0" roll="0.0" yaw="87.2"/>
    <waypoint x="200.58" y="11.04" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="200.41" y="49.31" z="0.00" pitch="0.0" roll="0.0" yaw="98.6"/>
    <waypoint x="188.32" y="62.68" z="0.00" pitch="0.0" roll="0.0" yaw="166.6"/>
    <waypoint x="170.38" y="63.01" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="128.36" y="62.95" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="88.00" y="62.88" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="64.36" y="62.83" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="40.14" y="62.65" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
  </route>
  <route id="20" town="Town01">
    <waypoint x="164.75" y="-37.53" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="125.75" y="-37.59" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="88.23" y="-37.65" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="71.75" y="-37.64" z="0.00" pitch="0.0" roll="0.0" yaw="176.3"/>
    <waypoint x="61.30" y="-28.12" z="0.00" pitch="0.0" roll="0.0" yaw="100.5"/>
    <waypoint x="61.22" y="1.87" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="61.34" y="32.32" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="60.72" y="51.78" z="0.00" pitch="0.0" roll="0.0" yaw="108.0"/>
    <waypoint x="45.48" y="62.70" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="7.70" y="62.34" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-3.63" y="62.24" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
  </route>
  <route id="21" town="Town01">
    <waypoint x="175.00" y="-166.54" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="200.46" y="-151.70" z="0.00" pitch="0.0" roll="0.0" yaw="71.3"/>
    <waypoint x="201.38" y="-119.82" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="201.13" y="-88.87" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="200.81" y="-49.83" z="0.00" pitch="0.0" roll="0.0" yaw="90.4"/>
    <waypoint x="200.64" y="-10.47" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="200.54" y="22.17" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="198.94" y="53.91" z="0.00" pitch="0.0" roll="0.0" yaw="116.2"/>
    <waypoint x="170.38" y="63.01" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="128.49" y="62.95" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="88.00" y="62.88" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="49.50" y="62.74" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="11.46" y="62.38" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="1.39" y="62.29" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
  </route>
  <route id="22" town="Town01">
    <waypoint x="-26.10" y="-101.22" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="1.90" y="-101.05" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="30.26" y="-100.87" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="45.90" y="-100.78" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="57.15" y="-109.24" z="0.00" pitch="0.0" roll="0.0" yaw="-73.7"/>
    <waypoint x="57.24" y="-138.57" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="59.30" y="-157.74" z="0.00" pitch="0.0" roll="0.0" yaw="-57.7"/>
    <waypoint x="76.41" y="-165.70" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="114.14" y="-166.02" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="148.41" y="-166.31" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="181.41" y="-166.52" z="0.00" pitch="0.0" roll="0.0" yaw="5.6"/>
    <waypoint x="196.23" y="-159.11" z="0.00" pitch="0.0" roll="0.0" yaw="48.4"/>
    <waypoint x="201.58" y="-144.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.4"/>
    <waypoint x="201.27" y="-106.41" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="200.97" y="-69.71" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="200.64" y="-50.43" z="0.00" pitch="0.0" roll="0.0" yaw="98.9"/>
    <waypoint x="188.85" y="-37.91" z="0.00" pitch="0.0" roll="0.0" yaw="166.7"/>
    <waypoint x="152.76" y="-37.55" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
</routes>
