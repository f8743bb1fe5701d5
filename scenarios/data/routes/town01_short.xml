<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town01">
    <waypoint x="-148.06" y="-41.43" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-93.18" y="-69.52" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-92.88" y="-139.17" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="-168.11" y="-163.03" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-198.77" y="-102.71" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
  </route>
  <route id="1" town="Town01">
    <waypoint x="-138.14" y="-41.34" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-93.18" y="-69.52" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-92.88" y="-139.17" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="-167.77" y="-163.03" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-198.86" y="-91.75" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-198.96" y="-79.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
  </route>
  <route id="2" town="Town01">
    <waypoint x="-66.18" y="-101.47" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="9.22" y="-101.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="57.24" y="-138.57" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="6.39" y="-162.21" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
  </route>
  <route id="3" town="Town01">
    <waypoint x="-178.40" y="-41.70" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-120.87" y="-41.18" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-88.30" y="10.21" z="0.00" pitch="0.0" roll="0.0" yaw="88.5"/>
    <waypoint x="-35.85" y="58.43" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="22.25" y="58.98" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
  </route>
  <route id="4" town="Town01">
    <waypoint x="-24.01" y="62.04" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-87.33" y="89.47" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="-66.07" y="164.43" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="-60.13" y="164.41" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
  </route>
  <route id="5" town="Town01">
    <waypoint x="-202.64" y="-10.04" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-146.19" y="-41.41" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-93.18" y="-69.52" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-92.88" y="-139.17" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="-167.81" y="-163.03" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-198.76" y="-103.44" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
  </route>
  <route id="6" town="Town01">
    <waypoint x="27.92" y="-162.15" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-62.83" y="-162.42" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-89.51" y="-124.95" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-89.68" y="-69.53" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-88.30" y="10.21" z="0.00" pitch="0.0" roll="0.0" yaw="88.5"/>
    <waypoint x="-40.16" y="58.39" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="10.75" y="58.87" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
  </route>
  <route id="7" town="Town01">
    <waypoint x="104.22" y="167.18" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="27.13" y="167.52" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-60.97" y="167.91" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-91.11" y="112.97" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
    <waypoint x="-59.85" y="58.21" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="-5.59" y="58.72" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
  </route>
  <route id="8" town="Town01">
    <waypoint x="115.74" y="-41.11" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="170.10" y="-41.02" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="200.58" y="11.04" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="170.38" y="63.01" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="88.00" y="62.88" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="57.74" y="7.26" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="57.69" y="-4.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
  </route>
  <route id="9" town="Town01">
    <waypoint x="57.84" y="32.92" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="87.67" y="-41.15" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="170.61" y="-41.02" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="200.58" y="11.04" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="200.79" y="89.45" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="201.44" y="140.28" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
  </route>
  <route id="10" town="Town01">
    <waypoint x="12.68" y="58.89" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="57.75" y="10.83" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="57.65" y="-65.68" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="57.68" y="-73.90" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
  </route>
  <route id="11" town="Town01">
    <waypoint x="-88.65" y="-3.05" z="0.00" pitch="0.0" roll="0.0" yaw="88.5"/>
    <waypoint x="-59.46" y="58.21" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="30.48" y="59.06" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="108.60" y="59.41" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="170.38" y="59.51" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="201.00" y="106.49" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
  </route>
  <route id="12" town="Town01">
    <waypoint x="8.06" y="-101.01" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="57.24" y="-138.57" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="119.24" y="-166.07" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="127.76" y="-166.14" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
  </route>
  <route id="13" town="Town01">
    <waypoint x="201.13" y="-88.67" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="200.64" y="-10.47" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="200.80" y="90.66" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="177.30" y="166.85" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="165.92" y="166.90" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
  </route>
  <route id="14" town="Town01">
    <waypoint x="150.68" y="-41.05" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="197.67" y="-93.81" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="162.00" y="-162.93" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="88.86" y="-162.31" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="5.09" y="-162.21" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
  </route>
  <route id="15" town="Town01">
    <waypoint x="4.48" y="58.81" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="88.01" y="59.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="170.38" y="59.51" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="201.12" y="115.49" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="146.94" y="166.99" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="134.87" y="167.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
  </route>
  <route id="16" town="Town01">
    <waypoint x="86.20" y="59.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="168.87" y="59.51" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="197.14" y="-10.48" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="129.13" y="-37.59" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="61.13" y="-21.27" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
  </route>
  <route id="17" town="Town01">
    <waypoint x="-170.40" y="-38.13" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-199.01" y="14.41" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-198.52" y="111.93" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-144.54" y="163.90" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="-65.33" y="164.43" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-58.67" y="164.40" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
  </route>
  <route id="18" town="Town01">
    <waypoint x="-89.05" y="-17.89" z="0.00" pitch="0.0" roll="0.0" yaw="88.5"/>
    <waypoint x="-87.33" y="89.47" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="-59.97" y="164.41" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-47.94" y="164.35" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
  </route>
  <route id="19" town="Town01">
    <waypoint x="85.17" y="-41.15" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="169.00" y="-41.02" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="200.58" y="11.04" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="170.38" y="63.01" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="88.00" y="62.88" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="40.14" y="62.65" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
  </route>
  <route id="20" town="Town01">
    <waypoint x="164.75" y="-37.53" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="88.23" y="-37.65" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="61.34" y="32.32" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="7.70" y="62.34" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-3.63" y="62.24" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
  </route>
  <route id="21" town="Town01">
    <waypoint x="175.00" y="-166.54" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="201.13" y="-88.87" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="200.64" y="-10.47" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="170.38" y="63.01" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="88.00" y="62.88" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="11.46" y="62.38" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="1.39" y="62.29" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
  </route>
  <route id="22" town="Town01">
    <waypoint x="-26.10" y="-101.22" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="30.26" y="-100.87" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="57.24" y="-138.57" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="114.14" y="-166.02" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="201.58" y="-144.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.4"/>
    <waypoint x="200.97" y="-69.71" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="152.76" y="-37.55" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
</routes>
