<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town05">
    <waypoint x="-113.55" y="-257.74" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-148.59" y="-224.60" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
  </route>
  <route id="1" town="Town05">
    <waypoint x="-110.83" y="-257.75" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-190.60" y="-257.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
  </route>
  <route id="2" town="Town05">
    <waypoint x="-152.07" y="-221.43" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-112.44" y="-261.24" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
  </route>
  <route id="3" town="Town05">
    <waypoint x="-152.06" y="-220.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-191.64" y="-257.86" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
  </route>
  <route id="4" town="Town05">
    <waypoint x="-184.07" y="-261.31" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-116.40" y="-261.22" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
  </route>
  <route id="5" town="Town05">
    <waypoint x="-192.34" y="-261.37" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="-148.58" y="-224.19" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
  </route>
  <route id="6" town="Town05">
    <waypoint x="-95.29" y="-261.31" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="-48.81" y="-215.25" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
  </route>
  <route id="7" town="Town05">
    <waypoint x="-91.02" y="-261.33" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="-22.84" y="-261.76" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
  </route>
  <route id="8" town="Town05">
    <waypoint x="-55.81" y="-214.08" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-90.91" y="-257.83" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
  </route>
  <route id="9" town="Town05">
    <waypoint x="-52.31" y="-217.15" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-22.84" y="-261.76" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
  </route>
  <route id="10" town="Town05">
    <waypoint x="-22.80" y="-258.26" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-93.87" y="-257.82" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
  </route>
  <route id="11" town="Town05">
    <waypoint x="-22.80" y="-258.26" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-45.30" y="-218.29" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
  </route>
  <route id="12" town="Town05">
    <waypoint x="94.42" y="-258.19" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="55.25" y="-213.67" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
  </route>
  <route id="13" town="Town05">
    <waypoint x="89.86" y="-258.18" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="22.16" y="-258.28" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
  </route>
  <route id="14" town="Town05">
    <waypoint x="44.63" y="-222.81" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="22.16" y="-258.28" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
  </route>
  <route id="15" town="Town05">
    <waypoint x="48.21" y="-216.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="95.28" y="-261.70" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
  </route>
  <route id="16" town="Town05">
    <waypoint x="22.19" y="-261.78" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="92.76" y="-261.69" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
  </route>
  <route id="17" town="Town05">
    <waypoint x="22.19" y="-261.78" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="51.73" y="-214.64" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
  </route>
  <route id="18" town="Town05">
    <waypoint x="109.73" y="-261.75" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="151.87" y="-220.56" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
  </route>
  <route id="19" town="Town05">
    <waypoint x="116.15" y="-261.77" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="184.57" y="-261.85" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="20" town="Town05">
    <waypoint x="148.38" y="-221.54" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="114.57" y="-258.27" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
  </route>
  <route id="21" town="Town05">
    <waypoint x="148.37" y="-220.73" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="191.54" y="-261.84" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="22" town="Town05">
    <waypoint x="191.86" y="-258.34" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="117.40" y="-258.28" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
  </route>
  <route id="23" town="Town05">
    <waypoint x="184.21" y="-258.35" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="151.90" y="-223.28" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
  </route>
  <route id="24" town="Town05">
    <waypoint x="-210.66" y="-138.16" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-248.38" y="-105.86" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
  </route>
  <route id="25" town="Town05">
    <waypoint x="-210.22" y="-138.15" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-252.14" y="-179.38" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="26" town="Town05">
    <waypoint x="-251.78" y="-98.04" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="-211.27" y="-141.66" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
  </route>
  <route id="27" town="Town05">
    <waypoint x="-251.83" y="-101.93" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="-252.17" y="-174.10" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="28" town="Town05">
    <waypoint x="-248.63" y="-181.61" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-208.01" y="-141.63" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
  </route>
  <route id="29" town="Town05">
    <waypoint x="-248.66" y="-175.78" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-248.31" y="-100.36" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
  </route>
  <route id="30" town="Town05">
    <waypoint x="-187.62" y="-141.39" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="-108.98" y="-141.61" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
  </route>
  <route id="31" town="Town05">
    <waypoint x="-184.72" y="-141.35" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="-151.80" y="-181.46" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="32" town="Town05">
    <waypoint x="-184.01" y="-141.34" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="-147.55" y="-98.01" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
  </route>
  <route id="33" town="Town05">
    <waypoint x="-109.63" y="-138.10" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="-186.41" y="-137.87" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
  </route>
  <route id="34" town="Town05">
    <waypoint x="-112.97" y="-138.05" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="-151.77" y="-176.94" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="35" town="Town05">
    <waypoint x="-108.54" y="-138.12" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="-147.54" y="-97.38" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
  </route>
  <route id="36" town="Town05">
    <waypoint x="-148.31" y="-182.07" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-183.30" y="-137.83" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
  </route>
  <route id="37" town="Town05">
    <waypoint x="-148.29" y="-179.89" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-110.25" y="-141.59" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
  </route>
  <route id="38" town="Town05">
    <waypoint x="-148.24" y="-172.74" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-147.63" y="-105.32" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
  </route>
  <route id="39" town="Town05">
    <waypoint x="-151.11" y="-103.27" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="-184.64" y="-137.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
  </route>
  <route id="40" town="Town05">
    <waypoint x="-151.08" y="-101.15" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="-109.51" y="-141.60" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
  </route>
  <route id="41" town="Town05">
    <waypoint x="-151.06" y="-98.67" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="-151.76" y="-175.23" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="42" town="Town05">
    <waypoint x="-96.94" y="-141.81" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="-20.82" y="-142.66" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="-12.49" y="-142.68" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="43" town="Town05">
    <waypoint x="-96.89" y="-141.81" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="-55.85" y="-182.31" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="44" town="Town05">
    <waypoint x="-96.05" y="-141.83" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="-48.07" y="-100.89" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
  </route>
  <route id="45" town="Town05">
    <waypoint x="-10.15" y="-139.19" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-97.11" y="-138.31" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
  </route>
  <route id="46" town="Town05">
    <waypoint x="-10.17" y="-139.19" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-52.36" y="-177.74" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="47" town="Town05">
    <waypoint x="-6.54" y="-139.20" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-44.44" y="-94.55" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
  </route>
  <route id="48" town="Town05">
    <waypoint x="-45.35" y="-179.48" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-12.81" y="-142.68" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="49" town="Town05">
    <waypoint x="-45.35" y="-179.89" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-44.57" y="-101.13" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
  </route>
  <route id="50" town="Town05">
    <waypoint x="-48.86" y="-179.02" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-88.29" y="-138.45" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
  </route>
  <route id="51" town="Town05">
    <waypoint x="-48.85" y="-181.44" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-48.08" y="-101.54" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
  </route>
  <route id="52" town="Town05">
    <waypoint x="-55.13" y="-103.71" z="0.00" pitch="0.0" roll="0.0" yaw="-91.2"/>
    <waypoint x="-92.38" y="-138.39" z="0.00" pitch="0.0" roll="0.0" yaw="179.1"/>
  </route>
  <route id="53" town="Town05">
    <waypoint x="-55.12" y="-102.98" z="0.00" pitch="0.0" roll="0.0" yaw="-91.2"/>
    <waypoint x="-55.85" y="-179.84" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="54" town="Town05">
    <waypoint x="-51.49" y="-97.23" z="0.00" pitch="0.0" roll="0.0" yaw="-91.2"/>
    <waypoint x="-7.82" y="-142.69" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="55" town="Town05">
    <waypoint x="-51.64" y="-104.14" z="0.00" pitch="0.0" roll="0.0" yaw="-91.2"/>
    <waypoint x="-52.35" y="-183.95" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="56" town="Town05">
    <waypoint x="12.27" y="-142.75" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="92.63" y="-142.13" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
  </route>
  <route id="57" town="Town05">
    <waypoint x="5.27" y="-142.73" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="45.12" y="-184.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
  </route>
  <route id="58" town="Town05">
    <waypoint x="6.75" y="-142.73" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="52.18" y="-99.28" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
  </route>
  <route id="59" town="Town05">
    <waypoint x="94.11" y="-138.60" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="18.86" y="-139.26" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="8.32" y="-139.24" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="60" town="Town05">
    <waypoint x="92.70" y="-138.62" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="48.64" y="-182.55" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
  </route>
  <route id="61" town="Town05">
    <waypoint x="97.19" y="-138.55" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="55.69" y="-99.43" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
  </route>
  <route id="62" town="Town05">
    <waypoint x="55.64" y="-181.91" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="88.54" y="-142.20" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
  </route>
  <route id="63" town="Town05">
    <waypoint x="55.64" y="-182.68" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="55.69" y="-99.45" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
  </route>
  <route id="64" town="Town05">
    <waypoint x="52.10" y="-185.34" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="5.50" y="-139.23" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="65" town="Town05">
    <waypoint x="52.18" y="-179.36" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="52.15" y="-95.90" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
  </route>
  <route id="66" town="Town05">
    <waypoint x="45.16" y="-97.51" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="4.71" y="-139.23" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
  </route>
  <route id="67" town="Town05">
    <waypoint x="45.14" y="-95.13" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="45.24" y="-174.65" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="45.08" y="-186.77" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
  </route>
  <route id="68" town="Town05">
    <waypoint x="48.66" y="-97.00" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="88.12" y="-142.20" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
  </route>
  <route id="69" town="Town05">
    <waypoint x="48.66" y="-96.89" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="48.74" y="-174.55" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="48.59" y="-186.51" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
  </route>
  <route id="70" town="Town05">
    <waypoint x="109.09" y="-141.84" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="185.09" y="-141.38" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
  </route>
  <route id="71" town="Town05">
    <waypoint x="111.84" y="-141.79" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="147.97" y="-179.42" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
  </route>
  <route id="72" town="Town05">
    <waypoint x="112.58" y="-141.78" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="150.92" y="-101.08" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
  </route>
  <route id="73" town="Town05">
    <waypoint x="183.74" y="-137.87" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="115.81" y="-138.22" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
  </route>
  <route id="74" town="Town05">
    <waypoint x="188.92" y="-137.90" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="147.91" y="-172.72" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
  </route>
  <route id="75" town="Town05">
    <waypoint x="185.68" y="-137.88" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="150.90" y="-98.09" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="76" town="Town05">
    <waypoint x="151.49" y="-180.64" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
    <waypoint x="108.30" y="-138.35" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
  </route>
  <route id="77" town="Town05">
    <waypoint x="151.48" y="-180.12" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
    <waypoint x="183.43" y="-141.37" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
  </route>
  <route id="78" town="Town05">
    <waypoint x="151.41" y="-172.72" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
    <waypoint x="150.90" y="-97.90" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="79" town="Town05">
    <waypoint x="147.44" y="-105.00" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="112.25" y="-138.28" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
  </route>
  <route id="80" town="Town05">
    <waypoint x="147.40" y="-97.11" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="190.82" y="-141.41" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
  </route>
  <route id="81" town="Town05">
    <waypoint x="147.42" y="-100.93" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="148.00" y="-181.78" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
  </route>
  <route id="82" town="Town05">
    <waypoint x="208.52" y="-141.53" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="251.92" y="-102.50" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
  </route>
  <route id="83" town="Town05">
    <waypoint x="216.35" y="-141.59" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="248.41" y="-181.11" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="84" town="Town05">
    <waypoint x="248.42" y="-106.59" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="207.65" y="-138.03" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
  </route>
  <route id="85" town="Town05">
    <waypoint x="248.42" y="-101.68" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="248.41" y="-182.45" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="86" town="Town05">
    <waypoint x="251.91" y="-179.69" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="213.42" y="-138.07" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
  </route>
  <route id="87" town="Town05">
    <waypoint x="251.91" y="-180.85" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="251.92" y="-106.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
  </route>
  <route id="88" town="Town05">
    <waypoint x="-204.64" y="-40.18" z="0.00" pitch="0.0" roll="0.0" yaw="179.1"/>
    <waypoint x="-247.59" y="-2.83" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="89" town="Town05">
    <waypoint x="-209.15" y="-43.61" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="-251.60" y="-84.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
  </route>
  <route id="90" town="Town05">
    <waypoint x="-248.19" y="-91.07" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
    <waypoint x="-212.18" y="-50.56" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
  </route>
  <route id="91" town="Town05">
    <waypoint x="-248.07" y="-81.80" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="-247.59" y="-2.11" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="92" town="Town05">
    <waypoint x="-251.09" y="-1.14" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-208.18" y="-47.12" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
  </route>
  <route id="93" town="Town05">
    <waypoint x="-251.09" y="-0.73" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-251.59" y="-83.77" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
  </route>
  <route id="94" town="Town05">
    <waypoint x="-191.73" y="-50.89" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="-108.33" y="-51.47" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
  </route>
  <route id="95" town="Town05">
    <waypoint x="-190.07" y="-50.92" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="-150.88" y="-83.72" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
  </route>
  <route id="96" town="Town05">
    <waypoint x="-194.48" y="-47.35" z="0.00" pitch="0.0" roll="0.0" yaw="-0.9"/>
    <waypoint x="-119.06" y="-48.01" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-110.92" y="-47.98" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
  </route>
  <route id="97" town="Town05">
    <waypoint x="-188.63" y="-47.44" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="-146.95" y="-2.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="98" town="Town05">
    <waypoint x="-110.98" y="-40.98" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-194.13" y="-40.35" z="0.00" pitch="0.0" roll="0.0" yaw="179.1"/>
  </route>
  <route id="99" town="Town05">
    <waypoint x="-102.83" y="-40.95" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-146.95" y="-5.52" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="100" town="Town05">
    <waypoint x="-102.94" y="-44.45" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-178.77" y="-44.11" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="-187.38" y="-43.96" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
  </route>
  <route id="101" town="Town05">
    <waypoint x="-105.63" y="-44.46" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-150.94" y="-88.61" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
  </route>
  <route id="102" town="Town05">
    <waypoint x="-147.45" y="-89.45" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="-193.67" y="-43.86" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
  </route>
  <route id="103" town="Town05">
    <waypoint x="-147.38" y="-83.73" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="-110.67" y="-51.48" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
  </route>
  <route id="104" town="Town05">
    <waypoint x="-147.48" y="-91.68" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="-146.95" y="-16.33" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-146.95" y="-7.81" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="105" town="Town05">
    <waypoint x="-150.45" y="-1.57" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-189.18" y="-40.43" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
  </route>
  <route id="106" town="Town05">
    <waypoint x="-150.45" y="-2.82" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-111.46" y="-47.98" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
  </route>
  <route id="107" town="Town05">
    <waypoint x="-150.45" y="-8.71" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-150.99" y="-92.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
  </route>
  <route id="108" town="Town05">
    <waypoint x="-93.53" y="-51.42" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-15.68" y="-51.09" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-4.22" y="-51.03" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
  </route>
  <route id="109" town="Town05">
    <waypoint x="-90.69" y="-51.41" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-54.75" y="-85.43" z="0.00" pitch="0.0" roll="0.0" yaw="-91.2"/>
  </route>
  <route id="110" town="Town05">
    <waypoint x="-87.56" y="-47.91" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-10.53" y="-47.56" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
  </route>
  <route id="111" town="Town05">
    <waypoint x="-86.90" y="-47.90" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-48.20" y="0.18" z="0.00" pitch="0.0" roll="0.0" yaw="91.6"/>
  </route>
  <route id="112" town="Town05">
    <waypoint x="-7.17" y="-40.54" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-89.10" y="-40.91" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
  </route>
  <route id="113" town="Town05">
    <waypoint x="-4.34" y="-40.53" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-44.64" y="-1.93" z="0.00" pitch="0.0" roll="0.0" yaw="91.6"/>
  </route>
  <route id="114" town="Town05">
    <waypoint x="-12.09" y="-44.07" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-94.14" y="-44.43" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
  </route>
  <route id="115" town="Town05">
    <waypoint x="-10.96" y="-44.06" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-51.21" y="-83.63" z="0.00" pitch="0.0" roll="0.0" yaw="-91.2"/>
  </route>
  <route id="116" town="Town05">
    <waypoint x="-44.30" y="-88.05" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
    <waypoint x="-6.84" y="-51.04" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
  </route>
  <route id="117" town="Town05">
    <waypoint x="-44.34" y="-89.77" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
    <waypoint x="-44.47" y="-8.02" z="0.00" pitch="0.0" roll="0.0" yaw="91.6"/>
  </route>
  <route id="118" town="Town05">
    <waypoint x="-47.86" y="-90.68" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
    <waypoint x="-93.64" y="-44.42" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
  </route>
  <route id="119" town="Town05">
    <waypoint x="-47.88" y="-91.76" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
    <waypoint x="-47.82" y="-13.70" z="0.00" pitch="0.0" roll="0.0" yaw="91.6"/>
    <waypoint x="-48.12" y="-2.91" z="0.00" pitch="0.0" roll="0.0" yaw="91.6"/>
  </route>
  <route id="120" town="Town05">
    <waypoint x="-55.21" y="0.28" z="0.00" pitch="0.0" roll="0.0" yaw="-88.4"/>
    <waypoint x="-89.33" y="-40.91" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
  </route>
  <route id="121" town="Town05">
    <waypoint x="-55.16" y="-1.36" z="0.00" pitch="0.0" roll="0.0" yaw="-88.4"/>
    <waypoint x="-54.61" y="-78.72" z="0.00" pitch="0.0" roll="0.0" yaw="-91.2"/>
    <waypoint x="-54.84" y="-90.02" z="0.00" pitch="0.0" roll="0.0" yaw="-91.2"/>
  </route>
  <route id="122" town="Town05">
    <waypoint x="-51.48" y="-7.81" z="0.00" pitch="0.0" roll="0.0" yaw="-88.4"/>
    <waypoint x="-5.68" y="-47.53" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
  </route>
  <route id="123" town="Town05">
    <waypoint x="-51.49" y="-7.48" z="0.00" pitch="0.0" roll="0.0" yaw="-88.4"/>
    <waypoint x="-51.27" y="-86.33" z="0.00" pitch="0.0" roll="0.0" yaw="-91.2"/>
  </route>
  <route id="124" town="Town05">
    <waypoint x="5.97" y="-50.97" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="88.48" y="-50.90" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
  </route>
  <route id="125" town="Town05">
    <waypoint x="7.34" y="-50.96" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="45.09" y="-91.07" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
  </route>
  <route id="126" town="Town05">
    <waypoint x="11.70" y="-47.43" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="94.94" y="-47.43" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
  </route>
  <route id="127" town="Town05">
    <waypoint x="13.31" y="-47.42" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="51.98" y="-5.81" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
  </route>
  <route id="128" town="Town05">
    <waypoint x="95.90" y="-40.44" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="17.87" y="-40.40" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="7.45" y="-40.46" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
  </route>
  <route id="129" town="Town05">
    <waypoint x="91.09" y="-40.42" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="55.45" y="-8.78" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
  </route>
  <route id="130" town="Town05">
    <waypoint x="87.91" y="-43.90" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="7.06" y="-43.96" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
  </route>
  <route id="131" town="Town05">
    <waypoint x="92.84" y="-43.92" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="48.58" y="-90.13" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
  </route>
  <route id="132" town="Town05">
    <waypoint x="55.59" y="-90.68" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
    <waypoint x="88.71" y="-50.90" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
  </route>
  <route id="133" town="Town05">
    <waypoint x="55.53" y="-85.77" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
    <waypoint x="55.46" y="-8.18" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
  </route>
  <route id="134" town="Town05">
    <waypoint x="52.00" y="-82.95" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
    <waypoint x="4.45" y="-43.97" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
  </route>
  <route id="135" town="Town05">
    <waypoint x="52.02" y="-84.43" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
    <waypoint x="52.01" y="-2.69" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
  </route>
  <route id="136" town="Town05">
    <waypoint x="44.97" y="-6.64" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="12.92" y="-40.43" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
  </route>
  <route id="137" town="Town05">
    <waypoint x="45.02" y="-1.89" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="44.94" y="-78.12" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="45.07" y="-89.22" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
  </route>
  <route id="138" town="Town05">
    <waypoint x="48.49" y="-5.43" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="95.12" y="-47.44" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
  </route>
  <route id="139" town="Town05">
    <waypoint x="48.54" y="-0.09" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="48.44" y="-78.12" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="48.57" y="-89.25" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
  </route>
  <route id="140" town="Town05">
    <waypoint x="102.50" y="-50.97" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="182.52" y="-50.83" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="193.57" y="-50.72" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
  </route>
  <route id="141" town="Town05">
    <waypoint x="103.58" y="-50.98" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="147.35" y="-84.87" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
  </route>
  <route id="142" town="Town05">
    <waypoint x="101.68" y="-47.47" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="181.82" y="-47.34" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="192.20" y="-47.23" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
  </route>
  <route id="143" town="Town05">
    <waypoint x="101.63" y="-47.47" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="151.33" y="-7.43" z="0.00" pitch="0.0" roll="0.0" yaw="89.0"/>
  </route>
  <route id="144" town="Town05">
    <waypoint x="195.83" y="-40.19" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="114.24" y="-40.53" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="102.02" y="-40.47" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
  </route>
  <route id="145" town="Town05">
    <waypoint x="193.39" y="-40.22" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="151.33" y="-7.74" z="0.00" pitch="0.0" roll="0.0" yaw="89.0"/>
  </route>
  <route id="146" town="Town05">
    <waypoint x="195.79" y="-43.69" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="118.86" y="-44.05" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="111.29" y="-44.01" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
  </route>
  <route id="147" town="Town05">
    <waypoint x="188.19" y="-43.77" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="147.37" y="-89.13" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
  </route>
  <route id="148" town="Town05">
    <waypoint x="150.85" y="-85.47" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="104.99" y="-43.98" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
  </route>
  <route id="149" town="Town05">
    <waypoint x="150.88" y="-93.02" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="193.83" y="-50.71" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
  </route>
  <route id="150" town="Town05">
    <waypoint x="150.86" y="-88.95" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="151.23" y="-13.47" z="0.00" pitch="0.0" roll="0.0" yaw="89.0"/>
    <waypoint x="151.40" y="-3.45" z="0.00" pitch="0.0" roll="0.0" yaw="89.0"/>
  </route>
  <route id="151" town="Town05">
    <waypoint x="147.88" y="-4.31" z="0.00" pitch="0.0" roll="0.0" yaw="-90.9"/>
    <waypoint x="102.57" y="-40.47" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
  </route>
  <route id="152" town="Town05">
    <waypoint x="147.96" y="0.30" z="0.00" pitch="0.0" roll="0.0" yaw="-91.0"/>
    <waypoint x="194.29" y="-47.21" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
  </route>
  <route id="153" town="Town05">
    <waypoint x="147.92" y="-1.92" z="0.00" pitch="0.0" roll="0.0" yaw="-91.0"/>
    <waypoint x="147.32" y="-78.30" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="147.36" y="-88.14" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="154" town="Town05">
    <waypoint x="210.93" y="-50.53" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="248.39" y="-89.92" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="155" town="Town05">
    <waypoint x="211.25" y="-47.02" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="251.68" y="-5.97" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
  </route>
  <route id="156" town="Town05">
    <waypoint x="251.88" y="-82.83" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="209.73" y="-43.54" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
  </route>
  <route id="157" town="Town05">
    <waypoint x="251.89" y="-90.97" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="251.70" y="-13.18" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="251.67" y="-3.02" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
  </route>
  <route id="158" town="Town05">
    <waypoint x="248.17" y="-3.16" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="206.22" y="-40.08" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
  </route>
  <route id="159" town="Town05">
    <waypoint x="248.17" y="-3.17" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="248.39" y="-87.80" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="160" town="Town05">
    <waypoint x="-208.84" y="50.07" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-247.84" y="86.58" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="161" town="Town05">
    <waypoint x="-202.95" y="46.60" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-251.09" y="7.50" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="162" town="Town05">
    <waypoint x="-247.59" y="0.38" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-203.79" y="39.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
  </route>
  <route id="163" town="Town05">
    <waypoint x="-247.59" y="2.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-247.82" y="84.24" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="164" town="Town05">
    <waypoint x="-251.35" y="89.51" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-206.10" y="43.08" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
  </route>
  <route id="165" town="Town05">
    <waypoint x="-251.36" y="90.51" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-251.09" y="14.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-251.09" y="6.26" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="166" town="Town05">
    <waypoint x="-193.98" y="39.65" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-118.55" y="40.16" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-109.95" y="40.23" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
  </route>
  <route id="167" town="Town05">
    <waypoint x="-192.40" y="39.66" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-150.45" y="6.55" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="168" town="Town05">
    <waypoint x="-193.03" y="43.16" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-115.63" y="43.68" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-104.09" y="43.78" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
  </route>
  <route id="169" town="Town05">
    <waypoint x="-189.21" y="43.18" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-147.92" y="84.00" z="0.00" pitch="0.0" roll="0.0" yaw="91.4"/>
  </route>
  <route id="170" town="Town05">
    <waypoint x="-105.96" y="50.76" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-190.45" y="50.17" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
  </route>
  <route id="171" town="Town05">
    <waypoint x="-104.19" y="50.78" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-148.01" y="87.38" z="0.00" pitch="0.0" roll="0.0" yaw="91.5"/>
  </route>
  <route id="172" town="Town05">
    <waypoint x="-111.33" y="47.22" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-188.84" y="46.68" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
  </route>
  <route id="173" town="Town05">
    <waypoint x="-105.61" y="47.27" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-150.45" y="8.28" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="174" town="Town05">
    <waypoint x="-146.95" y="7.35" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-186.61" y="46.69" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
  </route>
  <route id="175" town="Town05">
    <waypoint x="-146.95" y="-1.17" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-105.64" y="40.27" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
  </route>
  <route id="176" town="Town05">
    <waypoint x="-146.95" y="6.76" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-148.06" y="89.47" z="0.00" pitch="0.0" roll="0.0" yaw="91.4"/>
  </route>
  <route id="177" town="Town05">
    <waypoint x="-151.56" y="89.63" z="0.00" pitch="0.0" roll="0.0" yaw="-88.6"/>
    <waypoint x="-193.47" y="50.15" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
  </route>
  <route id="178" town="Town05">
    <waypoint x="-151.44" y="84.58" z="0.00" pitch="0.0" roll="0.0" yaw="-88.6"/>
    <waypoint x="-109.15" y="43.74" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
  </route>
  <route id="179" town="Town05">
    <waypoint x="-151.44" y="84.91" z="0.00" pitch="0.0" roll="0.0" yaw="-88.6"/>
    <waypoint x="-150.45" y="3.64" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="180" town="Town05">
    <waypoint x="-97.03" y="40.34" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-17.96" y="40.68" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-6.19" y="40.67" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="181" town="Town05">
    <waypoint x="-97.33" y="40.34" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-55.32" y="4.16" z="0.00" pitch="0.0" roll="0.0" yaw="-88.4"/>
  </route>
  <route id="182" town="Town05">
    <waypoint x="-89.21" y="43.91" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-13.06" y="44.18" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="183" town="Town05">
    <waypoint x="-89.03" y="43.91" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-49.47" y="87.96" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="184" town="Town05">
    <waypoint x="-13.73" y="51.18" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-94.19" y="50.86" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
  </route>
  <route id="185" town="Town05">
    <waypoint x="-5.21" y="51.17" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-45.97" y="83.76" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="186" town="Town05">
    <waypoint x="-5.33" y="47.67" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-83.72" y="47.45" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-94.70" y="47.36" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
  </route>
  <route id="187" town="Town05">
    <waypoint x="-14.10" y="47.68" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-51.82" y="4.54" z="0.00" pitch="0.0" roll="0.0" yaw="-88.4"/>
  </route>
  <route id="188" town="Town05">
    <waypoint x="-44.91" y="7.65" z="0.00" pitch="0.0" roll="0.0" yaw="91.6"/>
    <waypoint x="-8.01" y="40.67" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="189" town="Town05">
    <waypoint x="-44.81" y="4.17" z="0.00" pitch="0.0" roll="0.0" yaw="91.6"/>
    <waypoint x="-45.97" y="84.34" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="190" town="Town05">
    <waypoint x="-48.29" y="3.49" z="0.00" pitch="0.0" roll="0.0" yaw="91.6"/>
    <waypoint x="-88.34" y="47.41" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
  </route>
  <route id="191" town="Town05">
    <waypoint x="-48.25" y="1.74" z="0.00" pitch="0.0" roll="0.0" yaw="91.6"/>
    <waypoint x="-49.47" y="83.45" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="192" town="Town05">
    <waypoint x="-56.47" y="83.69" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-96.19" y="50.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
  </route>
  <route id="193" town="Town05">
    <waypoint x="-56.47" y="86.83" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-55.28" y="2.75" z="0.00" pitch="0.0" roll="0.0" yaw="-88.4"/>
  </route>
  <route id="194" town="Town05">
    <waypoint x="-52.97" y="91.79" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-7.58" y="44.17" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="195" town="Town05">
    <waypoint x="-52.97" y="88.28" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-51.86" y="5.90" z="0.00" pitch="0.0" roll="0.0" yaw="-88.4"/>
  </route>
  <route id="196" town="Town05">
    <waypoint x="8.26" y="40.65" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="87.34" y="39.94" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
  </route>
  <route id="197" town="Town05">
    <waypoint x="5.82" y="40.65" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="45.13" y="8.93" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
  </route>
  <route id="198" town="Town05">
    <waypoint x="7.87" y="44.15" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="92.58" y="43.34" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
  </route>
  <route id="199" town="Town05">
    <waypoint x="14.07" y="44.14" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="51.87" y="87.61" z="0.00" pitch="0.0" roll="0.0" yaw="90.9"/>
  </route>
  <route id="200" town="Town05">
    <waypoint x="89.55" y="50.40" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="5.23" y="51.15" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="201" town="Town05">
    <waypoint x="96.81" y="50.27" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="55.39" y="86.64" z="0.00" pitch="0.0" roll="0.0" yaw="90.9"/>
  </route>
  <route id="202" town="Town05">
    <waypoint x="87.58" y="46.93" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="11.14" y="47.65" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="203" town="Town05">
    <waypoint x="88.54" y="46.91" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="48.57" y="2.85" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
  </route>
  <route id="204" town="Town05">
    <waypoint x="55.56" y="1.82" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="90.45" y="39.88" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
  </route>
  <route id="205" town="Town05">
    <waypoint x="55.62" y="7.29" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="55.38" y="87.37" z="0.00" pitch="0.0" roll="0.0" yaw="90.9"/>
  </route>
  <route id="206" town="Town05">
    <waypoint x="52.12" y="7.90" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="6.66" y="47.65" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="207" town="Town05">
    <waypoint x="52.12" y="7.41" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="51.89" y="86.26" z="0.00" pitch="0.0" roll="0.0" yaw="90.9"/>
  </route>
  <route id="208" town="Town05">
    <waypoint x="44.81" y="91.91" z="0.00" pitch="0.0" roll="0.0" yaw="-89.1"/>
    <waypoint x="13.02" y="51.14" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="209" town="Town05">
    <waypoint x="44.88" y="87.12" z="0.00" pitch="0.0" roll="0.0" yaw="-89.1"/>
    <waypoint x="45.09" y="4.47" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
  </route>
  <route id="210" town="Town05">
    <waypoint x="48.43" y="83.74" z="0.00" pitch="0.0" roll="0.0" yaw="-89.1"/>
    <waypoint x="96.66" y="43.27" z="0.00" pitch="0.0" roll="0.0" yaw="-1.1"/>
  </route>
  <route id="211" town="Town05">
    <waypoint x="48.43" y="83.87" z="0.00" pitch="0.0" roll="0.0" yaw="-89.1"/>
    <waypoint x="48.62" y="8.14" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
  </route>
  <route id="212" town="Town05">
    <waypoint x="113.21" y="39.47" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="187.75" y="38.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="213" town="Town05">
    <waypoint x="107.84" y="39.57" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="148.08" y="7.43" z="0.00" pitch="0.0" roll="0.0" yaw="-91.0"/>
  </route>
  <route id="214" town="Town05">
    <waypoint x="106.86" y="43.08" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="183.58" y="42.37" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="195.19" y="42.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="215" town="Town05">
    <waypoint x="106.38" y="43.09" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="152.55" y="80.72" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
  </route>
  <route id="216" town="Town05">
    <waypoint x="187.94" y="49.38" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="104.79" y="50.12" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
  </route>
  <route id="217" town="Town05">
    <waypoint x="196.88" y="49.40" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="152.54" y="80.56" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
  </route>
  <route id="218" town="Town05">
    <waypoint x="191.95" y="45.89" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="107.21" y="46.58" z="0.00" pitch="0.0" roll="0.0" yaw="178.9"/>
  </route>
  <route id="219" town="Town05">
    <waypoint x="187.93" y="45.88" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="148.02" y="3.41" z="0.00" pitch="0.0" roll="0.0" yaw="-91.0"/>
  </route>
  <route id="220" town="Town05">
    <waypoint x="151.54" y="4.71" z="0.00" pitch="0.0" roll="0.0" yaw="89.0"/>
    <waypoint x="106.60" y="46.59" z="0.00" pitch="0.0" roll="0.0" yaw="178.9"/>
  </route>
  <route id="221" town="Town05">
    <waypoint x="151.50" y="2.13" z="0.00" pitch="0.0" roll="0.0" yaw="89.0"/>
    <waypoint x="196.81" y="38.90" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="222" town="Town05">
    <waypoint x="151.56" y="6.22" z="0.00" pitch="0.0" roll="0.0" yaw="89.0"/>
    <waypoint x="152.56" y="82.54" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
  </route>
  <route id="223" town="Town05">
    <waypoint x="149.05" y="80.81" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="110.03" y="50.03" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
  </route>
  <route id="224" town="Town05">
    <waypoint x="149.13" y="90.32" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="189.37" y="42.39" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="225" town="Town05">
    <waypoint x="149.11" y="88.08" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="148.15" y="11.09" z="0.00" pitch="0.0" roll="0.0" yaw="-91.0"/>
    <waypoint x="147.95" y="-0.41" z="0.00" pitch="0.0" roll="0.0" yaw="-91.0"/>
  </route>
  <route id="226" town="Town05">
    <waypoint x="206.07" y="38.92" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="248.14" y="4.91" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
  </route>
  <route id="227" town="Town05">
    <waypoint x="208.22" y="42.43" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="251.65" y="90.24" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
  </route>
  <route id="228" town="Town05">
    <waypoint x="251.64" y="4.63" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="206.64" y="45.92" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="229" town="Town05">
    <waypoint x="251.65" y="3.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="251.65" y="90.13" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
  </route>
  <route id="230" town="Town05">
    <waypoint x="248.13" y="84.03" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="208.17" y="49.43" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="231" town="Town05">
    <waypoint x="248.13" y="85.34" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="248.15" y="1.80" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
  </route>
  <route id="232" town="Town05">
    <waypoint x="-212.19" y="142.00" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-251.44" y="105.28" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="233" town="Town05">
    <waypoint x="-216.74" y="141.99" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-248.17" y="174.62" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
  </route>
  <route id="234" town="Town05">
    <waypoint x="-247.91" y="99.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-210.78" y="138.51" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="235" town="Town05">
    <waypoint x="-247.93" y="103.22" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-248.18" y="179.61" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
  </route>
  <route id="236" town="Town05">
    <waypoint x="-251.68" y="182.69" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-211.15" y="138.51" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="237" town="Town05">
    <waypoint x="-251.68" y="181.87" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-251.43" y="102.13" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="238" town="Town05">
    <waypoint x="-184.48" y="138.56" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-115.15" y="138.65" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="239" town="Town05">
    <waypoint x="-191.93" y="138.55" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-151.87" y="101.71" z="0.00" pitch="0.0" roll="0.0" yaw="-88.6"/>
  </route>
  <route id="240" town="Town05">
    <waypoint x="-187.39" y="138.56" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-148.69" y="182.61" z="0.00" pitch="0.0" roll="0.0" yaw="89.1"/>
  </route>
  <route id="241" town="Town05">
    <waypoint x="-114.97" y="142.15" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-190.62" y="142.05" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="242" town="Town05">
    <waypoint x="-109.12" y="142.15" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-151.77" y="97.74" z="0.00" pitch="0.0" roll="0.0" yaw="-88.6"/>
  </route>
  <route id="243" town="Town05">
    <waypoint x="-109.29" y="142.15" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-148.70" y="182.12" z="0.00" pitch="0.0" roll="0.0" yaw="89.1"/>
  </route>
  <route id="244" town="Town05">
    <waypoint x="-148.28" y="98.46" z="0.00" pitch="0.0" roll="0.0" yaw="91.4"/>
    <waypoint x="-192.99" y="142.05" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="245" town="Town05">
    <waypoint x="-148.48" y="106.24" z="0.00" pitch="0.0" roll="0.0" yaw="91.4"/>
    <waypoint x="-115.35" y="138.65" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="246" town="Town05">
    <waypoint x="-148.32" y="99.86" z="0.00" pitch="0.0" roll="0.0" yaw="91.4"/>
    <waypoint x="-148.80" y="175.76" z="0.00" pitch="0.0" roll="0.0" yaw="89.1"/>
  </route>
  <route id="247" town="Town05">
    <waypoint x="-152.26" y="178.27" z="0.00" pitch="0.0" roll="0.0" yaw="-90.9"/>
    <waypoint x="-189.04" y="142.05" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="248" town="Town05">
    <waypoint x="-152.28" y="177.12" z="0.00" pitch="0.0" roll="0.0" yaw="-90.9"/>
    <waypoint x="-112.91" y="138.65" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="249" town="Town05">
    <waypoint x="-152.21" y="181.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.9"/>
    <waypoint x="-152.01" y="107.26" z="0.00" pitch="0.0" roll="0.0" yaw="-88.5"/>
  </route>
  <route id="250" town="Town05">
    <waypoint x="-97.22" y="138.66" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-18.97" y="138.50" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-8.23" y="138.44" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
  </route>
  <route id="251" town="Town05">
    <waypoint x="-91.34" y="138.66" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-56.47" y="103.13" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="252" town="Town05">
    <waypoint x="-88.22" y="138.66" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-48.95" y="179.45" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
  </route>
  <route id="253" town="Town05">
    <waypoint x="-6.00" y="141.93" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-88.50" y="142.16" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="254" town="Town05">
    <waypoint x="-6.85" y="141.93" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-52.97" y="95.56" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="255" town="Town05">
    <waypoint x="-7.40" y="141.94" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-45.48" y="177.01" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
  </route>
  <route id="256" town="Town05">
    <waypoint x="-45.97" y="102.90" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-11.03" y="138.46" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
  </route>
  <route id="257" town="Town05">
    <waypoint x="-45.97" y="94.65" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-45.55" y="171.86" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
    <waypoint x="-45.41" y="181.86" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
  </route>
  <route id="258" town="Town05">
    <waypoint x="-49.47" y="100.03" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-94.21" y="142.16" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="259" town="Town05">
    <waypoint x="-49.47" y="100.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-48.87" y="185.34" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
  </route>
  <route id="260" town="Town05">
    <waypoint x="-55.86" y="186.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="-88.85" y="142.16" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="261" town="Town05">
    <waypoint x="-55.87" y="185.42" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="-56.47" y="107.11" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-56.47" y="95.29" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="262" town="Town05">
    <waypoint x="-52.47" y="177.62" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="-10.37" y="138.45" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
  </route>
  <route id="263" town="Town05">
    <waypoint x="-52.43" y="181.09" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="-52.97" y="102.35" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="264" town="Town05">
    <waypoint x="2.38" y="138.38" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="84.27" y="137.80" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="96.73" y="137.68" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
  </route>
  <route id="265" town="Town05">
    <waypoint x="6.37" y="138.36" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="44.77" y="94.25" z="0.00" pitch="0.0" roll="0.0" yaw="-89.1"/>
  </route>
  <route id="266" town="Town05">
    <waypoint x="6.07" y="138.36" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="51.53" y="186.88" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
  </route>
  <route id="267" town="Town05">
    <waypoint x="89.67" y="141.25" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="3.99" y="141.87" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
  </route>
  <route id="268" town="Town05">
    <waypoint x="93.12" y="141.21" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="48.27" y="94.46" z="0.00" pitch="0.0" roll="0.0" yaw="-89.1"/>
  </route>
  <route id="269" town="Town05">
    <waypoint x="90.46" y="141.24" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="54.99" y="182.07" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
  </route>
  <route id="270" town="Town05">
    <waypoint x="55.27" y="94.29" z="0.00" pitch="0.0" roll="0.0" yaw="90.9"/>
    <waypoint x="96.05" y="137.69" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
  </route>
  <route id="271" town="Town05">
    <waypoint x="55.24" y="96.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.9"/>
    <waypoint x="54.90" y="172.78" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="55.00" y="183.24" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
  </route>
  <route id="272" town="Town05">
    <waypoint x="51.67" y="100.84" z="0.00" pitch="0.0" roll="0.0" yaw="90.9"/>
    <waypoint x="9.55" y="141.84" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
  </route>
  <route id="273" town="Town05">
    <waypoint x="51.78" y="93.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.9"/>
    <waypoint x="51.40" y="173.35" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="51.51" y="184.34" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
  </route>
  <route id="274" town="Town05">
    <waypoint x="44.44" y="177.51" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="3.90" y="141.87" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
  </route>
  <route id="275" town="Town05">
    <waypoint x="44.48" y="181.76" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="44.68" y="100.17" z="0.00" pitch="0.0" roll="0.0" yaw="-89.1"/>
  </route>
  <route id="276" town="Town05">
    <waypoint x="47.96" y="179.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="95.07" y="137.70" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
  </route>
  <route id="277" town="Town05">
    <waypoint x="47.95" y="178.94" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="48.17" y="100.65" z="0.00" pitch="0.0" roll="0.0" yaw="-89.1"/>
  </route>
  <route id="278" town="Town05">
    <waypoint x="115.11" y="137.51" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="193.42" y="137.73" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
  </route>
  <route id="279" town="Town05">
    <waypoint x="112.88" y="137.53" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="149.26" y="103.78" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
  </route>
  <route id="280" town="Town05">
    <waypoint x="109.00" y="137.57" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="152.36" y="181.62" z="0.00" pitch="0.0" roll="0.0" yaw="91.0"/>
  </route>
  <route id="281" town="Town05">
    <waypoint x="187.69" y="141.16" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="109.82" y="141.06" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
  </route>
  <route id="282" town="Town05">
    <waypoint x="192.39" y="141.22" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="149.24" y="101.49" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
  </route>
  <route id="283" town="Town05">
    <waypoint x="190.23" y="141.19" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="152.45" y="176.15" z="0.00" pitch="0.0" roll="0.0" yaw="91.0"/>
  </route>
  <route id="284" town="Town05">
    <waypoint x="152.75" y="103.45" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="115.55" y="141.01" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
  </route>
  <route id="285" town="Town05">
    <waypoint x="152.78" y="105.58" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="184.86" y="137.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
  </route>
  <route id="286" town="Town05">
    <waypoint x="152.70" y="97.17" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="152.49" y="173.79" z="0.00" pitch="0.0" roll="0.0" yaw="91.0"/>
  </route>
  <route id="287" town="Town05">
    <waypoint x="148.98" y="174.77" z="0.00" pitch="0.0" roll="0.0" yaw="-89.0"/>
    <waypoint x="111.18" y="141.05" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
  </route>
  <route id="288" town="Town05">
    <waypoint x="148.95" y="176.24" z="0.00" pitch="0.0" roll="0.0" yaw="-89.0"/>
    <waypoint x="190.66" y="137.70" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
  </route>
  <route id="289" town="Town05">
    <waypoint x="148.93" y="177.32" z="0.00" pitch="0.0" roll="0.0" yaw="-89.0"/>
    <waypoint x="149.28" y="105.61" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
  </route>
  <route id="290" town="Town05">
    <waypoint x="210.24" y="137.96" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="248.18" y="103.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
  </route>
  <route id="291" town="Town05">
    <waypoint x="213.94" y="138.01" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="251.78" y="180.31" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="292" town="Town05">
    <waypoint x="251.67" y="98.02" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="207.39" y="141.42" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
  </route>
  <route id="293" town="Town05">
    <waypoint x="251.68" y="100.79" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="251.78" y="181.83" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="294" town="Town05">
    <waypoint x="248.28" y="175.09" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="208.37" y="141.43" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
  </route>
  <route id="295" town="Town05">
    <waypoint x="248.28" y="179.04" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="248.18" y="101.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="296" town="Town05">
    <waypoint x="-111.93" y="261.91" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-151.56" y="223.67" z="0.00" pitch="0.0" roll="0.0" yaw="-90.9"/>
  </route>
  <route id="297" town="Town05">
    <waypoint x="-107.32" y="261.92" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-184.65" y="261.82" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="298" town="Town05">
    <waypoint x="-148.16" y="217.27" z="0.00" pitch="0.0" roll="0.0" yaw="89.1"/>
    <waypoint x="-108.28" y="258.42" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="299" town="Town05">
    <waypoint x="-148.11" y="220.16" z="0.00" pitch="0.0" roll="0.0" yaw="89.1"/>
    <waypoint x="-191.60" y="261.81" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="300" town="Town05">
    <waypoint x="-185.62" y="258.31" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-116.19" y="258.41" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="301" town="Town05">
    <waypoint x="-190.25" y="258.31" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-151.54" y="225.02" z="0.00" pitch="0.0" roll="0.0" yaw="-90.9"/>
  </route>
  <route id="302" town="Town05">
    <waypoint x="-86.61" y="258.46" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-55.38" y="222.86" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
  </route>
  <route id="303" town="Town05">
    <waypoint x="-93.67" y="258.44" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-22.71" y="258.20" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
  </route>
  <route id="304" town="Town05">
    <waypoint x="-44.97" y="215.76" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
    <waypoint x="-22.71" y="258.20" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
  </route>
  <route id="305" town="Town05">
    <waypoint x="-48.42" y="219.81" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
    <waypoint x="-86.87" y="261.96" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="306" town="Town05">
    <waypoint x="-22.67" y="261.70" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-89.47" y="261.95" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="307" town="Town05">
    <waypoint x="-22.67" y="261.70" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-51.94" y="218.24" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
  </route>
  <route id="308" town="Town05">
    <waypoint x="96.01" y="261.75" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="48.37" y="221.39" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
  </route>
  <route id="309" town="Town05">
    <waypoint x="88.78" y="261.81" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="22.29" y="261.73" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
  </route>
  <route id="310" town="Town05">
    <waypoint x="55.35" y="219.54" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="94.64" y="258.26" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
  </route>
  <route id="311" town="Town05">
    <waypoint x="51.84" y="218.78" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="22.29" y="261.73" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
  </route>
  <route id="312" town="Town05">
    <waypoint x="22.33" y="258.24" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="90.14" y="258.30" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
  </route>
  <route id="313" town="Town05">
    <waypoint x="22.33" y="258.24" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="44.87" y="222.27" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
  </route>
  <route id="314" town="Town05">
    <waypoint x="108.58" y="258.15" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="148.26" y="217.61" z="0.00" pitch="0.0" roll="0.0" yaw="-89.0"/>
  </route>
  <route id="315" town="Town05">
    <waypoint x="107.35" y="258.16" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="184.14" y="257.97" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
  </route>
  <route id="316" town="Town05">
    <waypoint x="151.64" y="224.49" z="0.00" pitch="0.0" roll="0.0" yaw="91.0"/>
    <waypoint x="112.30" y="261.62" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
  </route>
  <route id="317" town="Town05">
    <waypoint x="151.64" y="224.80" z="0.00" pitch="0.0" roll="0.0" yaw="91.0"/>
    <waypoint x="188.64" y="257.99" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
  </route>
  <route id="318" town="Town05">
    <waypoint x="186.35" y="261.48" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="114.80" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
  </route>
  <route id="319" town="Town05">
    <waypoint x="185.71" y="261.48" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="148.24" y="218.62" z="0.00" pitch="0.0" roll="0.0" yaw="-89.0"/>
  </route>
  <route id="320" town="Town05">
    <waypoint x="-29.02" y="-261.70" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="27.93" y="-261.72" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
  </route>
  <route id="321" town="Town05">
    <waypoint x="-29.02" y="-261.70" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="2.06" y="-214.01" z="1.30" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="322" town="Town05">
    <waypoint x="27.90" y="-258.22" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-28.98" y="-258.20" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
  </route>
  <route id="323" town="Town05">
    <waypoint x="27.90" y="-258.22" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="5.81" y="-214.65" z="1.27" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="324" town="Town05">
    <waypoint x="-6.44" y="-219.27" z="1.02" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-28.98" y="-258.20" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
  </route>
  <route id="325" town="Town05">
    <waypoint x="-2.69" y="-218.24" z="1.07" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="27.93" y="-261.72" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
  </route>
  <route id="326" town="Town05">
    <waypoint x="-28.15" y="258.26" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="28.02" y="258.31" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
  </route>
  <route id="327" town="Town05">
    <waypoint x="-28.15" y="258.26" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="-6.32" y="217.93" z="1.06" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="328" town="Town05">
    <waypoint x="27.97" y="261.81" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-28.11" y="261.76" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
  </route>
  <route id="329" town="Town05">
    <waypoint x="27.97" y="261.81" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-2.57" y="220.15" z="0.94" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="330" town="Town05">
    <waypoint x="5.93" y="216.64" z="1.13" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="28.02" y="258.31" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
  </route>
  <route id="331" town="Town05">
    <waypoint x="2.17" y="214.20" z="1.26" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-28.11" y="261.76" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
  </route>
</routes>
