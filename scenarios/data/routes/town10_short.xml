<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town10">
    <waypoint x="-131.36" y="51.83" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-138.36" y="51.71" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-139.73" y="55.18" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-159.72" y="54.96" z="0.00" pitch="0.0" roll="0.0" yaw="174.1"/>
    <waypoint x="-168.82" y="58.78" z="0.00" pitch="0.0" roll="0.0" yaw="141.5"/>
    <waypoint x="-172.89" y="66.42" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="-173.05" y="103.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-173.09" y="126.42" z="0.00" pitch="0.0" roll="0.0" yaw="87.3"/>
    <waypoint x="-169.36" y="137.69" z="0.00" pitch="0.0" roll="0.0" yaw="57.6"/>
    <waypoint x="-162.29" y="144.65" z="0.00" pitch="0.0" roll="0.0" yaw="32.5"/>
    <waypoint x="-119.71" y="148.22" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-98.35" y="146.40" z="0.00" pitch="0.0" roll="0.0" yaw="-35.6"/>
    <waypoint x="-92.53" y="136.46" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-92.57" y="126.46" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-92.76" y="83.05" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-89.78" y="59.09" z="0.00" pitch="0.0" roll="0.0" yaw="-58.0"/>
    <waypoint x="-80.17" y="50.57" z="0.00" pitch="0.0" roll="0.0" yaw="-24.3"/>
    <waypoint x="-67.45" y="48.95" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="1" town="Town10">
    <waypoint x="115.99" y="52.45" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="89.32" y="41.35" z="0.00" pitch="0.0" roll="0.0" yaw="-118.0"/>
    <waypoint x="87.70" y="10.69" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="88.10" y="-19.05" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
    <waypoint x="89.90" y="-40.06" z="0.00" pitch="0.0" roll="0.0" yaw="-65.1"/>
    <waypoint x="103.90" y="-52.12" z="0.00" pitch="0.0" roll="0.0" yaw="-17.0"/>
    <waypoint x="143.13" y="-52.08" z="0.00" pitch="0.0" roll="0.0" yaw="0.9"/>
    <waypoint x="162.74" y="-50.99" z="0.00" pitch="0.0" roll="0.0" yaw="18.7"/>
    <waypoint x="176.39" y="-37.22" z="0.00" pitch="0.0" roll="0.0" yaw="69.7"/>
    <waypoint x="176.82" y="0.96" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="176.32" y="41.68" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="176.37" y="82.33" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="176.51" y="107.68" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="175.40" y="132.97" z="0.00" pitch="0.0" roll="0.0" yaw="107.3"/>
  </route>
  <route id="2" town="Town10">
    <waypoint x="-135.51" y="-54.96" z="0.00" pitch="0.0" roll="0.0" yaw="1.5"/>
    <waypoint x="-93.89" y="-59.39" z="0.00" pitch="0.0" roll="0.0" yaw="-45.9"/>
    <waypoint x="-91.03" y="-101.33" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="-88.27" y="-144.77" z="0.00" pitch="0.0" roll="0.0" yaw="-54.3"/>
    <waypoint x="-46.50" y="-151.59" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="-7.51" y="-151.73" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="30.30" y="-151.57" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="73.49" y="-151.29" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="116.42" y="-151.35" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="144.06" y="-151.54" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
  </route>
  <route id="3" town="Town10">
    <waypoint x="-176.59" y="-93.92" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-174.82" y="-134.69" z="0.00" pitch="0.0" roll="0.0" yaw="-68.3"/>
    <waypoint x="-160.62" y="-149.42" z="0.00" pitch="0.0" roll="0.0" yaw="-22.8"/>
    <waypoint x="-142.25" y="-151.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-102.93" y="-151.47" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-93.11" y="-147.11" z="0.00" pitch="0.0" roll="0.0" yaw="42.0"/>
    <waypoint x="-88.28" y="-139.64" z="0.00" pitch="0.0" roll="0.0" yaw="71.7"/>
    <waypoint x="-87.70" y="-121.57" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="-87.42" y="-87.68" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="-87.27" y="-69.68" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="-92.54" y="-54.11" z="0.00" pitch="0.0" roll="0.0" yaw="132.1"/>
    <waypoint x="-107.47" y="-47.24" z="0.00" pitch="0.0" roll="0.0" yaw="-178.5"/>
    <waypoint x="-123.88" y="-47.66" z="0.00" pitch="0.0" roll="0.0" yaw="-178.5"/>
    <waypoint x="-125.46" y="-47.70" z="0.00" pitch="0.0" roll="0.0" yaw="-178.5"/>
    <waypoint x="-127.46" y="-44.25" z="0.00" pitch="0.0" roll="0.0" yaw="-178.5"/>
    <waypoint x="-168.51" y="-40.93" z="0.00" pitch="0.0" roll="0.0" yaw="141.3"/>
    <waypoint x="-172.92" y="-20.42" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-172.89" y="-0.19" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-172.83" y="41.58" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-172.96" y="82.41" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-173.01" y="93.97" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
  </route>
  <route id="4" town="Town10">
    <waypoint x="-135.30" y="51.76" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-157.30" y="51.39" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-174.13" y="40.46" z="0.00" pitch="0.0" roll="0.0" yaw="-120.0"/>
    <waypoint x="-176.39" y="-0.18" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-176.46" y="-43.14" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-176.57" y="-85.51" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-176.66" y="-118.14" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-174.74" y="-134.89" z="0.00" pitch="0.0" roll="0.0" yaw="-68.3"/>
    <waypoint x="-164.81" y="-147.13" z="0.00" pitch="0.0" roll="0.0" yaw="-34.2"/>
    <waypoint x="-132.87" y="-151.59" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-120.56" y="-151.54" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
  </route>
  <route id="5" town="Town10">
    <waypoint x="-142.73" y="-51.64" z="0.00" pitch="0.0" roll="0.0" yaw="1.5"/>
    <waypoint x="-102.80" y="-50.14" z="0.00" pitch="0.0" roll="0.0" yaw="15.8"/>
    <waypoint x="-88.31" y="-35.95" z="0.00" pitch="0.0" roll="0.0" yaw="70.2"/>
    <waypoint x="-87.82" y="-16.93" z="0.00" pitch="0.0" roll="0.0" yaw="91.3"/>
    <waypoint x="-88.87" y="27.95" z="0.00" pitch="0.0" roll="0.0" yaw="91.3"/>
    <waypoint x="-86.56" y="39.33" z="0.00" pitch="0.0" roll="0.0" yaw="51.1"/>
    <waypoint x="-77.29" y="44.96" z="0.00" pitch="0.0" roll="0.0" yaw="13.7"/>
    <waypoint x="-56.79" y="45.42" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-12.34" y="45.31" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="30.57" y="45.34" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="56.66" y="45.39" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="57.82" y="48.90" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="72.82" y="48.94" z="0.00" pitch="0.0" roll="0.0" yaw="2.4"/>
    <waypoint x="85.76" y="55.76" z="0.00" pitch="0.0" roll="0.0" yaw="47.0"/>
    <waypoint x="91.09" y="83.51" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="91.23" y="94.83" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
  </route>
  <route id="6" town="Town10">
    <waypoint x="176.87" y="-3.07" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="175.81" y="37.87" z="0.00" pitch="0.0" roll="0.0" yaw="105.4"/>
    <waypoint x="161.34" y="51.97" z="0.00" pitch="0.0" roll="0.0" yaw="165.3"/>
    <waypoint x="142.31" y="52.45" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="99.39" y="52.45" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="56.02" y="52.39" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="15.39" y="52.22" z="0.00" pitch="0.0" roll="0.0" yaw="-173.1"/>
    <waypoint x="-0.31" y="39.57" z="0.00" pitch="0.0" roll="0.0" yaw="-111.9"/>
    <waypoint x="-1.63" y="20.29" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-1.86" y="-15.25" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-5.37" y="-16.93" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-6.78" y="-36.70" z="0.00" pitch="0.0" roll="0.0" yaw="-117.2"/>
    <waypoint x="-15.22" y="-43.26" z="0.00" pitch="0.0" roll="0.0" yaw="-169.5"/>
    <waypoint x="-23.87" y="-43.41" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-25.92" y="-43.41" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="7" town="Town10">
    <waypoint x="135.90" y="-151.49" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="171.53" y="-140.94" z="0.00" pitch="0.0" roll="0.0" yaw="53.7"/>
    <waypoint x="177.07" y="-104.96" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="176.95" y="-64.16" z="0.00" pitch="0.0" roll="0.0" yaw="104.2"/>
    <waypoint x="163.24" y="-49.26" z="0.00" pitch="0.0" roll="0.0" yaw="159.4"/>
    <waypoint x="143.08" y="-48.58" z="0.00" pitch="0.0" roll="0.0" yaw="-179.1"/>
    <waypoint x="99.36" y="-49.24" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="56.18" y="-48.50" z="0.00" pitch="0.0" roll="0.0" yaw="178.4"/>
    <waypoint x="11.38" y="-47.29" z="0.00" pitch="0.0" roll="0.0" yaw="178.6"/>
    <waypoint x="-32.95" y="-46.89" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-70.61" y="-46.81" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-87.29" y="-56.38" z="0.00" pitch="0.0" roll="0.0" yaw="-125.0"/>
    <waypoint x="-90.80" y="-73.23" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="-90.82" y="-75.47" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
  </route>
  <route id="8" town="Town10">
    <waypoint x="146.33" y="55.94" z="0.00" pitch="0.0" roll="0.0" yaw="180.0"/>
    <waypoint x="108.33" y="55.95" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="91.45" y="64.36" z="0.00" pitch="0.0" roll="0.0" yaw="115.4"/>
    <waypoint x="91.07" y="82.18" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="91.63" y="126.28" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="91.87" y="138.27" z="0.00" pitch="0.0" roll="0.0" yaw="78.8"/>
    <waypoint x="98.20" y="146.87" z="0.00" pitch="0.0" roll="0.0" yaw="31.0"/>
    <waypoint x="119.26" y="148.36" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="146.91" y="148.31" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="160.50" y="145.72" z="0.00" pitch="0.0" roll="0.0" yaw="-26.9"/>
    <waypoint x="170.23" y="136.24" z="0.00" pitch="0.0" roll="0.0" yaw="-61.2"/>
  </route>
</routes>
