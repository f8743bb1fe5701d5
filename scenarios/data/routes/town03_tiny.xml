<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town03">
    <waypoint x="-126.27" y="-162.97" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-126.10" y="-193.97" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-127.10" y="-224.82" z="0.00" pitch="0.0" roll="0.0" yaw="-112.4"/>
    <waypoint x="-138.86" y="-233.82" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-152.52" y="-233.74" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-183.74" y="-233.56" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
  </route>
  <route id="1" town="Town03">
    <waypoint x="-122.72" y="-172.66" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-122.47" y="-217.66" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-118.78" y="-228.80" z="0.00" pitch="0.0" roll="0.0" yaw="-52.8"/>
    <waypoint x="-110.34" y="-235.69" z="0.00" pitch="0.0" roll="0.0" yaw="-24.7"/>
    <waypoint x="-88.19" y="-236.83" z="0.00" pitch="0.0" roll="0.0" yaw="1.1"/>
    <waypoint x="-77.28" y="-236.62" z="0.00" pitch="0.0" roll="0.0" yaw="1.1"/>
  </route>
  <route id="2" town="Town03">
    <waypoint x="-190.42" y="-237.02" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-158.42" y="-237.21" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-127.28" y="-233.62" z="0.00" pitch="0.0" roll="0.0" yaw="36.4"/>
    <waypoint x="-119.03" y="-220.41" z="0.00" pitch="0.0" roll="0.0" yaw="83.2"/>
    <waypoint x="-119.04" y="-205.08" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-119.29" y="-159.62" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="3" town="Town03">
    <waypoint x="-197.30" y="-236.97" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-160.30" y="-237.20" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-124.30" y="-237.35" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-88.19" y="-236.83" z="0.00" pitch="0.0" roll="0.0" yaw="1.1"/>
    <waypoint x="-77.28" y="-236.62" z="0.00" pitch="0.0" roll="0.0" yaw="1.1"/>
  </route>
  <route id="4" town="Town03">
    <waypoint x="-77.35" y="-233.12" z="0.00" pitch="0.0" roll="0.0" yaw="-178.9"/>
    <waypoint x="-98.35" y="-233.52" z="0.00" pitch="0.0" roll="0.0" yaw="-178.9"/>
    <waypoint x="-108.97" y="-231.94" z="0.00" pitch="0.0" roll="0.0" yaw="142.4"/>
    <waypoint x="-114.25" y="-224.79" z="0.00" pitch="0.0" roll="0.0" yaw="111.0"/>
    <waypoint x="-115.65" y="-184.86" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-115.81" y="-155.57" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="5" town="Town03">
    <waypoint x="-77.35" y="-233.12" z="0.00" pitch="0.0" roll="0.0" yaw="-178.9"/>
    <waypoint x="-116.34" y="-233.80" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-154.29" y="-233.73" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-190.84" y="-233.51" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
  </route>
  <route id="6" town="Town03">
    <waypoint x="67.19" y="-233.44" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="23.19" y="-233.58" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="11.71" y="-231.49" z="0.00" pitch="0.0" roll="0.0" yaw="138.3"/>
    <waypoint x="6.48" y="-223.13" z="0.00" pitch="0.0" roll="0.0" yaw="106.5"/>
    <waypoint x="5.97" y="-201.74" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="6.24" y="-165.15" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
  </route>
  <route id="7" town="Town03">
    <waypoint x="73.65" y="-233.42" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="37.65" y="-233.53" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="2.65" y="-233.59" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-32.15" y="-233.19" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-43.29" y="-233.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
  </route>
  <route id="8" town="Town03">
    <waypoint x="-4.23" y="-161.11" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-4.47" y="-193.11" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-5.68" y="-223.98" z="0.00" pitch="0.0" roll="0.0" yaw="-110.2"/>
    <waypoint x="-17.18" y="-233.40" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-32.15" y="-233.19" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-43.29" y="-233.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
  </route>
  <route id="9" town="Town03">
    <waypoint x="-0.70" y="-157.67" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-0.97" y="-193.67" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="1.99" y="-227.99" z="0.00" pitch="0.0" roll="0.0" yaw="-56.3"/>
    <waypoint x="16.80" y="-237.09" z="0.00" pitch="0.0" roll="0.0" yaw="-2.3"/>
    <waypoint x="34.29" y="-237.04" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="71.25" y="-236.93" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
  </route>
  <route id="10" town="Town03">
    <waypoint x="-43.34" y="-236.54" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="-5.34" y="-237.04" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="31.99" y="-237.05" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="62.04" y="-236.96" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
  </route>
  <route id="11" town="Town03">
    <waypoint x="-43.34" y="-236.54" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="-11.43" y="-236.12" z="0.00" pitch="0.0" roll="0.0" yaw="18.3"/>
    <waypoint x="0.84" y="-224.95" z="0.00" pitch="0.0" roll="0.0" yaw="64.0"/>
    <waypoint x="2.41" y="-209.19" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="2.64" y="-178.31" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="2.73" y="-166.45" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
  </route>
  <route id="12" town="Town03">
    <waypoint x="50.29" y="-236.99" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="83.29" y="-236.89" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="100.29" y="-236.84" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="114.80" y="-231.40" z="0.00" pitch="0.0" roll="0.0" yaw="42.9"/>
    <waypoint x="121.16" y="-216.27" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="121.09" y="-201.56" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="120.92" y="-165.68" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="13" town="Town03">
    <waypoint x="46.88" y="-237.01" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="81.88" y="-236.90" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="115.88" y="-236.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="150.15" y="-236.77" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="173.88" y="-236.77" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="195.92" y="-236.76" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="14" town="Town03">
    <waypoint x="113.93" y="-167.21" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="114.14" y="-212.21" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="107.21" y="-231.97" z="0.00" pitch="0.0" roll="0.0" yaw="-148.0"/>
    <waypoint x="85.61" y="-233.39" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="48.46" y="-233.50" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
  </route>
  <route id="15" town="Town03">
    <waypoint x="117.37" y="-154.75" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="117.53" y="-189.75" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="119.11" y="-224.53" z="0.00" pitch="0.0" roll="0.0" yaw="-65.1"/>
    <waypoint x="132.17" y="-236.19" z="0.00" pitch="0.0" roll="0.0" yaw="-18.3"/>
    <waypoint x="149.60" y="-236.77" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="192.63" y="-236.76" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="16" town="Town03">
    <waypoint x="192.75" y="-233.26" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="156.75" y="-233.27" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="120.75" y="-233.29" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="85.85" y="-233.39" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="49.45" y="-233.50" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
  </route>
  <route id="17" town="Town03">
    <waypoint x="188.85" y="-233.26" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="144.85" y="-233.28" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="133.89" y="-232.94" z="0.00" pitch="0.0" roll="0.0" yaw="160.8"/>
    <waypoint x="126.35" y="-225.33" z="0.00" pitch="0.0" roll="0.0" yaw="115.5"/>
    <waypoint x="124.60" y="-204.12" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="124.49" y="-180.59" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="124.38" y="-157.17" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="18" town="Town03">
    <waypoint x="-157.83" y="-114.99" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-189.83" y="-114.61" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-220.81" y="-114.05" z="0.00" pitch="0.0" roll="0.0" yaw="169.2"/>
    <waypoint x="-233.03" y="-104.84" z="0.00" pitch="0.0" roll="0.0" yaw="109.1"/>
    <waypoint x="-233.31" y="-89.46" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-233.25" y="-47.56" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="19" town="Town03">
    <waypoint x="-173.50" y="-118.30" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-218.50" y="-117.78" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-235.87" y="-130.94" z="0.00" pitch="0.0" roll="0.0" yaw="-112.5"/>
    <waypoint x="-236.82" y="-151.86" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-236.79" y="-184.93" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="20" town="Town03">
    <waypoint x="-236.76" y="-54.67" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-236.80" y="-85.67" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-231.82" y="-114.36" z="0.00" pitch="0.0" roll="0.0" yaw="-47.7"/>
    <waypoint x="-217.93" y="-121.29" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="-203.84" y="-121.45" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="-178.94" y="-121.74" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="-154.89" y="-122.02" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
  </route>
  <route id="21" town="Town03">
    <waypoint x="-236.74" y="-39.32" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-236.79" y="-76.32" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-236.84" y="-113.32" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-236.82" y="-150.48" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-236.80" y="-175.32" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-236.78" y="-198.66" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="22" town="Town03">
    <waypoint x="-233.29" y="-190.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-233.33" y="-145.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-232.79" y="-133.17" z="0.00" pitch="0.0" roll="0.0" yaw="70.5"/>
    <waypoint x="-224.75" y="-126.07" z="0.00" pitch="0.0" roll="0.0" yaw="22.1"/>
    <waypoint x="-202.75" y="-124.97" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="-169.99" y="-125.34" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
  </route>
  <route id="23" town="Town03">
    <waypoint x="-233.29" y="-192.84" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-233.32" y="-157.84" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-233.34" y="-122.84" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-233.31" y="-88.45" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-233.28" y="-64.84" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-233.24" y="-41.50" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="24" town="Town03">
    <waypoint x="-185.69" y="-125.16" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="-153.69" y="-125.53" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="-121.69" y="-125.85" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="-90.87" y="-125.86" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-46.52" y="-125.78" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="25" town="Town03">
    <waypoint x="-195.41" y="-125.05" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="-164.41" y="-125.41" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="-134.51" y="-126.45" z="0.00" pitch="0.0" roll="0.0" yaw="-22.4"/>
    <waypoint x="-126.40" y="-139.03" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-126.32" y="-153.23" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-126.14" y="-186.34" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="26" town="Town03">
    <waypoint x="-192.64" y="-121.58" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="-157.64" y="-121.99" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="-123.64" y="-122.34" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-89.34" y="-122.35" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-58.11" y="-122.30" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="27" town="Town03">
    <waypoint x="-184.06" y="-121.68" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="-153.06" y="-122.04" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="-137.06" y="-122.20" z="0.00" pitch="0.0" roll="0.0" yaw="1.7"/>
    <waypoint x="-124.21" y="-115.22" z="0.00" pitch="0.0" roll="0.0" yaw="49.1"/>
    <waypoint x="-119.27" y="-86.69" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-119.01" y="-49.26" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
  </route>
  <route id="28" town="Town03">
    <waypoint x="-58.24" y="-115.30" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-90.24" y="-115.36" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-122.24" y="-115.35" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-153.18" y="-115.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-184.68" y="-114.67" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
  </route>
  <route id="29" town="Town03">
    <waypoint x="-51.51" y="-115.29" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-95.51" y="-115.36" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-107.46" y="-114.90" z="0.00" pitch="0.0" roll="0.0" yaw="163.2"/>
    <waypoint x="-115.19" y="-107.50" z="0.00" pitch="0.0" roll="0.0" yaw="111.9"/>
    <waypoint x="-115.77" y="-86.99" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-115.52" y="-50.39" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
  </route>
  <route id="30" town="Town03">
    <waypoint x="-48.44" y="-118.78" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-83.44" y="-118.84" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-118.44" y="-118.87" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-152.37" y="-118.55" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-176.44" y="-118.27" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-200.56" y="-117.99" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
  </route>
  <route id="31" town="Town03">
    <waypoint x="-42.97" y="-118.77" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-77.97" y="-118.83" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-112.52" y="-121.25" z="0.00" pitch="0.0" roll="0.0" yaw="-149.4"/>
    <waypoint x="-122.78" y="-135.38" z="0.00" pitch="0.0" roll="0.0" yaw="-96.5"/>
    <waypoint x="-122.83" y="-151.85" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-122.70" y="-175.37" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-122.56" y="-200.27" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="32" town="Town03">
    <waypoint x="-115.56" y="-200.46" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-115.74" y="-167.46" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-115.47" y="-134.51" z="0.00" pitch="0.0" roll="0.0" yaw="73.6"/>
    <waypoint x="-102.30" y="-125.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-87.52" y="-125.85" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-50.86" y="-125.79" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="33" town="Town03">
    <waypoint x="-115.59" y="-196.14" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-115.78" y="-160.14" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-115.95" y="-125.14" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-115.79" y="-89.73" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-115.63" y="-66.14" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-115.47" y="-42.38" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
  </route>
  <route id="34" town="Town03">
    <waypoint x="-119.09" y="-195.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-119.27" y="-161.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-122.24" y="-128.57" z="0.00" pitch="0.0" roll="0.0" yaw="123.0"/>
    <waypoint x="-135.69" y="-118.91" z="0.00" pitch="0.0" roll="0.0" yaw="168.6"/>
    <waypoint x="-151.65" y="-118.56" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-196.24" y="-118.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
  </route>
  <route id="35" town="Town03">
    <waypoint x="-119.12" y="-189.83" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-119.31" y="-155.83" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-119.45" y="-121.83" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-119.28" y="-89.11" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-119.08" y="-58.94" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
  </route>
  <route id="36" town="Town03">
    <waypoint x="-125.98" y="-44.04" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-126.20" y="-76.04" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-126.94" y="-106.97" z="0.00" pitch="0.0" roll="0.0" yaw="-112.6"/>
    <waypoint x="-139.39" y="-115.20" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-154.74" y="-115.02" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-190.92" y="-114.60" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
  </route>
  <route id="37" town="Town03">
    <waypoint x="-125.97" y="-42.95" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-126.22" y="-79.95" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-126.44" y="-116.95" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-126.32" y="-152.79" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-126.15" y="-184.61" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="38" town="Town03">
    <waypoint x="-122.49" y="-46.51" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-122.72" y="-79.51" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-120.50" y="-112.06" z="0.00" pitch="0.0" roll="0.0" yaw="-59.0"/>
    <waypoint x="-107.34" y="-122.10" z="0.00" pitch="0.0" roll="0.0" yaw="-11.3"/>
    <waypoint x="-91.31" y="-122.36" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-49.12" y="-122.28" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="39" town="Town03">
    <waypoint x="-122.51" y="-49.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-122.75" y="-84.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-122.94" y="-119.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-122.82" y="-152.84" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-122.65" y="-184.86" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="40" town="Town03">
    <waypoint x="-76.31" y="-125.83" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-39.31" y="-125.77" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-2.31" y="-125.68" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="33.44" y="-125.37" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="65.13" y="-125.04" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
  </route>
  <route id="41" town="Town03">
    <waypoint x="-78.33" y="-125.83" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-45.33" y="-125.78" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-13.35" y="-125.95" z="0.00" pitch="0.0" roll="0.0" yaw="-10.6"/>
    <waypoint x="-4.06" y="-138.59" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-4.17" y="-153.50" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-4.43" y="-188.29" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="42" town="Town03">
    <waypoint x="-66.96" y="-122.32" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-33.96" y="-122.26" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="0.04" y="-122.17" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="32.20" y="-121.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="56.04" y="-121.64" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="78.97" y="-121.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
  </route>
  <route id="43" town="Town03">
    <waypoint x="-74.62" y="-122.33" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-39.62" y="-122.27" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-5.48" y="-118.53" z="0.00" pitch="0.0" roll="0.0" yaw="36.9"/>
    <waypoint x="2.84" y="-103.31" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="2.61" y="-86.81" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="2.11" y="-50.45" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
  </route>
  <route id="44" town="Town03">
    <waypoint x="72.37" y="-114.47" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="37.37" y="-114.83" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="2.37" y="-115.15" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-31.73" y="-115.25" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-66.39" y="-115.31" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="45" town="Town03">
    <waypoint x="78.46" y="-114.41" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="46.46" y="-114.74" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="15.49" y="-114.70" z="0.00" pitch="0.0" roll="0.0" yaw="163.9"/>
    <waypoint x="6.33" y="-102.91" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="6.13" y="-88.29" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="5.70" y="-56.54" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
  </route>
  <route id="46" town="Town03">
    <waypoint x="64.90" y="-118.05" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="32.90" y="-118.37" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="0.90" y="-118.66" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-31.46" y="-118.75" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-65.32" y="-118.81" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="47" town="Town03">
    <waypoint x="70.86" y="-117.99" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="38.86" y="-118.31" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="7.78" y="-122.43" z="0.00" pitch="0.0" roll="0.0" yaw="-141.9"/>
    <waypoint x="-0.54" y="-136.67" z="0.00" pitch="0.0" roll="0.0" yaw="-92.8"/>
    <waypoint x="-0.66" y="-151.41" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-0.84" y="-175.67" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-1.01" y="-198.77" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="48" town="Town03">
    <waypoint x="5.97" y="-201.27" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="6.21" y="-169.27" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="6.45" y="-137.27" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="17.04" y="-125.59" z="0.00" pitch="0.0" roll="0.0" yaw="4.2"/>
    <waypoint x="31.64" y="-125.39" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="75.47" y="-124.94" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
  </route>
  <route id="49" town="Town03">
    <waypoint x="5.98" y="-199.22" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="6.26" y="-162.22" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="6.50" y="-125.22" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="6.13" y="-87.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="5.68" y="-55.31" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
  </route>
  <route id="50" town="Town03">
    <waypoint x="2.52" y="-193.97" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="2.78" y="-159.97" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-0.90" y="-126.88" z="0.00" pitch="0.0" roll="0.0" yaw="126.3"/>
    <waypoint x="-16.20" y="-118.73" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-31.95" y="-118.75" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-67.27" y="-118.82" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="51" town="Town03">
    <waypoint x="2.53" y="-192.58" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="2.80" y="-157.58" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="2.99" y="-122.58" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="2.62" y="-87.50" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="2.15" y="-53.22" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
  </route>
  <route id="52" town="Town03">
    <waypoint x="-4.96" y="-45.52" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-4.53" y="-76.52" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-4.53" y="-106.48" z="0.00" pitch="0.0" roll="0.0" yaw="-106.1"/>
    <waypoint x="-16.57" y="-115.23" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-30.37" y="-115.25" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-60.94" y="-115.30" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="53" town="Town03">
    <waypoint x="-4.81" y="-56.09" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-4.37" y="-88.09" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-4.01" y="-120.08" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-4.16" y="-151.31" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-4.33" y="-175.08" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-4.51" y="-198.31" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="54" town="Town03">
    <waypoint x="-1.31" y="-56.27" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-0.88" y="-87.27" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="4.89" y="-115.73" z="0.00" pitch="0.0" roll="0.0" yaw="-46.6"/>
    <waypoint x="19.05" y="-122.02" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="33.48" y="-121.87" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="65.39" y="-121.54" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
  </route>
  <route id="55" town="Town03">
    <waypoint x="-1.29" y="-57.72" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-0.85" y="-89.72" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-0.51" y="-120.71" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-0.66" y="-151.84" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-0.85" y="-176.71" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-1.03" y="-201.39" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="56" town="Town03">
    <waypoint x="42.06" y="-125.28" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="79.06" y="-124.90" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="115.06" y="-124.58" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="151.46" y="-124.75" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="184.62" y="-125.02" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
  </route>
  <route id="57" town="Town03">
    <waypoint x="49.71" y="-125.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="92.71" y="-124.76" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="103.70" y="-124.76" z="0.00" pitch="0.0" roll="0.0" yaw="-10.1"/>
    <waypoint x="112.33" y="-131.04" z="0.00" pitch="0.0" roll="0.0" yaw="-58.3"/>
    <waypoint x="113.86" y="-152.19" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="114.02" y="-186.45" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="58" town="Town03">
    <waypoint x="44.96" y="-121.75" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="79.96" y="-121.39" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="114.96" y="-121.08" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="149.94" y="-121.24" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="173.96" y="-121.44" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="197.41" y="-121.62" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
  </route>
  <route id="59" town="Town03">
    <waypoint x="54.93" y="-121.65" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="85.93" y="-121.33" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="101.93" y="-121.17" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="115.11" y="-114.92" z="0.00" pitch="0.0" roll="0.0" yaw="45.1"/>
    <waypoint x="120.90" y="-86.49" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="121.09" y="-52.68" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
  </route>
  <route id="60" town="Town03">
    <waypoint x="188.21" y="-114.55" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="153.21" y="-114.27" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="119.21" y="-114.07" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="85.30" y="-114.34" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="48.97" y="-114.71" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
  </route>
  <route id="61" town="Town03">
    <waypoint x="191.82" y="-114.58" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="160.82" y="-114.33" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="131.05" y="-112.84" z="0.00" pitch="0.0" roll="0.0" yaw="152.6"/>
    <waypoint x="124.32" y="-99.42" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="124.40" y="-85.89" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="124.61" y="-50.24" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
  </route>
  <route id="62" town="Town03">
    <waypoint x="188.37" y="-118.05" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="155.37" y="-117.79" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="122.37" y="-117.57" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="88.99" y="-117.80" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="46.77" y="-118.23" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
  </route>
  <route id="63" town="Town03">
    <waypoint x="183.92" y="-118.02" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="152.92" y="-117.77" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="136.92" y="-117.64" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="123.46" y="-123.16" z="0.00" pitch="0.0" roll="0.0" yaw="-136.3"/>
    <waypoint x="117.29" y="-137.36" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="117.36" y="-152.85" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="117.53" y="-189.13" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="64" town="Town03">
    <waypoint x="124.59" y="-200.71" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="124.43" y="-167.71" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="124.35" y="-134.71" z="0.00" pitch="0.0" roll="0.0" yaw="79.5"/>
    <waypoint x="136.33" y="-124.63" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="151.23" y="-124.75" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="183.70" y="-125.01" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
  </route>
  <route id="65" town="Town03">
    <waypoint x="124.51" y="-183.87" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="124.36" y="-151.87" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="124.25" y="-119.87" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="124.39" y="-88.31" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="124.53" y="-63.87" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="124.66" y="-41.00" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
  </route>
  <route id="66" town="Town03">
    <waypoint x="120.99" y="-180.87" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="120.78" y="-135.87" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="107.45" y="-118.62" z="0.00" pitch="0.0" roll="0.0" yaw="158.7"/>
    <waypoint x="85.12" y="-117.84" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="48.18" y="-118.22" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
  </route>
  <route id="67" town="Town03">
    <waypoint x="121.03" y="-187.91" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="120.87" y="-153.91" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="120.75" y="-120.91" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="120.89" y="-87.77" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="121.04" y="-61.91" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="121.18" y="-37.85" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
  </route>
  <route id="68" town="Town03">
    <waypoint x="114.12" y="-48.61" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="113.87" y="-91.61" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="109.28" y="-111.20" z="0.00" pitch="0.0" roll="0.0" yaw="-140.5"/>
    <waypoint x="88.76" y="-114.30" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="45.57" y="-114.74" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
  </route>
  <route id="69" town="Town03">
    <waypoint x="114.13" y="-46.94" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="113.92" y="-82.94" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="113.75" y="-117.94" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="113.86" y="-152.93" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="114.03" y="-189.43" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="70" town="Town03">
    <waypoint x="117.57" y="-56.24" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="117.31" y="-101.24" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="129.13" y="-119.51" z="0.00" pitch="0.0" roll="0.0" yaw="-25.2"/>
    <waypoint x="150.41" y="-121.25" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="175.87" y="-121.45" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="200.27" y="-121.65" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
  </route>
  <route id="71" town="Town03">
    <waypoint x="117.65" y="-42.47" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="117.44" y="-79.47" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="117.25" y="-116.47" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="117.36" y="-152.46" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="117.52" y="-187.57" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="72" town="Town03">
    <waypoint x="166.96" y="-124.88" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="209.96" y="-125.22" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="229.78" y="-129.98" z="0.00" pitch="0.0" roll="0.0" yaw="-40.8"/>
    <waypoint x="233.21" y="-150.31" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="233.23" y="-193.50" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="73" town="Town03">
    <waypoint x="168.25" y="-121.39" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="200.25" y="-121.65" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="229.92" y="-116.78" z="0.00" pitch="0.0" roll="0.0" yaw="41.2"/>
    <waypoint x="236.69" y="-102.84" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="236.68" y="-87.68" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="236.66" y="-54.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="74" town="Town03">
    <waypoint x="233.16" y="-58.21" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="233.19" y="-99.21" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="230.56" y="-109.49" z="0.00" pitch="0.0" roll="0.0" yaw="-131.8"/>
    <waypoint x="221.97" y="-114.35" z="0.00" pitch="0.0" roll="0.0" yaw="-166.7"/>
    <waypoint x="201.70" y="-114.66" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="166.30" y="-114.37" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
  </route>
  <route id="75" town="Town03">
    <waypoint x="233.16" y="-45.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="233.18" y="-80.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="233.20" y="-115.68" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="233.21" y="-150.14" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="233.23" y="-192.47" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="76" town="Town03">
    <waypoint x="236.73" y="-188.93" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="236.72" y="-156.93" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="232.38" y="-126.00" z="0.00" pitch="0.0" roll="0.0" yaw="130.2"/>
    <waypoint x="217.85" y="-118.29" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="203.30" y="-118.17" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="172.79" y="-117.93" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
  </route>
  <route id="77" town="Town03">
    <waypoint x="236.73" y="-196.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="236.72" y="-159.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="236.70" y="-123.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="236.68" y="-87.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="236.66" y="-52.38" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
  </route>
  <route id="78" town="Town03">
    <waypoint x="-169.38" y="4.84" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-211.38" y="5.30" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-230.73" y="11.16" z="0.00" pitch="0.0" roll="0.0" yaw="131.2"/>
    <waypoint x="-233.06" y="31.53" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-232.96" y="56.54" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-232.86" y="80.14" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
  </route>
  <route id="79" town="Town03">
    <waypoint x="-170.29" y="1.35" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-201.29" y="1.69" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-217.29" y="1.87" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-230.69" y="-3.83" z="0.00" pitch="0.0" roll="0.0" yaw="-136.5"/>
    <waypoint x="-236.71" y="-18.09" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-236.73" y="-32.61" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-236.78" y="-66.89" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="80" town="Town03">
    <waypoint x="-233.30" y="-79.98" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-233.25" y="-46.98" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-232.84" y="-14.02" z="0.00" pitch="0.0" roll="0.0" yaw="70.4"/>
    <waypoint x="-219.32" y="-5.14" z="0.00" pitch="0.0" roll="0.0" yaw="1.7"/>
    <waypoint x="-203.74" y="-5.28" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="-179.32" y="-5.55" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="-154.96" y="-5.81" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
  </route>
  <route id="81" town="Town03">
    <waypoint x="-233.28" y="-64.17" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-233.23" y="-31.17" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-233.17" y="1.83" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-233.05" y="33.97" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-232.90" y="70.47" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
  </route>
  <route id="82" town="Town03">
    <waypoint x="-236.37" y="79.32" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-236.51" y="44.32" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-234.67" y="9.65" z="0.00" pitch="0.0" roll="0.0" yaw="-62.7"/>
    <waypoint x="-221.05" y="-1.31" z="0.00" pitch="0.0" roll="0.0" yaw="-11.5"/>
    <waypoint x="-204.70" y="-1.77" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="-160.89" y="-2.25" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
  </route>
  <route id="83" town="Town03">
    <waypoint x="-236.40" y="71.81" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-236.53" y="37.81" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-236.66" y="3.81" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-236.73" y="-30.01" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-236.79" y="-74.14" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="84" town="Town03">
    <waypoint x="-187.09" y="-5.46" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="-145.09" y="-5.92" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="-134.16" y="-6.56" z="0.00" pitch="0.0" roll="0.0" yaw="-22.7"/>
    <waypoint x="-126.92" y="-13.14" z="0.00" pitch="0.0" roll="0.0" yaw="-63.5"/>
    <waypoint x="-125.91" y="-34.41" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-126.16" y="-70.43" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="85" town="Town03">
    <waypoint x="-196.19" y="-5.36" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="-159.19" y="-5.77" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="-122.19" y="-6.10" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-86.63" y="-5.86" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="-49.88" y="-5.50" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
  </route>
  <route id="86" town="Town03">
    <waypoint x="-187.31" y="-1.96" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="-155.31" y="-2.31" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="-125.59" y="2.37" z="0.00" pitch="0.0" roll="0.0" yaw="41.1"/>
    <waypoint x="-118.70" y="16.25" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-118.71" y="31.14" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-118.73" y="62.89" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="87" town="Town03">
    <waypoint x="-190.42" y="-1.93" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="-156.42" y="-2.30" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="-122.42" y="-2.60" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-88.07" y="-2.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="-55.51" y="-2.06" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
  </route>
  <route id="88" town="Town03">
    <waypoint x="-115.64" y="-68.25" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-115.42" y="-35.25" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-115.22" y="-2.25" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-115.21" y="29.76" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-115.24" y="75.73" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
  </route>
  <route id="89" town="Town03">
    <waypoint x="-115.61" y="-64.17" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-115.34" y="-23.17" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-113.73" y="-12.47" z="0.00" pitch="0.0" roll="0.0" yaw="58.6"/>
    <waypoint x="-106.09" y="-6.37" z="0.00" pitch="0.0" roll="0.0" yaw="17.0"/>
    <waypoint x="-87.59" y="-5.87" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="-53.71" y="-5.54" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
  </route>
  <route id="90" town="Town03">
    <waypoint x="-119.15" y="-69.63" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-118.93" y="-37.63" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-123.12" y="-6.69" z="0.00" pitch="0.0" roll="0.0" yaw="129.9"/>
    <waypoint x="-137.65" y="1.00" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-153.02" y="1.17" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-186.35" y="1.53" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
  </route>
  <route id="91" town="Town03">
    <waypoint x="-119.14" y="-68.07" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-118.92" y="-35.07" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-118.72" y="-2.07" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-118.71" y="31.33" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-118.73" y="63.66" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="92" town="Town03">
    <waypoint x="-125.75" y="76.93" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-125.72" y="44.93" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-126.15" y="12.98" z="0.00" pitch="0.0" roll="0.0" yaw="-106.9"/>
    <waypoint x="-139.39" y="4.52" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-153.96" y="4.68" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-190.22" y="5.07" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
  </route>
  <route id="93" town="Town03">
    <waypoint x="-125.74" y="75.33" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-125.72" y="39.33" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-125.70" y="4.33" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-125.89" y="-31.14" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-126.19" y="-74.79" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="94" town="Town03">
    <waypoint x="-122.24" y="74.33" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-122.22" y="38.33" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-122.21" y="2.33" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-122.40" y="-32.75" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-122.61" y="-63.73" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="95" town="Town03">
    <waypoint x="-122.23" y="62.02" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-122.20" y="17.02" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-110.13" y="-1.06" z="0.00" pitch="0.0" roll="0.0" yaw="-25.1"/>
    <waypoint x="-89.43" y="-2.39" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="-65.35" y="-2.15" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="-41.98" y="-1.93" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
  </route>
  <route id="96" town="Town03">
    <waypoint x="-46.47" y="5.03" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-81.47" y="4.69" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-116.47" y="4.40" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-151.96" y="4.65" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-182.21" y="4.98" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
  </route>
  <route id="97" town="Town03">
    <waypoint x="-47.10" y="5.02" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-78.10" y="4.72" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-107.94" y="5.45" z="0.00" pitch="0.0" roll="0.0" yaw="153.4"/>
    <waypoint x="-115.20" y="18.52" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-115.21" y="32.32" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-115.24" y="67.58" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="98" town="Town03">
    <waypoint x="-42.02" y="1.57" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-80.02" y="1.20" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-117.02" y="0.90" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-153.67" y="1.17" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-188.93" y="1.56" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
  </route>
  <route id="99" town="Town03">
    <waypoint x="-58.46" y="1.41" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-102.46" y="0.98" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-120.66" y="-10.99" z="0.00" pitch="0.0" roll="0.0" yaw="-114.8"/>
    <waypoint x="-122.39" y="-31.51" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-122.70" y="-76.93" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="100" town="Town03">
    <waypoint x="190.67" y="5.03" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="147.67" y="5.11" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="127.35" y="10.20" z="0.00" pitch="0.0" roll="0.0" yaw="129.1"/>
    <waypoint x="125.08" y="30.11" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="125.33" y="73.73" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
  </route>
  <route id="101" town="Town03">
    <waypoint x="188.46" y="5.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="154.46" y="5.10" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="119.46" y="5.16" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="86.38" y="5.20" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="51.05" y="5.23" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="102" town="Town03">
    <waypoint x="192.40" y="1.53" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="158.40" y="1.59" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="125.47" y="-2.70" z="0.00" pitch="0.0" roll="0.0" yaw="-139.9"/>
    <waypoint x="117.79" y="-18.24" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="117.70" y="-33.89" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="117.49" y="-70.85" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
  </route>
  <route id="103" town="Town03">
    <waypoint x="197.87" y="1.52" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="160.87" y="1.59" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="123.87" y="1.66" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="86.67" y="1.70" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="52.24" y="1.73" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="104" town="Town03">
    <waypoint x="124.47" y="-73.65" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="124.65" y="-42.65" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="126.22" y="-11.91" z="0.00" pitch="0.0" roll="0.0" yaw="58.4"/>
    <waypoint x="139.75" y="-5.37" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="153.38" y="-5.40" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="190.11" y="-5.47" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="105" town="Town03">
    <waypoint x="124.46" y="-75.83" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="124.67" y="-39.83" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="124.87" y="-4.83" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="125.07" y="29.73" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="125.32" y="71.42" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
  </route>
  <route id="106" town="Town03">
    <waypoint x="120.97" y="-73.18" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="121.18" y="-38.18" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="121.37" y="-4.18" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="121.57" y="29.88" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="121.82" y="72.25" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
  </route>
  <route id="107" town="Town03">
    <waypoint x="120.95" y="-77.00" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="121.15" y="-43.00" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="119.30" y="-9.35" z="0.00" pitch="0.0" roll="0.0" yaw="117.4"/>
    <waypoint x="105.55" y="1.43" z="0.00" pitch="0.0" roll="0.0" yaw="168.9"/>
    <waypoint x="89.69" y="1.69" z="0.00" pitch="0.0" roll="0.0" yaw="180.0"/>
    <waypoint x="47.36" y="1.73" z="0.00" pitch="0.0" roll="0.0" yaw="180.0"/>
  </route>
  <route id="108" town="Town03">
    <waypoint x="114.87" y="79.41" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="114.65" y="42.41" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="114.43" y="5.41" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="114.22" y="-31.11" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="114.08" y="-55.59" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="113.94" y="-78.91" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="109" town="Town03">
    <waypoint x="114.87" y="80.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="114.68" y="48.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="114.46" y="16.00" z="0.00" pitch="0.0" roll="0.0" yaw="-94.0"/>
    <waypoint x="104.07" y="5.24" z="0.00" pitch="0.0" roll="0.0" yaw="-176.3"/>
    <waypoint x="89.14" y="5.19" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="44.09" y="5.23" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="110" town="Town03">
    <waypoint x="118.32" y="70.79" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="118.12" y="37.79" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="122.25" y="5.83" z="0.00" pitch="0.0" roll="0.0" yaw="-49.9"/>
    <waypoint x="136.77" y="-1.87" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="153.07" y="-1.90" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="188.83" y="-1.96" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="111" town="Town03">
    <waypoint x="118.28" y="64.82" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="118.09" y="32.82" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="117.90" y="0.82" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="117.72" y="-30.18" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="117.47" y="-73.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="112" town="Town03">
    <waypoint x="41.99" y="-5.27" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="77.99" y="-5.30" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="113.99" y="-5.33" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="149.83" y="-5.39" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="193.29" y="-5.47" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="113" town="Town03">
    <waypoint x="43.09" y="-5.27" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="74.09" y="-5.29" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="105.07" y="-5.57" z="0.00" pitch="0.0" roll="0.0" yaw="-16.8"/>
    <waypoint x="114.30" y="-17.29" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="114.21" y="-32.38" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="114.02" y="-64.86" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
  </route>
  <route id="114" town="Town03">
    <waypoint x="43.71" y="-1.77" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="80.71" y="-1.80" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="116.71" y="-1.83" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="152.55" y="-1.90" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="186.78" y="-1.96" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="115" town="Town03">
    <waypoint x="49.32" y="-1.77" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="81.32" y="-1.80" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="112.57" y="1.57" z="0.00" pitch="0.0" roll="0.0" yaw="35.4"/>
    <waypoint x="121.45" y="15.48" z="0.00" pitch="0.0" roll="0.0" yaw="87.3"/>
    <waypoint x="121.58" y="30.71" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="121.72" y="54.48" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="121.85" y="77.22" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
  </route>
  <route id="116" town="Town03">
    <waypoint x="161.22" y="-5.41" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="192.22" y="-5.47" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="222.17" y="-6.07" z="0.00" pitch="0.0" roll="0.0" yaw="-16.8"/>
    <waypoint x="233.11" y="-16.45" z="0.00" pitch="0.0" roll="0.0" yaw="-85.9"/>
    <waypoint x="233.15" y="-30.83" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="233.18" y="-75.97" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="117" town="Town03">
    <waypoint x="165.26" y="-1.92" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="198.26" y="-1.98" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="229.89" y="3.10" z="0.00" pitch="0.0" roll="0.0" yaw="41.5"/>
    <waypoint x="236.54" y="18.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="236.46" y="33.68" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="236.28" y="71.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="118" town="Town03">
    <waypoint x="236.68" y="-78.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="236.66" y="-42.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="233.44" y="-7.67" z="0.00" pitch="0.0" roll="0.0" yaw="125.5"/>
    <waypoint x="218.64" y="1.47" z="0.00" pitch="0.0" roll="0.0" yaw="177.5"/>
    <waypoint x="201.22" y="1.51" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="164.71" y="1.58" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="119" town="Town03">
    <waypoint x="236.68" y="-79.07" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="236.65" y="-41.07" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="236.62" y="-4.07" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="236.47" y="32.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="236.30" y="66.77" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="120" town="Town03">
    <waypoint x="232.74" y="80.37" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="232.90" y="47.37" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="232.81" y="14.39" z="0.00" pitch="0.0" roll="0.0" yaw="-101.8"/>
    <waypoint x="219.64" y="5.05" z="0.00" pitch="0.0" roll="0.0" yaw="-173.5"/>
    <waypoint x="203.96" y="5.01" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="179.65" y="5.05" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="156.83" y="5.10" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="121" town="Town03">
    <waypoint x="232.74" y="78.85" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="232.93" y="40.85" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="233.10" y="2.85" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="233.15" y="-33.91" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="233.17" y="-70.24" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="122" town="Town03">
    <waypoint x="-172.06" y="124.69" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-213.06" y="125.23" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-231.57" y="132.76" z="0.00" pitch="0.0" roll="0.0" yaw="121.7"/>
    <waypoint x="-232.85" y="152.46" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-233.01" y="184.50" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
  </route>
  <route id="123" town="Town03">
    <waypoint x="-156.12" y="120.98" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-192.12" y="121.46" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-227.39" y="118.47" z="0.00" pitch="0.0" roll="0.0" yaw="-144.1"/>
    <waypoint x="-236.27" y="103.55" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-236.34" y="86.81" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-236.48" y="50.93" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
  </route>
  <route id="124" town="Town03">
    <waypoint x="-233.02" y="40.34" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-232.89" y="73.34" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-232.26" y="106.28" z="0.00" pitch="0.0" roll="0.0" yaw="70.3"/>
    <waypoint x="-218.48" y="114.79" z="0.00" pitch="0.0" roll="0.0" yaw="1.6"/>
    <waypoint x="-203.62" y="114.61" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="-179.49" y="114.29" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="-156.59" y="113.99" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
  </route>
  <route id="125" town="Town03">
    <waypoint x="-232.95" y="58.33" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-232.83" y="89.33" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-232.74" y="120.33" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-232.84" y="150.34" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-233.05" y="193.15" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
  </route>
  <route id="126" town="Town03">
    <waypoint x="-236.53" y="188.18" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-236.37" y="156.18" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-231.40" y="125.44" z="0.00" pitch="0.0" roll="0.0" yaw="-49.9"/>
    <waypoint x="-217.61" y="118.29" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="-202.96" y="118.10" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="-172.90" y="117.70" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
  </route>
  <route id="127" town="Town03">
    <waypoint x="-236.51" y="185.16" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-236.35" y="151.16" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-236.24" y="118.16" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-236.34" y="86.31" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-236.49" y="48.93" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
  </route>
  <route id="128" town="Town03">
    <waypoint x="-184.63" y="114.36" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="-151.63" y="113.92" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="-119.63" y="113.63" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-88.13" y="113.97" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="-55.66" y="114.44" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
  </route>
  <route id="129" town="Town03">
    <waypoint x="-191.67" y="114.45" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="-146.67" y="113.86" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="-134.72" y="113.32" z="0.00" pitch="0.0" roll="0.0" yaw="-17.2"/>
    <waypoint x="-126.73" y="106.19" z="0.00" pitch="0.0" roll="0.0" yaw="-63.4"/>
    <waypoint x="-125.75" y="85.44" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-125.72" y="50.01" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="130" town="Town03">
    <waypoint x="-185.41" y="117.87" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="-153.41" y="117.44" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="-121.41" y="117.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-89.66" y="117.45" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="-66.42" y="117.79" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="-42.93" y="118.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
  </route>
  <route id="131" town="Town03">
    <waypoint x="-195.30" y="118.00" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="-161.30" y="117.55" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="-127.95" y="120.28" z="0.00" pitch="0.0" roll="0.0" yaw="34.8"/>
    <waypoint x="-118.63" y="134.96" z="0.00" pitch="0.0" roll="0.0" yaw="87.1"/>
    <waypoint x="-118.45" y="151.36" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="-118.12" y="184.71" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
  </route>
  <route id="132" town="Town03">
    <waypoint x="-56.53" y="124.93" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-88.53" y="124.47" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-120.52" y="124.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-152.42" y="124.43" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-183.80" y="124.85" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
  </route>
  <route id="133" town="Town03">
    <waypoint x="-51.24" y="125.01" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-94.24" y="124.39" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-105.23" y="124.33" z="0.00" pitch="0.0" roll="0.0" yaw="169.3"/>
    <waypoint x="-113.80" y="130.66" z="0.00" pitch="0.0" roll="0.0" yaw="118.1"/>
    <waypoint x="-114.96" y="150.27" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="-114.66" y="180.46" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
  </route>
  <route id="134" town="Town03">
    <waypoint x="-44.87" y="121.60" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-80.87" y="121.08" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-116.86" y="120.63" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-152.80" y="120.94" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-185.18" y="121.36" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
  </route>
  <route id="135" town="Town03">
    <waypoint x="-58.81" y="121.40" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-102.81" y="120.76" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-120.34" y="109.35" z="0.00" pitch="0.0" roll="0.0" yaw="-117.3"/>
    <waypoint x="-122.25" y="87.98" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-122.23" y="64.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-122.22" y="41.60" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="136" town="Town03">
    <waypoint x="-115.23" y="55.03" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-115.26" y="95.03" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-114.43" y="105.91" z="0.00" pitch="0.0" roll="0.0" yaw="68.2"/>
    <waypoint x="-107.55" y="112.88" z="0.00" pitch="0.0" roll="0.0" yaw="22.7"/>
    <waypoint x="-88.80" y="113.97" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="-58.33" y="114.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
  </route>
  <route id="137" town="Town03">
    <waypoint x="-115.23" y="51.12" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-115.25" y="84.12" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-115.24" y="117.12" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-114.97" y="149.61" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="-114.73" y="173.12" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="-114.50" y="196.65" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
  </route>
  <route id="138" town="Town03">
    <waypoint x="-118.73" y="51.23" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-118.75" y="83.23" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-123.22" y="113.12" z="0.00" pitch="0.0" roll="0.0" yaw="130.0"/>
    <waypoint x="-136.80" y="120.72" z="0.00" pitch="0.0" roll="0.0" yaw="176.9"/>
    <waypoint x="-151.40" y="120.92" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-174.79" y="121.23" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-198.41" y="121.54" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
  </route>
  <route id="139" town="Town03">
    <waypoint x="-118.72" y="44.75" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-118.75" y="80.75" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-118.74" y="116.75" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-118.44" y="152.30" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="-118.08" y="188.46" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
  </route>
  <route id="140" town="Town03">
    <waypoint x="-125.02" y="194.44" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="-125.33" y="163.44" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="-125.86" y="133.46" z="0.00" pitch="0.0" roll="0.0" yaw="-101.3"/>
    <waypoint x="-137.59" y="124.24" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-151.27" y="124.42" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-175.58" y="124.74" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-197.86" y="125.03" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
  </route>
  <route id="141" town="Town03">
    <waypoint x="-125.14" y="182.63" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="-125.46" y="150.63" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="-125.73" y="118.63" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-125.75" y="87.60" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-125.73" y="63.63" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-125.72" y="39.33" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="142" town="Town03">
    <waypoint x="-121.64" y="182.53" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="-122.09" y="137.53" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="-110.80" y="119.00" z="0.00" pitch="0.0" roll="0.0" yaw="-28.2"/>
    <waypoint x="-90.14" y="117.45" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="-45.81" y="118.08" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
  </route>
  <route id="143" town="Town03">
    <waypoint x="-121.64" y="182.50" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="-121.96" y="150.50" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="-122.23" y="119.50" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-122.25" y="88.05" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-122.24" y="65.50" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-122.22" y="42.01" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="144" town="Town03">
    <waypoint x="-76.46" y="114.14" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="-40.46" y="114.66" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="-4.47" y="115.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="31.89" y="114.85" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="56.53" y="114.54" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="80.11" y="114.23" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
  </route>
  <route id="145" town="Town03">
    <waypoint x="-72.24" y="114.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="-27.24" y="114.85" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="-15.25" y="115.00" z="0.00" pitch="0.0" roll="0.0" yaw="-3.2"/>
    <waypoint x="-6.31" y="109.26" z="0.00" pitch="0.0" roll="0.0" yaw="-57.2"/>
    <waypoint x="-4.71" y="88.07" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="-4.99" y="55.12" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
  </route>
  <route id="146" town="Town03">
    <waypoint x="-73.22" y="117.69" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="-38.22" y="118.19" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="-3.23" y="118.63" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="31.97" y="118.35" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="55.77" y="118.05" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="80.39" y="117.73" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
  </route>
  <route id="147" town="Town03">
    <waypoint x="-62.25" y="117.85" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="-17.25" y="118.49" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="0.92" y="130.50" z="0.00" pitch="0.0" roll="0.0" yaw="65.6"/>
    <waypoint x="2.53" y="151.35" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="2.51" y="175.24" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="2.48" y="198.08" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
  </route>
  <route id="148" town="Town03">
    <waypoint x="72.58" y="124.83" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="37.58" y="125.28" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="2.58" y="125.64" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-32.35" y="125.28" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-67.12" y="124.78" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
  </route>
  <route id="149" town="Town03">
    <waypoint x="72.74" y="124.83" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="27.74" y="125.41" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="15.76" y="125.74" z="0.00" pitch="0.0" roll="0.0" yaw="168.8"/>
    <waypoint x="7.36" y="132.37" z="0.00" pitch="0.0" roll="0.0" yaw="121.1"/>
    <waypoint x="6.03" y="154.47" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="5.99" y="191.86" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
  </route>
  <route id="150" town="Town03">
    <waypoint x="80.11" y="121.23" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="43.11" y="121.71" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="6.12" y="122.13" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-31.01" y="121.80" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-61.89" y="121.35" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
  </route>
  <route id="151" town="Town03">
    <waypoint x="67.44" y="121.40" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="36.44" y="121.80" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="6.51" y="117.70" z="0.00" pitch="0.0" roll="0.0" yaw="-140.3"/>
    <waypoint x="-1.07" y="104.14" z="0.00" pitch="0.0" roll="0.0" yaw="-92.8"/>
    <waypoint x="-1.20" y="89.52" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="-1.40" y="65.14" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="-1.60" y="42.01" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
  </route>
  <route id="152" town="Town03">
    <waypoint x="-4.51" y="190.52" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-4.47" y="147.52" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-10.18" y="127.52" z="0.00" pitch="0.0" roll="0.0" yaw="-144.0"/>
    <waypoint x="-30.68" y="125.30" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-55.75" y="124.94" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-80.28" y="124.59" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
  </route>
  <route id="153" town="Town03">
    <waypoint x="-4.51" y="188.26" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-4.47" y="154.26" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-4.48" y="120.26" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-4.72" y="87.69" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="-5.00" y="53.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
  </route>
  <route id="154" town="Town03">
    <waypoint x="-1.01" y="193.21" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-0.98" y="160.21" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="2.20" y="127.88" z="0.00" pitch="0.0" roll="0.0" yaw="-54.8"/>
    <waypoint x="15.91" y="118.65" z="0.00" pitch="0.0" roll="0.0" yaw="-7.5"/>
    <waypoint x="30.62" y="118.37" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="72.32" y="117.83" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
  </route>
  <route id="155" town="Town03">
    <waypoint x="-1.01" y="191.46" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-0.98" y="156.46" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-0.97" y="122.46" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-1.21" y="88.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="-1.49" y="54.94" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
  </route>
  <route id="156" town="Town03">
    <waypoint x="5.45" y="47.43" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="5.82" y="91.43" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="11.03" y="112.72" z="0.00" pitch="0.0" roll="0.0" yaw="38.8"/>
    <waypoint x="31.14" y="114.86" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="75.63" y="114.29" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
  </route>
  <route id="157" town="Town03">
    <waypoint x="5.50" y="53.22" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="5.78" y="87.22" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="6.02" y="121.22" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="6.03" y="154.18" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="5.99" y="190.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
  </route>
  <route id="158" town="Town03">
    <waypoint x="2.01" y="54.52" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="2.27" y="85.52" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="-2.47" y="115.23" z="0.00" pitch="0.0" roll="0.0" yaw="131.6"/>
    <waypoint x="-16.40" y="122.01" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-30.18" y="121.81" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-54.40" y="121.46" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-77.50" y="121.13" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
  </route>
  <route id="159" town="Town03">
    <waypoint x="1.91" y="43.00" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="2.22" y="80.00" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="2.50" y="117.00" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="2.53" y="154.15" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="2.49" y="190.57" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
  </route>
  <route id="160" town="Town03">
    <waypoint x="54.97" y="114.56" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="87.97" y="114.13" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="121.97" y="113.80" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="154.25" y="113.97" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="191.35" y="114.25" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
  </route>
  <route id="161" town="Town03">
    <waypoint x="42.27" y="114.72" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="74.27" y="114.31" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="106.22" y="113.50" z="0.00" pitch="0.0" roll="0.0" yaw="-17.3"/>
    <waypoint x="115.00" y="101.41" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="114.91" y="86.83" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="114.72" y="54.84" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
  </route>
  <route id="162" town="Town03">
    <waypoint x="52.57" y="118.09" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="86.57" y="117.65" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="120.57" y="117.30" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="153.31" y="117.47" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="187.67" y="117.73" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
  </route>
  <route id="163" town="Town03">
    <waypoint x="48.25" y="118.14" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="81.25" y="117.72" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="113.46" y="120.92" z="0.00" pitch="0.0" roll="0.0" yaw="36.2"/>
    <waypoint x="122.01" y="135.00" z="0.00" pitch="0.0" roll="0.0" yaw="87.8"/>
    <waypoint x="121.96" y="151.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="121.82" y="182.56" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
  </route>
  <route id="164" town="Town03">
    <waypoint x="196.93" y="124.80" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="159.93" y="124.52" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="122.93" y="124.30" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="86.59" y="124.65" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="49.61" y="125.13" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
  </route>
  <route id="165" town="Town03">
    <waypoint x="183.27" y="124.69" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="144.27" y="124.40" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="134.31" y="124.74" z="0.00" pitch="0.0" roll="0.0" yaw="163.6"/>
    <waypoint x="126.82" y="131.02" z="0.00" pitch="0.0" roll="0.0" yaw="117.3"/>
    <waypoint x="125.47" y="149.05" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="125.28" y="191.82" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="166" town="Town03">
    <waypoint x="198.25" y="121.31" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="161.25" y="121.03" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="124.25" y="120.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="88.58" y="121.13" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="57.71" y="121.52" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
  </route>
  <route id="167" town="Town03">
    <waypoint x="188.41" y="121.23" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="155.41" y="120.98" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="124.92" y="115.34" z="0.00" pitch="0.0" roll="0.0" yaw="-137.3"/>
    <waypoint x="118.49" y="100.22" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="118.40" y="85.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="118.19" y="48.75" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="168" town="Town03">
    <waypoint x="125.16" y="43.70" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="125.34" y="74.70" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="126.17" y="105.61" z="0.00" pitch="0.0" roll="0.0" yaw="67.8"/>
    <waypoint x="138.66" y="113.86" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="153.13" y="113.97" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="186.86" y="114.22" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
  </route>
  <route id="169" town="Town03">
    <waypoint x="125.22" y="53.81" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="125.40" y="85.81" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="125.56" y="117.81" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="125.47" y="149.07" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="125.28" y="191.95" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="170" town="Town03">
    <waypoint x="121.70" y="51.42" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="121.89" y="83.42" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="116.94" y="114.09" z="0.00" pitch="0.0" roll="0.0" yaw="132.2"/>
    <waypoint x="102.03" y="120.95" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="86.65" y="121.15" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="49.98" y="121.62" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
  </route>
  <route id="171" town="Town03">
    <waypoint x="121.72" y="54.72" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="121.92" y="87.72" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="122.06" y="120.72" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="121.95" y="152.50" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="121.79" y="188.58" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="172" town="Town03">
    <waypoint x="114.75" y="198.08" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="114.89" y="166.08" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="115.00" y="135.08" z="0.00" pitch="0.0" roll="0.0" yaw="-93.5"/>
    <waypoint x="104.58" y="124.46" z="0.00" pitch="0.0" roll="0.0" yaw="-176.9"/>
    <waypoint x="89.79" y="124.61" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="44.14" y="125.20" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
  </route>
  <route id="173" town="Town03">
    <waypoint x="114.82" y="181.41" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="114.96" y="150.41" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="115.06" y="119.41" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="114.92" y="88.55" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="114.66" y="43.78" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
  </route>
  <route id="174" town="Town03">
    <waypoint x="118.26" y="195.17" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="118.42" y="160.17" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="122.06" y="125.97" z="0.00" pitch="0.0" roll="0.0" yaw="-54.1"/>
    <waypoint x="137.13" y="117.35" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="153.82" y="117.47" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="189.68" y="117.74" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
  </route>
  <route id="175" town="Town03">
    <waypoint x="118.33" y="180.50" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="118.47" y="149.50" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="118.56" y="118.50" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="118.42" y="88.43" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="118.15" y="43.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="176" town="Town03">
    <waypoint x="154.82" y="113.98" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="187.82" y="114.23" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="220.80" y="114.13" z="0.00" pitch="0.0" roll="0.0" yaw="-13.3"/>
    <waypoint x="232.61" y="103.47" z="0.00" pitch="0.0" roll="0.0" yaw="-85.6"/>
    <waypoint x="232.70" y="87.93" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="232.85" y="56.77" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="177" town="Town03">
    <waypoint x="171.20" y="117.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="215.20" y="117.94" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="234.01" y="128.92" z="0.00" pitch="0.0" roll="0.0" yaw="59.5"/>
    <waypoint x="236.23" y="149.66" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="236.48" y="191.34" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
  </route>
  <route id="178" town="Town03">
    <waypoint x="236.41" y="44.97" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="236.24" y="78.97" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="233.52" y="111.46" z="0.00" pitch="0.0" roll="0.0" yaw="120.7"/>
    <waypoint x="220.16" y="121.23" z="0.00" pitch="0.0" roll="0.0" yaw="169.4"/>
    <waypoint x="204.38" y="121.35" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="162.38" y="121.04" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
  </route>
  <route id="179" town="Town03">
    <waypoint x="236.34" y="58.11" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="236.19" y="89.11" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="236.09" y="120.11" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="236.23" y="150.95" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="236.38" y="175.11" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="236.53" y="199.08" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
  </route>
  <route id="180" town="Town03">
    <waypoint x="232.93" y="183.18" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="232.68" y="142.18" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="230.91" y="131.57" z="0.00" pitch="0.0" roll="0.0" yaw="-127.0"/>
    <waypoint x="222.83" y="125.92" z="0.00" pitch="0.0" roll="0.0" yaw="-160.2"/>
    <waypoint x="203.80" y="124.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="159.02" y="124.51" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
  </route>
  <route id="181" town="Town03">
    <waypoint x="232.94" y="184.15" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="232.74" y="152.15" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="232.59" y="119.15" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="232.70" y="88.43" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="232.82" y="63.15" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="232.94" y="38.98" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="182" town="Town03">
    <waypoint x="-114.88" y="158.77" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="-114.56" y="190.77" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="-113.40" y="222.67" z="0.00" pitch="0.0" roll="0.0" yaw="70.2"/>
    <waypoint x="-102.33" y="232.77" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-87.75" y="232.90" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-77.65" y="232.99" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
  </route>
  <route id="183" town="Town03">
    <waypoint x="-118.36" y="160.59" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="-118.01" y="195.59" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="-122.06" y="228.54" z="0.00" pitch="0.0" roll="0.0" yaw="129.9"/>
    <waypoint x="-137.59" y="236.21" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-153.10" y="236.30" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-189.80" y="236.50" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
  </route>
  <route id="184" town="Town03">
    <waypoint x="-196.45" y="233.04" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-163.45" y="232.86" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-130.91" y="230.78" z="0.00" pitch="0.0" roll="0.0" yaw="-37.4"/>
    <waypoint x="-124.81" y="215.59" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="-124.96" y="200.89" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="-125.32" y="164.81" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
  </route>
  <route id="185" town="Town03">
    <waypoint x="-188.30" y="232.99" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-154.30" y="232.81" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-120.30" y="232.67" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-87.75" y="232.90" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-77.65" y="232.99" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
  </route>
  <route id="186" town="Town03">
    <waypoint x="-77.68" y="236.49" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-100.68" y="236.28" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-111.99" y="233.05" z="0.00" pitch="0.0" roll="0.0" yaw="-144.4"/>
    <waypoint x="-118.80" y="225.83" z="0.00" pitch="0.0" roll="0.0" yaw="-120.5"/>
    <waypoint x="-121.64" y="182.49" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="-121.74" y="172.35" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
  </route>
  <route id="187" town="Town03">
    <waypoint x="-77.68" y="236.49" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-109.68" y="236.21" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-141.68" y="236.24" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-173.34" y="236.41" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-184.16" y="236.47" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
  </route>
  <route id="188" town="Town03">
    <waypoint x="67.07" y="237.20" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="36.07" y="237.27" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="7.02" y="233.34" z="0.00" pitch="0.0" roll="0.0" yaw="-142.1"/>
    <waypoint x="-1.00" y="219.99" z="0.00" pitch="0.0" roll="0.0" yaw="-92.3"/>
    <waypoint x="-1.02" y="205.55" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-0.98" y="162.82" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="189" town="Town03">
    <waypoint x="78.29" y="237.18" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="41.29" y="237.26" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="4.29" y="237.30" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-31.26" y="236.98" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-41.69" y="236.86" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
  </route>
  <route id="190" town="Town03">
    <waypoint x="6.01" y="167.37" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="5.97" y="211.37" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="11.87" y="231.66" z="0.00" pitch="0.0" roll="0.0" yaw="41.6"/>
    <waypoint x="31.99" y="233.78" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="56.34" y="233.73" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="80.97" y="233.67" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="191" town="Town03">
    <waypoint x="2.51" y="171.36" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="2.48" y="202.36" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="2.46" y="217.36" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-2.97" y="230.86" z="0.00" pitch="0.0" roll="0.0" yaw="134.1"/>
    <waypoint x="-17.13" y="237.14" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-31.26" y="236.98" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-41.69" y="236.86" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
  </route>
  <route id="192" town="Town03">
    <waypoint x="-41.65" y="233.36" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="-3.65" y="233.77" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="34.35" y="233.77" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="70.84" y="233.70" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="193" town="Town03">
    <waypoint x="-41.65" y="233.36" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="-20.65" y="233.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="-10.25" y="231.35" z="0.00" pitch="0.0" roll="0.0" yaw="-41.3"/>
    <waypoint x="-5.11" y="222.93" z="0.00" pitch="0.0" roll="0.0" yaw="-73.0"/>
    <waypoint x="-4.50" y="183.39" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-4.49" y="173.16" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="194" town="Town03">
    <waypoint x="57.87" y="233.72" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="97.87" y="233.64" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="108.41" y="231.67" z="0.00" pitch="0.0" roll="0.0" yaw="-37.0"/>
    <waypoint x="113.52" y="224.39" z="0.00" pitch="0.0" roll="0.0" yaw="-70.2"/>
    <waypoint x="114.72" y="205.38" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="114.90" y="163.19" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="195" town="Town03">
    <waypoint x="57.07" y="233.73" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="90.07" y="233.65" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="122.07" y="233.58" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="153.75" y="233.49" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="191.02" y="233.38" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
  </route>
  <route id="196" town="Town03">
    <waypoint x="125.42" y="159.66" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="125.28" y="190.66" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="125.45" y="221.64" z="0.00" pitch="0.0" roll="0.0" yaw="79.9"/>
    <waypoint x="135.07" y="233.41" z="0.00" pitch="0.0" roll="0.0" yaw="11.9"/>
    <waypoint x="150.27" y="233.50" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="194.99" y="233.37" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
  </route>
  <route id="197" town="Town03">
    <waypoint x="121.94" y="154.09" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="121.79" y="190.09" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="119.77" y="225.77" z="0.00" pitch="0.0" roll="0.0" yaw="117.8"/>
    <waypoint x="106.18" y="236.79" z="0.00" pitch="0.0" roll="0.0" yaw="168.9"/>
    <waypoint x="89.49" y="237.16" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="45.21" y="237.25" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="198" town="Town03">
    <waypoint x="199.85" y="236.85" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="162.85" y="236.96" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="125.85" y="237.07" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="89.99" y="237.15" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="48.21" y="237.24" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="199" town="Town03">
    <waypoint x="184.23" y="236.90" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="153.23" y="236.99" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="137.23" y="237.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="123.94" y="231.08" z="0.00" pitch="0.0" roll="0.0" yaw="-133.7"/>
    <waypoint x="118.23" y="201.65" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="118.40" y="165.09" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
  </route>
  <route id="200" town="Town03">
    <waypoint x="19.12" y="-22.13" z="0.00" pitch="0.0" roll="0.0" yaw="41.5"/>
    <waypoint x="32.01" y="-6.99" z="0.00" pitch="0.0" roll="0.0" yaw="34.0"/>
    <waypoint x="51.64" y="-5.27" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="90.22" y="-5.31" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="201" town="Town03">
    <waypoint x="17.28" y="-19.08" z="0.00" pitch="0.0" roll="0.0" yaw="41.5"/>
    <waypoint x="24.00" y="-9.28" z="0.00" pitch="0.0" roll="0.0" yaw="69.9"/>
    <waypoint x="25.59" y="0.54" z="0.00" pitch="0.0" roll="0.0" yaw="91.0"/>
    <waypoint x="23.61" y="10.28" z="0.00" pitch="0.0" roll="0.0" yaw="112.6"/>
    <waypoint x="17.28" y="19.08" z="0.00" pitch="0.0" roll="0.0" yaw="138.5"/>
  </route>
  <route id="202" town="Town03">
    <waypoint x="17.28" y="-19.08" z="0.00" pitch="0.0" roll="0.0" yaw="41.5"/>
    <waypoint x="30.31" y="-4.06" z="0.00" pitch="0.0" roll="0.0" yaw="35.0"/>
    <waypoint x="49.82" y="-1.77" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="88.79" y="-1.81" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="98.15" y="-1.81" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="203" town="Town03">
    <waypoint x="96.27" y="5.19" z="0.00" pitch="0.0" roll="0.0" yaw="180.0"/>
    <waypoint x="54.27" y="5.22" z="0.00" pitch="0.0" roll="0.0" yaw="180.0"/>
    <waypoint x="33.41" y="6.14" z="0.00" pitch="0.0" roll="0.0" yaw="156.0"/>
    <waypoint x="20.68" y="20.68" z="0.00" pitch="0.0" roll="0.0" yaw="133.8"/>
    <waypoint x="19.12" y="22.13" z="0.00" pitch="0.0" roll="0.0" yaw="138.5"/>
  </route>
  <route id="204" town="Town03">
    <waypoint x="92.47" y="1.69" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="51.47" y="1.73" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="30.86" y="3.69" z="0.00" pitch="0.0" roll="0.0" yaw="148.4"/>
    <waypoint x="18.21" y="18.21" z="0.00" pitch="0.0" roll="0.0" yaw="133.8"/>
    <waypoint x="17.28" y="19.08" z="0.00" pitch="0.0" roll="0.0" yaw="138.5"/>
  </route>
  <route id="205" town="Town03">
    <waypoint x="22.13" y="19.12" z="0.00" pitch="0.0" roll="0.0" yaw="131.5"/>
    <waypoint x="7.01" y="32.04" z="0.00" pitch="0.0" roll="0.0" yaw="123.7"/>
    <waypoint x="5.47" y="50.69" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="5.78" y="87.27" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="5.86" y="96.33" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
  </route>
  <route id="206" town="Town03">
    <waypoint x="19.08" y="17.28" z="0.00" pitch="0.0" roll="0.0" yaw="131.5"/>
    <waypoint x="9.28" y="24.00" z="0.00" pitch="0.0" roll="0.0" yaw="159.9"/>
    <waypoint x="-0.54" y="25.59" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-10.28" y="23.61" z="0.00" pitch="0.0" roll="0.0" yaw="-157.4"/>
    <waypoint x="-19.08" y="17.28" z="0.00" pitch="0.0" roll="0.0" yaw="-131.5"/>
  </route>
  <route id="207" town="Town03">
    <waypoint x="19.08" y="17.28" z="0.00" pitch="0.0" roll="0.0" yaw="131.5"/>
    <waypoint x="4.09" y="30.34" z="0.00" pitch="0.0" roll="0.0" yaw="124.7"/>
    <waypoint x="1.96" y="48.87" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="2.28" y="87.70" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
  </route>
  <route id="208" town="Town03">
    <waypoint x="-4.62" y="99.05" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="-4.98" y="56.05" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="-5.43" y="35.08" z="0.00" pitch="0.0" roll="0.0" yaw="-108.2"/>
    <waypoint x="-20.68" y="20.68" z="0.00" pitch="0.0" roll="0.0" yaw="-136.2"/>
    <waypoint x="-22.13" y="19.12" z="0.00" pitch="0.0" roll="0.0" yaw="-131.5"/>
  </route>
  <route id="209" town="Town03">
    <waypoint x="-1.15" y="95.09" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="-1.51" y="53.09" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="-2.83" y="32.28" z="0.00" pitch="0.0" roll="0.0" yaw="-114.1"/>
    <waypoint x="-18.21" y="18.21" z="0.00" pitch="0.0" roll="0.0" yaw="-136.2"/>
    <waypoint x="-19.08" y="17.28" z="0.00" pitch="0.0" roll="0.0" yaw="-131.5"/>
  </route>
  <route id="210" town="Town03">
    <waypoint x="-19.12" y="22.13" z="0.00" pitch="0.0" roll="0.0" yaw="-138.5"/>
    <waypoint x="-32.81" y="6.40" z="0.00" pitch="0.0" roll="0.0" yaw="-150.3"/>
    <waypoint x="-53.57" y="4.96" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-95.41" y="4.55" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
  </route>
  <route id="211" town="Town03">
    <waypoint x="-17.28" y="19.08" z="0.00" pitch="0.0" roll="0.0" yaw="-138.5"/>
    <waypoint x="-24.00" y="9.28" z="0.00" pitch="0.0" roll="0.0" yaw="-110.1"/>
    <waypoint x="-25.59" y="-0.54" z="0.00" pitch="0.0" roll="0.0" yaw="-89.0"/>
    <waypoint x="-23.61" y="-10.28" z="0.00" pitch="0.0" roll="0.0" yaw="-67.4"/>
    <waypoint x="-17.28" y="-19.08" z="0.00" pitch="0.0" roll="0.0" yaw="-41.5"/>
  </route>
  <route id="212" town="Town03">
    <waypoint x="-17.28" y="19.08" z="0.00" pitch="0.0" roll="0.0" yaw="-138.5"/>
    <waypoint x="-31.11" y="3.47" z="0.00" pitch="0.0" roll="0.0" yaw="-148.0"/>
    <waypoint x="-50.75" y="1.49" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-90.93" y="1.10" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
  </route>
  <route id="213" town="Town03">
    <waypoint x="-95.68" y="-5.95" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="-54.68" y="-5.55" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="-33.78" y="-6.06" z="0.00" pitch="0.0" roll="0.0" yaw="-24.9"/>
    <waypoint x="-20.68" y="-20.68" z="0.00" pitch="0.0" roll="0.0" yaw="-46.2"/>
    <waypoint x="-19.12" y="-22.13" z="0.00" pitch="0.0" roll="0.0" yaw="-41.5"/>
  </route>
  <route id="214" town="Town03">
    <waypoint x="-94.91" y="-2.44" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="-52.91" y="-2.03" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="-32.10" y="-3.07" z="0.00" pitch="0.0" roll="0.0" yaw="-27.5"/>
    <waypoint x="-18.21" y="-18.21" z="0.00" pitch="0.0" roll="0.0" yaw="-46.2"/>
    <waypoint x="-17.28" y="-19.08" z="0.00" pitch="0.0" roll="0.0" yaw="-41.5"/>
  </route>
  <route id="215" town="Town03">
    <waypoint x="-22.13" y="-19.12" z="0.00" pitch="0.0" roll="0.0" yaw="-48.5"/>
    <waypoint x="-7.54" y="-31.17" z="0.00" pitch="0.0" roll="0.0" yaw="-51.5"/>
    <waypoint x="-4.90" y="-49.55" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-4.39" y="-86.28" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
  </route>
  <route id="216" town="Town03">
    <waypoint x="-19.08" y="-17.28" z="0.00" pitch="0.0" roll="0.0" yaw="-48.5"/>
    <waypoint x="-9.28" y="-24.00" z="0.00" pitch="0.0" roll="0.0" yaw="-20.1"/>
    <waypoint x="0.54" y="-25.59" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="10.28" y="-23.61" z="0.00" pitch="0.0" roll="0.0" yaw="22.6"/>
    <waypoint x="19.08" y="-17.28" z="0.00" pitch="0.0" roll="0.0" yaw="48.5"/>
  </route>
  <route id="217" town="Town03">
    <waypoint x="-19.08" y="-17.28" z="0.00" pitch="0.0" roll="0.0" yaw="-48.5"/>
    <waypoint x="-3.46" y="-31.09" z="0.00" pitch="0.0" roll="0.0" yaw="-57.9"/>
    <waypoint x="-1.38" y="-50.72" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-0.85" y="-89.48" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-0.72" y="-98.97" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
  </route>
  <route id="218" town="Town03">
    <waypoint x="6.16" y="-89.96" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="5.64" y="-51.96" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="6.39" y="-33.12" z="0.00" pitch="0.0" roll="0.0" yaw="65.3"/>
    <waypoint x="20.68" y="-20.68" z="0.00" pitch="0.0" roll="0.0" yaw="43.8"/>
    <waypoint x="22.13" y="-19.12" z="0.00" pitch="0.0" roll="0.0" yaw="48.5"/>
  </route>
  <route id="219" town="Town03">
    <waypoint x="2.77" y="-98.47" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="2.17" y="-54.47" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="2.87" y="-32.61" z="0.00" pitch="0.0" roll="0.0" yaw="66.8"/>
    <waypoint x="18.21" y="-18.21" z="0.00" pitch="0.0" roll="0.0" yaw="43.8"/>
    <waypoint x="19.08" y="-17.28" z="0.00" pitch="0.0" roll="0.0" yaw="48.5"/>
  </route>
  <route id="220" town="Town03">
    <waypoint x="-99.09" y="-237.03" z="0.00" pitch="0.0" roll="0.0" yaw="1.1"/>
    <waypoint x="-59.10" y="-236.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-21.06" y="-236.85" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
  </route>
  <route id="221" town="Town03">
    <waypoint x="-99.09" y="-237.03" z="0.00" pitch="0.0" roll="0.0" yaw="1.1"/>
    <waypoint x="-76.09" y="-236.60" z="0.00" pitch="0.0" roll="0.0" yaw="1.1"/>
    <waypoint x="-64.80" y="-233.56" z="0.01" pitch="0.0" roll="0.0" yaw="37.8"/>
    <waypoint x="-59.03" y="-225.58" z="0.03" pitch="0.0" roll="0.0" yaw="71.5"/>
    <waypoint x="-58.49" y="-182.19" z="2.05" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.48" y="-170.40" z="2.74" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="222" town="Town03">
    <waypoint x="-21.01" y="-233.35" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-60.01" y="-232.90" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-99.16" y="-233.53" z="0.00" pitch="0.0" roll="0.0" yaw="-178.9"/>
  </route>
  <route id="223" town="Town03">
    <waypoint x="-21.01" y="-233.35" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-41.01" y="-233.07" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-50.94" y="-232.43" z="0.01" pitch="0.0" roll="0.0" yaw="161.0"/>
    <waypoint x="-57.48" y="-226.52" z="0.03" pitch="0.0" roll="0.0" yaw="119.1"/>
    <waypoint x="-58.50" y="-189.97" z="1.60" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-58.47" y="-162.38" z="3.20" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="224" town="Town03">
    <waypoint x="-61.98" y="-171.33" z="2.68" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-62.04" y="-213.33" z="0.30" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-62.28" y="-224.31" z="0.03" pitch="0.0" roll="0.0" yaw="-101.6"/>
    <waypoint x="-68.39" y="-231.89" z="0.01" pitch="0.0" roll="0.0" yaw="-149.9"/>
    <waypoint x="-88.25" y="-233.33" z="0.00" pitch="0.0" roll="0.0" yaw="-178.9"/>
    <waypoint x="-99.16" y="-233.53" z="0.00" pitch="0.0" roll="0.0" yaw="-178.9"/>
  </route>
  <route id="225" town="Town03">
    <waypoint x="-61.97" y="-165.16" z="3.04" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-62.01" y="-197.16" z="1.18" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-60.10" y="-228.78" z="0.03" pitch="0.0" roll="0.0" yaw="-59.8"/>
    <waypoint x="-46.94" y="-236.49" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="-32.20" y="-236.69" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="-21.06" y="-236.85" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
  </route>
  <route id="226" town="Town03">
    <waypoint x="-97.86" y="232.81" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-58.86" y="233.17" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="-20.78" y="233.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
  </route>
  <route id="227" town="Town03">
    <waypoint x="-97.86" y="232.81" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-77.86" y="232.99" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-68.09" y="231.75" z="0.01" pitch="0.0" roll="0.0" yaw="-31.1"/>
    <waypoint x="-61.81" y="224.26" z="0.03" pitch="0.0" roll="0.0" yaw="-73.2"/>
    <waypoint x="-61.48" y="185.90" z="1.80" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.50" y="175.56" z="2.40" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="228" town="Town03">
    <waypoint x="-20.82" y="237.10" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-59.82" y="236.66" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-97.89" y="236.31" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
  </route>
  <route id="229" town="Town03">
    <waypoint x="-20.82" y="237.10" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-40.82" y="236.87" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-50.71" y="235.97" z="0.01" pitch="0.0" roll="0.0" yaw="-157.3"/>
    <waypoint x="-58.46" y="229.85" z="0.02" pitch="0.0" roll="0.0" yaw="-125.8"/>
    <waypoint x="-61.48" y="191.08" z="1.50" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-61.51" y="165.24" z="3.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="230" town="Town03">
    <waypoint x="-58.01" y="170.50" z="2.69" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-57.94" y="215.50" z="0.19" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-59.34" y="227.27" z="0.03" pitch="0.0" roll="0.0" yaw="116.2"/>
    <waypoint x="-66.94" y="234.99" z="0.01" pitch="0.0" roll="0.0" yaw="150.7"/>
    <waypoint x="-87.79" y="236.40" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-97.89" y="236.31" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
  </route>
  <route id="231" town="Town03">
    <waypoint x="-58.00" y="172.53" z="2.57" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-57.95" y="213.53" z="0.26" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-57.49" y="224.48" z="0.03" pitch="0.0" roll="0.0" yaw="73.4"/>
    <waypoint x="-51.19" y="231.97" z="0.01" pitch="0.0" roll="0.0" yaw="27.3"/>
    <waypoint x="-31.21" y="233.48" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="-20.78" y="233.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
  </route>
</routes>
