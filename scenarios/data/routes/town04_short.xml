<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town04">
    <waypoint x="-43.04" y="-81.64" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="-11.06" y="-81.57" z="0.00" pitch="0.0" roll="0.0" yaw="13.2"/>
    <waypoint x="0.84" y="-70.40" z="0.00" pitch="0.0" roll="0.0" yaw="71.8"/>
    <waypoint x="1.38" y="-55.46" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="1.40" y="-24.87" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="1.43" y="13.54" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="1.46" y="49.77" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="1.50" y="67.54" z="0.00" pitch="0.0" roll="0.0" yaw="86.2"/>
    <waypoint x="5.65" y="75.27" z="0.00" pitch="0.0" roll="0.0" yaw="42.9"/>
    <waypoint x="12.83" y="78.37" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="46.75" y="78.12" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="71.54" y="82.67" z="0.02" pitch="0.0" roll="0.0" yaw="43.0"/>
    <waypoint x="76.60" y="105.79" z="0.44" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="1" town="Town04">
    <waypoint x="1.42" y="0.08" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="1.44" y="26.08" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="1.46" y="51.85" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="0.77" y="71.00" z="0.00" pitch="0.0" roll="0.0" yaw="108.0"/>
    <waypoint x="-12.46" y="81.94" z="0.00" pitch="0.0" roll="0.0" yaw="176.9"/>
    <waypoint x="-47.80" y="82.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-75.46" y="82.07" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-104.28" y="81.95" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
  </route>
  <route id="2" town="Town04">
    <waypoint x="1.42" y="-7.69" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="1.44" y="22.31" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="1.46" y="50.56" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="1.56" y="68.31" z="0.00" pitch="0.0" roll="0.0" yaw="79.3"/>
    <waypoint x="13.60" y="78.36" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="46.75" y="78.12" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="85.60" y="77.97" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="125.31" y="78.14" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
  </route>
  <route id="3" town="Town04">
    <waypoint x="24.67" y="78.28" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="64.67" y="77.99" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="103.89" y="78.05" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="145.55" y="69.36" z="0.00" pitch="0.0" roll="0.0" yaw="-57.6"/>
    <waypoint x="148.10" y="27.09" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="148.06" y="-12.15" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="148.16" y="-48.66" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="147.13" y="-66.03" z="0.00" pitch="0.0" roll="0.0" yaw="-110.2"/>
    <waypoint x="136.23" y="-77.04" z="0.00" pitch="0.0" roll="0.0" yaw="-158.5"/>
    <waypoint x="104.26" y="-78.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="66.36" y="-77.98" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="28.95" y="-78.23" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="19.67" y="-78.30" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
  </route>
  <route id="4" town="Town04">
    <waypoint x="47.59" y="-78.10" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="9.59" y="-78.37" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-28.06" y="-78.24" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-68.99" y="-80.16" z="0.00" pitch="0.0" roll="0.0" yaw="-148.6"/>
    <waypoint x="-77.22" y="-98.11" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-77.16" y="-117.92" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
  </route>
  <route id="5" town="Town04">
    <waypoint x="-35.56" y="-81.69" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="-13.56" y="-81.84" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="-3.76" y="-77.47" z="0.00" pitch="0.0" roll="0.0" yaw="44.8"/>
    <waypoint x="1.33" y="-67.98" z="0.00" pitch="0.0" roll="0.0" yaw="87.0"/>
    <waypoint x="1.40" y="-24.87" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="1.43" y="13.02" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="1.46" y="49.77" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="1.53" y="68.02" z="0.00" pitch="0.0" roll="0.0" yaw="86.2"/>
    <waypoint x="13.31" y="78.36" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="46.75" y="78.12" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="63.30" y="78.18" z="0.00" pitch="0.0" roll="0.0" yaw="7.7"/>
    <waypoint x="75.74" y="88.79" z="0.03" pitch="0.0" roll="0.0" yaw="68.1"/>
    <waypoint x="76.62" y="122.30" z="1.34" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="6" town="Town04">
    <waypoint x="-76.82" y="171.97" z="4.09" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-76.80" y="140.97" z="2.39" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-76.79" y="109.98" z="0.68" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-76.63" y="90.98" z="0.03" pitch="0.0" roll="0.0" yaw="-81.0"/>
    <waypoint x="-64.66" y="78.78" z="0.00" pitch="0.0" roll="0.0" yaw="-14.0"/>
    <waypoint x="-28.12" y="78.51" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="10.33" y="78.38" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="46.75" y="78.12" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="66.18" y="79.05" z="0.01" pitch="0.0" roll="0.0" yaw="24.7"/>
    <waypoint x="76.59" y="93.70" z="0.05" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="76.64" y="131.40" z="1.84" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="76.70" y="176.70" z="4.33" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="76.76" y="220.68" z="6.71" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="76.77" y="231.84" z="6.98" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="7" town="Town04">
    <waypoint x="-30.68" y="-78.22" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-62.68" y="-78.00" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-94.68" y="-78.00" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-126.43" y="-78.14" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-142.44" y="-73.28" z="0.00" pitch="0.0" roll="0.0" yaw="138.0"/>
    <waypoint x="-148.27" y="-58.92" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-148.31" y="-26.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-148.33" y="13.08" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-148.28" y="52.36" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="8" town="Town04">
    <waypoint x="93.68" y="-224.99" z="0.00" pitch="0.0" roll="0.0" yaw="163.3"/>
    <waypoint x="78.58" y="-211.44" z="0.00" pitch="0.0" roll="0.0" yaw="113.1"/>
    <waypoint x="76.89" y="-192.66" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="76.91" y="-154.06" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="76.93" y="-120.66" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="75.69" y="-87.85" z="0.00" pitch="0.0" roll="0.0" yaw="115.6"/>
    <waypoint x="47.01" y="-78.11" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="8.66" y="-78.37" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-28.06" y="-78.24" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-61.34" y="-78.01" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-75.23" y="-86.43" z="0.00" pitch="0.0" roll="0.0" yaw="-122.3"/>
    <waypoint x="-77.21" y="-101.05" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-77.12" y="-132.84" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-77.02" y="-174.05" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-79.78" y="-213.84" z="0.00" pitch="0.0" roll="0.0" yaw="-117.6"/>
  </route>
  <route id="9" town="Town04">
    <waypoint x="-37.30" y="82.02" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-82.30" y="82.05" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-126.90" y="81.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-144.07" y="76.69" z="0.00" pitch="0.0" roll="0.0" yaw="-139.4"/>
    <waypoint x="-151.69" y="61.97" z="0.00" pitch="0.0" roll="0.0" yaw="-93.9"/>
    <waypoint x="-151.81" y="27.91" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-151.84" y="0.97" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-151.81" y="-24.80" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="10" town="Town04">
    <waypoint x="-76.82" y="171.11" z="4.04" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-76.80" y="140.11" z="2.34" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-76.79" y="109.84" z="0.67" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-76.65" y="91.12" z="0.03" pitch="0.0" roll="0.0" yaw="-81.0"/>
    <waypoint x="-64.79" y="78.81" z="0.00" pitch="0.0" roll="0.0" yaw="-14.0"/>
    <waypoint x="-28.12" y="78.51" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-11.82" y="78.32" z="0.00" pitch="0.0" roll="0.0" yaw="-10.7"/>
    <waypoint x="-2.08" y="68.05" z="0.00" pitch="0.0" roll="0.0" yaw="-86.3"/>
    <waypoint x="-2.05" y="37.05" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-2.07" y="6.89" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-2.10" y="-26.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="11" town="Town04">
    <waypoint x="144.21" y="-71.29" z="0.00" pitch="0.0" roll="0.0" yaw="-127.2"/>
    <waypoint x="112.32" y="-78.08" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="79.32" y="-77.95" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="47.01" y="-78.11" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="15.32" y="-78.33" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="2.30" y="-70.98" z="0.00" pitch="0.0" roll="0.0" yaw="117.1"/>
    <waypoint x="1.38" y="-56.12" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="1.40" y="-24.87" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="1.43" y="12.88" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="1.46" y="49.77" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="1.44" y="67.88" z="0.00" pitch="0.0" roll="0.0" yaw="92.9"/>
    <waypoint x="-8.43" y="80.84" z="0.00" pitch="0.0" roll="0.0" yaw="153.9"/>
    <waypoint x="-42.00" y="82.03" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="12" town="Town04">
    <waypoint x="28.24" y="78.25" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="66.24" y="77.98" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="103.89" y="78.05" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="145.32" y="69.73" z="0.00" pitch="0.0" roll="0.0" yaw="-57.6"/>
    <waypoint x="148.10" y="27.09" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="148.05" y="-11.72" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="148.16" y="-48.66" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="147.27" y="-65.62" z="0.00" pitch="0.0" roll="0.0" yaw="-107.3"/>
    <waypoint x="135.69" y="-77.22" z="0.00" pitch="0.0" roll="0.0" yaw="-161.3"/>
    <waypoint x="104.26" y="-78.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="63.79" y="-77.99" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="24.67" y="-78.26" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
  </route>
  <route id="13" town="Town04">
    <waypoint x="1.40" y="-25.05" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="1.43" y="12.95" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="1.46" y="51.30" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="1.68" y="68.93" z="0.00" pitch="0.0" roll="0.0" yaw="79.3"/>
    <waypoint x="14.24" y="78.36" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="46.75" y="78.12" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="85.24" y="77.96" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="123.29" y="78.13" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="140.53" y="74.77" z="0.00" pitch="0.0" roll="0.0" yaw="-34.7"/>
    <waypoint x="148.19" y="59.28" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="148.09" y="24.43" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="14" town="Town04">
    <waypoint x="39.61" y="-78.16" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="17.61" y="-78.31" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="7.02" y="-76.42" z="0.00" pitch="0.0" roll="0.0" yaw="144.7"/>
    <waypoint x="1.39" y="-67.41" z="0.00" pitch="0.0" roll="0.0" yaw="93.7"/>
    <waypoint x="1.40" y="-24.87" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="1.43" y="13.59" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="1.46" y="49.77" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="1.37" y="68.58" z="0.00" pitch="0.0" roll="0.0" yaw="98.4"/>
    <waypoint x="-10.99" y="81.71" z="0.00" pitch="0.0" roll="0.0" yaw="166.4"/>
    <waypoint x="-47.80" y="82.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-86.97" y="82.03" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-124.44" y="81.86" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-150.50" y="67.41" z="0.00" pitch="0.0" roll="0.0" yaw="-110.9"/>
  </route>
  <route id="15" town="Town04">
    <waypoint x="43.34" y="-78.13" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="1.62" y="-69.12" z="0.00" pitch="0.0" roll="0.0" yaw="106.8"/>
    <waypoint x="1.40" y="-24.87" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="1.43" y="12.86" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="1.46" y="49.77" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="1.33" y="68.85" z="0.00" pitch="0.0" roll="0.0" yaw="98.4"/>
    <waypoint x="-11.25" y="81.77" z="0.00" pitch="0.0" roll="0.0" yaw="166.4"/>
    <waypoint x="-47.80" y="82.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-88.24" y="82.02" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-126.90" y="81.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-144.03" y="76.72" z="0.00" pitch="0.0" roll="0.0" yaw="-139.4"/>
    <waypoint x="-151.68" y="62.03" z="0.00" pitch="0.0" roll="0.0" yaw="-93.9"/>
    <waypoint x="-151.81" y="27.91" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-151.84" y="2.03" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-151.82" y="-23.92" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="16" town="Town04">
    <waypoint x="-45.04" y="-78.12" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-86.04" y="-77.96" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-126.43" y="-78.14" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-141.96" y="-73.71" z="0.00" pitch="0.0" roll="0.0" yaw="138.0"/>
    <waypoint x="-148.27" y="-58.56" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-148.31" y="-26.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-148.33" y="12.44" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-148.28" y="50.97" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-148.11" y="62.51" z="0.00" pitch="0.0" roll="0.0" yaw="83.3"/>
  </route>
  <route id="17" town="Town04">
    <waypoint x="-119.64" y="78.39" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-88.64" y="78.52" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-57.64" y="78.56" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-28.12" y="78.51" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="5.36" y="78.41" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="36.77" y="78.19" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
  </route>
  <route id="18" town="Town04">
    <waypoint x="-114.60" y="78.41" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-70.60" y="78.57" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-28.12" y="78.51" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-11.61" y="78.29" z="0.00" pitch="0.0" roll="0.0" yaw="-10.7"/>
    <waypoint x="-2.03" y="65.84" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-2.05" y="32.84" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-2.08" y="0.01" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-2.10" y="-33.16" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-2.13" y="-66.16" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-12.13" y="-78.24" z="0.00" pitch="0.0" roll="0.0" yaw="-169.7"/>
    <waypoint x="-28.06" y="-78.24" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-59.12" y="-78.03" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-73.32" y="-83.84" z="0.00" pitch="0.0" roll="0.0" yaw="-131.2"/>
    <waypoint x="-77.22" y="-98.14" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="19" town="Town04">
    <waypoint x="-41.36" y="82.03" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-84.36" y="82.04" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-126.90" y="81.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-144.12" y="76.65" z="0.00" pitch="0.0" roll="0.0" yaw="-139.4"/>
    <waypoint x="-151.69" y="61.91" z="0.00" pitch="0.0" roll="0.0" yaw="-93.9"/>
    <waypoint x="-151.81" y="27.91" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-151.83" y="-11.09" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-151.79" y="-47.72" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-146.68" y="-73.88" z="0.00" pitch="0.0" roll="0.0" yaw="-50.6"/>
    <waypoint x="-122.98" y="-81.63" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
  </route>
  <route id="20" town="Town04">
    <waypoint x="42.91" y="81.65" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="11.91" y="81.87" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-18.09" y="81.99" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-47.80" y="82.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-88.09" y="82.03" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-126.90" y="81.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-151.67" y="62.18" z="0.00" pitch="0.0" roll="0.0" yaw="-96.7"/>
    <waypoint x="-151.81" y="27.91" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-151.83" y="-12.82" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-151.78" y="-52.36" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="21" town="Town04">
    <waypoint x="-2.05" y="37.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-2.08" y="-7.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-2.11" y="-49.79" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-2.18" y="-68.00" z="0.00" pitch="0.0" roll="0.0" yaw="-93.8"/>
    <waypoint x="-13.96" y="-78.34" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-47.44" y="-78.11" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-86.96" y="-77.96" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-126.43" y="-78.14" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-141.90" y="-73.76" z="0.00" pitch="0.0" roll="0.0" yaw="138.0"/>
    <waypoint x="-148.27" y="-58.64" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-148.31" y="-26.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-148.32" y="17.68" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="22" town="Town04">
    <waypoint x="-148.32" y="17.99" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-148.28" y="55.99" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-141.77" y="74.05" z="0.00" pitch="0.0" roll="0.0" yaw="40.7"/>
    <waypoint x="-124.74" y="78.36" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-85.79" y="78.54" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-47.81" y="78.54" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-2.79" y="78.45" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="40.77" y="78.16" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="48.45" y="78.11" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
  </route>
  <route id="23" town="Town04">
    <waypoint x="1.38" y="-54.20" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="1.41" y="-13.20" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="1.44" y="27.29" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="1.47" y="65.80" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-9.28" y="81.19" z="0.00" pitch="0.0" roll="0.0" yaw="157.7"/>
    <waypoint x="-28.11" y="82.01" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-69.18" y="82.07" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-110.72" y="81.93" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
  </route>
</routes>
