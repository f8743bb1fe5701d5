<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town05">
    <waypoint x="199.04" y="38.91" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="251.62" y="79.88" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="214.24" y="141.51" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="196.47" y="141.27" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
  </route>
  <route id="1" town="Town05">
    <waypoint x="-83.98" y="142.16" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-148.74" y="179.29" z="0.00" pitch="0.0" roll="0.0" yaw="89.1"/>
    <waypoint x="-116.22" y="258.41" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-55.22" y="234.79" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="-55.27" y="230.73" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
  </route>
  <route id="2" town="Town05">
    <waypoint x="-224.26" y="-141.82" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="-151.78" y="-178.21" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-190.95" y="-257.86" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-248.46" y="-216.03" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-248.57" y="-193.65" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="3" town="Town05">
    <waypoint x="-251.73" y="235.11" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-251.68" y="177.41" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-184.79" y="138.56" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-151.33" y="80.54" z="0.00" pitch="0.0" roll="0.0" yaw="-88.6"/>
    <waypoint x="-102.32" y="43.79" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-77.46" y="44.01" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
  </route>
  <route id="4" town="Town05">
    <waypoint x="45.26" y="-172.46" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="25.03" y="-258.25" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-25.89" y="-258.23" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-117.42" y="-257.72" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-190.35" y="-257.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-247.61" y="-240.74" z="0.00" pitch="0.0" roll="0.0" yaw="105.3"/>
  </route>
  <route id="5" town="Town05">
    <waypoint x="-212.33" y="258.29" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-151.60" y="221.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.9"/>
    <waypoint x="-184.79" y="142.06" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-251.45" y="107.00" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-251.37" y="91.84" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="6" town="Town05">
    <waypoint x="-49.47" y="85.94" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-48.93" y="181.11" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
    <waypoint x="-86.16" y="261.96" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-151.48" y="228.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.9"/>
    <waypoint x="-151.69" y="215.27" z="0.00" pitch="0.0" roll="0.0" yaw="-90.9"/>
  </route>
  <route id="7" town="Town05">
    <waypoint x="248.20" y="-11.75" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="182.47" y="-43.83" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="88.53" y="-43.90" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
  </route>
  <route id="8" town="Town05">
    <waypoint x="-251.45" y="106.95" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-251.09" y="-0.05" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-251.54" y="-80.22" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="-252.15" y="-177.80" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-244.31" y="-253.47" z="0.00" pitch="0.0" roll="0.0" yaw="-45.0"/>
    <waypoint x="-227.11" y="-261.50" z="0.00" pitch="0.0" roll="0.0" yaw="-3.9"/>
  </route>
  <route id="9" town="Town05">
    <waypoint x="-50.95" y="-71.22" z="0.00" pitch="0.0" roll="0.0" yaw="-91.2"/>
    <waypoint x="-87.03" y="-138.47" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="-147.76" y="-116.30" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
  </route>
  <route id="10" town="Town05">
    <waypoint x="-95.99" y="138.66" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-56.47" y="80.34" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-113.62" y="50.70" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-148.54" y="108.50" z="0.00" pitch="0.0" roll="0.0" yaw="91.4"/>
    <waypoint x="-148.52" y="193.40" z="0.00" pitch="0.0" roll="0.0" yaw="89.1"/>
  </route>
  <route id="11" town="Town05">
    <waypoint x="-55.93" y="180.54" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="12.68" y="138.33" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="87.19" y="137.77" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="185.03" y="137.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="248.23" y="120.95" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="12" town="Town05">
    <waypoint x="245.81" y="-245.51" z="0.00" pitch="0.0" roll="0.0" yaw="-116.2"/>
    <waypoint x="189.05" y="-258.34" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="117.11" y="-258.28" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="25.03" y="-258.25" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="5.81" y="-213.25" z="1.35" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="5.84" y="-115.28" z="6.70" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="5.85" y="-90.79" z="7.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="13" town="Town05">
    <waypoint x="-104.94" y="-261.27" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="-48.80" y="-219.26" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-48.07" y="-100.89" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
    <waypoint x="-47.68" y="-82.42" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
  </route>
  <route id="14" town="Town05">
    <waypoint x="123.43" y="49.79" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="55.49" y="79.93" z="0.00" pitch="0.0" roll="0.0" yaw="90.9"/>
    <waypoint x="87.19" y="137.77" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="185.03" y="137.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="248.19" y="103.50" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="248.13" y="84.77" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="15" town="Town05">
    <waypoint x="251.71" y="-15.56" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="205.77" y="45.92" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="152.53" y="79.38" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="152.48" y="174.41" z="0.00" pitch="0.0" roll="0.0" yaw="91.0"/>
    <waypoint x="151.60" y="226.81" z="0.00" pitch="0.0" roll="0.0" yaw="91.0"/>
  </route>
  <route id="16" town="Town05">
    <waypoint x="-99.85" y="40.32" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-51.21" y="-17.57" z="0.00" pitch="0.0" roll="0.0" yaw="-88.4"/>
    <waypoint x="-51.68" y="-106.34" z="0.00" pitch="0.0" roll="0.0" yaw="-91.2"/>
    <waypoint x="-52.32" y="-203.58" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-85.34" y="-257.85" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-125.40" y="-257.69" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
  </route>
  <route id="17" town="Town05">
    <waypoint x="-248.34" y="-103.12" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
    <waypoint x="-213.51" y="-50.53" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="-150.86" y="-81.16" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="-151.78" y="-178.21" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-189.67" y="-257.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-246.76" y="-243.32" z="0.00" pitch="0.0" roll="0.0" yaw="112.2"/>
  </route>
  <route id="18" town="Town05">
    <waypoint x="248.23" y="119.64" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="248.16" y="-0.30" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="248.37" y="-80.28" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="216.03" y="-138.08" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="147.95" y="-176.69" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="148.51" y="-234.54" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
  </route>
  <route id="19" town="Town05">
    <waypoint x="248.09" y="-238.15" z="0.00" pitch="0.0" roll="0.0" yaw="-97.9"/>
    <waypoint x="190.99" y="-258.34" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="117.11" y="-258.28" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="55.17" y="-219.42" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="87.17" y="-142.22" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="147.90" y="-171.74" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="148.04" y="-186.08" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
  </route>
  <route id="20" town="Town05">
    <waypoint x="-45.33" y="-199.04" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-48.86" y="-177.78" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-48.09" y="-101.87" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
    <waypoint x="-44.08" y="-22.16" z="0.00" pitch="0.0" roll="0.0" yaw="91.6"/>
    <waypoint x="-44.14" y="-19.93" z="0.00" pitch="0.0" roll="0.0" yaw="91.6"/>
  </route>
  <route id="21" town="Town05">
    <waypoint x="-8.92" y="-51.05" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="23.09" y="-47.37" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="85.09" y="-47.39" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="173.77" y="-47.43" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="176.09" y="-47.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
  </route>
  <route id="22" town="Town05">
    <waypoint x="-77.62" y="-142.13" z="0.00" pitch="0.0" roll="0.0" yaw="-1.0"/>
    <waypoint x="-47.64" y="-80.51" z="0.00" pitch="0.0" roll="0.0" yaw="88.8"/>
    <waypoint x="-112.95" y="-44.49" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-151.16" y="-107.83" z="0.00" pitch="0.0" roll="0.0" yaw="-90.6"/>
    <waypoint x="-211.30" y="-138.16" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-225.80" y="-138.34" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
  </route>
  <route id="23" town="Town05">
    <waypoint x="52.11" y="6.94" z="0.00" pitch="0.0" roll="0.0" yaw="89.4"/>
    <waypoint x="-14.97" y="47.68" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-51.70" y="-0.07" z="0.00" pitch="0.0" roll="0.0" yaw="-88.4"/>
    <waypoint x="-10.17" y="-47.56" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
  </route>
  <route id="24" town="Town05">
    <waypoint x="-251.57" y="-82.38" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="-252.14" y="-180.26" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-234.02" y="-260.06" z="0.00" pitch="0.0" roll="0.0" yaw="-19.9"/>
    <waypoint x="-148.57" y="-221.75" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="-148.44" y="-202.16" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
  </route>
  <route id="25" town="Town05">
    <waypoint x="183.26" y="38.87" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="251.62" y="79.88" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="216.34" y="141.54" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="152.42" y="178.11" z="0.00" pitch="0.0" roll="0.0" yaw="91.0"/>
    <waypoint x="177.15" y="257.94" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="186.98" y="257.98" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
  </route>
  <route id="26" town="Town05">
    <waypoint x="16.98" y="-50.90" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="45.27" y="-106.50" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="-14.51" y="-139.17" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-75.33" y="-138.67" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
  </route>
  <route id="27" town="Town05">
    <waypoint x="17.28" y="-139.26" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-87.03" y="-138.47" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="-147.72" y="-112.59" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="-147.62" y="-103.97" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
  </route>
  <route id="28" town="Town05">
    <waypoint x="-120.74" y="-41.01" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-146.95" y="-0.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-147.92" y="84.08" z="0.00" pitch="0.0" roll="0.0" yaw="91.4"/>
    <waypoint x="-148.36" y="101.48" z="0.00" pitch="0.0" roll="0.0" yaw="91.4"/>
  </route>
  <route id="29" town="Town05">
    <waypoint x="-105.87" y="-44.46" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-121.21" y="-41.01" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-188.33" y="-43.95" z="0.00" pitch="0.0" roll="0.0" yaw="179.0"/>
    <waypoint x="-251.62" y="-85.96" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="-251.88" y="-105.75" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
  </route>
  <route id="30" town="Town05">
    <waypoint x="152.60" y="86.87" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="185.03" y="137.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.8"/>
    <waypoint x="251.78" y="161.65" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="251.78" y="165.06" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="31" town="Town05">
    <waypoint x="-248.40" y="-107.11" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="-247.59" y="-0.05" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-247.80" y="80.13" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-248.18" y="181.71" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-220.65" y="258.28" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-197.12" y="258.30" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
</routes>
