<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="16" town="Town05">
    <waypoint x="8.95" y="-50.95" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="45.32" y="-110.89" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="-19.39" y="-139.16" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-52.34" y="-190.80" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-25.93" y="-261.73" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="25.06" y="-261.75" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="55.60" y="-185.68" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="101.90" y="-141.96" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="148.07" y="-189.19" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="179.48" y="-261.86" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="251.80" y="-234.86" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="251.93" y="-169.04" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="199.80" y="-137.97" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="150.92" y="-102.39" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="150.90" y="-96.06" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
  </route>
  <route id="17" town="Town05">
    <waypoint x="-27.97" y="258.26" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="44.94" y="228.48" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="44.39" y="171.86" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="44.80" y="92.28" z="0.00" pitch="0.0" roll="0.0" yaw="-89.1"/>
    <waypoint x="-0.22" y="51.16" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-45.97" y="93.73" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-102.90" y="142.16" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-179.56" y="142.07" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-251.49" y="112.82" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-216.59" y="43.03" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-176.49" y="39.75" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-119.88" y="40.14" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-112.62" y="40.21" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
  </route>
  <route id="18" town="Town05">
    <waypoint x="79.45" y="-261.64" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="179.48" y="-261.86" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="251.80" y="-234.86" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="251.93" y="-169.04" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="251.86" y="-75.64" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="251.62" y="11.24" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="197.60" y="49.40" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="152.66" y="93.22" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="200.71" y="137.83" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="251.78" y="169.26" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="242.79" y="254.87" z="0.00" pitch="0.0" roll="0.0" yaw="137.3"/>
    <waypoint x="178.32" y="261.44" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="102.58" y="261.70" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="73.84" y="261.93" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
  </route>
  <route id="19" town="Town05">
    <waypoint x="148.17" y="-199.65" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="122.24" y="-258.30" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="55.05" y="-228.88" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="55.77" y="-172.12" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="121.55" y="-141.62" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="150.81" y="-77.26" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="151.65" y="11.02" z="0.00" pitch="0.0" roll="0.0" yaw="89.0"/>
    <waypoint x="152.66" y="93.22" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="102.60" y="141.13" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="17.41" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-52.97" y="110.35" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-19.89" y="44.19" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="52.01" y="78.62" z="0.00" pitch="0.0" roll="0.0" yaw="90.9"/>
    <waypoint x="54.88" y="171.49" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="51.93" y="227.60" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="25.13" y="261.77" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-25.39" y="261.73" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-101.19" y="261.93" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-151.76" y="210.73" z="0.00" pitch="0.0" roll="0.0" yaw="-90.9"/>
    <waypoint x="-123.03" y="138.65" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-49.09" y="168.24" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
    <waypoint x="-49.01" y="174.58" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
  </route>
  <route id="20" town="Town05">
    <waypoint x="52.32" y="-111.25" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
    <waypoint x="19.07" y="-43.89" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-51.05" y="-76.12" z="0.00" pitch="0.0" roll="0.0" yaw="-91.2"/>
    <waypoint x="-19.40" y="-142.66" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="82.26" y="-142.31" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="150.97" y="-112.56" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="151.25" y="-11.98" z="0.00" pitch="0.0" roll="0.0" yaw="89.0"/>
    <waypoint x="119.54" y="46.36" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="48.67" y="12.29" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="82.57" y="-47.37" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="121.35" y="-51.06" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="181.00" y="-50.85" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="248.36" y="-75.64" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="221.44" y="-138.12" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="147.85" y="-167.08" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="148.32" y="-215.48" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
  </route>
  <route id="21" town="Town05">
    <waypoint x="-176.92" y="50.24" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-247.78" y="75.45" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-248.17" y="170.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-228.34" y="258.03" z="0.00" pitch="0.0" roll="0.0" yaw="8.5"/>
    <waypoint x="-121.23" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-25.43" y="258.23" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="-6.32" y="226.31" z="0.60" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="22" town="Town05">
    <waypoint x="151.66" y="11.97" z="0.00" pitch="0.0" roll="0.0" yaw="89.0"/>
    <waypoint x="152.66" y="93.22" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="102.60" y="141.13" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="51.62" y="195.77" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="25.13" y="261.77" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-25.39" y="261.73" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-101.19" y="261.93" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-151.76" y="210.73" z="0.00" pitch="0.0" roll="0.0" yaw="-90.9"/>
    <waypoint x="-152.15" y="113.06" z="0.00" pitch="0.0" roll="0.0" yaw="-88.6"/>
    <waypoint x="-150.45" y="11.52" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-150.80" y="-76.72" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="-122.76" y="-141.38" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="-77.54" y="-142.13" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
  </route>
  <route id="23" town="Town05">
    <waypoint x="2.23" y="44.16" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="84.72" y="43.48" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="120.94" y="39.33" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="183.22" y="38.87" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="251.61" y="75.17" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="221.56" y="141.61" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="123.10" y="140.93" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="48.05" y="109.01" z="0.00" pitch="0.0" roll="0.0" yaw="-89.1"/>
    <waypoint x="48.76" y="21.86" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="44.91" y="-13.08" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="44.92" y="-75.80" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="19.65" y="-139.27" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-52.37" y="-171.82" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-52.29" y="-228.75" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-25.93" y="-261.73" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="2.07" y="-201.10" z="2.01" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="2.09" y="-103.42" z="6.99" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="2.11" y="-42.36" z="7.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="24" town="Town05">
    <waypoint x="-15.61" y="-47.59" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="80.48" y="-50.86" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="147.31" y="-77.28" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="147.86" y="-168.00" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="148.48" y="-231.57" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="81.19" y="-258.14" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="51.94" y="-197.96" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="19.65" y="-139.27" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-82.06" y="-138.56" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="-178.59" y="-137.78" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-252.19" y="-169.33" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-243.31" y="-254.44" z="0.00" pitch="0.0" roll="0.0" yaw="-42.7"/>
    <waypoint x="-179.49" y="-261.28" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="-148.49" y="-209.79" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-147.71" y="-112.32" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="-182.67" y="-44.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="-247.59" y="-11.62" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-247.78" y="75.45" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-221.42" y="138.48" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-148.90" y="168.82" z="0.00" pitch="0.0" roll="0.0" yaw="89.1"/>
    <waypoint x="-147.94" y="231.61" z="0.00" pitch="0.0" roll="0.0" yaw="89.1"/>
    <waypoint x="-81.15" y="258.47" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-25.43" y="258.23" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="-6.33" y="174.80" z="3.43" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-6.36" y="74.99" z="7.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-6.37" y="37.56" z="7.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="25" town="Town05">
    <waypoint x="-76.43" y="258.47" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-6.32" y="224.68" z="0.69" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-6.34" y="149.68" z="4.81" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-6.36" y="74.68" z="7.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-2.64" y="-25.31" z="7.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-2.66" y="-125.27" z="6.18" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-2.69" y="-225.24" z="0.69" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="25.06" y="-261.75" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="52.03" y="-191.00" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="19.65" y="-139.27" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-44.70" y="-106.94" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
    <waypoint x="-82.68" y="-44.39" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-146.95" y="-12.73" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-147.72" y="75.98" z="0.00" pitch="0.0" roll="0.0" yaw="91.4"/>
    <waypoint x="-123.03" y="138.65" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-56.47" y="107.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-52.04" y="12.18" z="0.00" pitch="0.0" roll="0.0" yaw="-88.4"/>
    <waypoint x="-18.41" y="-47.61" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="44.83" y="-68.33" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
    <waypoint x="44.85" y="-69.64" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
  </route>
</routes>
