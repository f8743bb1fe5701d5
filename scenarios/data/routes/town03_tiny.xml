<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town03">
    <waypoint x="-126.10" y="-193.59" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-157.92" y="-233.71" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
  </route>
  <route id="1" town="Town03">
    <waypoint x="-122.57" y="-198.42" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-77.28" y="-236.62" z="0.00" pitch="0.0" roll="0.0" yaw="1.1"/>
  </route>
  <route id="2" town="Town03">
    <waypoint x="-161.27" y="-237.19" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-119.11" y="-191.90" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="3" town="Town03">
    <waypoint x="-164.72" y="-237.17" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-88.62" y="-236.83" z="0.00" pitch="0.0" roll="0.0" yaw="1.1"/>
    <waypoint x="-78.15" y="-236.64" z="0.00" pitch="0.0" roll="0.0" yaw="1.1"/>
  </route>
  <route id="4" town="Town03">
    <waypoint x="-77.35" y="-233.12" z="0.00" pitch="0.0" roll="0.0" yaw="-178.9"/>
    <waypoint x="-115.62" y="-189.86" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="5" town="Town03">
    <waypoint x="-79.01" y="-233.15" z="0.00" pitch="0.0" roll="0.0" yaw="-178.9"/>
    <waypoint x="-161.48" y="-233.69" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
  </route>
  <route id="6" town="Town03">
    <waypoint x="39.57" y="-233.53" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="6.02" y="-194.54" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
  </route>
  <route id="7" town="Town03">
    <waypoint x="42.81" y="-233.52" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-43.29" y="-233.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
  </route>
  <route id="8" town="Town03">
    <waypoint x="-4.46" y="-192.49" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-43.29" y="-233.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
  </route>
  <route id="9" town="Town03">
    <waypoint x="-0.95" y="-190.78" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="41.61" y="-237.02" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
  </route>
  <route id="10" town="Town03">
    <waypoint x="-39.26" y="-236.60" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="37.00" y="-237.04" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
  </route>
  <route id="11" town="Town03">
    <waypoint x="-37.73" y="-236.62" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="2.52" y="-195.18" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
  </route>
  <route id="12" town="Town03">
    <waypoint x="79.15" y="-236.91" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="121.06" y="-194.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="13" town="Town03">
    <waypoint x="77.44" y="-236.91" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="163.46" y="-236.77" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="14" town="Town03">
    <waypoint x="114.06" y="-195.38" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="78.23" y="-233.41" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
  </route>
  <route id="15" town="Town03">
    <waypoint x="117.53" y="-189.15" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="161.81" y="-236.77" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="16" town="Town03">
    <waypoint x="161.87" y="-233.27" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="78.72" y="-233.41" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
  </route>
  <route id="17" town="Town03">
    <waypoint x="159.92" y="-233.27" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="124.54" y="-190.34" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="18" town="Town03">
    <waypoint x="-190.69" y="-114.60" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-233.29" y="-77.70" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="19" town="Town03">
    <waypoint x="-198.54" y="-118.01" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-236.82" y="-157.88" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="20" town="Town03">
    <waypoint x="-236.80" y="-81.25" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-189.26" y="-121.62" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
  </route>
  <route id="21" town="Town03">
    <waypoint x="-236.79" y="-73.58" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-236.82" y="-152.80" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-236.81" y="-164.75" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="22" town="Town03">
    <waypoint x="-233.32" y="-160.47" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-196.83" y="-125.03" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
  </route>
  <route id="23" town="Town03">
    <waypoint x="-233.31" y="-161.84" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-233.31" y="-86.26" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-233.29" y="-74.67" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="24" town="Town03">
    <waypoint x="-159.25" y="-125.47" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="-78.13" y="-125.83" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="25" town="Town03">
    <waypoint x="-164.11" y="-125.41" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="-126.29" y="-159.26" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="26" town="Town03">
    <waypoint x="-162.70" y="-121.93" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="-83.93" y="-122.34" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="27" town="Town03">
    <waypoint x="-158.41" y="-121.98" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="-119.22" y="-79.21" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
  </route>
  <route id="28" town="Town03">
    <waypoint x="-84.00" y="-115.34" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-158.68" y="-114.98" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
  </route>
  <route id="29" town="Town03">
    <waypoint x="-80.63" y="-115.34" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-115.72" y="-79.79" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
  </route>
  <route id="30" town="Town03">
    <waypoint x="-79.10" y="-118.84" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-154.69" y="-118.52" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-166.64" y="-118.38" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
  </route>
  <route id="31" town="Town03">
    <waypoint x="-76.36" y="-118.83" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-122.75" y="-166.22" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="32" town="Town03">
    <waypoint x="-115.75" y="-166.29" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-80.30" y="-125.84" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="33" town="Town03">
    <waypoint x="-115.76" y="-164.13" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-115.77" y="-87.49" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-115.69" y="-75.79" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
  </route>
  <route id="34" town="Town03">
    <waypoint x="-119.26" y="-164.07" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-164.48" y="-118.41" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
  </route>
  <route id="35" town="Town03">
    <waypoint x="-119.28" y="-160.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-119.25" y="-84.06" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
  </route>
  <route id="36" town="Town03">
    <waypoint x="-126.20" y="-76.58" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-161.80" y="-114.94" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
  </route>
  <route id="37" town="Town03">
    <waypoint x="-126.20" y="-76.04" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-126.29" y="-158.40" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="38" town="Town03">
    <waypoint x="-122.71" y="-77.83" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-79.43" y="-122.34" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="39" town="Town03">
    <waypoint x="-122.72" y="-79.17" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-122.79" y="-158.51" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="40" town="Town03">
    <waypoint x="-43.24" y="-125.77" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="39.00" y="-125.31" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
  </route>
  <route id="41" town="Town03">
    <waypoint x="-44.25" y="-125.78" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-4.22" y="-160.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="42" town="Town03">
    <waypoint x="-38.57" y="-122.27" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="45.91" y="-121.74" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
  </route>
  <route id="43" town="Town03">
    <waypoint x="-42.40" y="-122.27" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="2.52" y="-79.69" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
  </route>
  <route id="44" town="Town03">
    <waypoint x="42.57" y="-114.77" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-38.28" y="-115.27" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="45" town="Town03">
    <waypoint x="45.61" y="-114.74" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="6.06" y="-82.71" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
  </route>
  <route id="46" town="Town03">
    <waypoint x="38.86" y="-118.31" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-37.75" y="-118.76" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="47" town="Town03">
    <waypoint x="41.83" y="-118.28" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-0.76" y="-165.35" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="48" town="Town03">
    <waypoint x="6.23" y="-166.63" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="44.17" y="-125.26" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
  </route>
  <route id="49" town="Town03">
    <waypoint x="6.24" y="-165.60" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="6.16" y="-90.48" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="6.05" y="-82.09" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
  </route>
  <route id="50" town="Town03">
    <waypoint x="2.76" y="-162.97" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-38.72" y="-118.77" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="51" town="Town03">
    <waypoint x="2.76" y="-162.27" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="2.53" y="-81.07" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
  </route>
  <route id="52" town="Town03">
    <waypoint x="-4.52" y="-77.27" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-35.56" y="-115.26" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="53" town="Town03">
    <waypoint x="-4.45" y="-82.55" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-4.26" y="-165.11" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="54" town="Town03">
    <waypoint x="-0.94" y="-82.62" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="39.12" y="-121.81" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
  </route>
  <route id="55" town="Town03">
    <waypoint x="-0.93" y="-83.35" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-0.77" y="-166.66" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="56" town="Town03">
    <waypoint x="74.78" y="-124.95" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="157.52" y="-124.80" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
  </route>
  <route id="57" town="Town03">
    <waypoint x="78.61" y="-124.91" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="113.89" y="-158.61" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="58" town="Town03">
    <waypoint x="76.22" y="-121.43" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="152.18" y="-121.26" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="163.93" y="-121.35" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
  </route>
  <route id="59" town="Town03">
    <waypoint x="81.20" y="-121.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="120.93" y="-80.22" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
  </route>
  <route id="60" town="Town03">
    <waypoint x="159.35" y="-114.32" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="78.19" y="-114.41" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
  </route>
  <route id="61" town="Town03">
    <waypoint x="161.16" y="-114.33" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="124.44" y="-79.01" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
  </route>
  <route id="62" town="Town03">
    <waypoint x="159.42" y="-117.82" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="77.10" y="-117.92" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
  </route>
  <route id="63" town="Town03">
    <waypoint x="157.19" y="-117.80" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="117.40" y="-159.94" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="64" town="Town03">
    <waypoint x="124.42" y="-165.71" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="157.06" y="-124.80" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
  </route>
  <route id="65" town="Town03">
    <waypoint x="124.38" y="-157.29" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="124.47" y="-74.39" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
  </route>
  <route id="66" town="Town03">
    <waypoint x="120.88" y="-155.81" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="77.81" y="-117.92" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
  </route>
  <route id="67" town="Town03">
    <waypoint x="120.89" y="-159.32" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="120.98" y="-72.80" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
  </route>
  <route id="68" town="Town03">
    <waypoint x="113.94" y="-78.16" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="76.49" y="-114.43" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
  </route>
  <route id="69" town="Town03">
    <waypoint x="113.95" y="-77.33" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="113.90" y="-160.10" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="70" town="Town03">
    <waypoint x="117.42" y="-81.99" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="165.35" y="-121.37" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
  </route>
  <route id="71" town="Town03">
    <waypoint x="117.46" y="-75.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="117.39" y="-159.16" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="72" town="Town03">
    <waypoint x="195.19" y="-125.11" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="233.22" y="-162.59" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="73" town="Town03">
    <waypoint x="195.84" y="-121.61" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="236.68" y="-81.69" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="74" town="Town03">
    <waypoint x="233.18" y="-83.44" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="194.90" y="-114.60" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
  </route>
  <route id="75" town="Town03">
    <waypoint x="233.18" y="-77.18" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="233.22" y="-162.07" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="76" town="Town03">
    <waypoint x="236.72" y="-160.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="198.13" y="-118.13" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
  </route>
  <route id="77" town="Town03">
    <waypoint x="236.72" y="-164.03" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="236.68" y="-80.53" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="78" town="Town03">
    <waypoint x="-196.38" y="5.14" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-233.00" y="45.97" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
  </route>
  <route id="79" town="Town03">
    <waypoint x="-196.86" y="1.65" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-236.74" y="-39.04" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="80" town="Town03">
    <waypoint x="-233.25" y="-45.59" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-189.22" y="-5.44" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
  </route>
  <route id="81" town="Town03">
    <waypoint x="-233.24" y="-37.68" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-233.02" y="41.14" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
  </route>
  <route id="82" town="Town03">
    <waypoint x="-236.50" y="45.57" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-192.17" y="-1.91" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
  </route>
  <route id="83" town="Town03">
    <waypoint x="-236.52" y="41.81" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-236.75" y="-42.66" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="84" town="Town03">
    <waypoint x="-159.54" y="-5.76" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="-125.96" y="-41.42" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="85" town="Town03">
    <waypoint x="-164.09" y="-5.71" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="-79.38" y="-5.79" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
  </route>
  <route id="86" town="Town03">
    <waypoint x="-159.63" y="-2.26" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="-118.71" y="36.72" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="87" town="Town03">
    <waypoint x="-161.18" y="-2.25" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="-82.21" y="-2.32" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
  </route>
  <route id="88" town="Town03">
    <waypoint x="-115.45" y="-40.37" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-115.22" y="43.14" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
  </route>
  <route id="89" town="Town03">
    <waypoint x="-115.44" y="-38.32" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-81.29" y="-5.81" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
  </route>
  <route id="90" town="Town03">
    <waypoint x="-118.96" y="-41.04" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-159.13" y="1.23" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
  </route>
  <route id="91" town="Town03">
    <waypoint x="-118.95" y="-40.26" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-118.71" y="37.11" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="92" town="Town03">
    <waypoint x="-125.72" y="43.74" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-161.05" y="4.75" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
  </route>
  <route id="93" town="Town03">
    <waypoint x="-125.72" y="42.94" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-125.90" y="-33.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-125.97" y="-43.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="94" town="Town03">
    <waypoint x="-122.22" y="42.44" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-122.44" y="-38.08" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="95" town="Town03">
    <waypoint x="-122.21" y="36.29" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-75.39" y="-2.25" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
  </route>
  <route id="96" town="Town03">
    <waypoint x="-77.73" y="4.73" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-157.04" y="4.71" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
  </route>
  <route id="97" town="Town03">
    <waypoint x="-78.05" y="4.72" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-115.22" y="39.07" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
  </route>
  <route id="98" town="Town03">
    <waypoint x="-74.22" y="1.26" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-151.17" y="1.14" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-160.42" y="1.25" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
  </route>
  <route id="99" town="Town03">
    <waypoint x="-83.71" y="1.17" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-122.48" y="-44.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="100" town="Town03">
    <waypoint x="160.91" y="5.09" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="125.15" y="42.56" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
  </route>
  <route id="101" town="Town03">
    <waypoint x="159.81" y="5.09" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="79.60" y="5.20" z="0.00" pitch="0.0" roll="0.0" yaw="180.0"/>
  </route>
  <route id="102" town="Town03">
    <waypoint x="161.77" y="1.59" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="117.66" y="-41.21" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="103" town="Town03">
    <waypoint x="164.51" y="1.58" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="89.17" y="1.69" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="80.19" y="1.70" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="104" town="Town03">
    <waypoint x="124.65" y="-42.63" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="160.62" y="-5.41" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="105" town="Town03">
    <waypoint x="124.64" y="-43.72" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="125.08" y="31.40" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="125.14" y="41.40" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
  </route>
  <route id="106" town="Town03">
    <waypoint x="121.15" y="-42.39" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="121.64" y="41.83" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
  </route>
  <route id="107" town="Town03">
    <waypoint x="121.14" y="-44.29" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="77.76" y="1.70" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="108" town="Town03">
    <waypoint x="114.67" y="45.43" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="114.20" y="-33.39" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="114.14" y="-45.23" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
  </route>
  <route id="109" town="Town03">
    <waypoint x="114.67" y="45.72" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="76.12" y="5.20" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="110" town="Town03">
    <waypoint x="118.14" y="41.11" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="159.99" y="-1.91" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="111" town="Town03">
    <waypoint x="118.12" y="38.12" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="117.65" y="-42.38" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
  </route>
  <route id="112" town="Town03">
    <waypoint x="73.27" y="-5.29" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="151.68" y="-5.39" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="162.21" y="-5.41" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="113" town="Town03">
    <waypoint x="75.62" y="-5.29" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="114.18" y="-38.21" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
  </route>
  <route id="114" town="Town03">
    <waypoint x="75.93" y="-1.80" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="158.96" y="-1.91" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="115" town="Town03">
    <waypoint x="78.74" y="-1.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="121.66" y="44.31" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
  </route>
  <route id="116" town="Town03">
    <waypoint x="192.30" y="-5.47" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="233.16" y="-43.89" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="117" town="Town03">
    <waypoint x="194.32" y="-1.97" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="236.43" y="41.15" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="118" town="Town03">
    <waypoint x="236.66" y="-45.39" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="194.05" y="1.53" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="119" town="Town03">
    <waypoint x="236.66" y="-45.43" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="236.48" y="30.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="236.44" y="38.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="120" town="Town03">
    <waypoint x="232.90" y="45.78" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="190.11" y="5.03" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="121" town="Town03">
    <waypoint x="232.91" y="45.02" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="233.15" y="-31.41" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="233.15" y="-41.02" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="122" town="Town03">
    <waypoint x="-197.47" y="125.03" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-232.88" y="158.14" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="123" town="Town03">
    <waypoint x="-189.53" y="121.42" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-236.36" y="79.85" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
  </route>
  <route id="124" town="Town03">
    <waypoint x="-232.89" y="74.55" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-189.81" y="114.43" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
  </route>
  <route id="125" town="Town03">
    <waypoint x="-232.85" y="83.54" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-232.90" y="162.46" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
  </route>
  <route id="126" town="Town03">
    <waypoint x="-236.39" y="159.97" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-197.94" y="118.03" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
  </route>
  <route id="127" town="Town03">
    <waypoint x="-236.38" y="158.46" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-236.37" y="78.85" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
  </route>
  <route id="128" town="Town03">
    <waypoint x="-158.36" y="114.01" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="-82.31" y="114.06" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
  </route>
  <route id="129" town="Town03">
    <waypoint x="-161.88" y="114.06" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="-125.75" y="78.63" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="130" town="Town03">
    <waypoint x="-158.73" y="117.52" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="-75.97" y="117.65" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
  </route>
  <route id="131" town="Town03">
    <waypoint x="-163.68" y="117.58" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="-118.39" y="157.47" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
  </route>
  <route id="132" town="Town03">
    <waypoint x="-82.82" y="124.55" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-157.88" y="124.50" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
  </route>
  <route id="133" town="Town03">
    <waypoint x="-80.17" y="124.59" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-114.91" y="155.33" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
  </route>
  <route id="134" town="Town03">
    <waypoint x="-76.96" y="121.14" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-158.59" y="121.01" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
  </route>
  <route id="135" town="Town03">
    <waypoint x="-83.93" y="121.04" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-122.24" y="74.43" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="136" town="Town03">
    <waypoint x="-115.25" y="81.15" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-83.64" y="114.04" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
  </route>
  <route id="137" town="Town03">
    <waypoint x="-115.25" y="79.19" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-114.83" y="163.43" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
  </route>
  <route id="138" town="Town03">
    <waypoint x="-118.75" y="79.24" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-165.21" y="121.10" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
  </route>
  <route id="139" town="Town03">
    <waypoint x="-118.74" y="76.01" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-118.37" y="159.35" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
  </route>
  <route id="140" town="Town03">
    <waypoint x="-125.34" y="162.38" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="-164.91" y="124.60" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
  </route>
  <route id="141" town="Town03">
    <waypoint x="-125.40" y="156.47" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="-125.74" y="73.29" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="142" town="Town03">
    <waypoint x="-121.90" y="156.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="-77.41" y="117.63" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
  </route>
  <route id="143" town="Town03">
    <waypoint x="-121.90" y="156.39" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="-122.24" y="74.64" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="144" town="Town03">
    <waypoint x="-43.54" y="114.61" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="34.21" y="114.82" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="46.18" y="114.67" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
  </route>
  <route id="145" town="Town03">
    <waypoint x="-41.43" y="114.65" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="-4.76" y="82.08" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
  </route>
  <route id="146" town="Town03">
    <waypoint x="-41.94" y="118.14" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="34.31" y="118.32" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="46.34" y="118.17" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
  </route>
  <route id="147" town="Town03">
    <waypoint x="-36.46" y="118.22" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="2.52" y="165.04" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
  </route>
  <route id="148" town="Town03">
    <waypoint x="42.48" y="125.22" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-38.94" y="125.18" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
  </route>
  <route id="149" town="Town03">
    <waypoint x="42.56" y="125.22" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="6.02" y="161.93" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
  </route>
  <route id="150" town="Town03">
    <waypoint x="46.22" y="121.67" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-36.30" y="121.72" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
  </route>
  <route id="151" town="Town03">
    <waypoint x="39.89" y="121.75" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-1.33" y="74.38" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
  </route>
  <route id="152" town="Town03">
    <waypoint x="-4.48" y="161.26" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-45.52" y="125.09" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
  </route>
  <route id="153" town="Town03">
    <waypoint x="-4.48" y="160.13" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-4.77" y="81.32" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
  </route>
  <route id="154" town="Town03">
    <waypoint x="-0.98" y="162.60" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="42.30" y="118.22" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
  </route>
  <route id="155" town="Town03">
    <waypoint x="-0.98" y="161.73" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-1.26" y="81.98" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
  </route>
  <route id="156" town="Town03">
    <waypoint x="5.70" y="78.19" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="43.93" y="114.70" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
  </route>
  <route id="157" town="Town03">
    <waypoint x="5.73" y="81.09" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="6.02" y="161.35" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
  </route>
  <route id="158" town="Town03">
    <waypoint x="2.23" y="81.75" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="-44.11" y="121.61" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
  </route>
  <route id="159" town="Town03">
    <waypoint x="2.19" y="75.99" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="2.53" y="151.65" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="2.52" y="161.29" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
  </route>
  <route id="160" town="Town03">
    <waypoint x="81.88" y="114.21" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="161.62" y="114.03" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
  </route>
  <route id="161" town="Town03">
    <waypoint x="75.53" y="114.29" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="114.88" y="81.17" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="162" town="Town03">
    <waypoint x="80.70" y="117.73" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="159.77" y="117.52" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
  </route>
  <route id="163" town="Town03">
    <waypoint x="78.54" y="117.75" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="121.93" y="156.52" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
  </route>
  <route id="164" town="Town03">
    <waypoint x="164.37" y="124.55" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="89.09" y="124.62" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="79.27" y="124.75" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
  </route>
  <route id="165" town="Town03">
    <waypoint x="157.54" y="124.50" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="125.41" y="161.15" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="166" town="Town03">
    <waypoint x="165.04" y="121.06" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="83.29" y="121.19" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
  </route>
  <route id="167" town="Town03">
    <waypoint x="160.12" y="121.02" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="118.36" y="78.11" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
  </route>
  <route id="168" town="Town03">
    <waypoint x="125.34" y="75.57" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="159.38" y="114.01" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
  </route>
  <route id="169" town="Town03">
    <waypoint x="125.37" y="80.62" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="125.41" y="161.22" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="170" town="Town03">
    <waypoint x="121.87" y="79.44" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="79.43" y="121.24" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
  </route>
  <route id="171" town="Town03">
    <waypoint x="121.88" y="81.09" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="121.92" y="159.53" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="172" town="Town03">
    <waypoint x="114.90" y="164.26" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="76.53" y="124.78" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
  </route>
  <route id="173" town="Town03">
    <waypoint x="114.94" y="155.93" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="114.84" y="75.64" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="174" town="Town03">
    <waypoint x="118.41" y="162.81" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="160.77" y="117.52" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
  </route>
  <route id="175" town="Town03">
    <waypoint x="118.44" y="155.48" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="118.34" y="75.34" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="176" town="Town03">
    <waypoint x="188.83" y="114.24" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="232.72" y="82.55" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="177" town="Town03">
    <waypoint x="197.00" y="117.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="236.30" y="161.33" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
  </route>
  <route id="178" town="Town03">
    <waypoint x="236.25" y="76.66" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="192.58" y="121.26" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
  </route>
  <route id="179" town="Town03">
    <waypoint x="236.22" y="83.22" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="236.32" y="165.20" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
  </route>
  <route id="180" town="Town03">
    <waypoint x="232.77" y="157.26" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="190.88" y="124.75" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
  </route>
  <route id="181" town="Town03">
    <waypoint x="232.78" y="157.75" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="232.77" y="73.65" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="182" town="Town03">
    <waypoint x="-114.56" y="190.79" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="-77.65" y="232.99" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
  </route>
  <route id="183" town="Town03">
    <waypoint x="-118.05" y="191.72" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="-160.33" y="236.34" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
  </route>
  <route id="184" town="Town03">
    <waypoint x="-163.67" y="232.86" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-125.03" y="193.86" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
  </route>
  <route id="185" town="Town03">
    <waypoint x="-159.59" y="232.83" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-77.65" y="232.99" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
  </route>
  <route id="186" town="Town03">
    <waypoint x="-78.16" y="236.49" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-121.49" y="197.62" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
  </route>
  <route id="187" town="Town03">
    <waypoint x="-81.72" y="236.46" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-157.51" y="236.32" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
  </route>
  <route id="188" town="Town03">
    <waypoint x="39.63" y="237.26" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-1.01" y="193.46" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="189" town="Town03">
    <waypoint x="45.24" y="237.25" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-36.01" y="236.93" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
  </route>
  <route id="190" town="Town03">
    <waypoint x="5.98" y="195.73" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="46.58" y="233.75" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="191" town="Town03">
    <waypoint x="2.48" y="197.73" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-41.69" y="236.86" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
  </route>
  <route id="192" town="Town03">
    <waypoint x="-39.52" y="233.39" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="41.52" y="233.76" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="193" town="Town03">
    <waypoint x="-36.18" y="233.42" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="-4.52" y="198.63" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="194" town="Town03">
    <waypoint x="83.10" y="233.67" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="114.77" y="193.51" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="195" town="Town03">
    <waypoint x="82.70" y="233.67" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="161.18" y="233.47" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
  </route>
  <route id="196" town="Town03">
    <waypoint x="125.28" y="191.76" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="163.16" y="233.46" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
  </route>
  <route id="197" town="Town03">
    <waypoint x="121.79" y="188.97" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="76.78" y="237.18" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="198" town="Town03">
    <waypoint x="165.60" y="236.96" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="88.31" y="237.16" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="78.28" y="237.18" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="199" town="Town03">
    <waypoint x="157.78" y="236.98" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="118.27" y="194.46" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="200" town="Town03">
    <waypoint x="19.12" y="-22.13" z="0.00" pitch="0.0" roll="0.0" yaw="41.5"/>
    <waypoint x="61.11" y="-5.28" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="201" town="Town03">
    <waypoint x="17.28" y="-19.08" z="0.00" pitch="0.0" roll="0.0" yaw="41.5"/>
    <waypoint x="17.28" y="19.08" z="0.00" pitch="0.0" roll="0.0" yaw="138.5"/>
  </route>
  <route id="202" town="Town03">
    <waypoint x="17.28" y="-19.08" z="0.00" pitch="0.0" roll="0.0" yaw="41.5"/>
    <waypoint x="65.90" y="-1.79" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="203" town="Town03">
    <waypoint x="64.14" y="5.22" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="19.12" y="22.13" z="0.00" pitch="0.0" roll="0.0" yaw="138.5"/>
  </route>
  <route id="204" town="Town03">
    <waypoint x="62.24" y="1.72" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="17.28" y="19.08" z="0.00" pitch="0.0" roll="0.0" yaw="138.5"/>
  </route>
  <route id="205" town="Town03">
    <waypoint x="22.13" y="19.12" z="0.00" pitch="0.0" roll="0.0" yaw="131.5"/>
    <waypoint x="5.59" y="64.14" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
  </route>
  <route id="206" town="Town03">
    <waypoint x="19.08" y="17.28" z="0.00" pitch="0.0" roll="0.0" yaw="131.5"/>
    <waypoint x="-19.08" y="17.28" z="0.00" pitch="0.0" roll="0.0" yaw="-131.5"/>
  </route>
  <route id="207" town="Town03">
    <waypoint x="19.08" y="17.28" z="0.00" pitch="0.0" roll="0.0" yaw="131.5"/>
    <waypoint x="2.05" y="59.84" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
  </route>
  <route id="208" town="Town03">
    <waypoint x="-4.90" y="66.22" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="-22.13" y="19.12" z="0.00" pitch="0.0" roll="0.0" yaw="-131.5"/>
  </route>
  <route id="209" town="Town03">
    <waypoint x="-1.42" y="63.55" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="-19.08" y="17.28" z="0.00" pitch="0.0" roll="0.0" yaw="-131.5"/>
  </route>
  <route id="210" town="Town03">
    <waypoint x="-19.12" y="22.13" z="0.00" pitch="0.0" roll="0.0" yaw="-138.5"/>
    <waypoint x="-63.73" y="4.86" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
  </route>
  <route id="211" town="Town03">
    <waypoint x="-17.28" y="19.08" z="0.00" pitch="0.0" roll="0.0" yaw="-138.5"/>
    <waypoint x="-17.28" y="-19.08" z="0.00" pitch="0.0" roll="0.0" yaw="-41.5"/>
  </route>
  <route id="212" town="Town03">
    <waypoint x="-17.28" y="19.08" z="0.00" pitch="0.0" roll="0.0" yaw="-138.5"/>
    <waypoint x="-61.48" y="1.38" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
  </route>
  <route id="213" town="Town03">
    <waypoint x="-63.81" y="-5.64" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="-19.12" y="-22.13" z="0.00" pitch="0.0" roll="0.0" yaw="-41.5"/>
  </route>
  <route id="214" town="Town03">
    <waypoint x="-63.45" y="-2.14" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="-17.28" y="-19.08" z="0.00" pitch="0.0" roll="0.0" yaw="-41.5"/>
  </route>
  <route id="215" town="Town03">
    <waypoint x="-22.13" y="-19.12" z="0.00" pitch="0.0" roll="0.0" yaw="-48.5"/>
    <waypoint x="-4.77" y="-59.17" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
  </route>
  <route id="216" town="Town03">
    <waypoint x="-19.08" y="-17.28" z="0.00" pitch="0.0" roll="0.0" yaw="-48.5"/>
    <waypoint x="19.08" y="-17.28" z="0.00" pitch="0.0" roll="0.0" yaw="48.5"/>
  </route>
  <route id="217" town="Town03">
    <waypoint x="-19.08" y="-17.28" z="0.00" pitch="0.0" roll="0.0" yaw="-48.5"/>
    <waypoint x="-1.18" y="-65.75" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
  </route>
  <route id="218" town="Town03">
    <waypoint x="5.76" y="-60.94" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="22.13" y="-19.12" z="0.00" pitch="0.0" roll="0.0" yaw="48.5"/>
  </route>
  <route id="219" town="Town03">
    <waypoint x="2.32" y="-65.22" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="19.08" y="-17.28" z="0.00" pitch="0.0" roll="0.0" yaw="48.5"/>
  </route>
  <route id="220" town="Town03">
    <waypoint x="-98.90" y="-237.03" z="0.00" pitch="0.0" roll="0.0" yaw="1.1"/>
    <waypoint x="-21.06" y="-236.85" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
  </route>
  <route id="221" town="Town03">
    <waypoint x="-99.09" y="-237.03" z="0.00" pitch="0.0" roll="0.0" yaw="1.1"/>
    <waypoint x="-58.52" y="-198.98" z="1.08" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="222" town="Town03">
    <waypoint x="-26.48" y="-233.27" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-99.16" y="-233.53" z="0.00" pitch="0.0" roll="0.0" yaw="-178.9"/>
  </route>
  <route id="223" town="Town03">
    <waypoint x="-25.56" y="-233.29" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-58.51" y="-194.97" z="1.31" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="224" town="Town03">
    <waypoint x="-62.02" y="-199.44" z="1.05" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-98.03" y="-233.51" z="0.00" pitch="0.0" roll="0.0" yaw="-178.9"/>
  </route>
  <route id="225" town="Town03">
    <waypoint x="-62.01" y="-196.36" z="1.23" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-21.06" y="-236.85" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
  </route>
  <route id="226" town="Town03">
    <waypoint x="-95.00" y="232.83" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-24.89" y="233.55" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
  </route>
  <route id="227" town="Town03">
    <waypoint x="-97.86" y="232.81" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-61.46" y="201.23" z="0.91" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="228" town="Town03">
    <waypoint x="-21.40" y="237.09" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-97.89" y="236.31" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
  </route>
  <route id="229" town="Town03">
    <waypoint x="-20.82" y="237.10" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-61.47" y="196.08" z="1.21" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="230" town="Town03">
    <waypoint x="-57.97" y="198.70" z="1.06" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-97.03" y="236.32" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
  </route>
  <route id="231" town="Town03">
    <waypoint x="-57.97" y="199.72" z="1.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-21.69" y="233.59" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
  </route>
</routes>
