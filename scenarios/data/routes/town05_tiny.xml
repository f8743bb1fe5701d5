<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town05">
    <waypoint x="-84.54" y="-257.85" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-127.54" y="-257.68" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-138.54" y="-257.57" z="0.00" pitch="0.0" roll="0.0" yaw="169.1"/>
    <waypoint x="-147.20" y="-251.34" z="0.00" pitch="0.0" roll="0.0" yaw="121.1"/>
    <waypoint x="-148.63" y="-230.47" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-148.41" y="-197.85" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
  </route>
  <route id="1" town="Town05">
    <waypoint x="-79.10" y="-257.87" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-112.10" y="-257.74" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-145.10" y="-257.62" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-177.58" y="-257.77" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-222.62" y="-258.07" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
  </route>
  <route id="2" town="Town05">
    <waypoint x="-151.87" y="-191.53" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-152.07" y="-222.53" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-150.58" y="-252.24" z="0.00" pitch="0.0" roll="0.0" yaw="-60.7"/>
    <waypoint x="-138.02" y="-261.11" z="0.00" pitch="0.0" roll="0.0" yaw="-3.2"/>
    <waypoint x="-124.20" y="-261.19" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="-82.31" y="-261.36" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
  </route>
  <route id="3" town="Town05">
    <waypoint x="-151.85" y="-189.28" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-152.15" y="-234.28" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-156.83" y="-254.83" z="0.00" pitch="0.0" roll="0.0" yaw="-140.5"/>
    <waypoint x="-177.93" y="-257.77" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-202.11" y="-257.93" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-224.70" y="-258.08" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
  </route>
  <route id="4" town="Town05">
    <waypoint x="-209.59" y="-261.48" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-164.59" y="-261.18" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="-121.99" y="-261.20" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="-90.22" y="-261.33" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
  </route>
  <route id="5" town="Town05">
    <waypoint x="-226.13" y="-261.56" z="0.00" pitch="0.0" roll="0.0" yaw="-1.6"/>
    <waypoint x="-192.13" y="-261.36" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="-158.35" y="-259.84" z="0.00" pitch="0.0" roll="0.0" yaw="26.2"/>
    <waypoint x="-148.75" y="-246.68" z="0.00" pitch="0.0" roll="0.0" yaw="86.7"/>
    <waypoint x="-148.62" y="-230.27" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-148.40" y="-197.04" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
  </route>
  <route id="6" town="Town05">
    <waypoint x="-128.58" y="-261.17" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="-93.58" y="-261.32" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="-59.05" y="-258.99" z="0.00" pitch="0.0" roll="0.0" yaw="30.3"/>
    <waypoint x="-48.88" y="-244.81" z="0.00" pitch="0.0" roll="0.0" yaw="83.2"/>
    <waypoint x="-48.79" y="-228.91" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-48.82" y="-205.81" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-48.85" y="-182.26" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
  </route>
  <route id="7" town="Town05">
    <waypoint x="-120.04" y="-261.21" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="-88.04" y="-261.34" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="-57.04" y="-261.47" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-25.93" y="-261.73" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="-22.84" y="-261.76" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
  </route>
  <route id="8" town="Town05">
    <waypoint x="-55.85" y="-179.91" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-55.81" y="-213.91" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-56.27" y="-246.87" z="0.00" pitch="0.0" roll="0.0" yaw="-103.6"/>
    <waypoint x="-67.56" y="-257.92" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-83.95" y="-257.85" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-119.82" y="-257.71" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
  </route>
  <route id="9" town="Town05">
    <waypoint x="-52.35" y="-186.05" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-52.31" y="-217.05" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-51.39" y="-247.95" z="0.00" pitch="0.0" roll="0.0" yaw="-71.8"/>
    <waypoint x="-41.02" y="-259.69" z="0.00" pitch="0.0" roll="0.0" yaw="-27.9"/>
    <waypoint x="-25.93" y="-261.73" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="-22.84" y="-261.76" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
  </route>
  <route id="10" town="Town05">
    <waypoint x="-22.80" y="-258.26" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-61.80" y="-257.95" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-98.87" y="-257.79" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-125.75" y="-257.69" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
  </route>
  <route id="11" town="Town05">
    <waypoint x="-22.80" y="-258.26" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-34.80" y="-258.09" z="0.00" pitch="0.0" roll="0.0" yaw="175.4"/>
    <waypoint x="-42.99" y="-251.34" z="0.00" pitch="0.0" roll="0.0" yaw="118.0"/>
    <waypoint x="-45.29" y="-230.74" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-45.34" y="-188.34" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
  </route>
  <route id="12" town="Town05">
    <waypoint x="127.91" y="-258.32" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="94.91" y="-258.20" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="63.01" y="-257.43" z="0.00" pitch="0.0" roll="0.0" yaw="153.6"/>
    <waypoint x="54.87" y="-243.38" z="0.00" pitch="0.0" roll="0.0" yaw="91.6"/>
    <waypoint x="55.06" y="-228.45" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="55.37" y="-203.38" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="55.68" y="-178.99" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
  </route>
  <route id="13" town="Town05">
    <waypoint x="118.81" y="-258.28" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="86.81" y="-258.16" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="55.81" y="-258.07" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="25.03" y="-258.25" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="22.16" y="-258.28" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
  </route>
  <route id="14" town="Town05">
    <waypoint x="44.95" y="-197.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="44.46" y="-236.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="39.95" y="-254.33" z="0.00" pitch="0.0" roll="0.0" yaw="-130.7"/>
    <waypoint x="31.18" y="-258.19" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="22.16" y="-258.28" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
  </route>
  <route id="15" town="Town05">
    <waypoint x="48.61" y="-184.95" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="48.18" y="-218.95" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="50.92" y="-252.30" z="0.00" pitch="0.0" roll="0.0" yaw="-56.6"/>
    <waypoint x="64.63" y="-261.50" z="0.00" pitch="0.0" roll="0.0" yaw="-7.4"/>
    <waypoint x="80.70" y="-261.64" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="105.63" y="-261.73" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="129.66" y="-261.83" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
  </route>
  <route id="16" town="Town05">
    <waypoint x="22.19" y="-261.78" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="61.19" y="-261.57" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="97.76" y="-261.71" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="124.61" y="-261.81" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
  </route>
  <route id="17" town="Town05">
    <waypoint x="22.19" y="-261.78" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="38.05" y="-260.61" z="0.00" pitch="0.0" roll="0.0" yaw="21.8"/>
    <waypoint x="49.10" y="-250.87" z="0.00" pitch="0.0" roll="0.0" yaw="59.4"/>
    <waypoint x="51.66" y="-220.29" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="52.04" y="-190.53" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="52.16" y="-180.98" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
  </route>
  <route id="18" town="Town05">
    <waypoint x="76.97" y="-261.63" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="109.97" y="-261.75" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="141.84" y="-260.92" z="0.00" pitch="0.0" roll="0.0" yaw="22.3"/>
    <waypoint x="152.07" y="-248.24" z="0.00" pitch="0.0" roll="0.0" yaw="82.0"/>
    <waypoint x="151.99" y="-233.28" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
    <waypoint x="151.57" y="-188.97" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
  </route>
  <route id="19" town="Town05">
    <waypoint x="89.80" y="-261.68" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="134.80" y="-261.84" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="179.04" y="-261.86" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="210.64" y="-261.81" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="20" town="Town05">
    <waypoint x="148.08" y="-190.91" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="148.52" y="-235.91" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="148.59" y="-247.91" z="0.00" pitch="0.0" roll="0.0" yaw="-93.2"/>
    <waypoint x="142.60" y="-256.71" z="0.00" pitch="0.0" roll="0.0" yaw="-148.5"/>
    <waypoint x="121.04" y="-258.29" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="86.63" y="-258.16" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
  </route>
  <route id="21" town="Town05">
    <waypoint x="148.07" y="-189.29" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="148.38" y="-221.29" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="150.31" y="-252.99" z="0.00" pitch="0.0" roll="0.0" yaw="-60.0"/>
    <waypoint x="162.90" y="-261.85" z="0.00" pitch="0.0" roll="0.0" yaw="-2.8"/>
    <waypoint x="177.85" y="-261.86" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="201.90" y="-261.82" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="224.58" y="-261.79" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
  </route>
  <route id="22" town="Town05">
    <waypoint x="225.23" y="-258.29" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="190.23" y="-258.34" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="156.23" y="-258.39" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="122.45" y="-258.30" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="92.29" y="-258.19" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
  </route>
  <route id="23" town="Town05">
    <waypoint x="209.91" y="-258.31" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="168.91" y="-258.37" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="158.25" y="-256.69" z="0.00" pitch="0.0" roll="0.0" yaw="148.9"/>
    <waypoint x="152.36" y="-248.90" z="0.00" pitch="0.0" roll="0.0" yaw="101.1"/>
    <waypoint x="151.96" y="-230.21" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
    <waypoint x="151.62" y="-194.42" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
  </route>
  <route id="24" town="Town05">
    <waypoint x="-178.71" y="-137.78" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-209.71" y="-138.15" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-240.63" y="-137.89" z="0.00" pitch="0.0" roll="0.0" yaw="158.1"/>
    <waypoint x="-248.64" y="-125.34" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
    <waypoint x="-248.46" y="-111.63" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="-248.03" y="-79.32" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
  </route>
  <route id="25" town="Town05">
    <waypoint x="-177.83" y="-137.77" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-209.83" y="-138.15" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-241.71" y="-139.35" z="0.00" pitch="0.0" roll="0.0" yaw="-157.2"/>
    <waypoint x="-252.15" y="-151.90" z="0.00" pitch="0.0" roll="0.0" yaw="-98.1"/>
    <waypoint x="-252.20" y="-167.05" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-251.99" y="-210.37" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="26" town="Town05">
    <waypoint x="-251.36" y="-66.17" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="-251.79" y="-99.17" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="-251.50" y="-131.09" z="0.00" pitch="0.0" roll="0.0" yaw="-72.3"/>
    <waypoint x="-239.25" y="-141.83" z="0.00" pitch="0.0" roll="0.0" yaw="-8.0"/>
    <waypoint x="-223.80" y="-141.81" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="-179.98" y="-141.30" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
  </route>
  <route id="27" town="Town05">
    <waypoint x="-251.43" y="-71.51" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="-251.86" y="-104.51" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="-252.25" y="-136.50" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-252.19" y="-168.74" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-252.04" y="-199.81" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="28" town="Town05">
    <waypoint x="-248.47" y="-214.84" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-248.63" y="-182.84" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-248.61" y="-151.85" z="0.00" pitch="0.0" roll="0.0" yaw="79.7"/>
    <waypoint x="-237.39" y="-141.97" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="-222.71" y="-141.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="-197.39" y="-141.50" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="-173.45" y="-141.22" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
  </route>
  <route id="29" town="Town05">
    <waypoint x="-248.53" y="-203.19" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-248.75" y="-158.19" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-248.48" y="-113.39" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
    <waypoint x="-247.89" y="-68.31" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
  </route>
  <route id="30" town="Town05">
    <waypoint x="-217.50" y="-141.74" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="-185.50" y="-141.36" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="-153.50" y="-141.03" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-122.53" y="-141.39" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="-99.51" y="-141.77" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="-76.15" y="-142.16" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
  </route>
  <route id="31" town="Town05">
    <waypoint x="-211.70" y="-141.67" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="-170.70" y="-141.19" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="-159.77" y="-141.65" z="0.00" pitch="0.0" roll="0.0" yaw="-21.8"/>
    <waypoint x="-152.58" y="-148.27" z="0.00" pitch="0.0" roll="0.0" yaw="-63.0"/>
    <waypoint x="-151.70" y="-166.94" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-151.87" y="-192.12" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-152.03" y="-215.75" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="32" town="Town05">
    <waypoint x="-210.28" y="-141.65" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="-168.28" y="-141.16" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="-156.62" y="-139.25" z="0.00" pitch="0.0" roll="0.0" yaw="29.8"/>
    <waypoint x="-149.66" y="-132.24" z="0.00" pitch="0.0" roll="0.0" yaw="60.3"/>
    <waypoint x="-147.71" y="-112.32" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="-147.20" y="-67.87" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
  </route>
  <route id="33" town="Town05">
    <waypoint x="-77.52" y="-138.63" z="0.00" pitch="0.0" roll="0.0" yaw="179.1"/>
    <waypoint x="-111.52" y="-138.07" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="-145.51" y="-137.55" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-179.60" y="-137.79" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-215.02" y="-138.21" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
  </route>
  <route id="34" town="Town05">
    <waypoint x="-84.20" y="-138.52" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="-115.20" y="-138.01" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="-145.37" y="-141.05" z="0.00" pitch="0.0" roll="0.0" yaw="-141.6"/>
    <waypoint x="-151.63" y="-155.02" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-151.72" y="-169.56" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-151.97" y="-206.71" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="35" town="Town05">
    <waypoint x="-75.33" y="-138.67" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="-106.33" y="-138.16" z="0.00" pitch="0.0" roll="0.0" yaw="179.1"/>
    <waypoint x="-137.32" y="-137.61" z="0.00" pitch="0.0" roll="0.0" yaw="175.4"/>
    <waypoint x="-147.83" y="-126.97" z="0.00" pitch="0.0" roll="0.0" yaw="93.0"/>
    <waypoint x="-147.71" y="-112.32" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="-147.20" y="-67.87" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
  </route>
  <route id="36" town="Town05">
    <waypoint x="-148.54" y="-216.95" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-148.30" y="-181.95" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-148.95" y="-148.06" z="0.00" pitch="0.0" roll="0.0" yaw="112.2"/>
    <waypoint x="-162.49" y="-137.60" z="0.00" pitch="0.0" roll="0.0" yaw="177.7"/>
    <waypoint x="-178.04" y="-137.77" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-208.80" y="-138.13" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
  </route>
  <route id="37" town="Town05">
    <waypoint x="-148.51" y="-212.57" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-148.30" y="-181.57" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-148.06" y="-151.57" z="0.00" pitch="0.0" roll="0.0" yaw="85.9"/>
    <waypoint x="-137.36" y="-141.18" z="0.00" pitch="0.0" roll="0.0" yaw="2.8"/>
    <waypoint x="-122.95" y="-141.38" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="-78.70" y="-142.11" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
  </route>
  <route id="38" town="Town05">
    <waypoint x="-148.41" y="-198.29" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-148.12" y="-154.29" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-147.69" y="-110.77" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="-147.34" y="-79.43" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
  </route>
  <route id="39" town="Town05">
    <waypoint x="-150.79" y="-75.37" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="-151.27" y="-117.37" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="-151.71" y="-128.33" z="0.00" pitch="0.0" roll="0.0" yaw="-107.0"/>
    <waypoint x="-158.66" y="-136.48" z="0.00" pitch="0.0" roll="0.0" yaw="-152.9"/>
    <waypoint x="-178.72" y="-137.78" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-211.49" y="-138.17" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
  </route>
  <route id="40" town="Town05">
    <waypoint x="-150.74" y="-71.14" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="-151.10" y="-102.14" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="-149.40" y="-132.76" z="0.00" pitch="0.0" roll="0.0" yaw="-57.9"/>
    <waypoint x="-136.54" y="-141.16" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="-122.71" y="-141.39" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="-77.22" y="-142.14" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
  </route>
  <route id="41" town="Town05">
    <waypoint x="-150.70" y="-67.83" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="-151.09" y="-101.83" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="-151.47" y="-135.83" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="-151.72" y="-168.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-151.95" y="-203.28" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="42" town="Town05">
    <waypoint x="-131.69" y="-141.24" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="-93.70" y="-141.87" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="-55.70" y="-142.47" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="-18.32" y="-142.66" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="14.19" y="-142.75" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="43" town="Town05">
    <waypoint x="-131.60" y="-141.24" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="-97.60" y="-141.80" z="0.00" pitch="0.0" roll="0.0" yaw="-0.9"/>
    <waypoint x="-63.77" y="-143.23" z="0.00" pitch="0.0" roll="0.0" yaw="-26.6"/>
    <waypoint x="-55.88" y="-158.50" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-55.86" y="-174.82" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-55.81" y="-212.28" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="44" town="Town05">
    <waypoint x="-129.93" y="-141.27" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="-93.93" y="-141.86" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="-58.48" y="-139.57" z="0.00" pitch="0.0" roll="0.0" yaw="32.0"/>
    <waypoint x="-48.56" y="-124.21" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
    <waypoint x="-48.21" y="-107.63" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
    <waypoint x="-47.47" y="-72.42" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
  </route>
  <route id="45" town="Town05">
    <waypoint x="18.84" y="-139.26" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-15.16" y="-139.17" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-49.16" y="-139.03" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="-82.06" y="-138.56" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="-107.15" y="-138.14" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="-131.74" y="-137.74" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
  </route>
  <route id="46" town="Town05">
    <waypoint x="18.81" y="-139.26" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-13.19" y="-139.18" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-44.26" y="-143.04" z="0.00" pitch="0.0" roll="0.0" yaw="-142.1"/>
    <waypoint x="-52.38" y="-157.35" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-52.36" y="-172.53" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-52.32" y="-203.15" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="47" town="Town05">
    <waypoint x="26.06" y="-139.28" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-5.94" y="-139.20" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-36.86" y="-138.54" z="0.00" pitch="0.0" roll="0.0" yaw="159.4"/>
    <waypoint x="-45.03" y="-125.57" z="0.00" pitch="0.0" roll="0.0" yaw="95.8"/>
    <waypoint x="-44.78" y="-110.81" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
    <waypoint x="-43.87" y="-67.63" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
  </route>
  <route id="48" town="Town05">
    <waypoint x="-45.32" y="-206.65" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-45.38" y="-163.65" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-39.16" y="-144.52" z="0.00" pitch="0.0" roll="0.0" yaw="37.0"/>
    <waypoint x="-18.49" y="-142.66" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="13.53" y="-142.75" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="49" town="Town05">
    <waypoint x="-45.32" y="-207.46" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-45.36" y="-173.46" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-45.31" y="-140.46" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="-44.71" y="-107.78" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
    <waypoint x="-43.98" y="-72.81" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
  </route>
  <route id="50" town="Town05">
    <waypoint x="-48.82" y="-205.71" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-48.86" y="-174.71" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-54.42" y="-145.22" z="0.00" pitch="0.0" roll="0.0" yaw="132.2"/>
    <waypoint x="-68.53" y="-138.78" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="-82.71" y="-138.55" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="-114.46" y="-138.02" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
  </route>
  <route id="51" town="Town05">
    <waypoint x="-48.81" y="-210.55" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-48.86" y="-175.55" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-48.82" y="-141.55" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="-48.22" y="-107.95" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
    <waypoint x="-47.50" y="-73.72" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
  </route>
  <route id="52" town="Town05">
    <waypoint x="-54.60" y="-78.20" z="0.00" pitch="0.0" roll="0.0" yaw="-91.2"/>
    <waypoint x="-55.43" y="-118.19" z="0.00" pitch="0.0" roll="0.0" yaw="-91.2"/>
    <waypoint x="-61.46" y="-136.49" z="0.00" pitch="0.0" roll="0.0" yaw="-139.5"/>
    <waypoint x="-80.54" y="-138.58" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="-122.64" y="-137.89" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
  </route>
  <route id="53" town="Town05">
    <waypoint x="-54.57" y="-76.74" z="0.00" pitch="0.0" roll="0.0" yaw="-91.2"/>
    <waypoint x="-55.26" y="-109.73" z="0.00" pitch="0.0" roll="0.0" yaw="-91.2"/>
    <waypoint x="-55.82" y="-141.73" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="-55.86" y="-173.59" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-55.82" y="-207.35" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="54" town="Town05">
    <waypoint x="-50.87" y="-67.49" z="0.00" pitch="0.0" roll="0.0" yaw="-91.2"/>
    <waypoint x="-51.56" y="-100.48" z="0.00" pitch="0.0" roll="0.0" yaw="-91.2"/>
    <waypoint x="-49.33" y="-132.93" z="0.00" pitch="0.0" roll="0.0" yaw="-56.9"/>
    <waypoint x="-35.86" y="-142.48" z="0.00" pitch="0.0" roll="0.0" yaw="-7.3"/>
    <waypoint x="-20.38" y="-142.66" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="23.53" y="-142.78" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
  </route>
  <route id="55" town="Town05">
    <waypoint x="-51.11" y="-78.98" z="0.00" pitch="0.0" roll="0.0" yaw="-91.2"/>
    <waypoint x="-51.76" y="-109.97" z="0.00" pitch="0.0" roll="0.0" yaw="-91.2"/>
    <waypoint x="-52.32" y="-140.97" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="-52.37" y="-171.20" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-52.31" y="-215.58" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="56" town="Town05">
    <waypoint x="-14.87" y="-142.67" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="17.13" y="-142.76" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="49.13" y="-142.78" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="80.83" y="-142.33" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="122.83" y="-141.60" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
  </route>
  <route id="57" town="Town05">
    <waypoint x="-28.86" y="-142.64" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="4.14" y="-142.72" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="36.12" y="-143.04" z="0.00" pitch="0.0" roll="0.0" yaw="-12.2"/>
    <waypoint x="45.39" y="-156.24" z="0.00" pitch="0.0" roll="0.0" yaw="-84.1"/>
    <waypoint x="45.28" y="-171.42" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="44.72" y="-215.87" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
  </route>
  <route id="58" town="Town05">
    <waypoint x="-25.91" y="-142.64" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="8.09" y="-142.73" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="41.71" y="-140.71" z="0.00" pitch="0.0" roll="0.0" yaw="28.6"/>
    <waypoint x="52.28" y="-126.81" z="0.00" pitch="0.0" roll="0.0" yaw="79.1"/>
    <waypoint x="52.32" y="-111.15" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
    <waypoint x="51.84" y="-68.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
  </route>
  <route id="59" town="Town05">
    <waypoint x="125.85" y="-138.05" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="90.86" y="-138.66" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="55.86" y="-139.22" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="20.71" y="-139.27" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-22.78" y="-139.15" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="60" town="Town05">
    <waypoint x="123.02" y="-138.10" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="89.03" y="-138.69" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="56.27" y="-143.88" z="0.00" pitch="0.0" roll="0.0" yaw="-139.4"/>
    <waypoint x="48.94" y="-158.61" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="48.73" y="-175.06" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="48.26" y="-212.53" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
  </route>
  <route id="61" town="Town05">
    <waypoint x="131.31" y="-137.95" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="98.32" y="-138.53" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="66.32" y="-138.99" z="0.00" pitch="0.0" roll="0.0" yaw="169.0"/>
    <waypoint x="56.16" y="-126.56" z="0.00" pitch="0.0" roll="0.0" yaw="101.0"/>
    <waypoint x="55.82" y="-111.17" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="55.35" y="-69.31" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
  </route>
  <route id="62" town="Town05">
    <waypoint x="55.28" y="-211.16" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="55.84" y="-166.16" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="61.95" y="-144.88" z="0.00" pitch="0.0" roll="0.0" yaw="41.8"/>
    <waypoint x="82.99" y="-142.29" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="114.64" y="-141.74" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
  </route>
  <route id="63" town="Town05">
    <waypoint x="55.26" y="-212.69" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="55.69" y="-178.69" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="56.05" y="-144.69" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="55.82" y="-111.18" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="55.35" y="-69.36" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
  </route>
  <route id="64" town="Town05">
    <waypoint x="51.69" y="-218.07" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="52.13" y="-183.07" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="50.01" y="-149.54" z="0.00" pitch="0.0" roll="0.0" yaw="120.7"/>
    <waypoint x="35.82" y="-139.40" z="0.00" pitch="0.0" roll="0.0" yaw="172.7"/>
    <waypoint x="19.77" y="-139.27" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-4.17" y="-139.20" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-28.42" y="-139.14" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
  </route>
  <route id="65" town="Town05">
    <waypoint x="51.84" y="-206.10" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="52.24" y="-174.10" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="52.56" y="-142.10" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="52.32" y="-110.81" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="51.82" y="-66.94" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
  </route>
  <route id="66" town="Town05">
    <waypoint x="44.82" y="-67.02" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="45.17" y="-98.02" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="44.81" y="-128.95" z="0.00" pitch="0.0" roll="0.0" yaw="-107.0"/>
    <waypoint x="34.03" y="-139.31" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="19.65" y="-139.27" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-4.97" y="-139.20" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-29.15" y="-139.13" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
  </route>
  <route id="67" town="Town05">
    <waypoint x="44.82" y="-67.02" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="45.21" y="-102.02" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="45.55" y="-137.02" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="45.26" y="-172.28" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="44.95" y="-197.01" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="44.65" y="-221.01" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
  </route>
  <route id="68" town="Town05">
    <waypoint x="48.32" y="-66.98" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="48.70" y="-100.98" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="52.62" y="-134.13" z="0.00" pitch="0.0" roll="0.0" yaw="-52.8"/>
    <waypoint x="66.79" y="-142.55" z="0.00" pitch="0.0" roll="0.0" yaw="-1.5"/>
    <waypoint x="82.78" y="-142.30" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="113.80" y="-141.76" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
  </route>
  <route id="69" town="Town05">
    <waypoint x="48.32" y="-66.98" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="48.71" y="-101.98" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="49.05" y="-136.98" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="48.77" y="-172.22" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="48.45" y="-196.97" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="48.16" y="-220.45" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
  </route>
  <route id="70" town="Town05">
    <waypoint x="76.82" y="-142.40" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="110.81" y="-141.81" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="144.81" y="-141.25" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="178.71" y="-141.33" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="212.86" y="-141.56" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
  </route>
  <route id="71" town="Town05">
    <waypoint x="82.30" y="-142.30" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="125.29" y="-141.56" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="144.90" y="-145.84" z="0.00" pitch="0.0" roll="0.0" yaw="-49.8"/>
    <waypoint x="147.85" y="-166.41" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="148.28" y="-211.44" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
  </route>
  <route id="72" town="Town05">
    <waypoint x="83.79" y="-142.28" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="128.78" y="-141.50" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="140.65" y="-140.39" z="0.00" pitch="0.0" roll="0.0" yaw="23.0"/>
    <waypoint x="148.82" y="-133.29" z="0.00" pitch="0.0" roll="0.0" yaw="57.7"/>
    <waypoint x="150.97" y="-112.95" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="150.78" y="-70.78" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
  </route>
  <route id="73" town="Town05">
    <waypoint x="210.13" y="-138.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="165.13" y="-137.74" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="121.06" y="-138.13" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="90.31" y="-138.67" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
  </route>
  <route id="74" town="Town05">
    <waypoint x="220.49" y="-138.11" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="188.49" y="-137.90" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="156.75" y="-139.23" z="0.00" pitch="0.0" roll="0.0" yaw="-154.0"/>
    <waypoint x="147.72" y="-152.70" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="147.86" y="-167.56" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="148.15" y="-198.04" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
  </route>
  <route id="75" town="Town05">
    <waypoint x="214.01" y="-138.07" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="172.01" y="-137.79" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="153.01" y="-132.01" z="0.00" pitch="0.0" roll="0.0" yaw="125.4"/>
    <waypoint x="150.97" y="-112.56" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="150.77" y="-68.44" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="76" town="Town05">
    <waypoint x="151.81" y="-213.92" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
    <waypoint x="151.49" y="-180.92" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
    <waypoint x="150.24" y="-148.06" z="0.00" pitch="0.0" roll="0.0" yaw="112.9"/>
    <waypoint x="137.47" y="-137.92" z="0.00" pitch="0.0" roll="0.0" yaw="172.5"/>
    <waypoint x="121.97" y="-138.11" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="98.48" y="-138.52" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="75.28" y="-138.93" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
  </route>
  <route id="77" town="Town05">
    <waypoint x="151.80" y="-212.88" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
    <waypoint x="151.50" y="-181.88" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
    <waypoint x="151.36" y="-150.89" z="0.00" pitch="0.0" roll="0.0" yaw="79.8"/>
    <waypoint x="162.69" y="-141.23" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="177.88" y="-141.33" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="209.53" y="-141.54" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
  </route>
  <route id="78" town="Town05">
    <waypoint x="151.65" y="-198.08" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
    <waypoint x="151.24" y="-155.08" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
    <waypoint x="150.97" y="-112.56" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="150.77" y="-68.44" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="79" town="Town05">
    <waypoint x="147.32" y="-78.61" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="147.50" y="-119.61" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="146.52" y="-130.45" z="0.00" pitch="0.0" roll="0.0" yaw="-116.4"/>
    <waypoint x="139.42" y="-137.19" z="0.00" pitch="0.0" roll="0.0" yaw="-157.2"/>
    <waypoint x="119.28" y="-138.16" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="83.19" y="-138.79" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
  </route>
  <route id="80" town="Town05">
    <waypoint x="147.27" y="-68.45" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="147.42" y="-100.45" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="149.14" y="-132.17" z="0.00" pitch="0.0" roll="0.0" yaw="-60.4"/>
    <waypoint x="161.64" y="-141.19" z="0.00" pitch="0.0" roll="0.0" yaw="-3.3"/>
    <waypoint x="176.82" y="-141.32" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="200.63" y="-141.48" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="224.31" y="-141.64" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
  </route>
  <route id="81" town="Town05">
    <waypoint x="147.28" y="-70.47" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="147.43" y="-103.47" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="147.58" y="-135.47" z="0.00" pitch="0.0" roll="0.0" yaw="-89.6"/>
    <waypoint x="147.86" y="-167.20" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="148.10" y="-192.47" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="148.33" y="-216.15" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
  </route>
  <route id="82" town="Town05">
    <waypoint x="174.81" y="-141.31" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="208.81" y="-141.54" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="242.59" y="-140.36" z="0.00" pitch="0.0" roll="0.0" yaw="25.9"/>
    <waypoint x="251.96" y="-126.09" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="251.93" y="-109.78" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="251.86" y="-72.95" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
  </route>
  <route id="83" town="Town05">
    <waypoint x="190.47" y="-141.41" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="229.47" y="-141.67" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="247.02" y="-148.23" z="0.00" pitch="0.0" roll="0.0" yaw="-58.9"/>
    <waypoint x="248.44" y="-167.41" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="248.39" y="-190.96" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="248.34" y="-214.16" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="84" town="Town05">
    <waypoint x="248.37" y="-81.12" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="248.45" y="-120.12" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="247.88" y="-130.05" z="0.00" pitch="0.0" roll="0.0" yaw="-112.1"/>
    <waypoint x="241.24" y="-137.22" z="0.00" pitch="0.0" roll="0.0" yaw="-153.2"/>
    <waypoint x="222.38" y="-138.13" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="197.40" y="-137.96" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="173.04" y="-137.80" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
  </route>
  <route id="85" town="Town05">
    <waypoint x="248.35" y="-71.30" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="248.42" y="-104.30" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="248.48" y="-136.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="248.44" y="-167.86" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="248.39" y="-192.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="248.34" y="-216.85" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="86" town="Town05">
    <waypoint x="251.85" y="-211.32" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="251.91" y="-178.32" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="249.51" y="-145.84" z="0.00" pitch="0.0" roll="0.0" yaw="122.7"/>
    <waypoint x="235.21" y="-138.21" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="220.34" y="-138.11" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="184.59" y="-137.87" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
  </route>
  <route id="87" town="Town05">
    <waypoint x="251.84" y="-213.64" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="251.91" y="-179.64" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="251.98" y="-145.64" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="251.94" y="-111.73" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="251.87" y="-80.73" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
  </route>
  <route id="88" town="Town05">
    <waypoint x="-171.54" y="-40.72" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="-204.54" y="-40.18" z="0.00" pitch="0.0" roll="0.0" yaw="179.1"/>
    <waypoint x="-237.43" y="-38.84" z="0.00" pitch="0.0" roll="0.0" yaw="162.6"/>
    <waypoint x="-247.58" y="-26.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-247.59" y="-11.62" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-247.59" y="23.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="89" town="Town05">
    <waypoint x="-180.51" y="-44.08" z="0.00" pitch="0.0" roll="0.0" yaw="179.1"/>
    <waypoint x="-213.51" y="-43.53" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="-244.26" y="-48.03" z="0.00" pitch="0.0" roll="0.0" yaw="-138.2"/>
    <waypoint x="-251.32" y="-62.85" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="-251.51" y="-77.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="-251.96" y="-112.22" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
  </route>
  <route id="90" town="Town05">
    <waypoint x="-248.60" y="-122.40" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="-248.17" y="-89.40" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="-246.75" y="-57.59" z="0.00" pitch="0.0" roll="0.0" yaw="63.2"/>
    <waypoint x="-232.23" y="-50.23" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="-217.55" y="-50.47" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="-186.45" y="-50.98" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
  </route>
  <route id="91" town="Town05">
    <waypoint x="-248.40" y="-107.39" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="-247.98" y="-75.39" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
    <waypoint x="-247.63" y="-43.39" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-247.59" y="-11.62" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-247.59" y="23.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="92" town="Town05">
    <waypoint x="-251.09" y="23.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-251.09" y="-9.90" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-245.49" y="-40.36" z="0.00" pitch="0.0" roll="0.0" yaw="-45.5"/>
    <waypoint x="-230.35" y="-46.76" z="0.00" pitch="0.0" roll="0.0" yaw="-0.9"/>
    <waypoint x="-215.52" y="-47.00" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="-178.51" y="-47.61" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
  </route>
  <route id="93" town="Town05">
    <waypoint x="-251.09" y="23.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-251.09" y="-10.90" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-251.14" y="-44.90" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-251.51" y="-77.47" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="-251.95" y="-111.38" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
  </route>
  <route id="94" town="Town05">
    <waypoint x="-223.17" y="-50.37" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="-187.17" y="-50.97" z="0.00" pitch="0.0" roll="0.0" yaw="-0.9"/>
    <waypoint x="-151.18" y="-51.50" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="-115.26" y="-51.49" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-79.47" y="-51.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
  </route>
  <route id="95" town="Town05">
    <waypoint x="-219.85" y="-50.43" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="-174.86" y="-51.17" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="-153.35" y="-56.77" z="0.00" pitch="0.0" roll="0.0" yaw="-45.1"/>
    <waypoint x="-150.82" y="-78.28" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="-151.18" y="-109.61" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
  </route>
  <route id="96" town="Town05">
    <waypoint x="-227.86" y="-46.80" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="-190.86" y="-47.41" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="-153.87" y="-47.98" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="-116.56" y="-48.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-84.64" y="-47.90" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
  </route>
  <route id="97" town="Town05">
    <waypoint x="-217.03" y="-46.98" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="-184.03" y="-47.52" z="0.00" pitch="0.0" roll="0.0" yaw="-0.9"/>
    <waypoint x="-168.04" y="-47.78" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="-153.44" y="-42.62" z="0.00" pitch="0.0" roll="0.0" yaw="43.3"/>
    <waypoint x="-146.95" y="-27.56" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-146.95" y="-12.73" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-146.95" y="23.65" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="98" town="Town05">
    <waypoint x="-84.74" y="-40.90" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-116.74" y="-41.00" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-148.74" y="-41.02" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-179.72" y="-40.59" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="-204.73" y="-40.18" z="0.00" pitch="0.0" roll="0.0" yaw="179.1"/>
    <waypoint x="-227.75" y="-39.80" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
  </route>
  <route id="99" town="Town05">
    <waypoint x="-70.19" y="-40.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-103.19" y="-40.95" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-136.14" y="-40.48" z="0.00" pitch="0.0" roll="0.0" yaw="163.4"/>
    <waypoint x="-146.95" y="-29.01" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-146.95" y="-12.73" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-146.95" y="23.65" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="100" town="Town05">
    <waypoint x="-70.18" y="-44.35" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-108.18" y="-44.47" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-145.18" y="-44.54" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-181.27" y="-44.06" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="-214.58" y="-43.52" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
  </route>
  <route id="101" town="Town05">
    <waypoint x="-74.05" y="-44.36" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-108.05" y="-44.47" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-140.53" y="-47.20" z="0.00" pitch="0.0" roll="0.0" yaw="-147.1"/>
    <waypoint x="-150.39" y="-60.50" z="0.00" pitch="0.0" roll="0.0" yaw="-101.5"/>
    <waypoint x="-150.80" y="-76.42" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="-151.29" y="-119.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
  </route>
  <route id="102" town="Town05">
    <waypoint x="-147.81" y="-121.03" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="-147.42" y="-87.03" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="-150.24" y="-53.69" z="0.00" pitch="0.0" roll="0.0" yaw="124.7"/>
    <waypoint x="-163.92" y="-44.42" z="0.00" pitch="0.0" roll="0.0" yaw="172.3"/>
    <waypoint x="-179.67" y="-44.09" z="0.00" pitch="0.0" roll="0.0" yaw="179.1"/>
    <waypoint x="-203.91" y="-43.69" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="-227.17" y="-43.31" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
  </route>
  <route id="103" town="Town05">
    <waypoint x="-147.68" y="-109.58" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="-147.20" y="-67.58" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="-144.68" y="-57.23" z="0.00" pitch="0.0" roll="0.0" yaw="48.1"/>
    <waypoint x="-136.21" y="-52.16" z="0.00" pitch="0.0" roll="0.0" yaw="16.6"/>
    <waypoint x="-116.43" y="-51.50" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-84.15" y="-51.39" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
  </route>
  <route id="104" town="Town05">
    <waypoint x="-147.81" y="-121.21" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="-147.40" y="-85.21" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="-147.02" y="-49.21" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-146.95" y="-13.83" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-146.95" y="19.23" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="105" town="Town05">
    <waypoint x="-150.45" y="23.65" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-150.45" y="-21.35" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-151.33" y="-33.20" z="0.00" pitch="0.0" roll="0.0" yaw="-117.4"/>
    <waypoint x="-159.79" y="-39.85" z="0.00" pitch="0.0" roll="0.0" yaw="-160.1"/>
    <waypoint x="-182.15" y="-40.55" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="-218.25" y="-39.95" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
  </route>
  <route id="106" town="Town05">
    <waypoint x="-150.45" y="23.65" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-150.45" y="-9.35" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-146.23" y="-40.32" z="0.00" pitch="0.0" roll="0.0" yaw="-52.0"/>
    <waypoint x="-131.72" y="-48.05" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-116.83" y="-48.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-85.73" y="-47.90" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
  </route>
  <route id="107" town="Town05">
    <waypoint x="-150.45" y="17.44" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-150.45" y="-14.56" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-150.50" y="-45.56" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-150.80" y="-76.72" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="-151.31" y="-121.17" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
  </route>
  <route id="108" town="Town05">
    <waypoint x="-126.90" y="-51.53" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-89.90" y="-51.41" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-53.90" y="-51.29" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-17.89" y="-51.10" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="5.10" y="-50.97" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="28.36" y="-50.84" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
  </route>
  <route id="109" town="Town05">
    <waypoint x="-121.22" y="-51.51" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-76.22" y="-51.37" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-64.22" y="-51.40" z="0.00" pitch="0.0" roll="0.0" yaw="-3.9"/>
    <waypoint x="-55.62" y="-57.68" z="0.00" pitch="0.0" roll="0.0" yaw="-57.8"/>
    <waypoint x="-54.61" y="-78.92" z="0.00" pitch="0.0" roll="0.0" yaw="-91.2"/>
    <waypoint x="-55.33" y="-113.44" z="0.00" pitch="0.0" roll="0.0" yaw="-91.2"/>
  </route>
  <route id="110" town="Town05">
    <waypoint x="-114.96" y="-47.99" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-81.96" y="-47.89" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-48.96" y="-47.77" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-16.35" y="-47.59" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="16.10" y="-47.41" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
  </route>
  <route id="111" town="Town05">
    <waypoint x="-113.63" y="-47.99" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-81.63" y="-47.89" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-65.63" y="-47.83" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-52.57" y="-41.39" z="0.00" pitch="0.0" roll="0.0" yaw="47.1"/>
    <waypoint x="-47.86" y="-12.23" z="0.00" pitch="0.0" roll="0.0" yaw="91.6"/>
    <waypoint x="-48.88" y="24.54" z="0.00" pitch="0.0" roll="0.0" yaw="91.6"/>
  </route>
  <route id="112" town="Town05">
    <waypoint x="22.87" y="-40.37" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-13.13" y="-40.58" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-48.13" y="-40.77" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-82.15" y="-40.89" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-118.01" y="-41.00" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
  </route>
  <route id="113" town="Town05">
    <waypoint x="28.30" y="-40.34" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-3.70" y="-40.52" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-35.61" y="-39.98" z="0.00" pitch="0.0" roll="0.0" yaw="158.6"/>
    <waypoint x="-43.93" y="-27.52" z="0.00" pitch="0.0" roll="0.0" yaw="91.6"/>
    <waypoint x="-44.36" y="-12.14" z="0.00" pitch="0.0" roll="0.0" yaw="91.6"/>
    <waypoint x="-45.38" y="24.63" z="0.00" pitch="0.0" roll="0.0" yaw="91.6"/>
  </route>
  <route id="114" town="Town05">
    <waypoint x="13.01" y="-43.93" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-17.99" y="-44.10" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-48.99" y="-44.27" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-79.68" y="-44.38" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-103.99" y="-44.46" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-127.21" y="-44.53" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
  </route>
  <route id="115" town="Town05">
    <waypoint x="15.27" y="-43.91" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-15.73" y="-44.09" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-44.24" y="-49.68" z="0.00" pitch="0.0" roll="0.0" yaw="-137.7"/>
    <waypoint x="-50.79" y="-63.75" z="0.00" pitch="0.0" roll="0.0" yaw="-91.2"/>
    <waypoint x="-51.09" y="-78.06" z="0.00" pitch="0.0" roll="0.0" yaw="-91.2"/>
    <waypoint x="-51.76" y="-109.76" z="0.00" pitch="0.0" roll="0.0" yaw="-91.2"/>
  </route>
  <route id="116" town="Town05">
    <waypoint x="-44.94" y="-118.46" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
    <waypoint x="-44.02" y="-74.47" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
    <waypoint x="-38.97" y="-54.01" z="0.00" pitch="0.0" roll="0.0" yaw="39.0"/>
    <waypoint x="-18.71" y="-51.11" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="23.47" y="-50.87" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
  </route>
  <route id="117" town="Town05">
    <waypoint x="-44.96" y="-119.44" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
    <waypoint x="-44.20" y="-83.45" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
    <waypoint x="-43.62" y="-48.45" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-44.32" y="-13.71" z="0.00" pitch="0.0" roll="0.0" yaw="91.6"/>
    <waypoint x="-45.20" y="18.36" z="0.00" pitch="0.0" roll="0.0" yaw="91.6"/>
  </route>
  <route id="118" town="Town05">
    <waypoint x="-48.46" y="-119.37" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
    <waypoint x="-47.77" y="-86.38" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
    <waypoint x="-50.01" y="-53.94" z="0.00" pitch="0.0" roll="0.0" yaw="123.3"/>
    <waypoint x="-63.53" y="-44.45" z="0.00" pitch="0.0" roll="0.0" yaw="172.9"/>
    <waypoint x="-79.67" y="-44.38" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-103.53" y="-44.46" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-127.10" y="-44.53" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
  </route>
  <route id="119" town="Town05">
    <waypoint x="-48.46" y="-119.37" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
    <waypoint x="-47.70" y="-83.38" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
    <waypoint x="-47.12" y="-47.38" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-47.86" y="-12.23" z="0.00" pitch="0.0" roll="0.0" yaw="91.6"/>
    <waypoint x="-48.88" y="24.54" z="0.00" pitch="0.0" roll="0.0" yaw="91.6"/>
  </route>
  <route id="120" town="Town05">
    <waypoint x="-55.87" y="24.34" z="0.00" pitch="0.0" roll="0.0" yaw="-88.4"/>
    <waypoint x="-54.66" y="-19.64" z="0.00" pitch="0.0" roll="0.0" yaw="-88.4"/>
    <waypoint x="-54.59" y="-31.62" z="0.00" pitch="0.0" roll="0.0" yaw="-99.9"/>
    <waypoint x="-61.39" y="-39.86" z="0.00" pitch="0.0" roll="0.0" yaw="-156.2"/>
    <waypoint x="-82.26" y="-40.89" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-118.48" y="-41.00" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
  </route>
  <route id="121" town="Town05">
    <waypoint x="-55.87" y="24.34" z="0.00" pitch="0.0" roll="0.0" yaw="-88.4"/>
    <waypoint x="-54.93" y="-9.65" z="0.00" pitch="0.0" roll="0.0" yaw="-88.4"/>
    <waypoint x="-54.14" y="-42.64" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="-54.55" y="-76.05" z="0.00" pitch="0.0" roll="0.0" yaw="-91.2"/>
    <waypoint x="-55.45" y="-119.22" z="0.00" pitch="0.0" roll="0.0" yaw="-91.2"/>
  </route>
  <route id="122" town="Town05">
    <waypoint x="-52.22" y="18.96" z="0.00" pitch="0.0" roll="0.0" yaw="-88.4"/>
    <waypoint x="-51.37" y="-12.03" z="0.00" pitch="0.0" roll="0.0" yaw="-88.4"/>
    <waypoint x="-45.85" y="-40.69" z="0.00" pitch="0.0" roll="0.0" yaw="-48.7"/>
    <waypoint x="-31.97" y="-47.68" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-18.34" y="-47.61" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="25.79" y="-47.35" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
  </route>
  <route id="123" town="Town05">
    <waypoint x="-52.24" y="19.62" z="0.00" pitch="0.0" roll="0.0" yaw="-88.4"/>
    <waypoint x="-51.33" y="-13.37" z="0.00" pitch="0.0" roll="0.0" yaw="-88.4"/>
    <waypoint x="-50.62" y="-46.36" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-51.12" y="-79.41" z="0.00" pitch="0.0" roll="0.0" yaw="-91.2"/>
    <waypoint x="-51.87" y="-115.17" z="0.00" pitch="0.0" roll="0.0" yaw="-91.2"/>
  </route>
  <route id="124" town="Town05">
    <waypoint x="-26.42" y="-51.15" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="10.58" y="-50.94" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="46.58" y="-50.76" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="82.39" y="-50.87" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="115.67" y="-51.04" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
  </route>
  <route id="125" town="Town05">
    <waypoint x="-23.67" y="-51.14" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="20.33" y="-50.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="41.23" y="-54.61" z="0.00" pitch="0.0" roll="0.0" yaw="-46.4"/>
    <waypoint x="44.92" y="-75.80" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="45.41" y="-119.66" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
  </route>
  <route id="126" town="Town05">
    <waypoint x="-14.93" y="-47.59" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="17.07" y="-47.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="49.07" y="-47.26" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="80.50" y="-47.36" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="103.07" y="-47.47" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="126.42" y="-47.59" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
  </route>
  <route id="127" town="Town05">
    <waypoint x="-11.71" y="-47.57" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="33.29" y="-47.31" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="50.67" y="-34.08" z="0.00" pitch="0.0" roll="0.0" yaw="68.1"/>
    <waypoint x="51.91" y="-12.40" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="52.27" y="22.36" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
  </route>
  <route id="128" town="Town05">
    <waypoint x="126.45" y="-40.59" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="90.45" y="-40.41" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="54.45" y="-40.26" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="19.68" y="-40.39" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-23.40" y="-40.63" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
  </route>
  <route id="129" town="Town05">
    <waypoint x="120.83" y="-40.56" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="76.83" y="-40.35" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="65.83" y="-40.26" z="0.00" pitch="0.0" roll="0.0" yaw="176.0"/>
    <waypoint x="56.98" y="-34.35" z="0.00" pitch="0.0" roll="0.0" yaw="120.9"/>
    <waypoint x="55.40" y="-13.90" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="55.71" y="16.45" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
  </route>
  <route id="130" town="Town05">
    <waypoint x="114.49" y="-44.03" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="82.49" y="-43.87" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="50.49" y="-43.76" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="19.56" y="-43.89" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-24.20" y="-44.14" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
  </route>
  <route id="131" town="Town05">
    <waypoint x="124.35" y="-44.08" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="90.35" y="-43.91" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="57.91" y="-46.54" z="0.00" pitch="0.0" roll="0.0" yaw="-146.0"/>
    <waypoint x="48.40" y="-60.07" z="0.00" pitch="0.0" roll="0.0" yaw="-96.5"/>
    <waypoint x="48.42" y="-75.76" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="48.91" y="-119.62" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
  </route>
  <route id="132" town="Town05">
    <waypoint x="55.91" y="-119.54" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
    <waypoint x="55.56" y="-88.54" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="55.94" y="-58.64" z="0.00" pitch="0.0" roll="0.0" yaw="68.2"/>
    <waypoint x="68.62" y="-50.81" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="82.50" y="-50.87" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="116.11" y="-51.04" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
  </route>
  <route id="133" town="Town05">
    <waypoint x="55.86" y="-114.63" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
    <waypoint x="55.47" y="-80.63" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
    <waypoint x="55.17" y="-46.63" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="55.40" y="-13.60" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="55.72" y="17.66" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
  </route>
  <route id="134" town="Town05">
    <waypoint x="52.29" y="-108.95" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="51.78" y="-63.95" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
    <waypoint x="40.13" y="-45.57" z="0.00" pitch="0.0" roll="0.0" yaw="152.7"/>
    <waypoint x="19.07" y="-43.89" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-3.58" y="-44.02" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-27.18" y="-44.16" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
  </route>
  <route id="135" town="Town05">
    <waypoint x="52.33" y="-111.93" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
    <waypoint x="51.94" y="-77.93" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
    <waypoint x="51.66" y="-44.93" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="51.92" y="-11.91" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="52.29" y="24.33" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
  </route>
  <route id="136" town="Town05">
    <waypoint x="45.25" y="20.63" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="44.83" y="-20.37" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="44.34" y="-31.32" z="0.00" pitch="0.0" roll="0.0" yaw="-107.1"/>
    <waypoint x="38.10" y="-38.86" z="0.00" pitch="0.0" roll="0.0" yaw="-148.7"/>
    <waypoint x="18.11" y="-40.40" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-12.45" y="-40.57" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
  </route>
  <route id="137" town="Town05">
    <waypoint x="45.29" y="24.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="44.94" y="-9.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="44.66" y="-42.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="44.92" y="-75.80" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="45.41" y="-119.66" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
  </route>
  <route id="138" town="Town05">
    <waypoint x="48.78" y="23.09" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="48.45" y="-8.91" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="52.04" y="-39.02" z="0.00" pitch="0.0" roll="0.0" yaw="-52.5"/>
    <waypoint x="65.27" y="-47.24" z="0.00" pitch="0.0" roll="0.0" yaw="-7.1"/>
    <waypoint x="80.50" y="-47.36" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="103.27" y="-47.47" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="126.42" y="-47.59" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
  </route>
  <route id="139" town="Town05">
    <waypoint x="48.79" y="24.36" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="48.44" y="-9.64" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="48.16" y="-42.64" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="48.42" y="-75.76" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="48.91" y="-119.62" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
  </route>
  <route id="140" town="Town05">
    <waypoint x="71.30" y="-50.82" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="108.30" y="-51.00" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="144.30" y="-51.14" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="180.51" y="-50.86" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="225.65" y="-50.37" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
  </route>
  <route id="141" town="Town05">
    <waypoint x="71.30" y="-50.82" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="104.30" y="-50.98" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="137.15" y="-52.28" z="0.00" pitch="0.0" roll="0.0" yaw="-19.6"/>
    <waypoint x="147.26" y="-64.53" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="147.32" y="-79.16" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="147.46" y="-111.28" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="142" town="Town05">
    <waypoint x="71.32" y="-47.32" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="108.32" y="-47.50" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="144.32" y="-47.64" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="180.03" y="-47.36" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="222.97" y="-46.90" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
  </route>
  <route id="143" town="Town05">
    <waypoint x="71.32" y="-47.32" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="106.32" y="-47.49" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="140.70" y="-44.57" z="0.00" pitch="0.0" roll="0.0" yaw="34.1"/>
    <waypoint x="150.81" y="-30.27" z="0.00" pitch="0.0" roll="0.0" yaw="82.5"/>
    <waypoint x="151.24" y="-12.95" z="0.00" pitch="0.0" roll="0.0" yaw="89.0"/>
    <waypoint x="151.78" y="18.62" z="0.00" pitch="0.0" roll="0.0" yaw="89.0"/>
  </route>
  <route id="144" town="Town05">
    <waypoint x="228.50" y="-39.84" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="191.50" y="-40.24" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="154.50" y="-40.61" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="117.27" y="-40.54" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="94.50" y="-40.43" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="71.35" y="-40.32" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
  </route>
  <route id="145" town="Town05">
    <waypoint x="225.41" y="-39.87" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="193.41" y="-40.22" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="161.51" y="-39.68" z="0.00" pitch="0.0" roll="0.0" yaw="160.6"/>
    <waypoint x="150.98" y="-27.82" z="0.00" pitch="0.0" roll="0.0" yaw="89.0"/>
    <waypoint x="151.23" y="-13.11" z="0.00" pitch="0.0" roll="0.0" yaw="89.0"/>
    <waypoint x="151.77" y="18.00" z="0.00" pitch="0.0" roll="0.0" yaw="89.0"/>
  </route>
  <route id="146" town="Town05">
    <waypoint x="228.53" y="-43.34" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="190.53" y="-43.75" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="153.53" y="-44.11" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="116.36" y="-44.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="86.14" y="-43.89" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
  </route>
  <route id="147" town="Town05">
    <waypoint x="214.98" y="-43.48" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="183.98" y="-43.82" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="154.42" y="-49.39" z="0.00" pitch="0.0" roll="0.0" yaw="-137.9"/>
    <waypoint x="147.26" y="-63.23" z="0.00" pitch="0.0" roll="0.0" yaw="-92.0"/>
    <waypoint x="147.31" y="-77.01" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="147.50" y="-119.81" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="148" town="Town05">
    <waypoint x="150.97" y="-112.50" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="150.83" y="-81.50" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="145.78" y="-51.77" z="0.00" pitch="0.0" roll="0.0" yaw="131.6"/>
    <waypoint x="132.17" y="-44.14" z="0.00" pitch="0.0" roll="0.0" yaw="177.5"/>
    <waypoint x="117.62" y="-44.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="73.55" y="-43.83" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
  </route>
  <route id="149" town="Town05">
    <waypoint x="151.01" y="-121.38" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="150.87" y="-89.38" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="152.27" y="-58.69" z="0.00" pitch="0.0" roll="0.0" yaw="55.3"/>
    <waypoint x="165.76" y="-51.04" z="0.00" pitch="0.0" roll="0.0" yaw="2.9"/>
    <waypoint x="180.60" y="-50.86" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="226.18" y="-50.36" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
  </route>
  <route id="150" town="Town05">
    <waypoint x="151.00" y="-119.46" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="150.84" y="-83.46" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="150.76" y="-47.46" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="151.25" y="-11.98" z="0.00" pitch="0.0" roll="0.0" yaw="89.0"/>
    <waypoint x="151.84" y="22.52" z="0.00" pitch="0.0" roll="0.0" yaw="89.0"/>
  </route>
  <route id="151" town="Town05">
    <waypoint x="148.34" y="22.58" z="0.00" pitch="0.0" roll="0.0" yaw="-91.0"/>
    <waypoint x="147.59" y="-21.41" z="0.00" pitch="0.0" roll="0.0" yaw="-91.0"/>
    <waypoint x="146.42" y="-32.23" z="0.00" pitch="0.0" roll="0.0" yaw="-120.9"/>
    <waypoint x="138.12" y="-39.15" z="0.00" pitch="0.0" roll="0.0" yaw="-158.3"/>
    <waypoint x="117.27" y="-40.54" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="71.35" y="-40.32" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
  </route>
  <route id="152" town="Town05">
    <waypoint x="148.34" y="22.58" z="0.00" pitch="0.0" roll="0.0" yaw="-91.0"/>
    <waypoint x="147.80" y="-9.42" z="0.00" pitch="0.0" roll="0.0" yaw="-91.0"/>
    <waypoint x="152.41" y="-40.14" z="0.00" pitch="0.0" roll="0.0" yaw="-48.6"/>
    <waypoint x="166.12" y="-47.50" z="0.00" pitch="0.0" roll="0.0" yaw="-1.8"/>
    <waypoint x="180.72" y="-47.35" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="204.12" y="-47.10" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="227.14" y="-46.85" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
  </route>
  <route id="153" town="Town05">
    <waypoint x="148.34" y="22.58" z="0.00" pitch="0.0" roll="0.0" yaw="-91.0"/>
    <waypoint x="147.75" y="-12.41" z="0.00" pitch="0.0" roll="0.0" yaw="-91.0"/>
    <waypoint x="147.27" y="-46.41" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="147.33" y="-80.80" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="147.49" y="-117.82" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="154" town="Town05">
    <waypoint x="183.25" y="-50.83" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="226.25" y="-50.36" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="245.78" y="-55.65" z="0.00" pitch="0.0" roll="0.0" yaw="-48.0"/>
    <waypoint x="248.36" y="-75.64" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="248.41" y="-99.95" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="248.46" y="-122.07" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="155" town="Town05">
    <waypoint x="183.92" y="-47.32" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="215.92" y="-46.97" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="245.40" y="-41.27" z="0.00" pitch="0.0" roll="0.0" yaw="43.1"/>
    <waypoint x="251.75" y="-27.12" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="251.70" y="-12.16" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="251.59" y="21.42" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
  </route>
  <route id="156" town="Town05">
    <waypoint x="251.93" y="-109.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="251.87" y="-78.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="251.84" y="-62.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="245.84" y="-49.02" z="0.00" pitch="0.0" roll="0.0" yaw="136.5"/>
    <waypoint x="216.63" y="-43.47" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="180.93" y="-43.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
  </route>
  <route id="157" town="Town05">
    <waypoint x="251.96" y="-122.06" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="251.88" y="-85.06" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="251.80" y="-48.06" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="251.70" y="-11.82" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="251.59" y="22.77" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
  </route>
  <route id="158" town="Town05">
    <waypoint x="248.09" y="22.76" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="248.22" y="-20.24" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="247.68" y="-31.17" z="0.00" pitch="0.0" roll="0.0" yaw="-109.1"/>
    <waypoint x="239.68" y="-38.35" z="0.00" pitch="0.0" roll="0.0" yaw="-157.0"/>
    <waypoint x="219.40" y="-39.94" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="173.95" y="-40.43" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
  </route>
  <route id="159" town="Town05">
    <waypoint x="248.09" y="22.76" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="248.19" y="-10.24" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="248.29" y="-43.24" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="248.36" y="-75.17" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="248.45" y="-119.24" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="160" town="Town05">
    <waypoint x="-179.79" y="50.23" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-223.79" y="49.99" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-244.54" y="54.78" z="0.00" pitch="0.0" roll="0.0" yaw="136.0"/>
    <waypoint x="-247.77" y="74.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-248.01" y="117.04" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="161" town="Town05">
    <waypoint x="-170.20" y="46.78" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-206.20" y="46.58" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-240.73" y="44.00" z="0.00" pitch="0.0" roll="0.0" yaw="-149.4"/>
    <waypoint x="-250.96" y="29.85" z="0.00" pitch="0.0" roll="0.0" yaw="-96.8"/>
    <waypoint x="-251.09" y="12.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-251.09" y="-18.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="162" town="Town05">
    <waypoint x="-247.58" y="-23.19" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-247.59" y="19.81" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-246.65" y="31.65" z="0.00" pitch="0.0" roll="0.0" yaw="64.1"/>
    <waypoint x="-239.14" y="37.98" z="0.00" pitch="0.0" roll="0.0" yaw="22.7"/>
    <waypoint x="-218.21" y="39.52" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-193.35" y="39.65" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-170.16" y="39.78" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
  </route>
  <route id="163" town="Town05">
    <waypoint x="-247.58" y="-23.19" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-247.59" y="10.81" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-247.62" y="44.81" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="-247.79" y="77.67" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-247.98" y="112.37" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="164" town="Town05">
    <waypoint x="-251.54" y="122.16" z="0.00" pitch="0.0" roll="0.0" yaw="-89.6"/>
    <waypoint x="-251.34" y="87.16" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-248.95" y="53.57" z="0.00" pitch="0.0" roll="0.0" yaw="-59.2"/>
    <waypoint x="-234.96" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-10.7"/>
    <waypoint x="-218.93" y="43.01" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-174.36" y="43.26" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
  </route>
  <route id="165" town="Town05">
    <waypoint x="-251.54" y="122.16" z="0.00" pitch="0.0" roll="0.0" yaw="-89.6"/>
    <waypoint x="-251.33" y="85.16" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-251.13" y="48.16" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-251.09" y="12.18" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-251.08" y="-20.58" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="166" town="Town05">
    <waypoint x="-227.79" y="39.46" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-189.79" y="39.67" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-152.79" y="39.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="-116.05" y="40.18" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-82.75" y="40.46" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
  </route>
  <route id="167" town="Town05">
    <waypoint x="-224.64" y="39.48" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-192.64" y="39.66" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-160.72" y="39.09" z="0.00" pitch="0.0" roll="0.0" yaw="-16.5"/>
    <waypoint x="-150.45" y="27.22" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-150.45" y="12.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-150.45" y="-20.56" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="168" town="Town05">
    <waypoint x="-225.88" y="42.98" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-189.88" y="43.17" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-153.88" y="43.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="-118.10" y="43.66" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-72.71" y="44.05" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
  </route>
  <route id="169" town="Town05">
    <waypoint x="-218.24" y="43.02" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-185.24" y="43.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-154.44" y="47.95" z="0.00" pitch="0.0" roll="0.0" yaw="39.8"/>
    <waypoint x="-147.39" y="62.76" z="0.00" pitch="0.0" roll="0.0" yaw="91.4"/>
    <waypoint x="-147.77" y="77.84" z="0.00" pitch="0.0" roll="0.0" yaw="91.4"/>
    <waypoint x="-148.61" y="111.32" z="0.00" pitch="0.0" roll="0.0" yaw="91.4"/>
  </route>
  <route id="170" town="Town05">
    <waypoint x="-74.68" y="51.03" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-109.68" y="50.73" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-144.68" y="50.44" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-178.63" y="50.24" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-220.68" y="50.00" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
  </route>
  <route id="171" town="Town05">
    <waypoint x="-72.77" y="51.05" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-103.77" y="50.78" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-134.75" y="50.77" z="0.00" pitch="0.0" roll="0.0" yaw="170.5"/>
    <waypoint x="-147.06" y="59.85" z="0.00" pitch="0.0" roll="0.0" yaw="103.2"/>
    <waypoint x="-147.70" y="75.25" z="0.00" pitch="0.0" roll="0.0" yaw="91.4"/>
    <waypoint x="-148.78" y="118.07" z="0.00" pitch="0.0" roll="0.0" yaw="91.4"/>
  </route>
  <route id="172" town="Town05">
    <waypoint x="-85.45" y="47.44" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-118.45" y="47.16" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-150.45" y="46.90" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-182.02" y="46.72" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-217.49" y="46.52" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
  </route>
  <route id="173" town="Town05">
    <waypoint x="-74.01" y="47.54" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-108.01" y="47.25" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-141.31" y="43.80" z="0.00" pitch="0.0" roll="0.0" yaw="-144.2"/>
    <waypoint x="-150.43" y="28.98" z="0.00" pitch="0.0" roll="0.0" yaw="-92.3"/>
    <waypoint x="-150.45" y="13.46" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-150.45" y="-17.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="174" town="Town05">
    <waypoint x="-146.95" y="-18.95" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-146.95" y="12.05" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-146.95" y="27.05" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-152.44" y="40.54" z="0.00" pitch="0.0" roll="0.0" yaw="132.9"/>
    <waypoint x="-166.60" y="46.80" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-180.91" y="46.72" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-213.02" y="46.55" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
  </route>
  <route id="175" town="Town05">
    <waypoint x="-146.95" y="-24.85" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-146.95" y="19.15" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-146.49" y="31.09" z="0.00" pitch="0.0" roll="0.0" yaw="70.8"/>
    <waypoint x="-138.70" y="38.47" z="0.00" pitch="0.0" roll="0.0" yaw="25.6"/>
    <waypoint x="-118.31" y="40.16" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-74.13" y="40.53" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
  </route>
  <route id="176" town="Town05">
    <waypoint x="-146.95" y="-20.12" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-146.95" y="11.88" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-147.03" y="43.88" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
    <waypoint x="-147.72" y="75.95" z="0.00" pitch="0.0" roll="0.0" yaw="91.4"/>
    <waypoint x="-148.29" y="98.86" z="0.00" pitch="0.0" roll="0.0" yaw="91.4"/>
    <waypoint x="-148.88" y="122.26" z="0.00" pitch="0.0" roll="0.0" yaw="91.5"/>
  </route>
  <route id="177" town="Town05">
    <waypoint x="-152.39" y="122.35" z="0.00" pitch="0.0" roll="0.0" yaw="-88.6"/>
    <waypoint x="-151.58" y="90.36" z="0.00" pitch="0.0" roll="0.0" yaw="-88.6"/>
    <waypoint x="-151.54" y="58.47" z="0.00" pitch="0.0" roll="0.0" yaw="-116.0"/>
    <waypoint x="-164.56" y="50.34" z="0.00" pitch="0.0" roll="0.0" yaw="-177.2"/>
    <waypoint x="-179.64" y="50.23" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-203.56" y="50.10" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-226.73" y="49.97" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
  </route>
  <route id="178" town="Town05">
    <waypoint x="-152.14" y="112.55" z="0.00" pitch="0.0" roll="0.0" yaw="-88.6"/>
    <waypoint x="-151.33" y="80.56" z="0.00" pitch="0.0" roll="0.0" yaw="-88.6"/>
    <waypoint x="-145.43" y="50.06" z="0.00" pitch="0.0" roll="0.0" yaw="-46.4"/>
    <waypoint x="-130.34" y="43.56" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-115.66" y="43.68" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-81.12" y="43.97" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
  </route>
  <route id="179" town="Town05">
    <waypoint x="-152.16" y="113.23" z="0.00" pitch="0.0" roll="0.0" yaw="-88.6"/>
    <waypoint x="-151.30" y="79.24" z="0.00" pitch="0.0" roll="0.0" yaw="-88.6"/>
    <waypoint x="-150.55" y="45.25" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
    <waypoint x="-150.45" y="11.52" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-150.45" y="-24.85" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="180" town="Town05">
    <waypoint x="-127.15" y="40.08" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-91.15" y="40.39" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-55.15" y="40.67" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-20.22" y="40.69" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="3.85" y="40.66" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="27.35" y="40.62" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="181" town="Town05">
    <waypoint x="-127.15" y="40.08" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-95.15" y="40.35" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-64.25" y="39.88" z="0.00" pitch="0.0" roll="0.0" yaw="-21.3"/>
    <waypoint x="-55.96" y="27.40" z="0.00" pitch="0.0" roll="0.0" yaw="-88.4"/>
    <waypoint x="-55.54" y="12.09" z="0.00" pitch="0.0" roll="0.0" yaw="-88.4"/>
    <waypoint x="-54.52" y="-24.68" z="0.00" pitch="0.0" roll="0.0" yaw="-88.4"/>
  </route>
  <route id="182" town="Town05">
    <waypoint x="-115.71" y="43.68" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-82.71" y="43.96" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-50.71" y="44.19" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-18.89" y="44.19" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="13.60" y="44.14" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="183" town="Town05">
    <waypoint x="-115.35" y="43.68" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-70.35" y="44.07" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-51.57" y="55.08" z="0.00" pitch="0.0" roll="0.0" yaw="59.8"/>
    <waypoint x="-49.47" y="75.97" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-49.46" y="118.43" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="184" town="Town05">
    <waypoint x="12.26" y="51.14" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-19.74" y="51.19" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-50.74" y="51.19" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-81.57" y="50.97" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-125.61" y="50.60" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
  </route>
  <route id="185" town="Town05">
    <waypoint x="29.27" y="51.12" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-3.73" y="51.17" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-35.73" y="51.28" z="0.00" pitch="0.0" roll="0.0" yaw="169.3"/>
    <waypoint x="-45.97" y="63.19" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-45.97" y="78.12" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-45.97" y="110.04" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="186" town="Town05">
    <waypoint x="29.06" y="47.62" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-7.94" y="47.67" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-44.94" y="47.71" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-81.72" y="47.47" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-126.66" y="47.09" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
  </route>
  <route id="187" town="Town05">
    <waypoint x="11.52" y="47.65" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-19.48" y="47.69" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-34.48" y="47.71" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-47.49" y="41.13" z="0.00" pitch="0.0" roll="0.0" yaw="-133.0"/>
    <waypoint x="-52.04" y="12.18" z="0.00" pitch="0.0" roll="0.0" yaw="-88.4"/>
    <waypoint x="-51.02" y="-24.59" z="0.00" pitch="0.0" roll="0.0" yaw="-88.4"/>
  </route>
  <route id="188" town="Town05">
    <waypoint x="-44.16" y="-19.33" z="0.00" pitch="0.0" roll="0.0" yaw="91.6"/>
    <waypoint x="-45.27" y="20.65" z="0.00" pitch="0.0" roll="0.0" yaw="91.6"/>
    <waypoint x="-40.13" y="38.79" z="0.00" pitch="0.0" roll="0.0" yaw="33.4"/>
    <waypoint x="-20.82" y="40.69" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="23.70" y="40.63" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="189" town="Town05">
    <waypoint x="-44.02" y="-24.39" z="0.00" pitch="0.0" roll="0.0" yaw="91.6"/>
    <waypoint x="-44.99" y="10.60" z="0.00" pitch="0.0" roll="0.0" yaw="91.6"/>
    <waypoint x="-45.84" y="44.59" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-45.97" y="78.41" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-45.97" y="111.19" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="190" town="Town05">
    <waypoint x="-47.52" y="-24.49" z="0.00" pitch="0.0" roll="0.0" yaw="91.6"/>
    <waypoint x="-48.43" y="8.50" z="0.00" pitch="0.0" roll="0.0" yaw="91.6"/>
    <waypoint x="-53.74" y="40.27" z="0.00" pitch="0.0" roll="0.0" yaw="131.4"/>
    <waypoint x="-68.47" y="47.58" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-83.04" y="47.46" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-113.94" y="47.20" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
  </route>
  <route id="191" town="Town05">
    <waypoint x="-47.52" y="-24.49" z="0.00" pitch="0.0" roll="0.0" yaw="91.6"/>
    <waypoint x="-48.49" y="10.50" z="0.00" pitch="0.0" roll="0.0" yaw="91.6"/>
    <waypoint x="-49.34" y="44.49" z="0.00" pitch="0.0" roll="0.0" yaw="90.9"/>
    <waypoint x="-49.47" y="77.96" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-49.47" y="109.41" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="192" town="Town05">
    <waypoint x="-56.47" y="109.91" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-56.47" y="69.91" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-63.16" y="52.45" z="0.00" pitch="0.0" roll="0.0" yaw="-148.3"/>
    <waypoint x="-81.84" y="50.97" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-127.24" y="50.58" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
  </route>
  <route id="193" town="Town05">
    <waypoint x="-56.46" y="116.19" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-56.47" y="81.19" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-56.36" y="46.19" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-55.54" y="12.09" z="0.00" pitch="0.0" roll="0.0" yaw="-88.4"/>
    <waypoint x="-54.52" y="-24.68" z="0.00" pitch="0.0" roll="0.0" yaw="-88.4"/>
  </route>
  <route id="194" town="Town05">
    <waypoint x="-52.96" y="118.93" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-52.97" y="85.93" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-49.92" y="53.57" z="0.00" pitch="0.0" roll="0.0" yaw="-57.0"/>
    <waypoint x="-36.23" y="44.31" z="0.00" pitch="0.0" roll="0.0" yaw="-6.9"/>
    <waypoint x="-20.68" y="44.19" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="24.57" y="44.13" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="195" town="Town05">
    <waypoint x="-52.96" y="118.93" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-52.97" y="82.93" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-52.88" y="47.93" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="-52.05" y="12.67" z="0.00" pitch="0.0" roll="0.0" yaw="-88.4"/>
    <waypoint x="-51.07" y="-22.63" z="0.00" pitch="0.0" roll="0.0" yaw="-88.4"/>
  </route>
  <route id="196" town="Town05">
    <waypoint x="-22.73" y="40.69" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="12.27" y="40.64" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="47.27" y="40.56" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="82.25" y="40.03" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="112.51" y="39.48" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
  </route>
  <route id="197" town="Town05">
    <waypoint x="-27.61" y="40.70" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="4.39" y="40.66" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="35.38" y="40.52" z="0.00" pitch="0.0" roll="0.0" yaw="-10.8"/>
    <waypoint x="45.34" y="29.41" z="0.00" pitch="0.0" roll="0.0" yaw="-86.8"/>
    <waypoint x="45.19" y="14.16" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="44.87" y="-16.54" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
  </route>
  <route id="198" town="Town05">
    <waypoint x="-23.52" y="44.19" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="11.48" y="44.15" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="46.48" y="44.06" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="80.68" y="43.56" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="122.94" y="42.80" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
  </route>
  <route id="199" town="Town05">
    <waypoint x="-11.12" y="44.18" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="32.88" y="44.12" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="50.44" y="55.40" z="0.00" pitch="0.0" roll="0.0" yaw="62.1"/>
    <waypoint x="52.06" y="75.71" z="0.00" pitch="0.0" roll="0.0" yaw="90.9"/>
    <waypoint x="51.42" y="117.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.9"/>
  </route>
  <route id="200" town="Town05">
    <waypoint x="116.75" y="49.91" z="0.00" pitch="0.0" roll="0.0" yaw="178.9"/>
    <waypoint x="83.76" y="50.50" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="51.76" y="51.02" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="19.59" y="51.13" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-4.24" y="51.17" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-28.80" y="51.20" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="201" town="Town05">
    <waypoint x="129.06" y="49.69" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="96.07" y="50.28" z="0.00" pitch="0.0" roll="0.0" yaw="178.9"/>
    <waypoint x="64.16" y="51.48" z="0.00" pitch="0.0" roll="0.0" yaw="157.5"/>
    <waypoint x="55.72" y="64.91" z="0.00" pitch="0.0" roll="0.0" yaw="90.9"/>
    <waypoint x="55.50" y="79.53" z="0.00" pitch="0.0" roll="0.0" yaw="90.9"/>
    <waypoint x="54.94" y="115.86" z="0.00" pitch="0.0" roll="0.0" yaw="90.9"/>
  </route>
  <route id="202" town="Town05">
    <waypoint x="112.86" y="46.48" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="80.87" y="47.05" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="48.87" y="47.54" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="17.70" y="47.64" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-16.98" y="47.68" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="203" town="Town05">
    <waypoint x="114.79" y="46.44" z="0.00" pitch="0.0" roll="0.0" yaw="178.9"/>
    <waypoint x="83.80" y="47.00" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="67.80" y="47.29" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="54.53" y="41.25" z="0.00" pitch="0.0" roll="0.0" yaw="-134.6"/>
    <waypoint x="48.67" y="12.29" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="48.30" y="-23.95" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
  </route>
  <route id="204" town="Town05">
    <waypoint x="55.29" y="-24.02" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="55.75" y="19.98" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="56.06" y="30.96" z="0.00" pitch="0.0" roll="0.0" yaw="78.7"/>
    <waypoint x="62.86" y="39.19" z="0.00" pitch="0.0" roll="0.0" yaw="26.1"/>
    <waypoint x="83.81" y="40.00" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="118.73" y="39.37" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
  </route>
  <route id="205" town="Town05">
    <waypoint x="55.34" y="-19.70" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="55.69" y="14.30" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="55.90" y="47.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="55.49" y="79.90" z="0.00" pitch="0.0" roll="0.0" yaw="90.9"/>
    <waypoint x="54.92" y="117.32" z="0.00" pitch="0.0" roll="0.0" yaw="90.9"/>
  </route>
  <route id="206" town="Town05">
    <waypoint x="51.85" y="-18.52" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="52.31" y="26.48" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="41.69" y="45.44" z="0.00" pitch="0.0" roll="0.0" yaw="151.3"/>
    <waypoint x="20.06" y="47.63" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-3.92" y="47.67" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-25.94" y="47.70" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="207" town="Town05">
    <waypoint x="51.84" y="-19.51" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="52.18" y="13.49" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="52.40" y="46.49" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="52.00" y="79.31" z="0.00" pitch="0.0" roll="0.0" yaw="90.9"/>
    <waypoint x="51.45" y="115.14" z="0.00" pitch="0.0" roll="0.0" yaw="90.9"/>
  </route>
  <route id="208" town="Town05">
    <waypoint x="44.42" y="117.30" z="0.00" pitch="0.0" roll="0.0" yaw="-89.1"/>
    <waypoint x="45.09" y="73.31" z="0.00" pitch="0.0" roll="0.0" yaw="-89.1"/>
    <waypoint x="45.21" y="61.31" z="0.00" pitch="0.0" roll="0.0" yaw="-99.9"/>
    <waypoint x="39.06" y="52.60" z="0.00" pitch="0.0" roll="0.0" yaw="-148.3"/>
    <waypoint x="18.64" y="51.14" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-13.23" y="51.18" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="209" town="Town05">
    <waypoint x="44.43" y="116.98" z="0.00" pitch="0.0" roll="0.0" yaw="-89.1"/>
    <waypoint x="44.96" y="81.98" z="0.00" pitch="0.0" roll="0.0" yaw="-89.1"/>
    <waypoint x="45.40" y="46.99" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="45.17" y="12.32" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="44.80" y="-23.91" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
  </route>
  <route id="210" town="Town05">
    <waypoint x="48.03" y="110.16" z="0.00" pitch="0.0" roll="0.0" yaw="-89.1"/>
    <waypoint x="48.50" y="79.16" z="0.00" pitch="0.0" roll="0.0" yaw="-89.1"/>
    <waypoint x="54.07" y="50.59" z="0.00" pitch="0.0" roll="0.0" yaw="-47.4"/>
    <waypoint x="68.03" y="43.78" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="81.68" y="43.54" z="0.00" pitch="0.0" roll="0.0" yaw="-1.1"/>
    <waypoint x="106.02" y="43.10" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="128.93" y="42.69" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
  </route>
  <route id="211" town="Town05">
    <waypoint x="48.03" y="110.43" z="0.00" pitch="0.0" roll="0.0" yaw="-89.1"/>
    <waypoint x="48.53" y="77.43" z="0.00" pitch="0.0" roll="0.0" yaw="-89.1"/>
    <waypoint x="48.91" y="45.44" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="48.68" y="13.75" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="48.36" y="-18.08" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
  </route>
  <route id="212" town="Town05">
    <waypoint x="87.55" y="39.93" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="119.54" y="39.36" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="151.54" y="38.87" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="182.36" y="38.87" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="213.53" y="38.94" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="213" town="Town05">
    <waypoint x="76.80" y="40.13" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="107.79" y="39.57" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="138.68" y="38.15" z="0.00" pitch="0.0" roll="0.0" yaw="-20.7"/>
    <waypoint x="148.42" y="26.84" z="0.00" pitch="0.0" roll="0.0" yaw="-91.0"/>
    <waypoint x="148.17" y="12.51" z="0.00" pitch="0.0" roll="0.0" yaw="-91.0"/>
    <waypoint x="147.66" y="-17.71" z="0.00" pitch="0.0" roll="0.0" yaw="-91.0"/>
  </route>
  <route id="214" town="Town05">
    <waypoint x="74.79" y="43.66" z="0.00" pitch="0.0" roll="0.0" yaw="-1.1"/>
    <waypoint x="110.78" y="43.01" z="0.00" pitch="0.0" roll="0.0" yaw="-1.1"/>
    <waypoint x="146.78" y="42.42" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="181.35" y="42.37" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="205.78" y="42.42" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="228.27" y="42.47" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="215" town="Town05">
    <waypoint x="73.84" y="43.68" z="0.00" pitch="0.0" roll="0.0" yaw="-1.1"/>
    <waypoint x="108.83" y="43.05" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="142.33" y="45.17" z="0.00" pitch="0.0" roll="0.0" yaw="30.4"/>
    <waypoint x="152.30" y="59.47" z="0.00" pitch="0.0" roll="0.0" yaw="82.3"/>
    <waypoint x="152.50" y="75.63" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="152.78" y="105.90" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
  </route>
  <route id="216" town="Town05">
    <waypoint x="213.94" y="49.44" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="181.94" y="49.37" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="150.94" y="49.38" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="119.61" y="49.86" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="95.95" y="50.28" z="0.00" pitch="0.0" roll="0.0" yaw="178.9"/>
    <waypoint x="72.35" y="50.71" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
  </route>
  <route id="217" town="Town05">
    <waypoint x="228.26" y="49.47" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="196.26" y="49.40" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="164.28" y="49.62" z="0.00" pitch="0.0" roll="0.0" yaw="169.7"/>
    <waypoint x="152.38" y="60.21" z="0.00" pitch="0.0" roll="0.0" yaw="93.6"/>
    <waypoint x="152.50" y="75.55" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="152.78" y="105.58" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
  </route>
  <route id="218" town="Town05">
    <waypoint x="221.95" y="45.96" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="187.95" y="45.88" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="153.95" y="45.86" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="120.07" y="46.35" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="75.43" y="47.15" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
  </route>
  <route id="219" town="Town05">
    <waypoint x="213.90" y="45.94" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="182.90" y="45.87" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="166.90" y="45.83" z="0.00" pitch="0.0" roll="0.0" yaw="-177.5"/>
    <waypoint x="153.84" y="39.27" z="0.00" pitch="0.0" roll="0.0" yaw="-133.1"/>
    <waypoint x="148.15" y="11.08" z="0.00" pitch="0.0" roll="0.0" yaw="-91.0"/>
    <waypoint x="147.56" y="-23.42" z="0.00" pitch="0.0" roll="0.0" yaw="-91.0"/>
  </route>
  <route id="220" town="Town05">
    <waypoint x="151.06" y="-23.10" z="0.00" pitch="0.0" roll="0.0" yaw="89.1"/>
    <waypoint x="151.59" y="7.90" z="0.00" pitch="0.0" roll="0.0" yaw="89.0"/>
    <waypoint x="147.98" y="37.96" z="0.00" pitch="0.0" roll="0.0" yaw="127.0"/>
    <waypoint x="134.68" y="46.06" z="0.00" pitch="0.0" roll="0.0" yaw="176.6"/>
    <waypoint x="119.87" y="46.35" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="74.22" y="47.17" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
  </route>
  <route id="221" town="Town05">
    <waypoint x="151.06" y="-23.48" z="0.00" pitch="0.0" roll="0.0" yaw="89.1"/>
    <waypoint x="151.79" y="19.51" z="0.00" pitch="0.0" roll="0.0" yaw="89.0"/>
    <waypoint x="152.59" y="30.42" z="0.00" pitch="0.0" roll="0.0" yaw="63.4"/>
    <waypoint x="160.72" y="37.46" z="0.00" pitch="0.0" roll="0.0" yaw="22.2"/>
    <waypoint x="181.36" y="38.87" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="205.53" y="38.92" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="228.28" y="38.97" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="222" town="Town05">
    <waypoint x="151.12" y="-20.08" z="0.00" pitch="0.0" roll="0.0" yaw="89.0"/>
    <waypoint x="151.68" y="12.92" z="0.00" pitch="0.0" roll="0.0" yaw="89.0"/>
    <waypoint x="152.19" y="44.91" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="152.51" y="76.54" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="152.81" y="109.54" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
  </route>
  <route id="223" town="Town05">
    <waypoint x="149.28" y="106.05" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="148.89" y="64.05" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="145.47" y="54.10" z="0.00" pitch="0.0" roll="0.0" yaw="-136.5"/>
    <waypoint x="136.58" y="49.81" z="0.00" pitch="0.0" roll="0.0" yaw="-170.7"/>
    <waypoint x="117.04" y="49.90" z="0.00" pitch="0.0" roll="0.0" yaw="178.9"/>
    <waypoint x="81.00" y="50.55" z="0.00" pitch="0.0" roll="0.0" yaw="178.9"/>
  </route>
  <route id="224" town="Town05">
    <waypoint x="149.42" y="120.94" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="149.09" y="85.94" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="151.91" y="51.59" z="0.00" pitch="0.0" roll="0.0" yaw="-56.3"/>
    <waypoint x="166.64" y="42.35" z="0.00" pitch="0.0" roll="0.0" yaw="-2.3"/>
    <waypoint x="183.17" y="42.37" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="216.78" y="42.45" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="225" town="Town05">
    <waypoint x="149.41" y="120.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="149.07" y="83.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="148.71" y="46.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="148.15" y="11.08" z="0.00" pitch="0.0" roll="0.0" yaw="-91.0"/>
    <waypoint x="147.56" y="-23.42" z="0.00" pitch="0.0" roll="0.0" yaw="-91.0"/>
  </route>
  <route id="226" town="Town05">
    <waypoint x="173.86" y="38.85" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="205.86" y="38.92" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="237.78" y="38.24" z="0.00" pitch="0.0" roll="0.0" yaw="-16.6"/>
    <waypoint x="248.08" y="26.36" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="248.12" y="11.34" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="248.23" y="-22.93" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
  </route>
  <route id="227" town="Town05">
    <waypoint x="178.17" y="42.36" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="211.17" y="42.43" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="243.27" y="46.33" z="0.00" pitch="0.0" roll="0.0" yaw="37.9"/>
    <waypoint x="251.56" y="60.56" z="0.00" pitch="0.0" roll="0.0" yaw="87.5"/>
    <waypoint x="251.61" y="75.17" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="251.67" y="99.56" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="251.74" y="122.23" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
  </route>
  <route id="228" town="Town05">
    <waypoint x="251.73" y="-23.35" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="251.63" y="7.65" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="247.71" y="37.74" z="0.00" pitch="0.0" roll="0.0" yaw="128.1"/>
    <waypoint x="234.45" y="45.92" z="0.00" pitch="0.0" roll="0.0" yaw="173.3"/>
    <waypoint x="219.39" y="45.95" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="175.01" y="45.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="229" town="Town05">
    <waypoint x="251.73" y="-23.35" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="251.63" y="9.65" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="251.55" y="42.65" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="251.61" y="75.17" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="251.67" y="99.65" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="251.74" y="122.23" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
  </route>
  <route id="230" town="Town05">
    <waypoint x="248.21" y="112.28" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="248.09" y="69.28" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="247.60" y="58.34" z="0.00" pitch="0.0" roll="0.0" yaw="-109.4"/>
    <waypoint x="239.78" y="51.00" z="0.00" pitch="0.0" roll="0.0" yaw="-157.5"/>
    <waypoint x="219.89" y="49.45" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="178.08" y="49.36" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="231" town="Town05">
    <waypoint x="248.22" y="114.91" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="248.12" y="79.91" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="248.04" y="44.91" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="248.12" y="11.23" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="248.23" y="-23.36" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
  </route>
  <route id="232" town="Town05">
    <waypoint x="-182.48" y="142.07" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-213.48" y="142.00" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-243.97" y="139.53" z="0.00" pitch="0.0" roll="0.0" yaw="-146.9"/>
    <waypoint x="-251.56" y="126.23" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-251.48" y="111.22" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-251.29" y="78.39" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="233" town="Town05">
    <waypoint x="-191.58" y="142.05" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-230.58" y="141.97" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-241.36" y="143.20" z="0.00" pitch="0.0" roll="0.0" yaw="153.1"/>
    <waypoint x="-247.37" y="149.70" z="0.00" pitch="0.0" roll="0.0" yaw="112.2"/>
    <waypoint x="-248.17" y="168.90" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-248.20" y="201.06" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
  </route>
  <route id="234" town="Town05">
    <waypoint x="-247.72" y="66.21" z="0.00" pitch="0.0" roll="0.0" yaw="90.4"/>
    <waypoint x="-247.90" y="97.21" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-248.00" y="128.21" z="0.00" pitch="0.0" roll="0.0" yaw="79.7"/>
    <waypoint x="-237.12" y="138.44" z="0.00" pitch="0.0" roll="0.0" yaw="3.9"/>
    <waypoint x="-223.18" y="138.48" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-179.66" y="138.57" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="235" town="Town05">
    <waypoint x="-247.77" y="74.25" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-247.94" y="105.25" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-248.11" y="136.25" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="-248.17" y="166.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-248.21" y="211.04" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
  </route>
  <route id="236" town="Town05">
    <waypoint x="-251.71" y="217.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-251.68" y="183.20" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-251.22" y="150.24" z="0.00" pitch="0.0" roll="0.0" yaw="-71.9"/>
    <waypoint x="-239.55" y="138.81" z="0.00" pitch="0.0" roll="0.0" yaw="-13.4"/>
    <waypoint x="-223.31" y="138.48" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-180.40" y="138.57" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="237" town="Town05">
    <waypoint x="-251.71" y="215.57" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-251.68" y="181.57" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-251.65" y="147.57" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-251.49" y="113.82" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-251.26" y="72.10" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="238" town="Town05">
    <waypoint x="-209.87" y="138.51" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-165.87" y="138.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-121.62" y="138.65" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-87.20" y="138.66" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="239" town="Town05">
    <waypoint x="-224.77" y="138.48" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-193.77" y="138.54" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-162.78" y="138.49" z="0.00" pitch="0.0" roll="0.0" yaw="-10.2"/>
    <waypoint x="-152.53" y="127.54" z="0.00" pitch="0.0" roll="0.0" yaw="-84.9"/>
    <waypoint x="-152.17" y="113.80" z="0.00" pitch="0.0" roll="0.0" yaw="-88.6"/>
    <waypoint x="-151.10" y="71.09" z="0.00" pitch="0.0" roll="0.0" yaw="-88.5"/>
  </route>
  <route id="240" town="Town05">
    <waypoint x="-215.70" y="138.50" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-170.70" y="138.59" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-158.90" y="139.90" z="0.00" pitch="0.0" roll="0.0" yaw="25.8"/>
    <waypoint x="-150.98" y="147.30" z="0.00" pitch="0.0" roll="0.0" yaw="59.9"/>
    <waypoint x="-148.91" y="168.11" z="0.00" pitch="0.0" roll="0.0" yaw="89.1"/>
    <waypoint x="-148.53" y="192.95" z="0.00" pitch="0.0" roll="0.0" yaw="89.1"/>
    <waypoint x="-148.16" y="216.86" z="0.00" pitch="0.0" roll="0.0" yaw="89.1"/>
  </route>
  <route id="241" town="Town05">
    <waypoint x="-86.84" y="142.16" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-117.84" y="142.15" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-147.84" y="142.13" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-177.94" y="142.08" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-222.15" y="141.98" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="242" town="Town05">
    <waypoint x="-75.14" y="142.17" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-109.14" y="142.15" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-142.04" y="141.34" z="0.00" pitch="0.0" roll="0.0" yaw="-157.3"/>
    <waypoint x="-152.43" y="128.79" z="0.00" pitch="0.0" roll="0.0" yaw="-97.3"/>
    <waypoint x="-152.15" y="113.06" z="0.00" pitch="0.0" roll="0.0" yaw="-88.6"/>
    <waypoint x="-151.57" y="89.81" z="0.00" pitch="0.0" roll="0.0" yaw="-88.6"/>
    <waypoint x="-150.98" y="66.60" z="0.00" pitch="0.0" roll="0.0" yaw="-88.6"/>
  </route>
  <route id="243" town="Town05">
    <waypoint x="-75.49" y="142.17" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-107.49" y="142.15" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-138.49" y="142.17" z="0.00" pitch="0.0" roll="0.0" yaw="176.2"/>
    <waypoint x="-149.10" y="152.62" z="0.00" pitch="0.0" roll="0.0" yaw="92.9"/>
    <waypoint x="-148.92" y="167.94" z="0.00" pitch="0.0" roll="0.0" yaw="89.1"/>
    <waypoint x="-148.55" y="191.62" z="0.00" pitch="0.0" roll="0.0" yaw="89.1"/>
    <waypoint x="-148.18" y="215.89" z="0.00" pitch="0.0" roll="0.0" yaw="89.1"/>
  </route>
  <route id="244" town="Town05">
    <waypoint x="-147.48" y="66.69" z="0.00" pitch="0.0" roll="0.0" yaw="91.4"/>
    <waypoint x="-148.31" y="99.68" z="0.00" pitch="0.0" roll="0.0" yaw="91.4"/>
    <waypoint x="-150.35" y="132.46" z="0.00" pitch="0.0" roll="0.0" yaw="117.0"/>
    <waypoint x="-163.51" y="142.08" z="0.00" pitch="0.0" roll="0.0" yaw="177.2"/>
    <waypoint x="-178.73" y="142.08" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-202.51" y="142.02" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-226.89" y="141.97" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="245" town="Town05">
    <waypoint x="-147.82" y="80.05" z="0.00" pitch="0.0" roll="0.0" yaw="91.4"/>
    <waypoint x="-148.85" y="121.04" z="0.00" pitch="0.0" roll="0.0" yaw="91.4"/>
    <waypoint x="-147.86" y="131.84" z="0.00" pitch="0.0" roll="0.0" yaw="63.9"/>
    <waypoint x="-140.48" y="138.24" z="0.00" pitch="0.0" roll="0.0" yaw="17.1"/>
    <waypoint x="-121.72" y="138.65" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-87.61" y="138.66" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="246" town="Town05">
    <waypoint x="-147.50" y="67.28" z="0.00" pitch="0.0" roll="0.0" yaw="91.4"/>
    <waypoint x="-148.35" y="101.27" z="0.00" pitch="0.0" roll="0.0" yaw="91.4"/>
    <waypoint x="-149.16" y="135.26" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="-148.89" y="169.56" z="0.00" pitch="0.0" roll="0.0" yaw="89.1"/>
    <waypoint x="-148.37" y="203.16" z="0.00" pitch="0.0" roll="0.0" yaw="89.1"/>
  </route>
  <route id="247" town="Town05">
    <waypoint x="-151.80" y="208.12" z="0.00" pitch="0.0" roll="0.0" yaw="-90.9"/>
    <waypoint x="-152.49" y="163.13" z="0.00" pitch="0.0" roll="0.0" yaw="-90.9"/>
    <waypoint x="-153.01" y="151.16" z="0.00" pitch="0.0" roll="0.0" yaw="-107.3"/>
    <waypoint x="-160.08" y="143.12" z="0.00" pitch="0.0" roll="0.0" yaw="-153.3"/>
    <waypoint x="-181.56" y="142.07" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-218.98" y="141.99" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="248" town="Town05">
    <waypoint x="-151.83" y="205.83" z="0.00" pitch="0.0" roll="0.0" yaw="-90.9"/>
    <waypoint x="-152.51" y="161.84" z="0.00" pitch="0.0" roll="0.0" yaw="-90.9"/>
    <waypoint x="-152.06" y="149.90" z="0.00" pitch="0.0" roll="0.0" yaw="-72.6"/>
    <waypoint x="-145.49" y="141.30" z="0.00" pitch="0.0" roll="0.0" yaw="-36.5"/>
    <waypoint x="-124.69" y="138.65" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-82.72" y="138.66" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="249" town="Town05">
    <waypoint x="-151.70" y="214.39" z="0.00" pitch="0.0" roll="0.0" yaw="-90.9"/>
    <waypoint x="-152.23" y="180.39" z="0.00" pitch="0.0" roll="0.0" yaw="-90.9"/>
    <waypoint x="-152.71" y="146.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-152.13" y="112.30" z="0.00" pitch="0.0" roll="0.0" yaw="-88.6"/>
    <waypoint x="-151.38" y="82.17" z="0.00" pitch="0.0" roll="0.0" yaw="-88.6"/>
  </route>
  <route id="250" town="Town05">
    <waypoint x="-131.72" y="138.64" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-93.72" y="138.66" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-56.72" y="138.66" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-20.89" y="138.51" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="23.27" y="138.27" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
  </route>
  <route id="251" town="Town05">
    <waypoint x="-119.97" y="138.65" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-75.97" y="138.67" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-64.13" y="137.71" z="0.00" pitch="0.0" roll="0.0" yaw="-26.0"/>
    <waypoint x="-57.49" y="129.22" z="0.00" pitch="0.0" roll="0.0" yaw="-70.3"/>
    <waypoint x="-56.47" y="108.53" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-56.47" y="77.33" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="252" town="Town05">
    <waypoint x="-113.74" y="138.65" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-68.74" y="138.67" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-50.72" y="150.93" z="0.00" pitch="0.0" roll="0.0" yaw="64.7"/>
    <waypoint x="-49.03" y="173.18" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
    <waypoint x="-48.58" y="207.00" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
  </route>
  <route id="253" town="Town05">
    <waypoint x="26.84" y="141.75" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-10.16" y="141.95" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-47.16" y="142.14" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-83.11" y="142.16" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-114.29" y="142.15" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="254" town="Town05">
    <waypoint x="25.99" y="141.75" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-8.01" y="141.94" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-41.69" y="140.21" z="0.00" pitch="0.0" roll="0.0" yaw="-152.5"/>
    <waypoint x="-52.66" y="126.60" z="0.00" pitch="0.0" roll="0.0" yaw="-101.0"/>
    <waypoint x="-52.97" y="110.35" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-52.97" y="67.48" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="255" town="Town05">
    <waypoint x="24.91" y="141.76" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-7.09" y="141.93" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-38.82" y="143.42" z="0.00" pitch="0.0" roll="0.0" yaw="147.7"/>
    <waypoint x="-45.74" y="157.18" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
    <waypoint x="-45.55" y="171.93" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
    <waypoint x="-45.15" y="202.17" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
  </route>
  <route id="256" town="Town05">
    <waypoint x="-45.97" y="76.88" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-45.96" y="118.88" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-38.64" y="137.44" z="0.00" pitch="0.0" roll="0.0" yaw="31.6"/>
    <waypoint x="-17.88" y="138.49" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="17.66" y="138.30" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
  </route>
  <route id="257" town="Town05">
    <waypoint x="-45.97" y="67.48" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-45.97" y="102.48" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-45.93" y="136.48" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-45.57" y="170.19" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
    <waypoint x="-45.02" y="211.87" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
  </route>
  <route id="258" town="Town05">
    <waypoint x="-49.47" y="71.14" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-49.47" y="103.14" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-53.50" y="134.17" z="0.00" pitch="0.0" roll="0.0" yaw="127.9"/>
    <waypoint x="-66.88" y="142.14" z="0.00" pitch="0.0" roll="0.0" yaw="177.7"/>
    <waypoint x="-81.54" y="142.16" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-125.71" y="142.15" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="259" town="Town05">
    <waypoint x="-49.47" y="73.03" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-49.47" y="106.03" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-49.42" y="139.03" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-49.05" y="171.38" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
    <waypoint x="-48.74" y="195.03" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
    <waypoint x="-48.43" y="218.77" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
  </route>
  <route id="260" town="Town05">
    <waypoint x="-55.41" y="220.21" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="-55.84" y="187.21" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="-56.57" y="154.24" z="0.00" pitch="0.0" roll="0.0" yaw="-100.8"/>
    <waypoint x="-67.14" y="142.21" z="0.00" pitch="0.0" roll="0.0" yaw="-175.9"/>
    <waypoint x="-83.28" y="142.16" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-114.99" y="142.15" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="261" town="Town05">
    <waypoint x="-55.43" y="218.85" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="-55.92" y="181.85" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="-56.37" y="145.86" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="-56.47" y="110.35" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-56.47" y="67.48" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="262" town="Town05">
    <waypoint x="-52.13" y="203.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="-52.54" y="172.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="-52.72" y="156.30" z="0.00" pitch="0.0" roll="0.0" yaw="-88.3"/>
    <waypoint x="-45.79" y="143.43" z="0.00" pitch="0.0" roll="0.0" yaw="-41.9"/>
    <waypoint x="-17.55" y="138.49" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="18.98" y="138.29" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
  </route>
  <route id="263" town="Town05">
    <waypoint x="-52.04" y="210.24" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="-52.49" y="176.24" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="-52.89" y="142.25" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-52.97" y="108.14" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-52.97" y="75.76" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="264" town="Town05">
    <waypoint x="-29.72" y="138.56" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="8.28" y="138.35" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="45.28" y="138.14" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="81.78" y="137.82" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="107.28" y="137.58" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="131.65" y="137.35" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
  </route>
  <route id="265" town="Town05">
    <waypoint x="-24.09" y="138.53" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="6.91" y="138.36" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="36.60" y="136.67" z="0.00" pitch="0.0" roll="0.0" yaw="-35.0"/>
    <waypoint x="44.30" y="123.19" z="0.00" pitch="0.0" roll="0.0" yaw="-86.9"/>
    <waypoint x="44.55" y="108.96" z="0.00" pitch="0.0" roll="0.0" yaw="-89.1"/>
    <waypoint x="45.18" y="67.26" z="0.00" pitch="0.0" roll="0.0" yaw="-89.1"/>
  </route>
  <route id="266" town="Town05">
    <waypoint x="-24.67" y="138.53" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="9.33" y="138.34" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="42.41" y="142.21" z="0.00" pitch="0.0" roll="0.0" yaw="36.6"/>
    <waypoint x="51.18" y="156.24" z="0.00" pitch="0.0" roll="0.0" yaw="82.8"/>
    <waypoint x="51.39" y="172.20" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="51.63" y="197.24" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="51.87" y="221.40" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
  </route>
  <route id="267" town="Town05">
    <waypoint x="117.50" y="140.99" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="83.50" y="141.31" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="50.50" y="141.60" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="17.55" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-5.50" y="141.93" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-28.87" y="142.05" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
  </route>
  <route id="268" town="Town05">
    <waypoint x="124.40" y="140.92" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="90.40" y="141.24" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="57.98" y="138.59" z="0.00" pitch="0.0" roll="0.0" yaw="-147.7"/>
    <waypoint x="48.14" y="125.24" z="0.00" pitch="0.0" roll="0.0" yaw="-100.1"/>
    <waypoint x="48.05" y="109.01" z="0.00" pitch="0.0" roll="0.0" yaw="-89.1"/>
    <waypoint x="48.68" y="67.31" z="0.00" pitch="0.0" roll="0.0" yaw="-89.1"/>
  </route>
  <route id="269" town="Town05">
    <waypoint x="119.07" y="140.97" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="88.07" y="141.26" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="73.07" y="141.40" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="59.37" y="145.53" z="0.00" pitch="0.0" roll="0.0" yaw="132.2"/>
    <waypoint x="54.91" y="174.70" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="55.27" y="211.82" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
  </route>
  <route id="270" town="Town05">
    <waypoint x="55.68" y="67.42" z="0.00" pitch="0.0" roll="0.0" yaw="90.9"/>
    <waypoint x="55.21" y="98.42" z="0.00" pitch="0.0" roll="0.0" yaw="90.9"/>
    <waypoint x="55.98" y="128.27" z="0.00" pitch="0.0" roll="0.0" yaw="68.1"/>
    <waypoint x="67.43" y="137.96" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="81.56" y="137.82" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="106.43" y="137.59" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="130.28" y="137.37" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
  </route>
  <route id="271" town="Town05">
    <waypoint x="55.68" y="67.42" z="0.00" pitch="0.0" roll="0.0" yaw="90.9"/>
    <waypoint x="55.15" y="102.42" z="0.00" pitch="0.0" roll="0.0" yaw="90.9"/>
    <waypoint x="54.69" y="137.41" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="54.88" y="170.96" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="55.30" y="214.15" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
  </route>
  <route id="272" town="Town05">
    <waypoint x="52.08" y="74.28" z="0.00" pitch="0.0" roll="0.0" yaw="90.9"/>
    <waypoint x="51.59" y="106.28" z="0.00" pitch="0.0" roll="0.0" yaw="90.9"/>
    <waypoint x="51.35" y="122.27" z="0.00" pitch="0.0" roll="0.0" yaw="90.9"/>
    <waypoint x="44.98" y="135.46" z="0.00" pitch="0.0" roll="0.0" yaw="134.2"/>
    <waypoint x="30.75" y="141.73" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="15.69" y="141.81" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-17.74" y="141.99" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
  </route>
  <route id="273" town="Town05">
    <waypoint x="52.18" y="67.37" z="0.00" pitch="0.0" roll="0.0" yaw="90.9"/>
    <waypoint x="51.65" y="102.37" z="0.00" pitch="0.0" roll="0.0" yaw="90.9"/>
    <waypoint x="51.20" y="137.36" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="51.38" y="171.35" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="51.82" y="216.33" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
  </route>
  <route id="274" town="Town05">
    <waypoint x="44.68" y="202.59" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="44.29" y="161.59" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="36.48" y="143.15" z="0.00" pitch="0.0" roll="0.0" yaw="-150.3"/>
    <waypoint x="17.52" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-6.24" y="141.93" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-29.04" y="142.06" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
  </route>
  <route id="275" town="Town05">
    <waypoint x="44.77" y="211.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="44.43" y="176.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="44.18" y="141.10" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="44.59" y="106.23" z="0.00" pitch="0.0" roll="0.0" yaw="-89.1"/>
    <waypoint x="45.09" y="73.04" z="0.00" pitch="0.0" roll="0.0" yaw="-89.1"/>
  </route>
  <route id="276" town="Town05">
    <waypoint x="48.23" y="207.02" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="47.92" y="175.02" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="52.88" y="145.35" z="0.00" pitch="0.0" roll="0.0" yaw="-48.9"/>
    <waypoint x="66.59" y="137.97" z="0.00" pitch="0.0" roll="0.0" yaw="-2.8"/>
    <waypoint x="81.23" y="137.83" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="104.59" y="137.61" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="128.33" y="137.39" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
  </route>
  <route id="277" town="Town05">
    <waypoint x="48.21" y="205.50" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="47.89" y="172.50" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="47.69" y="139.50" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="48.09" y="106.50" z="0.00" pitch="0.0" roll="0.0" yaw="-89.1"/>
    <waypoint x="48.58" y="73.96" z="0.00" pitch="0.0" roll="0.0" yaw="-89.1"/>
  </route>
  <route id="278" town="Town05">
    <waypoint x="86.91" y="137.77" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="117.91" y="137.48" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="148.91" y="137.24" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="179.04" y="137.54" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="202.90" y="137.86" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="227.48" y="138.19" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
  </route>
  <route id="279" town="Town05">
    <waypoint x="82.44" y="137.81" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="127.44" y="137.39" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="139.43" y="137.19" z="0.00" pitch="0.0" roll="0.0" yaw="-11.2"/>
    <waypoint x="148.00" y="130.83" z="0.00" pitch="0.0" roll="0.0" yaw="-59.2"/>
    <waypoint x="149.31" y="109.86" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="149.01" y="76.63" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
  </route>
  <route id="280" town="Town05">
    <waypoint x="74.69" y="137.89" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="108.69" y="137.57" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="142.57" y="138.18" z="0.00" pitch="0.0" roll="0.0" yaw="22.2"/>
    <waypoint x="152.81" y="150.83" z="0.00" pitch="0.0" roll="0.0" yaw="82.2"/>
    <waypoint x="152.61" y="166.84" z="0.00" pitch="0.0" roll="0.0" yaw="91.0"/>
    <waypoint x="152.19" y="191.82" z="0.00" pitch="0.0" roll="0.0" yaw="91.0"/>
    <waypoint x="151.78" y="216.29" z="0.00" pitch="0.0" roll="0.0" yaw="91.0"/>
  </route>
  <route id="281" town="Town05">
    <waypoint x="216.08" y="141.53" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="185.08" y="141.12" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="154.08" y="140.75" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="123.84" y="140.93" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="100.09" y="141.15" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="76.30" y="141.37" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
  </route>
  <route id="282" town="Town05">
    <waypoint x="225.47" y="141.66" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="191.47" y="141.21" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="157.87" y="138.81" z="0.00" pitch="0.0" roll="0.0" yaw="-150.2"/>
    <waypoint x="149.45" y="124.92" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="149.30" y="108.71" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="148.97" y="72.03" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
  </route>
  <route id="283" town="Town05">
    <waypoint x="221.16" y="141.60" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="190.16" y="141.19" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="160.31" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="153.9"/>
    <waypoint x="152.81" y="154.77" z="0.00" pitch="0.0" roll="0.0" yaw="91.0"/>
    <waypoint x="152.57" y="169.05" z="0.00" pitch="0.0" roll="0.0" yaw="91.0"/>
    <waypoint x="151.96" y="205.34" z="0.00" pitch="0.0" roll="0.0" yaw="91.0"/>
  </route>
  <route id="284" town="Town05">
    <waypoint x="152.50" y="76.00" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="152.92" y="121.00" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="150.89" y="132.60" z="0.00" pitch="0.0" roll="0.0" yaw="122.4"/>
    <waypoint x="142.78" y="139.78" z="0.00" pitch="0.0" roll="0.0" yaw="157.3"/>
    <waypoint x="121.95" y="140.95" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="87.75" y="141.27" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
  </route>
  <route id="285" town="Town05">
    <waypoint x="152.54" y="80.25" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="152.90" y="119.25" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="153.66" y="129.15" z="0.00" pitch="0.0" roll="0.0" yaw="67.8"/>
    <waypoint x="160.36" y="136.30" z="0.00" pitch="0.0" roll="0.0" yaw="27.2"/>
    <waypoint x="179.61" y="137.55" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="210.36" y="137.96" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
  </route>
  <route id="286" town="Town05">
    <waypoint x="152.41" y="65.53" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="152.72" y="99.53" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="153.00" y="133.53" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="152.59" y="167.87" z="0.00" pitch="0.0" roll="0.0" yaw="91.0"/>
    <waypoint x="152.04" y="200.64" z="0.00" pitch="0.0" roll="0.0" yaw="91.0"/>
  </route>
  <route id="287" town="Town05">
    <waypoint x="148.51" y="202.65" z="0.00" pitch="0.0" roll="0.0" yaw="-89.0"/>
    <waypoint x="149.20" y="161.66" z="0.00" pitch="0.0" roll="0.0" yaw="-89.0"/>
    <waypoint x="143.75" y="142.64" z="0.00" pitch="0.0" roll="0.0" yaw="-144.4"/>
    <waypoint x="124.29" y="140.92" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="79.02" y="141.35" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
  </route>
  <route id="288" town="Town05">
    <waypoint x="148.46" y="205.59" z="0.00" pitch="0.0" roll="0.0" yaw="-89.0"/>
    <waypoint x="149.22" y="160.60" z="0.00" pitch="0.0" roll="0.0" yaw="-89.0"/>
    <waypoint x="149.94" y="148.66" z="0.00" pitch="0.0" roll="0.0" yaw="-71.0"/>
    <waypoint x="156.56" y="140.10" z="0.00" pitch="0.0" roll="0.0" yaw="-35.2"/>
    <waypoint x="178.12" y="137.53" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="221.96" y="138.11" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
  </route>
  <route id="289" town="Town05">
    <waypoint x="148.42" y="207.75" z="0.00" pitch="0.0" roll="0.0" yaw="-89.0"/>
    <waypoint x="148.98" y="174.75" z="0.00" pitch="0.0" roll="0.0" yaw="-89.0"/>
    <waypoint x="149.47" y="142.76" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="149.32" y="110.77" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="149.04" y="80.28" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
  </route>
  <route id="290" town="Town05">
    <waypoint x="178.41" y="137.53" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="209.41" y="137.94" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="240.32" y="137.65" z="0.00" pitch="0.0" roll="0.0" yaw="-21.6"/>
    <waypoint x="248.25" y="125.03" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="248.20" y="110.27" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="248.10" y="74.36" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="291" town="Town05">
    <waypoint x="185.82" y="137.63" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="229.82" y="138.22" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="241.66" y="139.40" z="0.00" pitch="0.0" roll="0.0" yaw="22.8"/>
    <waypoint x="249.73" y="146.63" z="0.00" pitch="0.0" roll="0.0" yaw="57.4"/>
    <waypoint x="251.78" y="167.26" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="251.76" y="212.38" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="292" town="Town05">
    <waypoint x="251.58" y="65.76" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="251.67" y="98.76" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="250.79" y="131.63" z="0.00" pitch="0.0" roll="0.0" yaw="112.4"/>
    <waypoint x="238.05" y="141.77" z="0.00" pitch="0.0" roll="0.0" yaw="172.1"/>
    <waypoint x="222.14" y="141.61" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="197.05" y="141.28" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="172.76" y="140.96" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
  </route>
  <route id="293" town="Town05">
    <waypoint x="251.59" y="69.35" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="251.68" y="102.35" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="251.77" y="135.35" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="251.78" y="167.77" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="251.77" y="191.35" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="251.76" y="215.42" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="294" town="Town05">
    <waypoint x="248.27" y="201.95" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="248.28" y="160.95" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="247.63" y="150.04" z="0.00" pitch="0.0" roll="0.0" yaw="-111.8"/>
    <waypoint x="240.98" y="142.86" z="0.00" pitch="0.0" roll="0.0" yaw="-152.6"/>
    <waypoint x="222.47" y="141.62" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="198.15" y="141.29" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="174.71" y="140.98" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
  </route>
  <route id="295" town="Town05">
    <waypoint x="248.27" y="209.84" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="248.28" y="176.84" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="248.28" y="144.84" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="248.21" y="113.49" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="248.09" y="69.76" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="296" town="Town05">
    <waypoint x="-82.62" y="261.96" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-113.62" y="261.91" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-144.00" y="259.06" z="0.00" pitch="0.0" roll="0.0" yaw="-144.2"/>
    <waypoint x="-151.22" y="245.55" z="0.00" pitch="0.0" roll="0.0" yaw="-90.9"/>
    <waypoint x="-151.46" y="230.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.9"/>
    <waypoint x="-152.00" y="195.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.9"/>
  </route>
  <route id="297" town="Town05">
    <waypoint x="-73.38" y="261.98" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-108.38" y="261.92" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-143.38" y="261.86" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-178.45" y="261.82" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-212.04" y="261.79" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="298" town="Town05">
    <waypoint x="-148.69" y="182.47" z="0.00" pitch="0.0" roll="0.0" yaw="89.1"/>
    <waypoint x="-148.20" y="214.47" z="0.00" pitch="0.0" roll="0.0" yaw="89.1"/>
    <waypoint x="-147.71" y="246.46" z="0.00" pitch="0.0" roll="0.0" yaw="89.1"/>
    <waypoint x="-137.31" y="258.29" z="0.00" pitch="0.0" roll="0.0" yaw="10.5"/>
    <waypoint x="-121.93" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-98.32" y="258.44" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-75.32" y="258.47" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="299" town="Town05">
    <waypoint x="-148.60" y="188.24" z="0.00" pitch="0.0" roll="0.0" yaw="89.1"/>
    <waypoint x="-148.11" y="220.24" z="0.00" pitch="0.0" roll="0.0" yaw="89.1"/>
    <waypoint x="-148.85" y="252.06" z="0.00" pitch="0.0" roll="0.0" yaw="115.5"/>
    <waypoint x="-161.85" y="261.82" z="0.00" pitch="0.0" roll="0.0" yaw="177.1"/>
    <waypoint x="-177.03" y="261.82" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-201.85" y="261.80" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-225.94" y="261.75" z="0.00" pitch="0.0" roll="0.0" yaw="-178.3"/>
  </route>
  <route id="300" town="Town05">
    <waypoint x="-214.00" y="258.29" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-183.00" y="258.32" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-152.00" y="258.35" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-121.22" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-91.14" y="258.45" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="301" town="Town05">
    <waypoint x="-223.25" y="258.28" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-191.25" y="258.31" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-160.27" y="258.07" z="0.00" pitch="0.0" roll="0.0" yaw="-16.9"/>
    <waypoint x="-151.21" y="246.26" z="0.00" pitch="0.0" roll="0.0" yaw="-90.9"/>
    <waypoint x="-151.45" y="231.08" z="0.00" pitch="0.0" roll="0.0" yaw="-90.9"/>
    <waypoint x="-151.96" y="197.92" z="0.00" pitch="0.0" roll="0.0" yaw="-90.9"/>
  </route>
  <route id="302" town="Town05">
    <waypoint x="-112.09" y="258.41" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-71.09" y="258.48" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-60.69" y="256.19" z="0.00" pitch="0.0" roll="0.0" yaw="-43.3"/>
    <waypoint x="-55.63" y="247.72" z="0.00" pitch="0.0" roll="0.0" yaw="-76.3"/>
    <waypoint x="-55.30" y="228.35" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="-55.72" y="196.87" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
  </route>
  <route id="303" town="Town05">
    <waypoint x="-126.22" y="258.39" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-92.22" y="258.45" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-58.22" y="258.49" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-25.43" y="258.23" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="-22.71" y="258.20" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
  </route>
  <route id="304" town="Town05">
    <waypoint x="-45.40" y="182.81" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
    <waypoint x="-44.81" y="227.81" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
    <waypoint x="-43.25" y="249.62" z="0.00" pitch="0.0" roll="0.0" yaw="66.8"/>
    <waypoint x="-35.21" y="258.03" z="0.00" pitch="0.0" roll="0.0" yaw="18.6"/>
    <waypoint x="-25.43" y="258.23" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="-22.71" y="258.20" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
  </route>
  <route id="305" town="Town05">
    <waypoint x="-48.80" y="190.88" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
    <waypoint x="-48.37" y="222.88" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
    <waypoint x="-52.01" y="253.95" z="0.00" pitch="0.0" roll="0.0" yaw="128.6"/>
    <waypoint x="-66.35" y="261.99" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-81.50" y="261.96" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-112.60" y="261.91" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="306" town="Town05">
    <waypoint x="-22.67" y="261.70" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-64.67" y="261.99" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-106.13" y="261.92" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-117.80" y="261.90" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="307" town="Town05">
    <waypoint x="-22.67" y="261.70" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-43.68" y="257.71" z="0.00" pitch="0.0" roll="0.0" yaw="-142.8"/>
    <waypoint x="-50.39" y="249.13" z="0.00" pitch="0.0" roll="0.0" yaw="-112.4"/>
    <waypoint x="-51.67" y="238.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="-52.23" y="196.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="-52.34" y="187.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
  </route>
  <route id="308" town="Town05">
    <waypoint x="129.02" y="261.48" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="93.02" y="261.78" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="58.66" y="258.89" z="0.00" pitch="0.0" roll="0.0" yaw="-145.8"/>
    <waypoint x="48.70" y="244.50" z="0.00" pitch="0.0" roll="0.0" yaw="-97.2"/>
    <waypoint x="48.42" y="227.14" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="48.11" y="194.89" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
  </route>
  <route id="309" town="Town05">
    <waypoint x="114.54" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="69.54" y="261.97" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="25.13" y="261.77" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="22.29" y="261.73" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
  </route>
  <route id="310" town="Town05">
    <waypoint x="55.08" y="191.27" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="55.50" y="235.27" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="61.49" y="255.62" z="0.00" pitch="0.0" roll="0.0" yaw="43.2"/>
    <waypoint x="81.86" y="258.37" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="126.29" y="258.01" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
  </route>
  <route id="311" town="Town05">
    <waypoint x="51.56" y="189.71" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="52.00" y="234.71" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="51.54" y="246.66" z="0.00" pitch="0.0" roll="0.0" yaw="104.1"/>
    <waypoint x="45.80" y="255.90" z="0.00" pitch="0.0" roll="0.0" yaw="136.2"/>
    <waypoint x="25.13" y="261.77" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="22.29" y="261.73" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
  </route>
  <route id="312" town="Town05">
    <waypoint x="22.33" y="258.24" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="65.33" y="258.50" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="106.22" y="258.17" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="117.30" y="258.08" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
  </route>
  <route id="313" town="Town05">
    <waypoint x="22.33" y="258.24" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="33.33" y="258.36" z="0.00" pitch="0.0" roll="0.0" yaw="-3.1"/>
    <waypoint x="41.48" y="253.18" z="0.00" pitch="0.0" roll="0.0" yaw="-53.7"/>
    <waypoint x="45.00" y="234.97" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="44.63" y="196.62" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
  </route>
  <route id="314" town="Town05">
    <waypoint x="75.86" y="258.41" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="106.86" y="258.16" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="137.84" y="257.74" z="0.00" pitch="0.0" roll="0.0" yaw="-10.8"/>
    <waypoint x="147.77" y="246.50" z="0.00" pitch="0.0" roll="0.0" yaw="-89.0"/>
    <waypoint x="148.02" y="231.90" z="0.00" pitch="0.0" roll="0.0" yaw="-89.0"/>
    <waypoint x="148.43" y="207.51" z="0.00" pitch="0.0" roll="0.0" yaw="-89.0"/>
    <waypoint x="148.83" y="183.69" z="0.00" pitch="0.0" roll="0.0" yaw="-89.0"/>
  </route>
  <route id="315" town="Town05">
    <waypoint x="73.42" y="258.43" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="108.42" y="258.15" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="143.42" y="257.88" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="178.22" y="257.94" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="210.97" y="258.08" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
  </route>
  <route id="316" town="Town05">
    <waypoint x="152.10" y="197.38" z="0.00" pitch="0.0" roll="0.0" yaw="91.0"/>
    <waypoint x="151.34" y="242.37" z="0.00" pitch="0.0" roll="0.0" yaw="91.0"/>
    <waypoint x="148.71" y="253.83" z="0.00" pitch="0.0" roll="0.0" yaw="123.3"/>
    <waypoint x="140.28" y="260.64" z="0.00" pitch="0.0" roll="0.0" yaw="157.7"/>
    <waypoint x="119.31" y="261.56" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="83.29" y="261.85" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
  </route>
  <route id="317" town="Town05">
    <waypoint x="152.09" y="198.01" z="0.00" pitch="0.0" roll="0.0" yaw="91.0"/>
    <waypoint x="151.41" y="238.00" z="0.00" pitch="0.0" roll="0.0" yaw="91.0"/>
    <waypoint x="151.61" y="248.97" z="0.00" pitch="0.0" roll="0.0" yaw="74.1"/>
    <waypoint x="157.79" y="256.54" z="0.00" pitch="0.0" roll="0.0" yaw="27.5"/>
    <waypoint x="176.08" y="257.94" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="219.97" y="258.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
  </route>
  <route id="318" town="Town05">
    <waypoint x="215.40" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="183.40" y="261.47" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="151.40" y="261.36" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="120.56" y="261.55" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="88.28" y="261.81" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
  </route>
  <route id="319" town="Town05">
    <waypoint x="214.14" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="169.14" y="261.41" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="157.34" y="260.13" z="0.00" pitch="0.0" roll="0.0" yaw="-153.4"/>
    <waypoint x="149.49" y="252.67" z="0.00" pitch="0.0" roll="0.0" yaw="-118.9"/>
    <waypoint x="148.01" y="232.24" z="0.00" pitch="0.0" roll="0.0" yaw="-89.0"/>
    <waypoint x="148.40" y="208.98" z="0.00" pitch="0.0" roll="0.0" yaw="-89.0"/>
    <waypoint x="148.79" y="185.70" z="0.00" pitch="0.0" roll="0.0" yaw="-89.0"/>
  </route>
  <route id="320" town="Town05">
    <waypoint x="-29.02" y="-261.70" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="-1.02" y="-261.90" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="27.93" y="-261.72" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
  </route>
  <route id="321" town="Town05">
    <waypoint x="-29.02" y="-261.70" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="-13.10" y="-261.04" z="0.01" pitch="0.0" roll="0.0" yaw="16.8"/>
    <waypoint x="-0.76" y="-251.33" z="0.02" pitch="0.0" roll="0.0" yaw="56.3"/>
    <waypoint x="2.06" y="-220.90" z="0.93" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="2.07" y="-189.87" z="2.63" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="2.07" y="-180.29" z="3.16" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="322" town="Town05">
    <waypoint x="27.90" y="-258.22" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-0.10" y="-258.40" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-28.98" y="-258.20" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
  </route>
  <route id="323" town="Town05">
    <waypoint x="27.90" y="-258.22" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="16.90" y="-258.31" z="0.00" pitch="0.0" roll="0.0" yaw="176.3"/>
    <waypoint x="8.48" y="-251.98" z="0.02" pitch="0.0" roll="0.0" yaw="119.2"/>
    <waypoint x="5.81" y="-231.46" z="0.37" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="5.82" y="-190.93" z="2.57" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="5.82" y="-181.57" z="3.09" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="324" town="Town05">
    <waypoint x="-6.43" y="-190.81" z="2.58" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-6.44" y="-231.81" z="0.35" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-8.80" y="-251.41" z="0.02" pitch="0.0" roll="0.0" yaw="-119.2"/>
    <waypoint x="-16.90" y="-258.25" z="0.00" pitch="0.0" roll="0.0" yaw="-176.3"/>
    <waypoint x="-25.89" y="-258.23" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-28.98" y="-258.20" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
  </route>
  <route id="325" town="Town05">
    <waypoint x="-2.68" y="-188.74" z="2.69" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-2.69" y="-219.74" z="0.99" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-0.48" y="-250.34" z="0.03" pitch="0.0" roll="0.0" yaw="-59.1"/>
    <waypoint x="10.44" y="-260.27" z="0.01" pitch="0.0" roll="0.0" yaw="-22.9"/>
    <waypoint x="25.06" y="-261.75" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="27.93" y="-261.72" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
  </route>
  <route id="326" town="Town05">
    <waypoint x="-28.15" y="258.26" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="-0.15" y="258.04" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="28.02" y="258.31" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
  </route>
  <route id="327" town="Town05">
    <waypoint x="-28.15" y="258.26" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="-17.15" y="258.09" z="0.00" pitch="0.0" roll="0.0" yaw="-4.7"/>
    <waypoint x="-8.90" y="251.47" z="0.02" pitch="0.0" roll="0.0" yaw="-59.8"/>
    <waypoint x="-6.32" y="230.92" z="0.37" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-6.33" y="188.67" z="2.67" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="328" town="Town05">
    <waypoint x="27.97" y="261.81" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-0.03" y="261.54" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-28.11" y="261.76" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
  </route>
  <route id="329" town="Town05">
    <waypoint x="27.97" y="261.81" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="7.65" y="258.38" z="0.01" pitch="0.0" roll="0.0" yaw="-146.9"/>
    <waypoint x="-2.53" y="243.06" z="0.04" pitch="0.0" roll="0.0" yaw="-92.2"/>
    <waypoint x="-2.58" y="204.14" z="1.82" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-2.58" y="193.12" z="2.42" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="330" town="Town05">
    <waypoint x="5.92" y="186.10" z="2.81" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="5.93" y="229.10" z="0.45" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="7.71" y="249.84" z="0.02" pitch="0.0" roll="0.0" yaw="65.2"/>
    <waypoint x="14.98" y="257.71" z="0.00" pitch="0.0" roll="0.0" yaw="20.0"/>
    <waypoint x="25.18" y="258.27" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="28.02" y="258.31" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
  </route>
  <route id="331" town="Town05">
    <waypoint x="2.17" y="181.22" z="3.08" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="2.17" y="214.22" z="1.26" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="1.25" y="247.11" z="0.03" pitch="0.0" roll="0.0" yaw="111.1"/>
    <waypoint x="-9.90" y="259.47" z="0.01" pitch="0.0" roll="0.0" yaw="151.8"/>
    <waypoint x="-25.39" y="261.73" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-28.11" y="261.76" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
  </route>
</routes>
