<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town03">
    <waypoint x="-122.64" y="-186.56" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-163.83" y="-233.68" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-233.28" y="-205.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-195.95" y="-125.04" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="-85.99" y="-125.85" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-32.46" y="-122.26" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="2.47" y="-76.43" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="19.92" y="-21.42" z="0.00" pitch="0.0" roll="0.0" yaw="43.8"/>
    <waypoint x="18.65" y="-17.75" z="0.00" pitch="0.0" roll="0.0" yaw="46.2"/>
    <waypoint x="-17.75" y="18.65" z="0.00" pitch="0.0" roll="0.0" yaw="-136.2"/>
    <waypoint x="-84.75" y="4.66" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-118.74" y="76.41" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-118.40" y="156.49" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="-87.75" y="232.90" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-61.47" y="192.77" z="1.40" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.61" y="96.22" z="6.50" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.74" y="-0.32" z="6.50" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.87" y="-96.87" z="6.50" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-62.01" y="-193.41" z="1.40" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-32.20" y="-236.69" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="2.68" y="-172.66" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="52.75" y="-121.67" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="158.69" y="-121.31" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="236.68" y="-77.26" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="236.66" y="-55.86" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="1" town="Town03">
    <waypoint x="6.01" y="173.93" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="41.23" y="233.76" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="114.76" y="195.47" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="79.78" y="124.74" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-23.26" y="125.41" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-80.72" y="121.08" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-149.50" y="120.89" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-170.94" y="124.68" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-232.91" y="163.47" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-205.98" y="233.09" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-125.06" y="190.42" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="-122.25" y="78.08" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-91.42" y="-2.41" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="-20.68" y="-20.68" z="0.00" pitch="0.0" roll="0.0" yaw="-46.2"/>
    <waypoint x="-0.87" y="-88.00" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-4.25" y="-163.64" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-32.15" y="-233.19" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-58.51" y="-194.43" z="1.34" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.38" y="-101.92" z="6.44" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.25" y="-9.41" z="6.50" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.13" y="83.10" z="6.50" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.09" y="106.23" z="6.31" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="2" town="Town03">
    <waypoint x="94.61" y="5.19" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="21.42" y="19.92" z="0.00" pitch="0.0" roll="0.0" yaw="133.8"/>
    <waypoint x="-49.55" y="5.00" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-122.45" y="-39.93" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-126.21" y="-78.26" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-126.31" y="-154.69" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-88.19" y="-236.83" z="0.00" pitch="0.0" roll="0.0" yaw="1.1"/>
    <waypoint x="-32.20" y="-236.69" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="2.51" y="-196.41" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="41.54" y="-125.29" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="162.91" y="-124.85" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="236.68" y="-79.45" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="195.88" y="1.52" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="125.04" y="23.89" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="121.87" y="79.70" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="82.63" y="121.20" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="28.15" y="125.40" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-51.55" y="121.50" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-164.50" y="121.09" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-232.90" y="161.44" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-216.06" y="232.27" z="0.00" pitch="0.0" roll="0.0" yaw="16.6"/>
    <waypoint x="-196.47" y="233.04" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
  </route>
  <route id="3" town="Town03">
    <waypoint x="-118.89" y="-31.11" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-190.13" y="5.07" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-233.02" y="41.04" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-232.91" y="163.47" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-205.98" y="233.09" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-87.75" y="232.90" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-61.47" y="192.77" z="1.40" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.61" y="96.22" z="6.50" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.74" y="-0.32" z="6.50" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.87" y="-96.87" z="6.50" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-62.01" y="-193.41" z="1.40" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-32.20" y="-236.69" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="2.51" y="-195.92" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="2.58" y="-84.69" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="18.21" y="-18.21" z="0.00" pitch="0.0" roll="0.0" yaw="43.8"/>
    <waypoint x="84.11" y="-1.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="121.64" y="40.42" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="121.95" y="152.97" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="160.68" y="233.47" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="231.64" y="218.16" z="0.00" pitch="0.0" roll="0.0" yaw="-70.4"/>
    <waypoint x="233.03" y="198.98" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
  </route>
  <route id="4" town="Town03">
    <waypoint x="92.16" y="5.19" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="21.42" y="19.92" z="0.00" pitch="0.0" roll="0.0" yaw="133.8"/>
    <waypoint x="-56.25" y="1.44" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-122.42" y="-36.18" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-126.28" y="-88.26" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-195.65" y="-118.05" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-236.81" y="-163.24" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-209.34" y="-236.90" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-88.19" y="-236.83" z="0.00" pitch="0.0" roll="0.0" yaw="1.1"/>
    <waypoint x="-58.51" y="-193.42" z="1.40" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.37" y="-96.87" z="6.50" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.24" y="-0.33" z="6.50" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.11" y="96.22" z="6.50" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-57.97" y="192.77" z="1.40" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-87.79" y="236.40" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-163.25" y="236.35" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-236.63" y="208.93" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-236.35" y="82.13" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-236.56" y="32.21" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
  </route>
  <route id="5" town="Town03">
    <waypoint x="121.73" y="203.02" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="79.31" y="237.18" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-31.26" y="236.98" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-61.47" y="192.77" z="1.40" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.61" y="96.22" z="6.50" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.74" y="-0.32" z="6.50" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.87" y="-96.87" z="6.50" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-62.01" y="-193.41" z="1.40" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-32.20" y="-236.69" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="40.98" y="-237.02" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="121.06" y="-195.33" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="120.90" y="-84.96" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="120.98" y="-72.17" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
  </route>
  <route id="6" town="Town03">
    <waypoint x="117.51" y="-184.86" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="78.98" y="-233.41" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-32.15" y="-233.19" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-58.51" y="-193.42" z="1.40" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.37" y="-96.87" z="6.50" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.24" y="-0.33" z="6.50" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.11" y="96.22" z="6.50" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-57.97" y="192.77" z="1.40" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-31.21" y="233.48" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="41.23" y="233.76" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="163.05" y="233.46" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="233.08" y="206.50" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="232.74" y="79.04" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="233.15" y="-41.02" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="195.24" y="-114.61" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="124.44" y="-78.73" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="125.10" y="33.89" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="121.90" y="84.70" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="79.74" y="121.24" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-1.23" y="86.52" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="-19.94" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="-136.2"/>
  </route>
  <route id="7" town="Town03">
    <waypoint x="-87.91" y="-2.37" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="-52.92" y="-5.53" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="-17.75" y="-18.65" z="0.00" pitch="0.0" roll="0.0" yaw="-43.8"/>
    <waypoint x="54.49" y="-5.28" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="82.57" y="-1.80" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="148.64" y="-1.89" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="199.06" y="-5.48" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="233.15" y="-41.02" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="233.22" y="-163.41" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="206.19" y="-233.26" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="124.56" y="-195.31" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="124.44" y="-78.73" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="125.14" y="40.40" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="125.44" y="154.24" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="121.72" y="204.66" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="79.31" y="237.18" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-1.02" y="196.07" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="41.42" y="118.23" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="164.36" y="117.55" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="232.65" y="96.82" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="232.66" y="95.32" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="8" town="Town03">
    <waypoint x="6.01" y="173.63" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="41.23" y="233.76" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="163.05" y="233.46" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="233.08" y="206.50" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="195.02" y="124.78" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="96.42" y="124.53" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="40.22" y="121.75" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-51.60" y="125.00" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-159.69" y="124.53" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-232.91" y="163.47" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-205.98" y="233.09" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-87.75" y="232.90" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-61.47" y="192.77" z="1.40" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.61" y="96.22" z="6.50" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.74" y="-0.32" z="6.50" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.87" y="-96.87" z="6.50" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-62.01" y="-193.41" z="1.40" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-32.20" y="-236.69" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="40.98" y="-237.02" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="162.80" y="-236.77" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="184.61" y="-236.76" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="9" town="Town03">
    <waypoint x="-236.75" y="-47.43" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-236.81" y="-163.24" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-209.34" y="-236.90" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-119.09" y="-196.17" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-119.22" y="-79.99" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-149.41" y="1.13" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-233.02" y="41.04" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-195.29" y="114.50" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="-79.37" y="114.10" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="41.38" y="114.73" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="114.86" y="78.49" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="114.20" y="-35.02" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="113.96" y="-75.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
  </route>
  <route id="10" town="Town03">
    <waypoint x="154.18" y="-5.40" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="233.15" y="-41.02" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="233.22" y="-163.41" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="206.19" y="-233.26" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="78.98" y="-233.41" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-32.15" y="-233.19" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-58.51" y="-193.42" z="1.40" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.37" y="-96.87" z="6.50" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.24" y="-0.33" z="6.50" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.11" y="96.22" z="6.50" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-57.97" y="192.77" z="1.40" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-87.79" y="236.40" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-121.52" y="194.73" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="-122.25" y="78.08" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-84.68" y="-2.34" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="-18.65" y="-17.75" z="0.00" pitch="0.0" roll="0.0" yaw="-46.2"/>
    <waypoint x="-19.94" y="-21.40" z="0.00" pitch="0.0" roll="0.0" yaw="-43.8"/>
    <waypoint x="-4.41" y="-84.78" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-42.68" y="-115.27" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-82.46" y="-118.84" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-165.23" y="-118.40" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-233.30" y="-78.68" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-195.62" y="-5.37" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="-125.88" y="-29.01" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-125.92" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="11" town="Town03">
    <waypoint x="-82.47" y="-233.22" z="0.00" pitch="0.0" roll="0.0" yaw="-178.9"/>
    <waypoint x="-163.83" y="-233.68" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-233.28" y="-205.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-233.30" y="-78.68" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-233.02" y="41.04" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-232.91" y="163.47" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-205.98" y="233.09" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-125.01" y="195.42" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="-79.42" y="117.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="41.42" y="118.23" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="159.60" y="117.51" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="236.31" y="163.73" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="208.57" y="236.83" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="79.31" y="237.18" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-31.26" y="236.98" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-61.47" y="196.16" z="1.20" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.58" y="113.15" z="6.01" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.61" y="92.40" z="6.50" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="12" town="Town03">
    <waypoint x="-1.46" y="58.87" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="-44.52" y="1.55" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-115.22" y="39.74" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-114.93" y="153.96" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="-117.93" y="204.04" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="-163.25" y="236.35" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-236.63" y="208.93" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-236.37" y="79.53" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-236.74" y="-40.35" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-199.88" y="-121.50" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="-150.74" y="-125.57" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="-87.24" y="-125.85" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-33.81" y="-122.26" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="5.79" y="-62.90" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="18.65" y="-17.75" z="0.00" pitch="0.0" roll="0.0" yaw="46.2"/>
    <waypoint x="50.83" y="-1.77" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="59.66" y="-1.78" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="13" town="Town03">
    <waypoint x="65.41" y="121.42" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-1.24" y="84.77" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="-17.75" y="18.65" z="0.00" pitch="0.0" roll="0.0" yaw="-136.2"/>
    <waypoint x="-21.40" y="19.94" z="0.00" pitch="0.0" roll="0.0" yaw="-133.8"/>
    <waypoint x="-92.98" y="1.08" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-190.66" y="1.58" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-233.02" y="41.04" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-195.29" y="114.50" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="-125.75" y="78.08" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-125.85" y="-24.90" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-122.73" y="-81.22" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-126.26" y="-163.94" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-163.83" y="-233.68" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-233.28" y="-205.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-195.95" y="-125.04" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="-79.85" y="-125.84" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-4.18" y="-154.39" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-4.27" y="-166.87" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="14" town="Town03">
    <waypoint x="125.28" y="190.64" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="163.05" y="233.46" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="233.08" y="206.50" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="200.25" y="124.82" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="164.81" y="121.05" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="79.74" y="121.24" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-1.18" y="91.52" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="-19.92" y="21.42" z="0.00" pitch="0.0" roll="0.0" yaw="-136.2"/>
    <waypoint x="-4.81" y="-56.31" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-4.22" y="-159.89" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-32.15" y="-233.19" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-58.51" y="-193.71" z="1.38" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.38" y="-98.31" z="6.49" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.24" y="-2.92" z="6.50" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.11" y="92.48" z="6.50" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.08" y="116.33" z="5.83" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="15" town="Town03">
    <waypoint x="169.44" y="233.44" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="232.73" y="214.15" z="0.00" pitch="0.0" roll="0.0" yaw="-79.6"/>
    <waypoint x="232.74" y="79.04" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="233.15" y="-41.02" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="233.22" y="-163.41" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="206.19" y="-233.26" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="124.56" y="-195.31" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="124.44" y="-78.73" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="125.14" y="40.40" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="125.46" y="150.04" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="125.42" y="159.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="16" town="Town03">
    <waypoint x="121.79" y="188.65" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="79.31" y="237.18" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-1.02" y="196.07" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="29.78" y="118.38" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="83.40" y="114.19" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="159.62" y="114.01" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="232.74" y="79.04" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="195.33" y="5.02" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="84.12" y="5.20" z="0.00" pitch="0.0" roll="0.0" yaw="180.0"/>
    <waypoint x="17.75" y="18.65" z="0.00" pitch="0.0" roll="0.0" yaw="136.2"/>
    <waypoint x="-56.28" y="4.94" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-159.75" y="4.74" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-233.02" y="41.04" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-195.29" y="114.50" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="-125.75" y="78.08" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-125.96" y="-41.58" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-145.19" y="-115.13" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-197.12" y="-118.03" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-236.81" y="-164.37" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-203.71" y="-236.94" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-180.18" y="-237.08" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
  </route>
  <route id="17" town="Town03">
    <waypoint x="6.29" y="-158.05" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="2.58" y="-84.69" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="18.21" y="-18.21" z="0.00" pitch="0.0" roll="0.0" yaw="43.8"/>
    <waypoint x="82.57" y="-5.30" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="114.03" y="-62.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="158.69" y="-121.31" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="236.68" y="-79.45" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="197.13" y="1.52" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="125.04" y="23.89" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="121.87" y="79.70" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="79.74" y="121.24" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-36.96" y="121.71" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-92.43" y="124.41" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-189.96" y="121.43" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-236.37" y="79.53" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-190.96" y="-1.92" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="-125.96" y="-41.58" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-160.40" y="-114.96" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-233.32" y="-95.31" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-233.31" y="-92.77" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="18" town="Town03">
    <waypoint x="-65.07" y="-118.81" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-160.44" y="-118.46" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-236.81" y="-163.24" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-209.34" y="-236.90" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-119.09" y="-196.17" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-119.22" y="-79.99" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-155.66" y="1.19" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-233.02" y="41.04" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-195.29" y="114.50" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="-79.37" y="114.10" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="-4.63" y="97.33" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
  </route>
  <route id="19" town="Town03">
    <waypoint x="125.21" y="53.53" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="125.42" y="158.83" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="163.05" y="233.46" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="233.08" y="206.50" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="195.25" y="124.79" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="159.81" y="121.02" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="82.63" y="121.20" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="28.15" y="125.40" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-40.35" y="125.16" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-149.45" y="124.39" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-236.37" y="79.53" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-200.96" y="-1.81" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="-125.96" y="-41.58" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-158.93" y="-114.97" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-210.65" y="-117.87" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-236.81" y="-163.24" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-209.34" y="-236.90" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-89.54" y="-236.85" z="0.00" pitch="0.0" roll="0.0" yaw="1.1"/>
    <waypoint x="-79.98" y="-236.67" z="0.00" pitch="0.0" roll="0.0" yaw="1.1"/>
  </route>
</routes>
