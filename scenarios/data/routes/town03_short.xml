<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town03">
    <waypoint x="192.39" y="124.76" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="149.39" y="124.44" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="128.65" y="128.50" z="0.00" pitch="0.0" roll="0.0" yaw="133.5"/>
    <waypoint x="125.47" y="147.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="125.44" y="154.67" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="121.93" y="156.48" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="121.83" y="180.48" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="121.72" y="204.12" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="120.46" y="224.31" z="0.00" pitch="0.0" roll="0.0" yaw="111.8"/>
    <waypoint x="106.78" y="236.64" z="0.00" pitch="0.0" roll="0.0" yaw="165.2"/>
    <waypoint x="69.79" y="237.20" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="35.82" y="237.27" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="1.82" y="237.29" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-31.26" y="236.98" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-50.11" y="236.18" z="0.01" pitch="0.0" roll="0.0" yaw="-161.5"/>
    <waypoint x="-61.34" y="223.17" z="0.04" pitch="0.0" roll="0.0" yaw="-98.4"/>
    <waypoint x="-61.48" y="187.77" z="1.69" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="1" town="Town03">
    <waypoint x="-67.99" y="1.32" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-86.99" y="1.14" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-88.05" y="4.62" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-121.05" y="4.40" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-153.79" y="4.67" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-185.05" y="5.02" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-216.04" y="5.36" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-229.81" y="10.20" z="0.00" pitch="0.0" roll="0.0" yaw="135.3"/>
    <waypoint x="-233.09" y="24.31" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-233.08" y="26.81" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
  </route>
  <route id="2" town="Town03">
    <waypoint x="30.16" y="233.78" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="59.16" y="233.72" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="86.97" y="233.66" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="118.16" y="233.59" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="148.16" y="233.51" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="178.57" y="233.42" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="212.16" y="233.21" z="0.00" pitch="0.0" roll="0.0" yaw="-6.4"/>
    <waypoint x="227.01" y="225.75" z="0.00" pitch="0.0" roll="0.0" yaw="-47.6"/>
    <waypoint x="233.06" y="211.28" z="0.00" pitch="0.0" roll="0.0" yaw="-86.4"/>
    <waypoint x="232.90" y="178.58" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="232.68" y="142.28" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="225.66" y="127.18" z="0.00" pitch="0.0" roll="0.0" yaw="-151.8"/>
    <waypoint x="208.52" y="124.88" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
  </route>
  <route id="3" town="Town03">
    <waypoint x="120.91" y="-163.07" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="120.84" y="-149.07" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="124.34" y="-147.51" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="126.98" y="-129.18" z="0.00" pitch="0.0" roll="0.0" yaw="50.5"/>
    <waypoint x="142.53" y="-124.68" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="176.91" y="-124.96" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="216.52" y="-125.28" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="233.10" y="-135.51" z="0.00" pitch="0.0" roll="0.0" yaw="-78.1"/>
    <waypoint x="233.22" y="-154.09" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="233.23" y="-187.51" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="230.91" y="-220.15" z="0.00" pitch="0.0" roll="0.0" yaw="-115.2"/>
    <waypoint x="218.78" y="-231.53" z="0.00" pitch="0.0" roll="0.0" yaw="-158.7"/>
    <waypoint x="203.08" y="-233.26" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="164.01" y="-233.27" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="127.01" y="-233.28" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="89.39" y="-233.38" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="80.79" y="-233.40" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
  </route>
  <route id="4" town="Town03">
    <waypoint x="-49.50" y="5.00" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-86.50" y="4.64" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-88.01" y="1.13" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-103.01" y="0.98" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-116.32" y="-4.99" z="0.00" pitch="0.0" roll="0.0" yaw="-134.9"/>
    <waypoint x="-122.31" y="-19.29" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-122.40" y="-33.26" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-122.57" y="-57.29" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-126.08" y="-58.41" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-126.31" y="-93.26" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-126.44" y="-120.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-126.36" y="-146.40" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-122.85" y="-148.17" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-122.68" y="-178.92" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-122.47" y="-218.17" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-119.64" y="-227.59" z="0.00" pitch="0.0" roll="0.0" yaw="-58.1"/>
    <waypoint x="-113.37" y="-233.97" z="0.00" pitch="0.0" roll="0.0" yaw="-33.1"/>
    <waypoint x="-94.73" y="-236.95" z="0.00" pitch="0.0" roll="0.0" yaw="1.1"/>
    <waypoint x="-90.36" y="-236.87" z="0.00" pitch="0.0" roll="0.0" yaw="1.1"/>
  </route>
  <route id="5" town="Town03">
    <waypoint x="236.67" y="-59.52" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="236.56" y="-15.52" z="0.00" pitch="0.0" roll="0.0" yaw="96.9"/>
    <waypoint x="222.12" y="0.91" z="0.00" pitch="0.0" roll="0.0" yaw="165.1"/>
    <waypoint x="201.35" y="1.51" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="163.18" y="1.58" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="126.18" y="1.65" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="88.79" y="1.69" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="50.18" y="1.73" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="30.61" y="3.85" z="0.00" pitch="0.0" roll="0.0" yaw="148.4"/>
    <waypoint x="18.21" y="18.21" z="0.00" pitch="0.0" roll="0.0" yaw="133.8"/>
    <waypoint x="4.56" y="29.67" z="0.00" pitch="0.0" roll="0.0" yaw="127.7"/>
    <waypoint x="1.94" y="46.05" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="2.23" y="80.77" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
  </route>
  <route id="6" town="Town03">
    <waypoint x="124.62" y="-208.54" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="124.51" y="-183.54" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="124.39" y="-158.54" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="120.88" y="-157.53" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="120.85" y="-149.63" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="118.88" y="-128.85" z="0.00" pitch="0.0" roll="0.0" yaw="118.1"/>
    <waypoint x="111.57" y="-120.78" z="0.00" pitch="0.0" roll="0.0" yaw="144.9"/>
    <waypoint x="103.23" y="-117.69" z="0.00" pitch="0.0" roll="0.0" yaw="178.2"/>
    <waypoint x="63.69" y="-118.06" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="33.23" y="-118.37" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="31.40" y="-114.89" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="19.41" y="-115.01" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="9.61" y="-110.97" z="0.00" pitch="0.0" roll="0.0" yaw="133.8"/>
    <waypoint x="6.15" y="-89.38" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="5.63" y="-51.86" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="6.96" y="-32.17" z="0.00" pitch="0.0" roll="0.0" yaw="54.9"/>
    <waypoint x="20.68" y="-20.68" z="0.00" pitch="0.0" roll="0.0" yaw="43.8"/>
    <waypoint x="29.13" y="-9.56" z="0.00" pitch="0.0" roll="0.0" yaw="47.0"/>
    <waypoint x="40.77" y="-5.26" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="67.73" y="-5.29" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="7" town="Town03">
    <waypoint x="2.48" y="199.87" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-2.64" y="230.51" z="0.00" pitch="0.0" roll="0.0" yaw="131.8"/>
    <waypoint x="-31.26" y="236.98" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-51.47" y="235.65" z="0.01" pitch="0.0" roll="0.0" yaw="-153.5"/>
    <waypoint x="-61.44" y="219.71" z="0.08" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.49" y="182.19" z="2.01" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.53" y="150.71" z="3.84" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.58" y="119.71" z="5.64" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.62" y="89.63" z="6.50" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.66" y="57.71" z="6.50" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.70" y="26.71" z="6.50" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.74" y="-2.94" z="6.50" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.79" y="-37.66" z="6.50" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="8" town="Town03">
    <waypoint x="38.19" y="-121.82" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="73.19" y="-121.46" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="108.01" y="-119.91" z="0.00" pitch="0.0" roll="0.0" yaw="22.0"/>
    <waypoint x="120.01" y="-107.14" z="0.00" pitch="0.0" roll="0.0" yaw="71.6"/>
    <waypoint x="120.87" y="-90.26" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="120.97" y="-73.24" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="124.48" y="-71.78" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="124.71" y="-31.78" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="126.15" y="-12.02" z="0.00" pitch="0.0" roll="0.0" yaw="58.4"/>
    <waypoint x="134.64" y="-5.52" z="0.00" pitch="0.0" roll="0.0" yaw="10.5"/>
    <waypoint x="143.64" y="-5.38" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="175.63" y="-5.44" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="177.14" y="-1.94" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="202.17" y="-1.99" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="228.27" y="1.75" z="0.00" pitch="0.0" roll="0.0" yaw="36.5"/>
    <waypoint x="236.14" y="13.02" z="0.00" pitch="0.0" roll="0.0" yaw="74.9"/>
    <waypoint x="236.51" y="25.12" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="9" town="Town03">
    <waypoint x="-190.85" y="117.94" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="-178.85" y="117.78" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="-177.02" y="114.26" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="-141.03" y="113.78" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="-126.14" y="104.65" z="0.00" pitch="0.0" roll="0.0" yaw="-73.4"/>
    <waypoint x="-125.75" y="87.67" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-125.73" y="58.69" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-125.71" y="30.14" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-125.76" y="-11.31" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-126.03" y="-51.17" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-126.33" y="-95.31" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-133.80" y="-114.29" z="0.00" pitch="0.0" roll="0.0" yaw="-153.5"/>
    <waypoint x="-154.50" y="-115.02" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-185.65" y="-114.66" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-216.65" y="-114.30" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-230.98" y="-108.44" z="0.00" pitch="0.0" roll="0.0" yaw="131.2"/>
    <waypoint x="-233.32" y="-94.24" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-233.31" y="-90.64" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="10" town="Town03">
    <waypoint x="-61.83" y="124.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-92.83" y="124.41" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-123.83" y="124.13" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-153.78" y="124.45" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-187.82" y="124.90" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-221.76" y="125.90" z="0.00" pitch="0.0" roll="0.0" yaw="162.9"/>
    <waypoint x="-232.79" y="138.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-232.86" y="154.17" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-233.02" y="187.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-230.82" y="219.95" z="0.00" pitch="0.0" roll="0.0" yaw="64.5"/>
    <waypoint x="-218.73" y="231.36" z="0.00" pitch="0.0" roll="0.0" yaw="23.4"/>
    <waypoint x="-202.88" y="233.07" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-167.96" y="232.88" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-133.05" y="232.08" z="0.00" pitch="0.0" roll="0.0" yaw="-26.4"/>
    <waypoint x="-124.95" y="201.22" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="-125.30" y="166.14" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
  </route>
  <route id="11" town="Town03">
    <waypoint x="48.89" y="-5.27" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="91.89" y="-5.31" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="112.10" y="-10.58" z="0.00" pitch="0.0" roll="0.0" yaw="-54.7"/>
    <waypoint x="114.22" y="-31.07" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="114.05" y="-60.08" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="113.89" y="-88.19" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="113.76" y="-131.08" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="113.96" y="-173.27" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="114.01" y="-185.08" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="117.52" y="-186.75" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="119.55" y="-225.43" z="0.00" pitch="0.0" roll="0.0" yaw="-62.1"/>
    <waypoint x="135.12" y="-236.74" z="0.00" pitch="0.0" roll="0.0" yaw="-2.4"/>
    <waypoint x="152.75" y="-236.77" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="194.12" y="-236.76" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="214.10" y="-236.44" z="0.00" pitch="0.0" roll="0.0" yaw="9.9"/>
    <waypoint x="231.50" y="-225.90" z="0.00" pitch="0.0" roll="0.0" yaw="53.4"/>
  </route>
  <route id="12" town="Town03">
    <waypoint x="5.83" y="93.46" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="11.05" y="112.74" z="0.00" pitch="0.0" roll="0.0" yaw="38.8"/>
    <waypoint x="30.52" y="114.87" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="70.08" y="114.36" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="106.46" y="113.43" z="0.00" pitch="0.0" roll="0.0" yaw="-17.3"/>
    <waypoint x="113.29" y="107.82" z="0.00" pitch="0.0" roll="0.0" yaw="-59.1"/>
    <waypoint x="114.98" y="99.16" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="114.88" y="82.07" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="13" town="Town03">
    <waypoint x="-206.13" y="-233.42" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-233.23" y="-211.56" z="0.00" pitch="0.0" roll="0.0" yaw="94.6"/>
    <waypoint x="-233.30" y="-173.75" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-233.34" y="-130.56" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-233.31" y="-88.26" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-233.27" y="-58.56" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-233.23" y="-30.77" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-233.14" y="10.44" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-232.98" y="50.66" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-232.85" y="84.44" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-232.74" y="118.44" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-232.85" y="152.11" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-233.00" y="183.13" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="14" town="Town03">
    <waypoint x="236.69" y="-92.38" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="236.67" y="-62.38" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="236.65" y="-33.56" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="236.58" y="9.62" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="236.38" y="50.13" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="236.22" y="84.62" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="236.09" y="118.62" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="236.24" y="151.73" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="236.46" y="187.62" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="232.74" y="223.90" z="0.00" pitch="0.0" roll="0.0" yaw="121.0"/>
  </route>
  <route id="15" town="Town03">
    <waypoint x="194.15" y="1.53" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="159.15" y="1.59" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="125.28" y="-2.86" z="0.00" pitch="0.0" roll="0.0" yaw="-139.9"/>
    <waypoint x="117.79" y="-18.49" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="117.70" y="-34.07" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="117.45" y="-76.49" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="113.95" y="-77.55" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="113.88" y="-89.19" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="113.75" y="-122.55" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="113.88" y="-155.55" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="117.38" y="-156.75" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="117.42" y="-165.38" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="117.58" y="-198.75" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="123.04" y="-230.29" z="0.00" pitch="0.0" roll="0.0" yaw="-47.1"/>
    <waypoint x="138.12" y="-236.78" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="153.03" y="-236.77" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="183.12" y="-236.76" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="213.21" y="-236.56" z="0.00" pitch="0.0" roll="0.0" yaw="7.6"/>
  </route>
  <route id="16" town="Town03">
    <waypoint x="-122.59" y="-195.88" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-118.65" y="-228.98" z="0.00" pitch="0.0" roll="0.0" yaw="-52.8"/>
    <waypoint x="-104.34" y="-237.12" z="0.00" pitch="0.0" roll="0.0" yaw="-1.4"/>
    <waypoint x="-88.19" y="-236.83" z="0.00" pitch="0.0" roll="0.0" yaw="1.1"/>
    <waypoint x="-69.39" y="-236.03" z="0.01" pitch="0.0" roll="0.0" yaw="19.5"/>
    <waypoint x="-58.55" y="-221.87" z="0.05" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.50" y="-184.39" z="1.92" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.43" y="-139.87" z="4.51" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.37" y="-95.94" z="6.50" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.36" y="-84.89" z="6.50" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="17" town="Town03">
    <waypoint x="-115.22" y="40.38" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-115.25" y="78.38" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-115.25" y="115.38" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-114.94" y="152.31" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="-114.60" y="186.38" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="-114.01" y="220.36" z="0.00" pitch="0.0" roll="0.0" yaw="79.5"/>
    <waypoint x="-103.72" y="232.69" z="0.00" pitch="0.0" roll="0.0" yaw="4.5"/>
    <waypoint x="-87.75" y="232.90" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-66.32" y="230.57" z="0.02" pitch="0.0" roll="0.0" yaw="-39.2"/>
    <waypoint x="-61.45" y="211.17" z="0.36" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.51" y="169.95" z="2.72" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.52" y="160.56" z="3.27" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="18" town="Town03">
    <waypoint x="44.64" y="-233.51" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="5.64" y="-233.60" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-32.15" y="-233.19" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-49.35" y="-232.87" z="0.00" pitch="0.0" roll="0.0" yaw="167.5"/>
    <waypoint x="-58.55" y="-221.36" z="0.06" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.50" y="-188.36" z="1.69" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.46" y="-156.47" z="3.54" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.42" y="-126.36" z="5.29" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.37" y="-95.38" z="6.50" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="19" town="Town03">
    <waypoint x="5.64" y="-52.06" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="6.35" y="-33.21" z="0.00" pitch="0.0" roll="0.0" yaw="65.3"/>
    <waypoint x="19.92" y="-21.42" z="0.00" pitch="0.0" roll="0.0" yaw="43.8"/>
    <waypoint x="20.53" y="-20.83" z="0.00" pitch="0.0" roll="0.0" yaw="43.8"/>
    <waypoint x="18.65" y="-17.75" z="0.00" pitch="0.0" roll="0.0" yaw="46.2"/>
    <waypoint x="32.27" y="-2.91" z="0.00" pitch="0.0" roll="0.0" yaw="23.7"/>
    <waypoint x="51.36" y="-1.77" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="94.09" y="-1.81" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="105.08" y="-1.67" z="0.00" pitch="0.0" roll="0.0" yaw="10.9"/>
    <waypoint x="114.73" y="3.30" z="0.00" pitch="0.0" roll="0.0" yaw="42.5"/>
    <waypoint x="120.80" y="12.33" z="0.00" pitch="0.0" roll="0.0" yaw="71.3"/>
    <waypoint x="121.54" y="23.14" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
  </route>
  <route id="20" town="Town03">
    <waypoint x="232.99" y="27.89" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="231.25" y="11.31" z="0.00" pitch="0.0" roll="0.0" yaw="-126.9"/>
    <waypoint x="217.17" y="4.98" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="185.17" y="5.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="153.20" y="5.10" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="139.17" y="5.13" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="132.32" y="6.10" z="0.00" pitch="0.0" roll="0.0" yaw="152.8"/>
    <waypoint x="127.06" y="10.61" z="0.00" pitch="0.0" roll="0.0" yaw="125.2"/>
    <waypoint x="125.12" y="37.30" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
  </route>
  <route id="21" town="Town03">
    <waypoint x="-34.84" y="125.24" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-62.84" y="124.84" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-88.39" y="124.47" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-128.83" y="124.15" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-166.83" y="124.62" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-168.00" y="121.14" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-178.48" y="121.28" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-219.99" y="121.64" z="0.00" pitch="0.0" roll="0.0" yaw="-169.3"/>
    <waypoint x="-235.32" y="108.56" z="0.00" pitch="0.0" roll="0.0" yaw="-109.3"/>
    <waypoint x="-236.33" y="89.15" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-236.45" y="59.67" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-236.56" y="31.44" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-236.70" y="-9.32" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-236.75" y="-49.08" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-236.79" y="-76.98" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
</routes>
