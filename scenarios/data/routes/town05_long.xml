<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="16" town="Town05">
    <waypoint x="8.95" y="-50.95" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="45.27" y="-106.50" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="-14.51" y="-139.17" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-52.35" y="-181.31" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-25.93" y="-261.73" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="25.06" y="-261.75" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="51.72" y="-215.80" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="87.17" y="-142.22" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="147.97" y="-178.60" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="190.45" y="-261.84" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="251.82" y="-223.89" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="216.03" y="-138.08" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="150.95" y="-108.72" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="150.90" y="-96.06" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
  </route>
  <route id="17" town="Town05">
    <waypoint x="-27.97" y="258.26" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="25.18" y="258.27" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="44.48" y="181.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="44.61" y="104.79" z="0.00" pitch="0.0" roll="0.0" yaw="-89.1"/>
    <waypoint x="14.52" y="51.14" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-45.97" y="84.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-87.81" y="142.16" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-184.79" y="142.06" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-251.46" y="108.14" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-205.34" y="43.09" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-176.49" y="39.75" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-119.88" y="40.14" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-112.62" y="40.21" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
  </route>
  <route id="18" town="Town05">
    <waypoint x="79.45" y="-261.64" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="190.45" y="-261.84" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="251.82" y="-223.89" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="251.93" y="-108.13" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="251.66" y="-0.29" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="210.43" y="49.43" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="152.53" y="79.38" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="185.03" y="137.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="251.78" y="180.28" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="233.30" y="260.32" z="0.00" pitch="0.0" roll="0.0" yaw="162.4"/>
    <waypoint x="116.95" y="261.58" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="73.84" y="261.93" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
  </route>
  <route id="19" town="Town05">
    <waypoint x="148.17" y="-199.65" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="117.11" y="-258.28" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="55.17" y="-219.42" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="87.17" y="-142.22" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="150.95" y="-108.15" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="151.45" y="-0.48" z="0.00" pitch="0.0" roll="0.0" yaw="89.0"/>
    <waypoint x="152.53" y="79.38" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="117.97" y="140.98" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="12.70" y="141.83" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-52.97" y="106.07" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-14.98" y="44.18" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="51.84" y="89.86" z="0.00" pitch="0.0" roll="0.0" yaw="90.9"/>
    <waypoint x="54.93" y="176.07" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="51.93" y="227.60" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="25.13" y="261.77" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-25.39" y="261.73" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-116.22" y="261.91" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-151.60" y="221.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.9"/>
    <waypoint x="-117.99" y="138.65" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-49.09" y="168.24" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
    <waypoint x="-49.01" y="174.58" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
  </route>
  <route id="20" town="Town05">
    <waypoint x="52.32" y="-111.25" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
    <waypoint x="14.44" y="-43.92" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-51.14" y="-80.44" z="0.00" pitch="0.0" roll="0.0" yaw="-91.2"/>
    <waypoint x="-14.52" y="-142.67" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="87.17" y="-142.22" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="150.95" y="-108.15" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="151.45" y="-0.48" z="0.00" pitch="0.0" roll="0.0" yaw="89.0"/>
    <waypoint x="114.82" y="46.44" z="0.00" pitch="0.0" roll="0.0" yaw="178.9"/>
    <waypoint x="48.54" y="0.21" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="93.82" y="-47.43" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="121.35" y="-51.06" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="185.76" y="-50.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="248.37" y="-80.28" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="216.03" y="-138.08" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="147.90" y="-171.92" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="148.32" y="-215.48" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
  </route>
  <route id="21" town="Town05">
    <waypoint x="-176.92" y="50.24" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-247.80" y="80.13" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-248.18" y="179.56" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-231.33" y="257.39" z="0.00" pitch="0.0" roll="0.0" yaw="15.4"/>
    <waypoint x="-116.22" y="258.41" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-25.43" y="258.23" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="-6.32" y="226.31" z="0.60" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="22" town="Town05">
    <waypoint x="151.66" y="11.97" z="0.00" pitch="0.0" roll="0.0" yaw="89.0"/>
    <waypoint x="152.79" y="107.06" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="87.22" y="141.27" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="51.66" y="199.98" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="25.13" y="261.77" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-25.39" y="261.73" z="0.00" pitch="0.0" roll="0.0" yaw="179.3"/>
    <waypoint x="-116.22" y="261.91" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-151.60" y="221.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.9"/>
    <waypoint x="-152.04" y="108.41" z="0.00" pitch="0.0" roll="0.0" yaw="-88.6"/>
    <waypoint x="-150.45" y="-0.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-150.86" y="-81.16" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="-118.24" y="-141.46" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="-77.54" y="-142.13" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
  </route>
  <route id="23" town="Town05">
    <waypoint x="2.23" y="44.16" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="84.72" y="43.48" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="113.01" y="39.47" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="194.47" y="38.90" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="251.62" y="79.88" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="216.34" y="141.54" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="117.97" y="140.98" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="48.11" y="104.84" z="0.00" pitch="0.0" roll="0.0" yaw="-89.1"/>
    <waypoint x="48.76" y="21.86" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="45.02" y="-2.26" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="44.97" y="-80.18" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
    <waypoint x="14.77" y="-139.25" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-52.35" y="-181.31" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-25.93" y="-261.73" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="2.06" y="-213.31" z="1.34" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="2.09" y="-115.63" z="6.68" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="2.11" y="-42.36" z="7.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="24" town="Town05">
    <waypoint x="-15.61" y="-47.59" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="85.07" y="-50.89" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="147.33" y="-81.69" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="147.97" y="-178.60" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="117.11" y="-258.28" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="54.97" y="-235.84" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="52.16" y="-180.29" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="-14.51" y="-139.17" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-87.03" y="-138.47" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="-183.99" y="-137.84" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-252.14" y="-180.26" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-234.02" y="-260.06" z="0.00" pitch="0.0" roll="0.0" yaw="-19.9"/>
    <waypoint x="-148.56" y="-220.31" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-147.66" y="-107.88" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="-182.67" y="-44.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="-247.59" y="-0.05" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-247.80" y="80.13" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-216.19" y="138.50" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-148.74" y="179.29" z="0.00" pitch="0.0" roll="0.0" yaw="89.1"/>
    <waypoint x="-116.22" y="258.41" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-25.43" y="258.23" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="-6.33" y="212.23" z="1.37" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-6.35" y="112.42" z="6.78" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-6.37" y="37.56" z="7.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="25" town="Town05">
    <waypoint x="-76.43" y="258.47" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-25.43" y="258.23" z="0.00" pitch="0.0" roll="0.0" yaw="-0.7"/>
    <waypoint x="-6.32" y="214.68" z="1.24" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-6.35" y="124.68" z="6.19" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-6.37" y="34.68" z="7.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-2.65" y="-62.80" z="7.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-2.67" y="-162.76" z="4.12" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="25.06" y="-261.75" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="52.15" y="-181.54" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="14.77" y="-139.25" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-44.70" y="-106.94" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
    <waypoint x="-82.68" y="-44.39" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-146.95" y="-0.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-147.84" y="80.62" z="0.00" pitch="0.0" roll="0.0" yaw="91.4"/>
    <waypoint x="-117.99" y="138.65" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-56.47" y="96.43" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-51.70" y="-0.07" z="0.00" pitch="0.0" roll="0.0" yaw="-88.4"/>
    <waypoint x="-9.66" y="-47.56" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="44.85" y="-69.64" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
  </route>
</routes>
