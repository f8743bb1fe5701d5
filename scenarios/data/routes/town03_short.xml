<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town03">
    <waypoint x="192.39" y="124.76" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="125.47" y="147.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="121.72" y="204.12" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="69.79" y="237.20" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-31.26" y="236.98" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-61.48" y="187.77" z="1.69" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="1" town="Town03">
    <waypoint x="-67.99" y="1.32" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-153.79" y="4.67" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-233.09" y="24.31" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-233.08" y="26.81" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
  </route>
  <route id="2" town="Town03">
    <waypoint x="30.16" y="233.78" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="86.97" y="233.66" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="178.57" y="233.42" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="232.90" y="178.58" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="208.52" y="124.88" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
  </route>
  <route id="3" town="Town03">
    <waypoint x="120.91" y="-163.07" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="176.91" y="-124.96" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="233.22" y="-154.09" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="203.08" y="-233.26" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="89.39" y="-233.38" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="80.79" y="-233.40" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
  </route>
  <route id="4" town="Town03">
    <waypoint x="-49.50" y="5.00" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-122.40" y="-33.26" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-126.31" y="-93.26" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-122.68" y="-178.92" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-94.73" y="-236.95" z="0.00" pitch="0.0" roll="0.0" yaw="1.1"/>
    <waypoint x="-90.36" y="-236.87" z="0.00" pitch="0.0" roll="0.0" yaw="1.1"/>
  </route>
  <route id="5" town="Town03">
    <waypoint x="236.67" y="-59.52" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="201.35" y="1.51" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="88.79" y="1.69" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="18.21" y="18.21" z="0.00" pitch="0.0" roll="0.0" yaw="133.8"/>
    <waypoint x="2.23" y="80.77" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
  </route>
  <route id="6" town="Town03">
    <waypoint x="124.62" y="-208.54" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="120.85" y="-149.63" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="63.69" y="-118.06" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="6.15" y="-89.38" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="20.68" y="-20.68" z="0.00" pitch="0.0" roll="0.0" yaw="43.8"/>
    <waypoint x="67.73" y="-5.29" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="7" town="Town03">
    <waypoint x="2.48" y="199.87" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-31.26" y="236.98" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-61.49" y="182.19" z="2.01" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.62" y="89.63" z="6.50" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.74" y="-2.94" z="6.50" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.79" y="-37.66" z="6.50" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="8" town="Town03">
    <waypoint x="38.19" y="-121.82" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="120.87" y="-90.26" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="143.64" y="-5.38" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="202.17" y="-1.99" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="236.51" y="25.12" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="9" town="Town03">
    <waypoint x="-190.85" y="117.94" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="-125.75" y="87.67" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-125.71" y="30.14" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-126.03" y="-51.17" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-154.50" y="-115.02" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-233.32" y="-94.24" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-233.31" y="-90.64" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="10" town="Town03">
    <waypoint x="-61.83" y="124.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-153.78" y="124.45" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-232.86" y="154.17" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-202.88" y="233.07" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-124.95" y="201.22" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="-125.30" y="166.14" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
  </route>
  <route id="11" town="Town03">
    <waypoint x="48.89" y="-5.27" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="114.22" y="-31.07" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="113.89" y="-88.19" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="113.96" y="-173.27" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="152.75" y="-236.77" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="231.50" y="-225.90" z="0.00" pitch="0.0" roll="0.0" yaw="53.4"/>
  </route>
  <route id="12" town="Town03">
    <waypoint x="5.83" y="93.46" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="70.08" y="114.36" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="114.88" y="82.07" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="13" town="Town03">
    <waypoint x="-206.13" y="-233.42" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-233.30" y="-173.75" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-233.31" y="-88.26" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-233.23" y="-30.77" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-232.98" y="50.66" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-232.85" y="152.11" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-233.00" y="183.13" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="14" town="Town03">
    <waypoint x="236.69" y="-92.38" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="236.65" y="-33.56" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="236.38" y="50.13" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="236.24" y="151.73" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="232.74" y="223.90" z="0.00" pitch="0.0" roll="0.0" yaw="121.0"/>
  </route>
  <route id="15" town="Town03">
    <waypoint x="194.15" y="1.53" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="117.70" y="-34.07" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="113.88" y="-89.19" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="117.42" y="-165.38" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="153.03" y="-236.77" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="213.21" y="-236.56" z="0.00" pitch="0.0" roll="0.0" yaw="7.6"/>
  </route>
  <route id="16" town="Town03">
    <waypoint x="-122.59" y="-195.88" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-88.19" y="-236.83" z="0.00" pitch="0.0" roll="0.0" yaw="1.1"/>
    <waypoint x="-58.50" y="-184.39" z="1.92" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.37" y="-95.94" z="6.50" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.36" y="-84.89" z="6.50" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="17" town="Town03">
    <waypoint x="-115.22" y="40.38" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-114.94" y="152.31" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="-87.75" y="232.90" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-61.51" y="169.95" z="2.72" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.52" y="160.56" z="3.27" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="18" town="Town03">
    <waypoint x="44.64" y="-233.51" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-32.15" y="-233.19" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-58.46" y="-156.47" z="3.54" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.37" y="-95.38" z="6.50" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="19" town="Town03">
    <waypoint x="5.64" y="-52.06" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="19.92" y="-21.42" z="0.00" pitch="0.0" roll="0.0" yaw="43.8"/>
    <waypoint x="18.65" y="-17.75" z="0.00" pitch="0.0" roll="0.0" yaw="46.2"/>
    <waypoint x="51.36" y="-1.77" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="121.54" y="23.14" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
  </route>
  <route id="20" town="Town03">
    <waypoint x="232.99" y="27.89" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="153.20" y="5.10" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="125.12" y="37.30" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
  </route>
  <route id="21" town="Town03">
    <waypoint x="-34.84" y="125.24" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-88.39" y="124.47" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-178.48" y="121.28" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-236.33" y="89.15" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-236.56" y="31.44" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-236.75" y="-49.08" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-236.79" y="-76.98" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
</routes>
