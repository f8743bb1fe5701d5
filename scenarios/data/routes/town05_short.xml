<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town05">
    <waypoint x="199.04" y="38.91" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="206.04" y="38.92" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="207.96" y="42.43" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="241.46" y="45.07" z="0.00" pitch="0.0" roll="0.0" yaw="30.4"/>
    <waypoint x="251.47" y="59.36" z="0.00" pitch="0.0" roll="0.0" yaw="83.1"/>
    <waypoint x="251.61" y="75.17" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="251.73" y="119.36" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="251.27" y="130.31" z="0.00" pitch="0.0" roll="0.0" yaw="108.2"/>
    <waypoint x="244.81" y="138.99" z="0.00" pitch="0.0" roll="0.0" yaw="144.3"/>
    <waypoint x="223.13" y="141.63" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="196.47" y="141.27" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
  </route>
  <route id="1" town="Town05">
    <waypoint x="-83.98" y="142.16" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-127.98" y="142.14" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-138.98" y="142.20" z="0.00" pitch="0.0" roll="0.0" yaw="176.2"/>
    <waypoint x="-147.64" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="120.9"/>
    <waypoint x="-148.90" y="168.82" z="0.00" pitch="0.0" roll="0.0" yaw="89.1"/>
    <waypoint x="-148.41" y="201.11" z="0.00" pitch="0.0" roll="0.0" yaw="89.1"/>
    <waypoint x="-147.94" y="231.61" z="0.00" pitch="0.0" roll="0.0" yaw="89.1"/>
    <waypoint x="-144.44" y="254.22" z="0.00" pitch="0.0" roll="0.0" yaw="46.5"/>
    <waypoint x="-123.68" y="258.39" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-81.15" y="258.47" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-68.68" y="258.49" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-58.43" y="253.64" z="0.00" pitch="0.0" roll="0.0" yaw="-54.7"/>
    <waypoint x="-55.27" y="230.73" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
  </route>
  <route id="2" town="Town05">
    <waypoint x="-224.26" y="-141.82" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="-192.26" y="-141.44" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="-161.27" y="-141.24" z="0.00" pitch="0.0" roll="0.0" yaw="-10.1"/>
    <waypoint x="-151.61" y="-152.56" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-151.71" y="-167.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-151.92" y="-199.56" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-152.13" y="-230.81" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-152.25" y="-246.55" z="0.00" pitch="0.0" roll="0.0" yaw="-94.1"/>
    <waypoint x="-162.39" y="-257.56" z="0.00" pitch="0.0" roll="0.0" yaw="-169.2"/>
    <waypoint x="-193.39" y="-257.87" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-224.51" y="-258.08" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-242.91" y="-249.79" z="0.00" pitch="0.0" roll="0.0" yaw="130.4"/>
    <waypoint x="-248.39" y="-232.09" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-248.57" y="-193.65" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="3" town="Town05">
    <waypoint x="-251.73" y="235.11" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-251.70" y="201.11" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-251.67" y="167.79" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-251.59" y="152.11" z="0.00" pitch="0.0" roll="0.0" yaw="-81.5"/>
    <waypoint x="-242.26" y="139.84" z="0.00" pitch="0.0" roll="0.0" yaw="-25.9"/>
    <waypoint x="-210.49" y="138.51" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-179.55" y="138.57" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-157.98" y="136.38" z="0.00" pitch="0.0" roll="0.0" yaw="-34.8"/>
    <waypoint x="-152.26" y="117.26" z="0.00" pitch="0.0" roll="0.0" yaw="-88.6"/>
    <waypoint x="-151.22" y="75.89" z="0.00" pitch="0.0" roll="0.0" yaw="-88.6"/>
    <waypoint x="-148.81" y="54.65" z="0.00" pitch="0.0" roll="0.0" yaw="-61.3"/>
    <waypoint x="-132.06" y="43.54" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-89.89" y="43.90" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-77.46" y="44.01" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
  </route>
  <route id="4" town="Town05">
    <waypoint x="45.26" y="-172.46" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="44.85" y="-205.46" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="44.43" y="-238.45" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="39.91" y="-254.37" z="0.00" pitch="0.0" roll="0.0" yaw="-130.7"/>
    <waypoint x="25.03" y="-258.25" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-0.88" y="-258.40" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-25.89" y="-258.23" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-64.88" y="-257.93" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-102.28" y="-257.78" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-140.88" y="-257.63" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-179.46" y="-257.78" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-217.87" y="-258.04" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-247.61" y="-240.74" z="0.00" pitch="0.0" roll="0.0" yaw="105.3"/>
  </route>
  <route id="5" town="Town05">
    <waypoint x="-212.33" y="258.29" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-170.33" y="258.33" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-152.20" y="251.18" z="0.00" pitch="0.0" roll="0.0" yaw="-63.5"/>
    <waypoint x="-151.44" y="231.66" z="0.00" pitch="0.0" roll="0.0" yaw="-90.9"/>
    <waypoint x="-151.93" y="199.34" z="0.00" pitch="0.0" roll="0.0" yaw="-90.9"/>
    <waypoint x="-152.40" y="168.87" z="0.00" pitch="0.0" roll="0.0" yaw="-90.9"/>
    <waypoint x="-152.62" y="154.35" z="0.00" pitch="0.0" roll="0.0" yaw="-90.9"/>
    <waypoint x="-161.73" y="142.48" z="0.00" pitch="0.0" roll="0.0" yaw="-163.5"/>
    <waypoint x="-191.69" y="142.05" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-221.43" y="141.98" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-240.61" y="141.25" z="0.00" pitch="0.0" roll="0.0" yaw="-161.8"/>
    <waypoint x="-251.53" y="128.01" z="0.00" pitch="0.0" roll="0.0" yaw="-92.6"/>
    <waypoint x="-251.37" y="91.84" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="6" town="Town05">
    <waypoint x="-49.47" y="85.94" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-49.46" y="129.94" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-49.05" y="171.51" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
    <waypoint x="-48.66" y="200.94" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
    <waypoint x="-48.29" y="229.14" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
    <waypoint x="-49.07" y="248.81" z="0.00" pitch="0.0" roll="0.0" yaw="111.9"/>
    <waypoint x="-63.42" y="261.68" z="0.00" pitch="0.0" roll="0.0" yaw="168.7"/>
    <waypoint x="-101.19" y="261.93" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-142.98" y="259.74" z="0.00" pitch="0.0" roll="0.0" yaw="-147.4"/>
    <waypoint x="-151.59" y="221.99" z="0.00" pitch="0.0" roll="0.0" yaw="-90.9"/>
    <waypoint x="-151.69" y="215.27" z="0.00" pitch="0.0" roll="0.0" yaw="-90.9"/>
  </route>
  <route id="7" town="Town05">
    <waypoint x="248.20" y="-11.75" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="248.22" y="-28.75" z="0.00" pitch="0.0" roll="0.0" yaw="-93.9"/>
    <waypoint x="236.35" y="-39.44" z="0.00" pitch="0.0" roll="0.0" yaw="-169.2"/>
    <waypoint x="204.38" y="-40.10" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="202.53" y="-43.62" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="182.47" y="-43.83" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="139.54" y="-44.14" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="98.01" y="-43.95" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="88.53" y="-43.90" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
  </route>
  <route id="8" town="Town05">
    <waypoint x="-251.45" y="106.95" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-251.27" y="74.95" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-251.12" y="42.95" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-251.09" y="11.52" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-251.09" y="-32.05" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-251.48" y="-75.53" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="-251.90" y="-107.04" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="-252.27" y="-139.04" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-252.19" y="-170.03" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-252.04" y="-201.04" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-251.89" y="-232.04" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-238.17" y="-258.18" z="0.00" pitch="0.0" roll="0.0" yaw="-29.0"/>
    <waypoint x="-227.11" y="-261.50" z="0.00" pitch="0.0" roll="0.0" yaw="-3.9"/>
  </route>
  <route id="9" town="Town05">
    <waypoint x="-50.95" y="-71.22" z="0.00" pitch="0.0" roll="0.0" yaw="-91.2"/>
    <waypoint x="-51.60" y="-102.21" z="0.00" pitch="0.0" roll="0.0" yaw="-91.2"/>
    <waypoint x="-55.12" y="-103.41" z="0.00" pitch="0.0" roll="0.0" yaw="-91.2"/>
    <waypoint x="-57.40" y="-131.11" z="0.00" pitch="0.0" roll="0.0" yaw="-116.4"/>
    <waypoint x="-62.42" y="-137.23" z="0.00" pitch="0.0" roll="0.0" yaw="-144.0"/>
    <waypoint x="-69.08" y="-138.77" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="-82.06" y="-138.56" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="-122.07" y="-137.90" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="-141.74" y="-136.00" z="0.00" pitch="0.0" roll="0.0" yaw="147.8"/>
    <waypoint x="-147.63" y="-128.20" z="0.00" pitch="0.0" roll="0.0" yaw="106.0"/>
    <waypoint x="-147.79" y="-118.76" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="-147.76" y="-116.30" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
  </route>
  <route id="10" town="Town05">
    <waypoint x="-95.99" y="138.66" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-75.99" y="138.67" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-66.01" y="138.44" z="0.00" pitch="0.0" roll="0.0" yaw="-12.0"/>
    <waypoint x="-58.74" y="131.97" z="0.00" pitch="0.0" roll="0.0" yaw="-61.8"/>
    <waypoint x="-56.47" y="93.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-61.15" y="53.85" z="0.00" pitch="0.0" roll="0.0" yaw="-140.4"/>
    <waypoint x="-100.00" y="50.81" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-142.67" y="54.16" z="0.00" pitch="0.0" roll="0.0" yaw="143.7"/>
    <waypoint x="-147.68" y="74.51" z="0.00" pitch="0.0" roll="0.0" yaw="91.4"/>
    <waypoint x="-148.19" y="94.56" z="0.00" pitch="0.0" roll="0.0" yaw="91.4"/>
    <waypoint x="-149.20" y="139.49" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-148.66" y="184.64" z="0.00" pitch="0.0" roll="0.0" yaw="89.1"/>
    <waypoint x="-148.52" y="193.40" z="0.00" pitch="0.0" roll="0.0" yaw="89.1"/>
  </route>
  <route id="11" town="Town05">
    <waypoint x="-55.93" y="180.54" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="-56.01" y="174.54" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="-52.54" y="172.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="-52.12" y="152.86" z="0.00" pitch="0.0" roll="0.0" yaw="-71.7"/>
    <waypoint x="-39.44" y="139.52" z="0.00" pitch="0.0" roll="0.0" yaw="-19.3"/>
    <waypoint x="-1.45" y="138.40" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="40.44" y="138.17" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="82.06" y="137.82" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="115.44" y="137.51" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="147.44" y="137.25" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="179.80" y="137.55" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="220.43" y="138.09" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="240.34" y="137.64" z="0.00" pitch="0.0" roll="0.0" yaw="-21.6"/>
    <waypoint x="248.23" y="120.95" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="12" town="Town05">
    <waypoint x="245.81" y="-245.51" z="0.00" pitch="0.0" roll="0.0" yaw="-116.2"/>
    <waypoint x="213.71" y="-258.31" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="178.78" y="-258.36" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="139.71" y="-258.36" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="101.71" y="-258.22" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="62.71" y="-258.08" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="25.03" y="-258.25" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="9.45" y="-253.50" z="0.02" pitch="0.0" roll="0.0" yaw="125.3"/>
    <waypoint x="5.81" y="-239.27" z="0.10" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="5.82" y="-207.27" z="1.68" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="5.82" y="-176.51" z="3.37" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="5.83" y="-133.27" z="5.75" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="5.85" y="-90.79" z="7.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="13" town="Town05">
    <waypoint x="-104.94" y="-261.27" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="-64.95" y="-261.25" z="0.00" pitch="0.0" roll="0.0" yaw="10.8"/>
    <waypoint x="-49.70" y="-248.06" z="0.00" pitch="0.0" roll="0.0" yaw="68.3"/>
    <waypoint x="-48.79" y="-228.75" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-48.83" y="-200.17" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-48.87" y="-171.81" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-48.69" y="-131.18" z="0.00" pitch="0.0" roll="0.0" yaw="89.0"/>
    <waypoint x="-47.88" y="-91.66" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
    <waypoint x="-47.68" y="-82.42" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
  </route>
  <route id="14" town="Town05">
    <waypoint x="123.43" y="49.79" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="79.44" y="50.58" z="0.00" pitch="0.0" roll="0.0" yaw="178.9"/>
    <waypoint x="58.84" y="55.34" z="0.00" pitch="0.0" roll="0.0" yaw="129.4"/>
    <waypoint x="55.56" y="75.76" z="0.00" pitch="0.0" roll="0.0" yaw="90.9"/>
    <waypoint x="54.92" y="117.54" z="0.00" pitch="0.0" roll="0.0" yaw="90.9"/>
    <waypoint x="61.91" y="136.30" z="0.00" pitch="0.0" roll="0.0" yaw="35.2"/>
    <waypoint x="82.06" y="137.82" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="115.55" y="137.51" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="147.55" y="137.24" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="179.80" y="137.55" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="224.54" y="138.15" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="245.90" y="133.34" z="0.00" pitch="0.0" roll="0.0" yaw="-54.3"/>
    <waypoint x="248.21" y="112.87" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="248.13" y="84.77" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="15" town="Town05">
    <waypoint x="251.71" y="-15.56" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="251.54" y="28.44" z="0.00" pitch="0.0" roll="0.0" yaw="92.5"/>
    <waypoint x="237.58" y="45.24" z="0.00" pitch="0.0" roll="0.0" yaw="161.8"/>
    <waypoint x="217.02" y="45.95" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="183.66" y="45.87" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="182.26" y="49.37" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="157.85" y="52.29" z="0.00" pitch="0.0" roll="0.0" yaw="145.8"/>
    <waypoint x="152.49" y="74.76" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="152.78" y="106.21" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="153.00" y="137.21" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="152.58" y="168.59" z="0.00" pitch="0.0" roll="0.0" yaw="91.0"/>
    <waypoint x="152.08" y="198.20" z="0.00" pitch="0.0" roll="0.0" yaw="91.0"/>
    <waypoint x="151.60" y="226.81" z="0.00" pitch="0.0" roll="0.0" yaw="91.0"/>
  </route>
  <route id="16" town="Town05">
    <waypoint x="-99.85" y="40.32" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-59.85" y="36.98" z="0.00" pitch="0.0" roll="0.0" yaw="-45.8"/>
    <waypoint x="-55.15" y="-1.90" z="0.00" pitch="0.0" roll="0.0" yaw="-88.4"/>
    <waypoint x="-54.93" y="-9.89" z="0.00" pitch="0.0" roll="0.0" yaw="-88.4"/>
    <waypoint x="-51.38" y="-11.55" z="0.00" pitch="0.0" roll="0.0" yaw="-88.4"/>
    <waypoint x="-51.21" y="-17.57" z="0.00" pitch="0.0" roll="0.0" yaw="-88.4"/>
    <waypoint x="-50.62" y="-47.54" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-51.05" y="-76.12" z="0.00" pitch="0.0" roll="0.0" yaw="-91.2"/>
    <waypoint x="-51.41" y="-93.39" z="0.00" pitch="0.0" roll="0.0" yaw="-91.2"/>
    <waypoint x="-52.21" y="-132.52" z="0.00" pitch="0.0" roll="0.0" yaw="-90.9"/>
    <waypoint x="-52.37" y="-171.49" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-52.33" y="-199.52" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-52.29" y="-226.52" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-55.79" y="-227.79" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-55.79" y="-228.33" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-57.44" y="-250.08" z="0.00" pitch="0.0" roll="0.0" yaw="-115.4"/>
    <waypoint x="-74.98" y="-257.89" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-116.50" y="-257.72" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-125.40" y="-257.69" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
  </route>
  <route id="17" town="Town05">
    <waypoint x="-248.34" y="-103.12" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
    <waypoint x="-247.83" y="-64.12" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="-235.93" y="-50.52" z="0.00" pitch="0.0" roll="0.0" yaw="12.7"/>
    <waypoint x="-218.31" y="-50.46" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="-173.96" y="-51.19" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="-153.42" y="-56.70" z="0.00" pitch="0.0" roll="0.0" yaw="-45.1"/>
    <waypoint x="-150.80" y="-76.72" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="-151.16" y="-107.93" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="-151.49" y="-137.92" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="-151.71" y="-167.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-151.92" y="-199.92" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-152.13" y="-230.81" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-152.27" y="-246.92" z="0.00" pitch="0.0" roll="0.0" yaw="-94.1"/>
    <waypoint x="-161.77" y="-257.44" z="0.00" pitch="0.0" roll="0.0" yaw="-169.2"/>
    <waypoint x="-191.75" y="-257.86" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-221.31" y="-258.06" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-237.14" y="-254.73" z="0.00" pitch="0.0" roll="0.0" yaw="148.8"/>
    <waypoint x="-246.76" y="-243.32" z="0.00" pitch="0.0" roll="0.0" yaw="112.2"/>
  </route>
  <route id="18" town="Town05">
    <waypoint x="248.23" y="119.64" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="248.13" y="83.64" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="248.04" y="47.64" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="248.12" y="11.23" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="248.26" y="-32.36" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="248.36" y="-75.64" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="248.45" y="-118.36" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="241.03" y="-137.33" z="0.00" pitch="0.0" roll="0.0" yaw="-153.2"/>
    <waypoint x="221.44" y="-138.12" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="189.16" y="-137.90" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="157.35" y="-138.93" z="0.00" pitch="0.0" roll="0.0" yaw="-154.0"/>
    <waypoint x="147.85" y="-167.05" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="148.18" y="-201.03" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="148.51" y="-234.54" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
  </route>
  <route id="19" town="Town05">
    <waypoint x="248.09" y="-238.15" z="0.00" pitch="0.0" roll="0.0" yaw="-97.9"/>
    <waypoint x="236.87" y="-255.06" z="0.00" pitch="0.0" roll="0.0" yaw="-150.5"/>
    <waypoint x="218.45" y="-258.30" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="179.74" y="-258.36" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="139.45" y="-258.36" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="101.71" y="-258.22" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="78.45" y="-258.13" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="67.45" y="-258.09" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="58.21" y="-253.21" z="0.00" pitch="0.0" roll="0.0" yaw="126.7"/>
    <waypoint x="55.29" y="-209.96" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="55.85" y="-165.92" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="61.38" y="-145.38" z="0.00" pitch="0.0" roll="0.0" yaw="41.8"/>
    <waypoint x="82.26" y="-142.31" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="124.59" y="-141.57" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="144.43" y="-145.32" z="0.00" pitch="0.0" roll="0.0" yaw="-46.1"/>
    <waypoint x="147.83" y="-164.57" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="148.04" y="-186.08" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
  </route>
  <route id="20" town="Town05">
    <waypoint x="-45.33" y="-199.04" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-45.34" y="-194.04" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-48.84" y="-192.24" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-48.85" y="-185.51" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-48.86" y="-147.24" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-48.27" y="-110.62" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
    <waypoint x="-47.53" y="-75.25" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
    <waypoint x="-44.00" y="-73.45" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
    <waypoint x="-43.62" y="-47.45" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-44.08" y="-22.16" z="0.00" pitch="0.0" roll="0.0" yaw="91.6"/>
    <waypoint x="-44.14" y="-19.93" z="0.00" pitch="0.0" roll="0.0" yaw="91.6"/>
  </route>
  <route id="21" town="Town05">
    <waypoint x="-8.92" y="-51.05" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="11.16" y="-50.94" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="17.08" y="-50.90" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="18.84" y="-47.39" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="23.09" y="-47.37" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="51.84" y="-47.26" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="80.50" y="-47.36" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="111.84" y="-47.52" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="142.84" y="-47.64" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="173.77" y="-47.43" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="176.09" y="-47.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
  </route>
  <route id="22" town="Town05">
    <waypoint x="-77.62" y="-142.13" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="-56.58" y="-138.25" z="0.00" pitch="0.0" roll="0.0" yaw="36.9"/>
    <waypoint x="-49.82" y="-129.72" z="0.00" pitch="0.0" roll="0.0" yaw="67.2"/>
    <waypoint x="-48.45" y="-118.90" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
    <waypoint x="-47.55" y="-76.20" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
    <waypoint x="-47.52" y="-59.93" z="0.00" pitch="0.0" roll="0.0" yaw="100.4"/>
    <waypoint x="-56.61" y="-47.23" z="0.00" pitch="0.0" roll="0.0" yaw="145.7"/>
    <waypoint x="-87.00" y="-44.40" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-117.71" y="-44.50" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-133.99" y="-44.69" z="0.00" pitch="0.0" roll="0.0" yaw="-173.1"/>
    <waypoint x="-146.44" y="-52.46" z="0.00" pitch="0.0" roll="0.0" yaw="-128.3"/>
    <waypoint x="-150.87" y="-82.43" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="-151.21" y="-112.28" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="-154.75" y="-133.51" z="0.00" pitch="0.0" roll="0.0" yaw="-133.1"/>
    <waypoint x="-174.54" y="-137.73" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-216.13" y="-138.22" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-225.80" y="-138.34" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
  </route>
  <route id="23" town="Town05">
    <waypoint x="52.11" y="6.94" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="52.34" y="28.94" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="48.74" y="39.12" z="0.00" pitch="0.0" roll="0.0" yaw="126.1"/>
    <waypoint x="41.28" y="45.66" z="0.00" pitch="0.0" roll="0.0" yaw="151.3"/>
    <waypoint x="-0.23" y="47.66" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-40.20" y="46.48" z="0.00" pitch="0.0" roll="0.0" yaw="-157.2"/>
    <waypoint x="-52.38" y="31.56" z="0.00" pitch="0.0" roll="0.0" yaw="-100.0"/>
    <waypoint x="-52.04" y="12.18" z="0.00" pitch="0.0" roll="0.0" yaw="-88.4"/>
    <waypoint x="-50.88" y="-29.41" z="0.00" pitch="0.0" roll="0.0" yaw="-88.4"/>
    <waypoint x="-39.27" y="-45.82" z="0.00" pitch="0.0" roll="0.0" yaw="-26.9"/>
    <waypoint x="-18.67" y="-47.61" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-10.17" y="-47.56" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
  </route>
  <route id="24" town="Town05">
    <waypoint x="-251.57" y="-82.38" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="-252.15" y="-126.38" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="-252.19" y="-169.33" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-251.98" y="-213.37" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-251.86" y="-235.37" z="0.00" pitch="0.0" roll="0.0" yaw="-88.3"/>
    <waypoint x="-243.31" y="-254.44" z="0.00" pitch="0.0" roll="0.0" yaw="-42.7"/>
    <waypoint x="-211.60" y="-261.49" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="-179.49" y="-261.28" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="-158.76" y="-260.04" z="0.00" pitch="0.0" roll="0.0" yaw="26.2"/>
    <waypoint x="-148.71" y="-243.15" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-148.44" y="-202.16" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
  </route>
  <route id="25" town="Town05">
    <waypoint x="183.26" y="38.87" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="206.26" y="38.92" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="207.96" y="42.43" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="241.46" y="45.07" z="0.00" pitch="0.0" roll="0.0" yaw="30.4"/>
    <waypoint x="251.47" y="59.36" z="0.00" pitch="0.0" roll="0.0" yaw="83.1"/>
    <waypoint x="251.61" y="75.17" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="251.73" y="120.36" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="250.55" y="132.17" z="0.00" pitch="0.0" roll="0.0" yaw="116.3"/>
    <waypoint x="243.13" y="140.07" z="0.00" pitch="0.0" roll="0.0" yaw="150.8"/>
    <waypoint x="221.56" y="141.61" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="176.46" y="141.01" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="155.18" y="146.02" z="0.00" pitch="0.0" roll="0.0" yaw="126.3"/>
    <waypoint x="152.60" y="167.53" z="0.00" pitch="0.0" roll="0.0" yaw="91.0"/>
    <waypoint x="152.06" y="199.47" z="0.00" pitch="0.0" roll="0.0" yaw="91.0"/>
    <waypoint x="151.53" y="231.02" z="0.00" pitch="0.0" roll="0.0" yaw="91.0"/>
    <waypoint x="151.29" y="245.46" z="0.00" pitch="0.0" roll="0.0" yaw="91.0"/>
    <waypoint x="158.20" y="256.75" z="0.00" pitch="0.0" roll="0.0" yaw="27.5"/>
    <waypoint x="186.98" y="257.98" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
  </route>
  <route id="26" town="Town05">
    <waypoint x="16.98" y="-50.90" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="37.78" y="-52.01" z="0.00" pitch="0.0" roll="0.0" yaw="-26.5"/>
    <waypoint x="44.86" y="-70.27" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="45.32" y="-110.89" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="43.15" y="-132.85" z="0.00" pitch="0.0" roll="0.0" yaw="-119.1"/>
    <waypoint x="33.78" y="-139.30" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="23.78" y="-139.28" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-19.39" y="-139.16" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-47.22" y="-139.05" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="-75.33" y="-138.67" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
  </route>
  <route id="27" town="Town05">
    <waypoint x="17.28" y="-139.26" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-15.72" y="-139.17" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-48.72" y="-139.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="-82.06" y="-138.56" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="-124.71" y="-137.85" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="-145.18" y="-132.92" z="0.00" pitch="0.0" roll="0.0" yaw="128.6"/>
    <waypoint x="-147.72" y="-112.59" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="-147.62" y="-103.97" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
  </route>
  <route id="28" town="Town05">
    <waypoint x="-120.74" y="-41.01" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-139.45" y="-39.21" z="0.00" pitch="0.0" roll="0.0" yaw="154.8"/>
    <waypoint x="-146.95" y="-24.45" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-146.95" y="11.52" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-147.16" y="52.54" z="0.00" pitch="0.0" roll="0.0" yaw="91.1"/>
    <waypoint x="-148.14" y="92.78" z="0.00" pitch="0.0" roll="0.0" yaw="91.4"/>
    <waypoint x="-148.36" y="101.48" z="0.00" pitch="0.0" roll="0.0" yaw="91.4"/>
  </route>
  <route id="29" town="Town05">
    <waypoint x="-105.87" y="-44.46" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-114.87" y="-44.49" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-116.19" y="-41.00" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-121.21" y="-41.01" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-148.19" y="-41.02" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-174.19" y="-40.68" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="-176.17" y="-44.15" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="-183.95" y="-44.02" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="-215.17" y="-43.51" z="0.00" pitch="0.0" roll="0.0" yaw="179.1"/>
    <waypoint x="-231.17" y="-43.24" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="-244.76" y="-48.48" z="0.00" pitch="0.0" roll="0.0" yaw="-138.2"/>
    <waypoint x="-251.31" y="-62.51" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="-251.49" y="-76.06" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="-251.88" y="-105.75" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
  </route>
  <route id="30" town="Town05">
    <waypoint x="152.60" y="86.87" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="152.89" y="117.87" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="156.12" y="133.04" z="0.00" pitch="0.0" roll="0.0" yaw="47.0"/>
    <waypoint x="170.81" y="137.43" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="200.71" y="137.83" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="235.80" y="138.30" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="245.07" y="141.44" z="0.00" pitch="0.0" roll="0.0" yaw="36.5"/>
    <waypoint x="250.22" y="147.49" z="0.00" pitch="0.0" roll="0.0" yaw="60.8"/>
    <waypoint x="251.78" y="165.06" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="31" town="Town05">
    <waypoint x="-248.40" y="-107.11" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="-247.98" y="-75.11" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
    <waypoint x="-247.62" y="-43.11" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-247.59" y="-11.62" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-247.60" y="31.89" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-247.78" y="75.45" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-247.96" y="107.88" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-248.12" y="138.88" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="-248.17" y="169.94" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-248.20" y="201.88" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-248.23" y="232.88" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-232.30" y="257.09" z="0.00" pitch="0.0" roll="0.0" yaw="17.7"/>
    <waypoint x="-197.12" y="258.30" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
</routes>
