<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town03">
    <waypoint x="192.39" y="124.76" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="125.47" y="147.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="121.75" y="199.26" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="79.31" y="237.18" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-31.26" y="236.98" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-61.48" y="187.77" z="1.69" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="1" town="Town03">
    <waypoint x="-67.99" y="1.32" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-159.75" y="4.74" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-233.09" y="24.31" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-233.08" y="26.81" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
  </route>
  <route id="2" town="Town03">
    <waypoint x="30.16" y="233.78" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="81.29" y="233.67" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="163.05" y="233.46" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="233.08" y="206.50" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="210.64" y="124.90" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="208.52" y="124.88" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
  </route>
  <route id="3" town="Town03">
    <waypoint x="120.91" y="-163.07" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="158.66" y="-124.81" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="233.22" y="-163.41" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="206.19" y="-233.26" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="89.39" y="-233.38" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="80.79" y="-233.40" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
  </route>
  <route id="4" town="Town03">
    <waypoint x="-49.50" y="5.00" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-122.44" y="-38.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-126.31" y="-93.26" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-122.62" y="-190.68" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-90.36" y="-236.87" z="0.00" pitch="0.0" roll="0.0" yaw="1.1"/>
  </route>
  <route id="5" town="Town03">
    <waypoint x="236.67" y="-59.52" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="195.33" y="1.52" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="84.11" y="1.70" z="0.00" pitch="0.0" roll="0.0" yaw="180.0"/>
    <waypoint x="18.21" y="18.21" z="0.00" pitch="0.0" roll="0.0" yaw="133.8"/>
    <waypoint x="2.23" y="80.77" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
  </route>
  <route id="6" town="Town03">
    <waypoint x="124.62" y="-208.54" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="120.85" y="-149.63" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="74.94" y="-117.94" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="6.08" y="-84.64" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="20.68" y="-20.68" z="0.00" pitch="0.0" roll="0.0" yaw="43.8"/>
    <waypoint x="67.73" y="-5.29" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="7" town="Town03">
    <waypoint x="2.48" y="199.87" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-31.26" y="236.98" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-61.47" y="195.69" z="1.23" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.59" y="110.84" z="6.13" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.70" y="25.98" z="6.50" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.79" y="-37.66" z="6.50" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="8" town="Town03">
    <waypoint x="38.19" y="-121.82" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="120.87" y="-90.26" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="143.64" y="-5.38" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="196.57" y="-1.98" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="236.51" y="25.12" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="9" town="Town03">
    <waypoint x="-190.85" y="117.94" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="-125.75" y="78.08" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-125.96" y="-41.58" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-160.40" y="-114.96" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-233.32" y="-94.24" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-233.31" y="-90.64" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="10" town="Town03">
    <waypoint x="-61.83" y="124.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-159.69" y="124.53" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-232.91" y="163.47" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-205.98" y="233.09" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-125.07" y="189.53" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="-125.30" y="166.14" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
  </route>
  <route id="11" town="Town03">
    <waypoint x="48.89" y="-5.27" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="114.16" y="-40.59" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="113.88" y="-157.02" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="117.63" y="-209.65" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="164.50" y="-236.77" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="231.50" y="-225.90" z="0.00" pitch="0.0" roll="0.0" yaw="53.4"/>
  </route>
  <route id="12" town="Town03">
    <waypoint x="5.83" y="93.46" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="79.65" y="114.24" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="114.88" y="82.07" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="13" town="Town03">
    <waypoint x="-206.13" y="-233.42" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-233.32" y="-159.13" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-233.30" y="-78.68" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-233.02" y="41.04" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-232.90" y="162.45" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="-233.00" y="183.13" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="14" town="Town03">
    <waypoint x="236.69" y="-92.38" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="236.65" y="-39.44" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="236.43" y="40.49" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="236.30" y="162.14" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="232.74" y="223.90" z="0.00" pitch="0.0" roll="0.0" yaw="121.0"/>
  </route>
  <route id="15" town="Town03">
    <waypoint x="194.15" y="1.53" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="117.70" y="-34.07" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="113.90" y="-84.92" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="113.84" y="-148.27" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="117.44" y="-170.20" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="159.05" y="-236.77" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="213.21" y="-236.56" z="0.00" pitch="0.0" roll="0.0" yaw="7.6"/>
  </route>
  <route id="16" town="Town03">
    <waypoint x="-122.59" y="-195.88" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-88.19" y="-236.83" z="0.00" pitch="0.0" roll="0.0" yaw="1.1"/>
    <waypoint x="-58.51" y="-195.44" z="1.28" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.39" y="-107.00" z="6.31" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.36" y="-84.89" z="6.50" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="17" town="Town03">
    <waypoint x="-115.22" y="40.38" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-114.88" y="158.36" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="-87.75" y="232.90" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-61.50" y="174.65" z="2.45" pitch="0.0" roll="0.0" yaw="-90.1"/>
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
    <waypoint x="56.04" y="-1.78" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="121.54" y="23.14" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
  </route>
  <route id="20" town="Town03">
    <waypoint x="232.99" y="27.89" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="159.22" y="5.09" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="125.12" y="37.30" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
  </route>
  <route id="21" town="Town03">
    <waypoint x="-34.84" y="125.24" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-154.45" y="124.46" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-236.37" y="79.53" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-236.73" y="-35.14" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-236.79" y="-76.98" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
</routes>
