<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town10">
    <waypoint x="-52.96" y="-148.06" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-87.65" y="-115.66" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
  </route>
  <route id="1" town="Town10">
    <waypoint x="-49.64" y="-148.07" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-126.98" y="-148.06" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
  </route>
  <route id="2" town="Town10">
    <waypoint x="-91.14" y="-114.03" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="-55.14" y="-151.55" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
  </route>
  <route id="3" town="Town10">
    <waypoint x="-91.10" y="-109.52" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="-131.58" y="-148.08" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
  </route>
  <route id="4" town="Town10">
    <waypoint x="-126.76" y="-151.56" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-87.65" y="-114.83" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
  </route>
  <route id="5" town="Town10">
    <waypoint x="-38.65" y="-151.62" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="39.15" y="-151.51" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
  </route>
  <route id="6" town="Town10">
    <waypoint x="-36.98" y="-151.62" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="1.75" y="-110.03" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="7" town="Town10">
    <waypoint x="43.00" y="-147.99" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-38.91" y="-148.12" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
  </route>
  <route id="8" town="Town10">
    <waypoint x="41.84" y="-148.00" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="5.26" y="-111.54" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="9" town="Town10">
    <waypoint x="-5.28" y="-104.05" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-42.36" y="-148.10" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
  </route>
  <route id="10" town="Town10">
    <waypoint x="-1.74" y="-111.70" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="44.06" y="-151.48" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
  </route>
  <route id="11" town="Town10">
    <waypoint x="88.49" y="-112.84" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="51.72" y="-147.93" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
  </route>
  <route id="12" town="Town10">
    <waypoint x="88.49" y="-116.84" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="123.21" y="-151.40" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
  </route>
  <route id="13" town="Town10">
    <waypoint x="130.37" y="-147.95" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="50.40" y="-147.94" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
  </route>
  <route id="14" town="Town10">
    <waypoint x="-130.47" y="-47.83" z="0.00" pitch="0.0" roll="0.0" yaw="-178.5"/>
    <waypoint x="-176.59" y="-92.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
  </route>
  <route id="15" town="Town10">
    <waypoint x="-176.40" y="-3.86" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-132.07" y="-51.37" z="0.00" pitch="0.0" roll="0.0" yaw="1.5"/>
  </route>
  <route id="16" town="Town10">
    <waypoint x="-176.40" y="-8.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-176.57" y="-85.63" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-176.60" y="-98.05" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
  </route>
  <route id="17" town="Town10">
    <waypoint x="-173.10" y="-97.25" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-172.92" y="-18.58" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-172.91" y="-8.94" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="18" town="Town10">
    <waypoint x="-128.37" y="-54.78" z="0.00" pitch="0.0" roll="0.0" yaw="1.5"/>
    <waypoint x="-44.25" y="-53.87" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="19" town="Town10">
    <waypoint x="-135.95" y="-54.97" z="0.00" pitch="0.0" roll="0.0" yaw="1.5"/>
    <waypoint x="-90.95" y="-90.97" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
  </route>
  <route id="20" town="Town10">
    <waypoint x="-128.95" y="-51.29" z="0.00" pitch="0.0" roll="0.0" yaw="1.5"/>
    <waypoint x="-48.08" y="-50.36" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="21" town="Town10">
    <waypoint x="-136.02" y="-51.47" z="0.00" pitch="0.0" roll="0.0" yaw="1.5"/>
    <waypoint x="-87.90" y="-13.69" z="0.00" pitch="0.0" roll="0.0" yaw="91.3"/>
    <waypoint x="-88.18" y="-1.41" z="0.00" pitch="0.0" roll="0.0" yaw="91.4"/>
  </route>
  <route id="22" town="Town10">
    <waypoint x="-50.17" y="-43.35" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-127.99" y="-44.26" z="0.00" pitch="0.0" roll="0.0" yaw="-178.5"/>
  </route>
  <route id="23" town="Town10">
    <waypoint x="-44.77" y="-43.37" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-88.01" y="-8.85" z="0.00" pitch="0.0" roll="0.0" yaw="91.3"/>
  </route>
  <route id="24" town="Town10">
    <waypoint x="-51.22" y="-46.85" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-130.47" y="-47.83" z="0.00" pitch="0.0" roll="0.0" yaw="-178.5"/>
  </route>
  <route id="25" town="Town10">
    <waypoint x="-43.17" y="-46.87" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-90.88" y="-83.23" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="-90.98" y="-95.47" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
  </route>
  <route id="26" town="Town10">
    <waypoint x="-87.48" y="-95.12" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="-129.61" y="-47.80" z="0.00" pitch="0.0" roll="0.0" yaw="-178.5"/>
  </route>
  <route id="27" town="Town10">
    <waypoint x="-87.47" y="-94.22" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="-50.58" y="-53.85" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="28" town="Town10">
    <waypoint x="-91.53" y="-7.99" z="0.00" pitch="0.0" roll="0.0" yaw="-88.7"/>
    <waypoint x="-127.59" y="-44.25" z="0.00" pitch="0.0" roll="0.0" yaw="-178.5"/>
  </route>
  <route id="29" town="Town10">
    <waypoint x="-91.57" y="-6.52" z="0.00" pitch="0.0" roll="0.0" yaw="-88.7"/>
    <waypoint x="-90.91" y="-86.47" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
  </route>
  <route id="30" town="Town10">
    <waypoint x="-46.24" y="-53.86" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="32.73" y="-54.87" z="0.00" pitch="0.0" roll="0.0" yaw="-1.6"/>
    <waypoint x="44.43" y="-55.19" z="0.00" pitch="0.0" roll="0.0" yaw="-1.6"/>
  </route>
  <route id="31" town="Town10">
    <waypoint x="-43.56" y="-53.87" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-5.37" y="-87.42" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="32" town="Town10">
    <waypoint x="-36.83" y="-50.38" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="1.70" y="-5.73" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
  </route>
  <route id="33" town="Town10">
    <waypoint x="39.56" y="-44.55" z="0.00" pitch="0.0" roll="0.0" yaw="178.4"/>
    <waypoint x="5.21" y="-4.50" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
  </route>
  <route id="34" town="Town10">
    <waypoint x="43.40" y="-48.16" z="0.00" pitch="0.0" roll="0.0" yaw="178.4"/>
    <waypoint x="-32.23" y="-46.90" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-42.64" y="-46.87" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="35" town="Town10">
    <waypoint x="37.93" y="-48.01" z="0.00" pitch="0.0" roll="0.0" yaw="178.4"/>
    <waypoint x="-1.85" y="-92.19" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="36" town="Town10">
    <waypoint x="5.14" y="-89.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="39.52" y="-55.05" z="0.00" pitch="0.0" roll="0.0" yaw="-1.6"/>
  </route>
  <route id="37" town="Town10">
    <waypoint x="5.16" y="-92.54" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="5.18" y="-8.73" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
  </route>
  <route id="38" town="Town10">
    <waypoint x="1.62" y="-85.73" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-38.20" y="-46.88" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="39" town="Town10">
    <waypoint x="1.63" y="-87.43" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="1.66" y="-12.13" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
  </route>
  <route id="40" town="Town10">
    <waypoint x="-5.31" y="-8.04" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-5.34" y="-94.32" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="41" town="Town10">
    <waypoint x="50.99" y="-55.36" z="0.00" pitch="0.0" roll="0.0" yaw="-1.6"/>
    <waypoint x="135.10" y="-55.71" z="0.00" pitch="0.0" roll="0.0" yaw="0.9"/>
  </route>
  <route id="42" town="Town10">
    <waypoint x="44.84" y="-51.69" z="0.00" pitch="0.0" roll="0.0" yaw="-1.6"/>
    <waypoint x="124.39" y="-52.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.9"/>
    <waypoint x="135.98" y="-52.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.9"/>
  </route>
  <route id="43" town="Town10">
    <waypoint x="136.68" y="-45.19" z="0.00" pitch="0.0" roll="0.0" yaw="-179.1"/>
    <waypoint x="57.48" y="-45.03" z="0.00" pitch="0.0" roll="0.0" yaw="178.4"/>
    <waypoint x="47.04" y="-44.75" z="0.00" pitch="0.0" roll="0.0" yaw="178.4"/>
  </route>
  <route id="44" town="Town10">
    <waypoint x="137.58" y="-45.17" z="0.00" pitch="0.0" roll="0.0" yaw="-179.1"/>
    <waypoint x="91.44" y="-6.93" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
  </route>
  <route id="45" town="Town10">
    <waypoint x="128.57" y="-48.82" z="0.00" pitch="0.0" roll="0.0" yaw="-179.1"/>
    <waypoint x="44.29" y="-48.18" z="0.00" pitch="0.0" roll="0.0" yaw="178.5"/>
  </route>
  <route id="46" town="Town10">
    <waypoint x="128.98" y="-48.81" z="0.00" pitch="0.0" roll="0.0" yaw="-179.1"/>
    <waypoint x="88.50" y="-91.11" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="47" town="Town10">
    <waypoint x="92.00" y="-95.45" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="130.59" y="-55.78" z="0.00" pitch="0.0" roll="0.0" yaw="0.9"/>
  </route>
  <route id="48" town="Town10">
    <waypoint x="87.90" y="-4.00" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
    <waypoint x="44.98" y="-44.70" z="0.00" pitch="0.0" roll="0.0" yaw="178.4"/>
  </route>
  <route id="49" town="Town10">
    <waypoint x="87.98" y="-9.81" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="128.94" y="-52.31" z="0.00" pitch="0.0" roll="0.0" yaw="0.9"/>
  </route>
  <route id="50" town="Town10">
    <waypoint x="87.90" y="-4.14" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
    <waypoint x="88.51" y="-84.04" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="88.50" y="-94.41" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="51" town="Town10">
    <waypoint x="129.42" y="-55.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.9"/>
    <waypoint x="173.67" y="-90.48" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="52" town="Town10">
    <waypoint x="129.31" y="-52.30" z="0.00" pitch="0.0" roll="0.0" yaw="0.9"/>
    <waypoint x="176.93" y="-7.95" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
  </route>
  <route id="53" town="Town10">
    <waypoint x="173.45" y="-9.74" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
    <waypoint x="173.64" y="-95.63" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="54" town="Town10">
    <waypoint x="177.19" y="-87.74" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="137.17" y="-48.68" z="0.00" pitch="0.0" roll="0.0" yaw="-179.1"/>
  </route>
  <route id="55" town="Town10">
    <waypoint x="177.16" y="-92.03" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="177.04" y="-16.66" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="176.91" y="-6.02" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
  </route>
  <route id="56" town="Town10">
    <waypoint x="-137.84" y="55.22" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-172.97" y="86.33" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="57" town="Town10">
    <waypoint x="-130.80" y="51.84" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-176.37" y="12.28" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="58" town="Town10">
    <waypoint x="-172.88" y="7.53" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-130.17" y="44.85" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
  </route>
  <route id="59" town="Town10">
    <waypoint x="-172.87" y="11.02" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-172.99" y="89.89" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
  </route>
  <route id="60" town="Town10">
    <waypoint x="-176.49" y="89.41" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-130.01" y="48.35" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
  </route>
  <route id="61" town="Town10">
    <waypoint x="-176.49" y="89.63" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-176.37" y="11.65" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="62" town="Town10">
    <waypoint x="-131.96" y="44.82" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="-47.08" y="45.40" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="63" town="Town10">
    <waypoint x="-138.50" y="44.70" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="-91.97" y="10.63" z="0.00" pitch="0.0" roll="0.0" yaw="-88.7"/>
  </route>
  <route id="64" town="Town10">
    <waypoint x="-131.20" y="48.33" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="-48.94" y="48.90" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="65" town="Town10">
    <waypoint x="-133.22" y="48.29" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="-89.22" y="93.02" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
  </route>
  <route id="66" town="Town10">
    <waypoint x="-51.42" y="55.91" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-129.64" y="55.36" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
  </route>
  <route id="67" town="Town10">
    <waypoint x="-45.08" y="55.89" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-89.24" y="88.37" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
  </route>
  <route id="68" town="Town10">
    <waypoint x="-53.31" y="52.42" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-136.36" y="51.74" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
  </route>
  <route id="69" town="Town10">
    <waypoint x="-48.72" y="52.40" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-91.90" y="7.84" z="0.00" pitch="0.0" roll="0.0" yaw="-88.7"/>
  </route>
  <route id="70" town="Town10">
    <waypoint x="-88.47" y="10.82" z="0.00" pitch="0.0" roll="0.0" yaw="91.4"/>
    <waypoint x="-133.20" y="51.80" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
  </route>
  <route id="71" town="Town10">
    <waypoint x="-88.30" y="3.69" z="0.00" pitch="0.0" roll="0.0" yaw="91.3"/>
    <waypoint x="-52.96" y="45.41" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="72" town="Town10">
    <waypoint x="-88.41" y="8.48" z="0.00" pitch="0.0" roll="0.0" yaw="91.3"/>
    <waypoint x="-89.21" y="93.49" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
  </route>
  <route id="73" town="Town10">
    <waypoint x="-92.71" y="95.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-133.67" y="55.29" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
  </route>
  <route id="74" town="Town10">
    <waypoint x="-92.71" y="93.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-45.61" y="48.90" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="75" town="Town10">
    <waypoint x="-92.70" y="96.92" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-92.11" y="17.01" z="0.00" pitch="0.0" roll="0.0" yaw="-88.7"/>
    <waypoint x="-91.85" y="5.80" z="0.00" pitch="0.0" roll="0.0" yaw="-88.7"/>
  </route>
  <route id="76" town="Town10">
    <waypoint x="-38.38" y="48.88" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="43.27" y="48.87" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="77" town="Town10">
    <waypoint x="44.33" y="55.87" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-39.21" y="55.88" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="78" town="Town10">
    <waypoint x="43.87" y="55.87" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="5.32" y="88.74" z="0.00" pitch="0.0" roll="0.0" yaw="90.4"/>
  </route>
  <route id="79" town="Town10">
    <waypoint x="45.39" y="52.37" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-29.62" y="52.36" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-38.06" y="52.38" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="80" town="Town10">
    <waypoint x="40.99" y="52.36" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-1.70" y="8.99" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="81" town="Town10">
    <waypoint x="5.28" y="5.96" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="42.99" y="45.37" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="82" town="Town10">
    <waypoint x="1.78" y="5.94" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="1.86" y="82.48" z="0.00" pitch="0.0" roll="0.0" yaw="90.4"/>
    <waypoint x="1.79" y="92.93" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="83" town="Town10">
    <waypoint x="-5.21" y="92.99" z="0.00" pitch="0.0" roll="0.0" yaw="-89.6"/>
    <waypoint x="-44.83" y="55.89" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="84" town="Town10">
    <waypoint x="-5.19" y="90.08" z="0.00" pitch="0.0" roll="0.0" yaw="-89.6"/>
    <waypoint x="-5.20" y="9.53" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="85" town="Town10">
    <waypoint x="-1.68" y="89.25" z="0.00" pitch="0.0" roll="0.0" yaw="-89.6"/>
    <waypoint x="43.24" y="48.87" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="86" town="Town10">
    <waypoint x="-1.71" y="93.05" z="0.00" pitch="0.0" roll="0.0" yaw="-89.6"/>
    <waypoint x="-1.71" y="7.45" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="87" town="Town10">
    <waypoint x="52.27" y="45.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="131.22" y="45.45" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="88" town="Town10">
    <waypoint x="49.61" y="45.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="87.76" y="6.26" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
  </route>
  <route id="89" town="Town10">
    <waypoint x="46.98" y="48.87" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="130.48" y="48.95" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="90" town="Town10">
    <waypoint x="44.19" y="48.87" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="91.15" y="88.66" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
  </route>
  <route id="91" town="Town10">
    <waypoint x="132.41" y="52.45" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="56.76" y="52.39" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="46.10" y="52.37" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="92" town="Town10">
    <waypoint x="128.15" y="52.45" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="87.71" y="10.17" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
  </route>
  <route id="93" town="Town10">
    <waypoint x="91.17" y="13.36" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="48.95" y="52.38" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="94" town="Town10">
    <waypoint x="91.17" y="12.86" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="91.21" y="93.32" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
  </route>
  <route id="95" town="Town10">
    <waypoint x="87.72" y="94.26" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="51.71" y="55.88" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="96" town="Town10">
    <waypoint x="87.72" y="93.98" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="126.25" y="48.95" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="97" town="Town10">
    <waypoint x="87.73" y="94.75" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="87.59" y="19.12" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="87.73" y="9.05" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
  </route>
  <route id="98" town="Town10">
    <waypoint x="129.34" y="45.45" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="173.23" y="7.83" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
  </route>
  <route id="99" town="Town10">
    <waypoint x="176.70" y="9.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="130.08" y="52.45" z="0.00" pitch="0.0" roll="0.0" yaw="180.0"/>
  </route>
  <route id="100" town="Town10">
    <waypoint x="176.66" y="13.35" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="176.44" y="94.86" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
  </route>
  <route id="101" town="Town10">
    <waypoint x="172.94" y="95.14" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="134.43" y="55.95" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="102" town="Town10">
    <waypoint x="172.91" y="90.86" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="173.16" y="13.32" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
  </route>
  <route id="103" town="Town10">
    <waypoint x="-51.05" y="151.90" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-92.65" y="107.23" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
  </route>
  <route id="104" town="Town10">
    <waypoint x="-52.89" y="151.89" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-130.19" y="151.73" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="105" town="Town10">
    <waypoint x="-89.12" y="114.90" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-48.06" y="148.41" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
  </route>
  <route id="106" town="Town10">
    <waypoint x="-130.53" y="148.23" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-49.32" y="148.41" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
  </route>
  <route id="107" town="Town10">
    <waypoint x="-123.75" y="148.22" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-92.62" y="116.59" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
  </route>
  <route id="108" town="Town10">
    <waypoint x="-42.83" y="148.44" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="38.84" y="148.55" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="109" town="Town10">
    <waypoint x="-41.67" y="148.44" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-5.31" y="108.75" z="0.00" pitch="0.0" roll="0.0" yaw="-89.6"/>
  </route>
  <route id="110" town="Town10">
    <waypoint x="44.90" y="152.03" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-33.75" y="151.98" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-45.66" y="151.93" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
  </route>
  <route id="111" town="Town10">
    <waypoint x="5.17" y="111.57" z="0.00" pitch="0.0" roll="0.0" yaw="90.4"/>
    <waypoint x="39.12" y="148.55" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="112" town="Town10">
    <waypoint x="55.31" y="148.50" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="88.01" y="116.83" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
  </route>
  <route id="113" town="Town10">
    <waypoint x="56.24" y="148.50" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="126.33" y="148.35" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="114" town="Town10">
    <waypoint x="91.44" y="111.59" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="49.07" y="152.02" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="115" town="Town10">
    <waypoint x="91.50" y="116.01" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="132.07" y="148.34" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="116" town="Town10">
    <waypoint x="125.04" y="151.85" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="87.94" y="111.18" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
  </route>
</routes>
