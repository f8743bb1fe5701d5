<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town05">
    <waypoint x="199.04" y="38.91" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="251.61" y="75.17" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="223.13" y="141.63" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="196.47" y="141.27" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
  </route>
  <route id="1" town="Town05">
    <waypoint x="-83.98" y="142.16" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-148.90" y="168.82" z="0.00" pitch="0.0" roll="0.0" yaw="89.1"/>
    <waypoint x="-147.94" y="231.61" z="0.00" pitch="0.0" roll="0.0" yaw="89.1"/>
    <waypoint x="-81.15" y="258.47" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-55.27" y="230.73" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
  </route>
  <route id="2" town="Town05">
    <waypoint x="-224.26" y="-141.82" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="-151.71" y="-167.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-152.13" y="-230.81" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-224.51" y="-258.08" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-248.57" y="-193.65" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="3" town="Town05">
    <waypoint x="-251.73" y="235.11" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-251.67" y="167.79" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-179.55" y="138.57" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-151.22" y="75.89" z="0.00" pitch="0.0" roll="0.0" yaw="-88.6"/>
    <waypoint x="-89.89" y="43.90" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-77.46" y="44.01" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
  </route>
  <route id="4" town="Town05">
    <waypoint x="45.26" y="-172.46" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="25.03" y="-258.25" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-25.89" y="-258.23" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-102.28" y="-257.78" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-179.46" y="-257.78" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-247.61" y="-240.74" z="0.00" pitch="0.0" roll="0.0" yaw="105.3"/>
  </route>
  <route id="5" town="Town05">
    <waypoint x="-212.33" y="258.29" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-151.44" y="231.66" z="0.00" pitch="0.0" roll="0.0" yaw="-90.9"/>
    <waypoint x="-152.40" y="168.87" z="0.00" pitch="0.0" roll="0.0" yaw="-90.9"/>
    <waypoint x="-221.43" y="141.98" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-251.37" y="91.84" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="6" town="Town05">
    <waypoint x="-49.47" y="85.94" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-49.05" y="171.51" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
    <waypoint x="-48.29" y="229.14" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
    <waypoint x="-101.19" y="261.93" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-151.59" y="221.99" z="0.00" pitch="0.0" roll="0.0" yaw="-90.9"/>
    <waypoint x="-151.69" y="215.27" z="0.00" pitch="0.0" roll="0.0" yaw="-90.9"/>
  </route>
  <route id="7" town="Town05">
    <waypoint x="248.20" y="-11.75" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="182.47" y="-43.83" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="98.01" y="-43.95" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="88.53" y="-43.90" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
  </route>
  <route id="8" town="Town05">
    <waypoint x="-251.45" y="106.95" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-251.09" y="11.52" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-251.48" y="-75.53" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="-252.19" y="-170.03" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-238.17" y="-258.18" z="0.00" pitch="0.0" roll="0.0" yaw="-29.0"/>
    <waypoint x="-227.11" y="-261.50" z="0.00" pitch="0.0" roll="0.0" yaw="-3.9"/>
  </route>
  <route id="9" town="Town05">
    <waypoint x="-50.95" y="-71.22" z="0.00" pitch="0.0" roll="0.0" yaw="-91.2"/>
    <waypoint x="-82.06" y="-138.56" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="-147.79" y="-118.76" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="-147.76" y="-116.30" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
  </route>
  <route id="10" town="Town05">
    <waypoint x="-95.99" y="138.66" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-56.47" y="93.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-100.00" y="50.81" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-148.19" y="94.56" z="0.00" pitch="0.0" roll="0.0" yaw="91.4"/>
    <waypoint x="-148.66" y="184.64" z="0.00" pitch="0.0" roll="0.0" yaw="89.1"/>
    <waypoint x="-148.52" y="193.40" z="0.00" pitch="0.0" roll="0.0" yaw="89.1"/>
  </route>
  <route id="11" town="Town05">
    <waypoint x="-55.93" y="180.54" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="-1.45" y="138.40" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="82.06" y="137.82" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="179.80" y="137.55" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="248.23" y="120.95" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="12" town="Town05">
    <waypoint x="245.81" y="-245.51" z="0.00" pitch="0.0" roll="0.0" yaw="-116.2"/>
    <waypoint x="178.78" y="-258.36" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="101.71" y="-258.22" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="25.03" y="-258.25" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="5.82" y="-176.51" z="3.37" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="5.85" y="-90.79" z="7.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="13" town="Town05">
    <waypoint x="-104.94" y="-261.27" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="-48.79" y="-228.75" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-48.87" y="-171.81" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-47.88" y="-91.66" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
    <waypoint x="-47.68" y="-82.42" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
  </route>
  <route id="14" town="Town05">
    <waypoint x="123.43" y="49.79" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="55.56" y="75.76" z="0.00" pitch="0.0" roll="0.0" yaw="90.9"/>
    <waypoint x="82.06" y="137.82" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="179.80" y="137.55" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="248.21" y="112.87" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="248.13" y="84.77" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="15" town="Town05">
    <waypoint x="251.71" y="-15.56" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="217.02" y="45.95" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="152.49" y="74.76" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="152.58" y="168.59" z="0.00" pitch="0.0" roll="0.0" yaw="91.0"/>
    <waypoint x="151.60" y="226.81" z="0.00" pitch="0.0" roll="0.0" yaw="91.0"/>
  </route>
  <route id="16" town="Town05">
    <waypoint x="-99.85" y="40.32" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-55.15" y="-1.90" z="0.00" pitch="0.0" roll="0.0" yaw="-88.4"/>
    <waypoint x="-51.21" y="-17.57" z="0.00" pitch="0.0" roll="0.0" yaw="-88.4"/>
    <waypoint x="-51.05" y="-76.12" z="0.00" pitch="0.0" roll="0.0" yaw="-91.2"/>
    <waypoint x="-51.41" y="-93.39" z="0.00" pitch="0.0" roll="0.0" yaw="-91.2"/>
    <waypoint x="-52.37" y="-171.49" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-55.79" y="-227.79" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-116.50" y="-257.72" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-125.40" y="-257.69" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
  </route>
  <route id="17" town="Town05">
    <waypoint x="-248.34" y="-103.12" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
    <waypoint x="-218.31" y="-50.46" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="-150.80" y="-76.72" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="-151.71" y="-167.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-152.13" y="-230.81" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-221.31" y="-258.06" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-246.76" y="-243.32" z="0.00" pitch="0.0" roll="0.0" yaw="112.2"/>
  </route>
  <route id="18" town="Town05">
    <waypoint x="248.23" y="119.64" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="248.12" y="11.23" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="248.36" y="-75.64" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="221.44" y="-138.12" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="147.85" y="-167.05" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="148.51" y="-234.54" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
  </route>
  <route id="19" town="Town05">
    <waypoint x="248.09" y="-238.15" z="0.00" pitch="0.0" roll="0.0" yaw="-97.9"/>
    <waypoint x="179.74" y="-258.36" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="101.71" y="-258.22" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="55.29" y="-209.96" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="82.26" y="-142.31" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="147.83" y="-164.57" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="148.04" y="-186.08" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
  </route>
  <route id="20" town="Town05">
    <waypoint x="-45.33" y="-199.04" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-48.85" y="-185.51" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-48.27" y="-110.62" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
    <waypoint x="-44.08" y="-22.16" z="0.00" pitch="0.0" roll="0.0" yaw="91.6"/>
    <waypoint x="-44.14" y="-19.93" z="0.00" pitch="0.0" roll="0.0" yaw="91.6"/>
  </route>
  <route id="21" town="Town05">
    <waypoint x="-8.92" y="-51.05" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="11.16" y="-50.94" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="23.09" y="-47.37" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="80.50" y="-47.36" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="173.77" y="-47.43" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="176.09" y="-47.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
  </route>
  <route id="22" town="Town05">
    <waypoint x="-77.62" y="-142.13" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="-47.55" y="-76.20" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
    <waypoint x="-117.71" y="-44.50" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-151.21" y="-112.28" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="-216.13" y="-138.22" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-225.80" y="-138.34" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
  </route>
  <route id="23" town="Town05">
    <waypoint x="52.11" y="6.94" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="-0.23" y="47.66" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-52.04" y="12.18" z="0.00" pitch="0.0" roll="0.0" yaw="-88.4"/>
    <waypoint x="-18.67" y="-47.61" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-10.17" y="-47.56" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
  </route>
  <route id="24" town="Town05">
    <waypoint x="-251.57" y="-82.38" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="-252.19" y="-169.33" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-243.31" y="-254.44" z="0.00" pitch="0.0" roll="0.0" yaw="-42.7"/>
    <waypoint x="-179.49" y="-261.28" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="-148.44" y="-202.16" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
  </route>
  <route id="25" town="Town05">
    <waypoint x="183.26" y="38.87" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="251.61" y="75.17" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="221.56" y="141.61" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="152.60" y="167.53" z="0.00" pitch="0.0" roll="0.0" yaw="91.0"/>
    <waypoint x="151.53" y="231.02" z="0.00" pitch="0.0" roll="0.0" yaw="91.0"/>
    <waypoint x="186.98" y="257.98" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
  </route>
  <route id="26" town="Town05">
    <waypoint x="16.98" y="-50.90" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="45.32" y="-110.89" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="-19.39" y="-139.16" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-75.33" y="-138.67" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
  </route>
  <route id="27" town="Town05">
    <waypoint x="17.28" y="-139.26" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-82.06" y="-138.56" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="-147.72" y="-112.59" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="-147.62" y="-103.97" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
  </route>
  <route id="28" town="Town05">
    <waypoint x="-120.74" y="-41.01" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-146.95" y="11.52" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-148.14" y="92.78" z="0.00" pitch="0.0" roll="0.0" yaw="91.4"/>
    <waypoint x="-148.36" y="101.48" z="0.00" pitch="0.0" roll="0.0" yaw="91.4"/>
  </route>
  <route id="29" town="Town05">
    <waypoint x="-105.87" y="-44.46" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-121.21" y="-41.01" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-183.95" y="-44.02" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="-251.49" y="-76.06" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="-251.88" y="-105.75" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
  </route>
  <route id="30" town="Town05">
    <waypoint x="152.60" y="86.87" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="200.71" y="137.83" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="251.78" y="165.06" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="31" town="Town05">
    <waypoint x="-248.40" y="-107.11" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="-247.59" y="-11.62" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-247.78" y="75.45" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-248.17" y="169.94" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-232.30" y="257.09" z="0.00" pitch="0.0" roll="0.0" yaw="17.7"/>
    <waypoint x="-197.12" y="258.30" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
</routes>
