<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town03">
    <waypoint x="-122.64" y="-186.56" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-179.34" y="-233.58" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-233.30" y="-178.07" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-201.85" y="-124.98" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="-90.57" y="-125.86" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-32.46" y="-122.26" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="2.32" y="-65.18" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="19.92" y="-21.42" z="0.00" pitch="0.0" roll="0.0" yaw="43.8"/>
    <waypoint x="18.21" y="18.21" z="0.00" pitch="0.0" roll="0.0" yaw="133.8"/>
    <waypoint x="-51.54" y="4.98" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-115.21" y="29.31" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-118.75" y="86.84" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-118.24" y="172.74" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="-87.75" y="232.90" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-61.52" y="156.57" z="3.50" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.66" y="60.02" z="6.50" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.79" y="-36.53" z="6.50" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.92" y="-133.07" z="4.90" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-62.02" y="-205.48" z="0.70" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-32.20" y="-236.69" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="2.58" y="-186.41" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="30.38" y="-125.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="87.54" y="-121.32" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="176.94" y="-121.46" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="236.68" y="-87.97" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="236.66" y="-55.86" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="1" town="Town03">
    <waypoint x="6.01" y="173.93" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="31.71" y="233.78" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="88.81" y="233.66" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="114.84" y="177.13" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="70.22" y="124.86" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-23.26" y="125.41" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-86.83" y="120.99" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-166.28" y="124.62" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-232.86" y="154.17" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-202.88" y="233.07" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-124.95" y="201.67" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="-121.99" y="147.18" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="-122.24" y="68.50" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-91.42" y="-2.41" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="-20.68" y="-20.68" z="0.00" pitch="0.0" roll="0.0" yaw="-46.2"/>
    <waypoint x="-0.87" y="-88.00" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-4.37" y="-180.38" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-32.15" y="-233.19" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-58.46" y="-155.29" z="3.61" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.32" y="-55.66" z="6.50" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.18" y="43.96" z="6.50" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.09" y="106.23" z="6.31" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="2" town="Town03">
    <waypoint x="94.61" y="5.19" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="21.42" y="19.92" z="0.00" pitch="0.0" roll="0.0" yaw="133.8"/>
    <waypoint x="-49.55" y="5.00" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-122.39" y="-31.18" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-126.28" y="-88.69" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-122.68" y="-178.92" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-88.19" y="-236.83" z="0.00" pitch="0.0" roll="0.0" yaw="1.1"/>
    <waypoint x="-32.20" y="-236.69" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="2.57" y="-187.66" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="35.32" y="-125.35" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="151.66" y="-124.76" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="206.44" y="-121.70" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="236.66" y="-50.63" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="204.63" y="1.51" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="125.04" y="23.89" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="121.90" y="85.62" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="66.38" y="121.41" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="28.15" y="125.40" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-28.26" y="125.34" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-88.50" y="120.97" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-175.75" y="121.24" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-232.86" y="153.58" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="-208.27" y="233.10" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-196.47" y="233.04" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
  </route>
  <route id="3" town="Town03">
    <waypoint x="-118.89" y="-31.11" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-178.50" y="4.94" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-232.98" y="50.66" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-232.86" y="154.17" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-202.88" y="233.07" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-87.75" y="232.90" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-61.52" y="156.57" z="3.50" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.66" y="60.02" z="6.50" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.79" y="-36.53" z="6.50" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.92" y="-133.07" z="4.90" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-62.02" y="-205.48" z="0.70" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-32.20" y="-236.69" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="2.64" y="-177.93" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="2.65" y="-89.43" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="18.21" y="-18.21" z="0.00" pitch="0.0" roll="0.0" yaw="43.8"/>
    <waypoint x="88.79" y="-1.81" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="121.69" y="49.93" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="121.95" y="152.97" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="152.94" y="233.49" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="233.09" y="210.60" z="0.00" pitch="0.0" roll="0.0" yaw="-88.7"/>
    <waypoint x="233.03" y="198.98" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
  </route>
  <route id="4" town="Town03">
    <waypoint x="92.16" y="5.19" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="21.42" y="19.92" z="0.00" pitch="0.0" roll="0.0" yaw="133.8"/>
    <waypoint x="-51.51" y="1.48" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-122.39" y="-31.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-126.28" y="-88.26" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-186.69" y="-118.15" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-236.82" y="-152.04" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-220.27" y="-234.86" z="0.00" pitch="0.0" roll="0.0" yaw="-21.4"/>
    <waypoint x="-153.33" y="-237.24" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-88.19" y="-236.83" z="0.00" pitch="0.0" roll="0.0" yaw="1.1"/>
    <waypoint x="-58.49" y="-181.35" z="2.10" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.36" y="-84.80" z="6.50" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.22" y="11.74" z="6.50" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.09" y="108.29" z="6.24" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-57.96" y="204.83" z="0.70" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-87.79" y="236.40" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-174.45" y="236.42" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-236.57" y="197.74" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-236.33" y="87.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-236.56" y="32.21" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
  </route>
  <route id="5" town="Town03">
    <waypoint x="121.73" y="203.02" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="69.79" y="237.20" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-31.26" y="236.98" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-61.49" y="180.70" z="2.10" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.62" y="84.16" z="6.50" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.76" y="-12.39" z="6.50" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.89" y="-108.94" z="6.24" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-62.02" y="-205.48" z="0.70" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-32.20" y="-236.69" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="50.48" y="-236.99" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="121.09" y="-201.39" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="120.87" y="-91.36" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="120.98" y="-72.17" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
  </route>
  <route id="6" town="Town03">
    <waypoint x="117.51" y="-184.86" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="69.48" y="-233.44" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-32.15" y="-233.19" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-58.46" y="-157.21" z="3.50" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.32" y="-60.67" z="6.50" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.19" y="35.88" z="6.50" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.06" y="132.42" z="4.90" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-57.96" y="204.83" z="0.70" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="31.71" y="233.78" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="88.81" y="233.66" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="178.57" y="233.42" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="232.90" y="178.58" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="232.69" y="88.68" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="232.98" y="30.83" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="233.16" y="-50.63" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="201.33" y="-114.65" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="124.39" y="-88.25" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="124.72" y="-31.13" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="121.72" y="54.92" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="89.31" y="121.12" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="31.90" y="121.85" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-4.90" y="66.05" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="-19.94" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="-136.2"/>
  </route>
  <route id="7" town="Town03">
    <waypoint x="-87.91" y="-2.37" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="-52.92" y="-5.53" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="-17.75" y="-18.65" z="0.00" pitch="0.0" roll="0.0" yaw="-43.8"/>
    <waypoint x="54.49" y="-5.28" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="90.36" y="-1.81" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="148.64" y="-1.89" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="203.83" y="-5.49" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="233.17" y="-69.85" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="233.22" y="-154.09" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="203.08" y="-233.26" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="124.59" y="-201.38" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="124.39" y="-88.25" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="124.72" y="-31.13" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="125.19" y="49.91" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="125.46" y="149.66" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="121.72" y="204.66" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="69.79" y="237.20" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-1.02" y="202.08" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="31.85" y="118.35" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="89.26" y="117.62" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="175.61" y="117.64" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="232.66" y="95.32" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="8" town="Town03">
    <waypoint x="6.01" y="173.63" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="31.71" y="233.78" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="88.81" y="233.66" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="178.57" y="233.42" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="232.90" y="178.58" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="200.93" y="124.83" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="96.42" y="124.53" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="34.25" y="121.82" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-46.32" y="125.08" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-153.78" y="124.45" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-232.86" y="154.17" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-202.88" y="233.07" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-87.75" y="232.90" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-61.52" y="156.57" z="3.50" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.66" y="60.02" z="6.50" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.79" y="-36.53" z="6.50" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.92" y="-133.07" z="4.90" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-62.02" y="-205.48" z="0.70" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-32.20" y="-236.69" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="50.48" y="-236.99" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="151.90" y="-236.77" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="184.61" y="-236.76" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="9" town="Town03">
    <waypoint x="-236.75" y="-47.43" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-236.82" y="-152.04" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-220.27" y="-234.86" z="0.00" pitch="0.0" roll="0.0" yaw="-21.4"/>
    <waypoint x="-153.33" y="-237.24" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-119.19" y="-178.16" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-119.29" y="-89.58" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-118.90" y="-32.04" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-185.13" y="5.02" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-232.98" y="50.66" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-201.20" y="114.58" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="-89.16" y="113.96" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="-30.41" y="114.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="50.94" y="114.61" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="114.92" y="87.99" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="114.58" y="30.95" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="114.12" y="-48.48" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="113.96" y="-75.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
  </route>
  <route id="10" town="Town03">
    <waypoint x="154.18" y="-5.40" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="233.15" y="-31.41" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="233.18" y="-89.07" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="233.23" y="-178.93" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="178.25" y="-233.27" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="88.49" y="-233.38" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="31.46" y="-233.55" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-32.15" y="-233.19" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-58.46" y="-157.21" z="3.50" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.32" y="-60.67" z="6.50" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.19" y="35.88" z="6.50" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.06" y="132.42" z="4.90" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-57.96" y="204.83" z="0.70" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-87.79" y="236.40" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-121.70" y="176.58" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="-122.25" y="87.67" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-122.21" y="30.15" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-70.45" y="-2.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="-18.65" y="-17.75" z="0.00" pitch="0.0" roll="0.0" yaw="-46.2"/>
    <waypoint x="-4.87" y="-51.56" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-31.43" y="-115.25" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-91.11" y="-118.86" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-176.47" y="-118.27" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-233.31" y="-88.26" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-233.23" y="-30.77" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-177.74" y="-5.56" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="-125.92" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="11" town="Town03">
    <waypoint x="-82.47" y="-233.22" z="0.00" pitch="0.0" roll="0.0" yaw="-178.9"/>
    <waypoint x="-179.34" y="-233.58" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-233.30" y="-178.07" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-233.31" y="-88.26" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-233.23" y="-30.77" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-232.98" y="50.66" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-232.86" y="154.17" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-202.88" y="233.07" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-124.92" y="204.17" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="-121.97" y="149.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="-69.63" y="117.74" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="31.85" y="118.35" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="89.26" y="117.62" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="177.33" y="117.65" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="236.24" y="152.52" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="219.55" y="235.00" z="0.00" pitch="0.0" roll="0.0" yaw="157.6"/>
    <waypoint x="152.55" y="236.99" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="69.79" y="237.20" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-31.26" y="236.98" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-61.49" y="179.56" z="2.17" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.61" y="92.40" z="6.50" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="12" town="Town03">
    <waypoint x="-1.46" y="58.87" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="-44.52" y="1.55" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-115.21" y="30.15" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-115.25" y="87.68" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-114.79" y="167.71" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="-152.06" y="236.29" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-234.68" y="219.88" z="0.00" pitch="0.0" roll="0.0" yaw="-110.9"/>
    <waypoint x="-236.36" y="152.95" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-236.40" y="69.91" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-236.73" y="-30.77" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-236.81" y="-88.26" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-186.13" y="-121.66" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="-150.74" y="-125.57" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="-87.24" y="-125.85" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-29.27" y="-122.25" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="5.64" y="-52.41" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="18.65" y="-17.75" z="0.00" pitch="0.0" roll="0.0" yaw="46.2"/>
    <waypoint x="50.83" y="-1.77" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="59.66" y="-1.78" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="13" town="Town03">
    <waypoint x="65.41" y="121.42" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-1.20" y="89.52" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="-17.75" y="18.65" z="0.00" pitch="0.0" roll="0.0" yaw="-136.2"/>
    <waypoint x="-53.30" y="4.96" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-92.98" y="1.08" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-174.41" y="1.40" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-233.06" y="31.42" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-232.83" y="89.14" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-177.56" y="114.26" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="-125.74" y="68.49" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-125.85" y="-24.90" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-122.77" y="-87.19" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-126.17" y="-180.70" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-154.52" y="-233.73" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-233.28" y="-202.89" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-201.85" y="-124.98" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="-89.79" y="-125.85" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-30.11" y="-125.75" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-4.27" y="-166.87" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="14" town="Town03">
    <waypoint x="125.28" y="190.64" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="178.57" y="233.42" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="232.90" y="178.58" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="200.25" y="124.82" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="153.32" y="120.97" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="89.31" y="121.12" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="31.90" y="121.85" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-5.01" y="52.54" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="-18.65" y="-17.75" z="0.00" pitch="0.0" roll="0.0" yaw="-46.2"/>
    <waypoint x="-4.35" y="-89.53" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-4.36" y="-177.88" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-32.15" y="-233.19" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-58.46" y="-157.93" z="3.46" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.33" y="-62.54" z="6.50" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.20" y="32.86" z="6.50" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.08" y="116.33" z="5.83" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="15" town="Town03">
    <waypoint x="169.44" y="233.44" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="233.05" y="202.03" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="232.69" y="88.68" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="232.98" y="30.83" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="233.16" y="-50.63" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="233.22" y="-154.09" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="203.08" y="-233.26" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="124.59" y="-201.38" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="124.39" y="-88.25" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="124.72" y="-31.13" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="125.19" y="49.91" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="125.46" y="150.04" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="125.42" y="159.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="16" town="Town03">
    <waypoint x="121.79" y="188.65" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="69.79" y="237.20" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-1.02" y="202.08" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="29.78" y="118.38" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="88.53" y="114.13" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="177.36" y="114.15" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="232.69" y="88.68" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="232.98" y="30.83" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="177.27" y="5.06" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="88.80" y="5.19" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="17.75" y="18.65" z="0.00" pitch="0.0" roll="0.0" yaw="136.2"/>
    <waypoint x="-51.54" y="4.98" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-153.79" y="4.67" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-233.06" y="31.42" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-232.83" y="89.14" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-177.56" y="114.26" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="-125.74" y="68.49" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-125.90" y="-31.99" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-145.19" y="-115.13" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-202.61" y="-117.97" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-236.80" y="-176.13" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-191.94" y="-237.01" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-180.18" y="-237.08" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
  </route>
  <route id="17" town="Town03">
    <waypoint x="6.29" y="-158.05" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="2.39" y="-70.45" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="18.21" y="-18.21" z="0.00" pitch="0.0" roll="0.0" yaw="43.8"/>
    <waypoint x="90.36" y="-5.31" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="114.01" y="-67.38" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="152.61" y="-121.26" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="236.68" y="-89.06" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="236.65" y="-31.41" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="180.88" y="1.55" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="121.62" y="38.25" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="89.31" y="121.12" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="31.90" y="121.85" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-53.21" y="121.48" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-154.45" y="124.46" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-236.33" y="89.15" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-236.56" y="31.44" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-179.71" y="-2.04" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="-126.03" y="-51.17" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-154.50" y="-115.02" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-233.32" y="-95.31" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-233.31" y="-92.77" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="18" town="Town03">
    <waypoint x="-65.07" y="-118.81" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-154.54" y="-118.52" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-236.82" y="-152.04" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-220.27" y="-234.86" z="0.00" pitch="0.0" roll="0.0" yaw="-21.4"/>
    <waypoint x="-153.33" y="-237.24" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-119.19" y="-178.16" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-119.29" y="-89.58" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-118.90" y="-32.04" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-169.41" y="1.34" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-233.06" y="31.42" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-232.83" y="89.14" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-177.56" y="114.26" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="-89.16" y="113.96" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="-4.63" y="97.33" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
  </route>
  <route id="19" town="Town03">
    <waypoint x="125.21" y="53.53" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="125.45" y="152.72" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="153.74" y="233.49" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="233.06" y="203.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="204.00" y="124.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="150.82" y="120.95" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="66.38" y="121.41" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="28.15" y="125.40" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-30.56" y="125.30" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-89.31" y="124.46" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-166.32" y="121.12" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-236.33" y="89.15" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-236.56" y="31.44" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-176.87" y="-5.57" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="-126.03" y="-51.17" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-153.52" y="-115.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-210.65" y="-117.87" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-236.78" y="-196.85" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-175.73" y="-237.10" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-89.54" y="-236.85" z="0.00" pitch="0.0" roll="0.0" yaw="1.1"/>
    <waypoint x="-79.98" y="-236.67" z="0.00" pitch="0.0" roll="0.0" yaw="1.1"/>
  </route>
</routes>
