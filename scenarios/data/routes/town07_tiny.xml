<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town07">
    <waypoint x="-77.31" y="6.65" z="0.00" pitch="0.0" roll="0.0" yaw="-54.5"/>
    <waypoint x="-62.12" y="-8.91" z="0.00" pitch="0.0" roll="0.0" yaw="-27.1"/>
    <waypoint x="-40.77" y="-11.88" z="0.00" pitch="0.0" roll="0.0" yaw="12.9"/>
    <waypoint x="0.81" y="-0.95" z="0.00" pitch="0.0" roll="0.0" yaw="16.9"/>
    <waypoint x="41.11" y="12.90" z="0.00" pitch="0.0" roll="0.0" yaw="20.0"/>
    <waypoint x="64.02" y="21.23" z="0.00" pitch="0.0" roll="0.0" yaw="19.3"/>
    <waypoint x="87.28" y="21.76" z="0.00" pitch="0.0" roll="0.0" yaw="-5.8"/>
  </route>
  <route id="1" town="Town07">
    <waypoint x="-77.18" y="6.48" z="0.00" pitch="0.0" roll="0.0" yaw="-54.5"/>
    <waypoint x="-65.35" y="-6.93" z="0.00" pitch="0.0" roll="0.0" yaw="-34.7"/>
    <waypoint x="-48.51" y="-12.55" z="0.00" pitch="0.0" roll="0.0" yaw="-2.4"/>
    <waypoint x="-30.84" y="-9.49" z="0.00" pitch="0.0" roll="0.0" yaw="13.6"/>
    <waypoint x="-21.03" y="-9.40" z="0.00" pitch="0.0" roll="0.0" yaw="-19.2"/>
    <waypoint x="-14.09" y="-13.29" z="0.00" pitch="0.0" roll="0.0" yaw="-39.0"/>
    <waypoint x="-5.79" y="-28.52" z="0.00" pitch="0.0" roll="0.0" yaw="-95.1"/>
    <waypoint x="-8.16" y="-45.85" z="0.00" pitch="0.0" roll="0.0" yaw="-97.9"/>
    <waypoint x="-15.75" y="-80.58" z="0.00" pitch="0.0" roll="0.0" yaw="-111.3"/>
  </route>
  <route id="2" town="Town07">
    <waypoint x="-81.89" y="13.06" z="0.00" pitch="0.0" roll="0.0" yaw="-54.4"/>
    <waypoint x="-67.80" y="-5.04" z="0.00" pitch="0.0" roll="0.0" yaw="-40.4"/>
    <waypoint x="-46.60" y="-12.57" z="0.00" pitch="0.0" roll="0.0" yaw="1.5"/>
    <waypoint x="-24.19" y="-7.66" z="0.00" pitch="0.0" roll="0.0" yaw="19.8"/>
    <waypoint x="-5.76" y="4.06" z="0.00" pitch="0.0" roll="0.0" yaw="44.2"/>
    <waypoint x="12.20" y="43.02" z="0.00" pitch="0.0" roll="0.0" yaw="75.8"/>
    <waypoint x="19.34" y="76.21" z="0.00" pitch="0.0" roll="0.0" yaw="92.6"/>
  </route>
  <route id="3" town="Town07">
    <waypoint x="79.45" y="25.56" z="0.00" pitch="0.0" roll="0.0" yaw="174.3"/>
    <waypoint x="38.28" y="15.06" z="0.00" pitch="0.0" roll="0.0" yaw="-160.0"/>
    <waypoint x="-2.42" y="1.21" z="0.00" pitch="0.0" roll="0.0" yaw="-163.4"/>
    <waypoint x="-43.31" y="-9.29" z="0.00" pitch="0.0" roll="0.0" yaw="-170.9"/>
    <waypoint x="-66.30" y="-2.38" z="0.00" pitch="0.0" roll="0.0" yaw="137.7"/>
    <waypoint x="-80.92" y="16.86" z="0.00" pitch="0.0" roll="0.0" yaw="125.5"/>
  </route>
  <route id="4" town="Town07">
    <waypoint x="81.12" y="25.40" z="0.00" pitch="0.0" roll="0.0" yaw="174.2"/>
    <waypoint x="39.85" y="15.64" z="0.00" pitch="0.0" roll="0.0" yaw="-160.0"/>
    <waypoint x="4.58" y="-5.73" z="0.00" pitch="0.0" roll="0.0" yaw="-128.4"/>
    <waypoint x="-7.89" y="-43.91" z="0.00" pitch="0.0" roll="0.0" yaw="-97.9"/>
    <waypoint x="-11.47" y="-68.82" z="0.00" pitch="0.0" roll="0.0" yaw="-103.4"/>
    <waypoint x="-20.15" y="-91.81" z="0.00" pitch="0.0" roll="0.0" yaw="-111.3"/>
  </route>
  <route id="5" town="Town07">
    <waypoint x="85.56" y="24.95" z="0.00" pitch="0.0" roll="0.0" yaw="174.3"/>
    <waypoint x="51.56" y="19.89" z="0.00" pitch="0.0" roll="0.0" yaw="-160.0"/>
    <waypoint x="34.65" y="13.74" z="0.00" pitch="0.0" roll="0.0" yaw="-160.0"/>
    <waypoint x="26.19" y="10.68" z="0.00" pitch="0.0" roll="0.0" yaw="-164.1"/>
    <waypoint x="18.44" y="11.68" z="0.00" pitch="0.0" roll="0.0" yaw="154.2"/>
    <waypoint x="10.84" y="18.03" z="0.00" pitch="0.0" roll="0.0" yaw="127.6"/>
    <waypoint x="7.99" y="25.36" z="0.00" pitch="0.0" roll="0.0" yaw="87.4"/>
    <waypoint x="11.77" y="41.30" z="0.00" pitch="0.0" roll="0.0" yaw="75.9"/>
    <waypoint x="17.55" y="64.18" z="0.00" pitch="0.0" roll="0.0" yaw="75.9"/>
    <waypoint x="16.71" y="87.89" z="0.00" pitch="0.0" roll="0.0" yaw="113.6"/>
  </route>
  <route id="6" town="Town07">
    <waypoint x="-13.27" y="-82.48" z="0.00" pitch="0.0" roll="0.0" yaw="68.6"/>
    <waypoint x="-5.37" y="-47.56" z="0.00" pitch="0.0" roll="0.0" yaw="82.1"/>
    <waypoint x="-2.90" y="-29.73" z="0.00" pitch="0.0" roll="0.0" yaw="82.1"/>
    <waypoint x="-9.62" y="-13.69" z="0.00" pitch="0.0" roll="0.0" yaw="135.2"/>
    <waypoint x="-25.29" y="-5.63" z="0.00" pitch="0.0" roll="0.0" yaw="177.9"/>
    <waypoint x="-42.35" y="-9.13" z="0.00" pitch="0.0" roll="0.0" yaw="-169.0"/>
    <waypoint x="-53.80" y="-8.84" z="0.00" pitch="0.0" roll="0.0" yaw="166.3"/>
    <waypoint x="-63.78" y="-4.37" z="0.00" pitch="0.0" roll="0.0" yaw="145.3"/>
    <waypoint x="-77.50" y="12.08" z="0.00" pitch="0.0" roll="0.0" yaw="125.5"/>
  </route>
  <route id="7" town="Town07">
    <waypoint x="-15.87" y="-89.11" z="0.00" pitch="0.0" roll="0.0" yaw="68.6"/>
    <waypoint x="-5.39" y="-47.68" z="0.00" pitch="0.0" roll="0.0" yaw="82.1"/>
    <waypoint x="7.13" y="-7.28" z="0.00" pitch="0.0" roll="0.0" yaw="52.1"/>
    <waypoint x="42.65" y="13.46" z="0.00" pitch="0.0" roll="0.0" yaw="20.0"/>
    <waypoint x="74.74" y="22.95" z="0.00" pitch="0.0" roll="0.0" yaw="-1.8"/>
  </route>
  <route id="8" town="Town07">
    <waypoint x="-10.33" y="-74.95" z="0.00" pitch="0.0" roll="0.0" yaw="68.6"/>
    <waypoint x="-3.71" y="-35.59" z="0.00" pitch="0.0" roll="0.0" yaw="82.1"/>
    <waypoint x="2.66" y="2.88" z="0.00" pitch="0.0" roll="0.0" yaw="78.5"/>
    <waypoint x="11.68" y="40.98" z="0.00" pitch="0.0" roll="0.0" yaw="75.9"/>
    <waypoint x="17.28" y="63.13" z="0.00" pitch="0.0" roll="0.0" yaw="75.8"/>
    <waypoint x="17.45" y="86.05" z="0.00" pitch="0.0" roll="0.0" yaw="109.7"/>
  </route>
  <route id="9" town="Town07">
    <waypoint x="16.35" y="75.54" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
    <waypoint x="7.73" y="37.58" z="0.00" pitch="0.0" roll="0.0" yaw="-104.2"/>
    <waypoint x="2.09" y="19.49" z="0.00" pitch="0.0" roll="0.0" yaw="-117.4"/>
    <waypoint x="-9.54" y="4.60" z="0.00" pitch="0.0" roll="0.0" yaw="-138.5"/>
    <waypoint x="-44.07" y="-9.39" z="0.00" pitch="0.0" roll="0.0" yaw="-172.8"/>
    <waypoint x="-59.80" y="-6.72" z="0.00" pitch="0.0" roll="0.0" yaw="154.8"/>
    <waypoint x="-71.31" y="3.41" z="0.00" pitch="0.0" roll="0.0" yaw="125.5"/>
  </route>
  <route id="10" town="Town07">
    <waypoint x="16.23" y="77.91" z="0.00" pitch="0.0" roll="0.0" yaw="-85.5"/>
    <waypoint x="9.54" y="44.73" z="0.00" pitch="0.0" roll="0.0" yaw="-104.2"/>
    <waypoint x="5.37" y="28.24" z="0.00" pitch="0.0" roll="0.0" yaw="-104.1"/>
    <waypoint x="11.64" y="13.29" z="0.00" pitch="0.0" roll="0.0" yaw="-42.1"/>
    <waypoint x="19.16" y="8.45" z="0.00" pitch="0.0" roll="0.0" yaw="-20.8"/>
    <waypoint x="27.93" y="8.11" z="0.00" pitch="0.0" roll="0.0" yaw="20.0"/>
    <waypoint x="42.77" y="13.51" z="0.00" pitch="0.0" roll="0.0" yaw="20.0"/>
    <waypoint x="75.28" y="22.93" z="0.00" pitch="0.0" roll="0.0" yaw="-3.6"/>
  </route>
  <route id="11" town="Town07">
    <waypoint x="13.89" y="86.86" z="0.00" pitch="0.0" roll="0.0" yaw="-66.4"/>
    <waypoint x="11.57" y="52.77" z="0.00" pitch="0.0" roll="0.0" yaw="-104.2"/>
    <waypoint x="3.31" y="19.79" z="0.00" pitch="0.0" roll="0.0" yaw="-103.3"/>
    <waypoint x="-3.43" y="-13.53" z="0.00" pitch="0.0" roll="0.0" yaw="-99.6"/>
    <waypoint x="-8.19" y="-46.05" z="0.00" pitch="0.0" roll="0.0" yaw="-97.9"/>
    <waypoint x="-16.05" y="-81.35" z="0.00" pitch="0.0" roll="0.0" yaw="-111.3"/>
  </route>
  <route id="12" town="Town07">
    <waypoint x="-96.96" y="39.32" z="0.00" pitch="0.0" roll="0.0" yaw="125.5"/>
    <waypoint x="-110.55" y="53.73" z="0.00" pitch="0.0" roll="0.0" yaw="148.6"/>
    <waypoint x="-129.72" y="58.66" z="0.00" pitch="0.0" roll="0.0" yaw="173.8"/>
    <waypoint x="-140.34" y="60.97" z="0.00" pitch="0.0" roll="0.0" yaw="145.9"/>
    <waypoint x="-145.76" y="69.07" z="0.00" pitch="0.0" roll="0.0" yaw="101.9"/>
    <waypoint x="-144.29" y="87.68" z="0.00" pitch="0.0" roll="0.0" yaw="84.6"/>
    <waypoint x="-141.03" y="122.73" z="0.00" pitch="0.0" roll="0.0" yaw="84.7"/>
  </route>
  <route id="13" town="Town07">
    <waypoint x="-93.26" y="34.15" z="0.00" pitch="0.0" roll="0.0" yaw="125.6"/>
    <waypoint x="-114.70" y="55.80" z="0.00" pitch="0.0" roll="0.0" yaw="158.1"/>
    <waypoint x="-144.27" y="58.86" z="0.00" pitch="0.0" roll="0.0" yaw="-166.4"/>
    <waypoint x="-167.49" y="40.36" z="0.00" pitch="0.0" roll="0.0" yaw="-132.2"/>
    <waypoint x="-184.04" y="22.03" z="0.00" pitch="0.0" roll="0.0" yaw="-132.1"/>
    <waypoint x="-200.15" y="4.21" z="0.00" pitch="0.0" roll="0.0" yaw="-132.1"/>
  </route>
  <route id="14" town="Town07">
    <waypoint x="-143.06" y="133.32" z="0.00" pitch="0.0" roll="0.0" yaw="-95.4"/>
    <waypoint x="-146.11" y="100.46" z="0.00" pitch="0.0" roll="0.0" yaw="-95.4"/>
    <waypoint x="-148.68" y="68.60" z="0.00" pitch="0.0" roll="0.0" yaw="-80.9"/>
    <waypoint x="-137.81" y="56.61" z="0.00" pitch="0.0" roll="0.0" yaw="-15.3"/>
    <waypoint x="-123.21" y="54.93" z="0.00" pitch="0.0" roll="0.0" yaw="-6.8"/>
    <waypoint x="-104.25" y="44.30" z="0.00" pitch="0.0" roll="0.0" yaw="-52.3"/>
    <waypoint x="-92.35" y="27.71" z="0.00" pitch="0.0" roll="0.0" yaw="-54.5"/>
  </route>
  <route id="15" town="Town07">
    <waypoint x="-144.11" y="122.03" z="0.00" pitch="0.0" roll="0.0" yaw="-95.4"/>
    <waypoint x="-148.27" y="77.22" z="0.00" pitch="0.0" roll="0.0" yaw="-95.3"/>
    <waypoint x="-168.91" y="38.78" z="0.00" pitch="0.0" roll="0.0" yaw="-132.1"/>
    <waypoint x="-192.79" y="12.36" z="0.00" pitch="0.0" roll="0.0" yaw="-132.1"/>
  </route>
  <route id="16" town="Town07">
    <waypoint x="-192.37" y="8.34" z="0.00" pitch="0.0" roll="0.0" yaw="47.9"/>
    <waypoint x="-171.59" y="31.34" z="0.00" pitch="0.0" roll="0.0" yaw="47.9"/>
    <waypoint x="-150.90" y="52.97" z="0.00" pitch="0.0" roll="0.0" yaw="32.7"/>
    <waypoint x="-121.58" y="54.69" z="0.00" pitch="0.0" roll="0.0" yaw="-10.5"/>
    <waypoint x="-107.48" y="47.76" z="0.00" pitch="0.0" roll="0.0" yaw="-42.9"/>
    <waypoint x="-98.44" y="36.23" z="0.00" pitch="0.0" roll="0.0" yaw="-54.5"/>
  </route>
  <route id="17" town="Town07">
    <waypoint x="-189.70" y="11.30" z="0.00" pitch="0.0" roll="0.0" yaw="47.9"/>
    <waypoint x="-168.92" y="34.30" z="0.00" pitch="0.0" roll="0.0" yaw="47.9"/>
    <waypoint x="-149.42" y="58.26" z="0.00" pitch="0.0" roll="0.0" yaw="64.8"/>
    <waypoint x="-144.24" y="88.19" z="0.00" pitch="0.0" roll="0.0" yaw="84.7"/>
    <waypoint x="-140.84" y="124.77" z="0.00" pitch="0.0" roll="0.0" yaw="84.7"/>
  </route>
  <route id="18" town="Town07">
    <waypoint x="106.42" y="19.85" z="0.00" pitch="0.0" roll="0.0" yaw="-5.8"/>
    <waypoint x="128.75" y="23.10" z="0.00" pitch="0.0" roll="0.0" yaw="28.0"/>
    <waypoint x="147.16" y="33.21" z="0.00" pitch="0.0" roll="0.0" yaw="28.8"/>
    <waypoint x="161.34" y="49.39" z="0.00" pitch="0.0" roll="0.0" yaw="69.6"/>
    <waypoint x="164.55" y="70.00" z="0.00" pitch="0.0" roll="0.0" yaw="83.4"/>
    <waypoint x="167.32" y="93.93" z="0.00" pitch="0.0" roll="0.0" yaw="83.4"/>
    <waypoint x="169.86" y="117.25" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="19" town="Town07">
    <waypoint x="103.56" y="20.14" z="0.00" pitch="0.0" roll="0.0" yaw="-5.7"/>
    <waypoint x="125.25" y="21.47" z="0.00" pitch="0.0" roll="0.0" yaw="22.3"/>
    <waypoint x="142.89" y="30.87" z="0.00" pitch="0.0" roll="0.0" yaw="28.8"/>
    <waypoint x="152.98" y="34.80" z="0.00" pitch="0.0" roll="0.0" yaw="-3.5"/>
    <waypoint x="162.05" y="31.12" z="0.00" pitch="0.0" roll="0.0" yaw="-43.5"/>
    <waypoint x="170.55" y="13.50" z="0.00" pitch="0.0" roll="0.0" yaw="-66.3"/>
    <waypoint x="184.15" y="-17.55" z="0.00" pitch="0.0" roll="0.0" yaw="-66.3"/>
  </route>
  <route id="20" town="Town07">
    <waypoint x="166.80" y="119.41" z="0.00" pitch="0.0" roll="0.0" yaw="-86.2"/>
    <waypoint x="163.22" y="84.62" z="0.00" pitch="0.0" roll="0.0" yaw="-96.6"/>
    <waypoint x="158.38" y="50.02" z="0.00" pitch="0.0" roll="0.0" yaw="-111.9"/>
    <waypoint x="146.96" y="36.54" z="0.00" pitch="0.0" roll="0.0" yaw="-149.9"/>
    <waypoint x="133.18" y="28.95" z="0.00" pitch="0.0" roll="0.0" yaw="-151.2"/>
    <waypoint x="103.06" y="23.20" z="0.00" pitch="0.0" roll="0.0" yaw="174.2"/>
  </route>
  <route id="21" town="Town07">
    <waypoint x="166.85" y="118.34" z="0.00" pitch="0.0" roll="0.0" yaw="-88.1"/>
    <waypoint x="162.98" y="82.56" z="0.00" pitch="0.0" roll="0.0" yaw="-96.6"/>
    <waypoint x="159.65" y="46.75" z="0.00" pitch="0.0" roll="0.0" yaw="-86.6"/>
    <waypoint x="170.44" y="13.76" z="0.00" pitch="0.0" roll="0.0" yaw="-66.3"/>
    <waypoint x="183.69" y="-16.49" z="0.00" pitch="0.0" roll="0.0" yaw="-66.4"/>
  </route>
  <route id="22" town="Town07">
    <waypoint x="187.37" y="-17.42" z="0.00" pitch="0.0" roll="0.0" yaw="113.6"/>
    <waypoint x="169.32" y="23.80" z="0.00" pitch="0.0" roll="0.0" yaw="113.7"/>
    <waypoint x="163.23" y="33.95" z="0.00" pitch="0.0" roll="0.0" yaw="140.8"/>
    <waypoint x="154.06" y="37.60" z="0.00" pitch="0.0" roll="0.0" yaw="174.7"/>
    <waypoint x="133.70" y="29.24" z="0.00" pitch="0.0" roll="0.0" yaw="-151.2"/>
    <waypoint x="109.60" y="22.55" z="0.00" pitch="0.0" roll="0.0" yaw="174.3"/>
    <waypoint x="85.67" y="24.94" z="0.00" pitch="0.0" roll="0.0" yaw="174.3"/>
  </route>
  <route id="23" town="Town07">
    <waypoint x="186.41" y="-15.23" z="0.00" pitch="0.0" roll="0.0" yaw="113.6"/>
    <waypoint x="173.97" y="13.17" z="0.00" pitch="0.0" roll="0.0" yaw="113.6"/>
    <waypoint x="163.16" y="42.11" z="0.00" pitch="0.0" roll="0.0" yaw="98.5"/>
    <waypoint x="164.80" y="72.19" z="0.00" pitch="0.0" roll="0.0" yaw="83.4"/>
    <waypoint x="168.85" y="107.09" z="0.00" pitch="0.0" roll="0.0" yaw="83.4"/>
  </route>
  <route id="24" town="Town07">
    <waypoint x="-17.72" y="-85.60" z="0.00" pitch="0.0" roll="0.0" yaw="-111.4"/>
    <waypoint x="-29.02" y="-114.47" z="0.00" pitch="0.0" roll="0.0" yaw="-111.3"/>
    <waypoint x="-38.26" y="-143.70" z="0.00" pitch="0.0" roll="0.0" yaw="-79.6"/>
    <waypoint x="-28.40" y="-155.27" z="0.00" pitch="0.0" roll="0.0" yaw="-21.1"/>
    <waypoint x="-14.35" y="-160.68" z="0.00" pitch="0.0" roll="0.0" yaw="-21.1"/>
    <waypoint x="19.22" y="-173.60" z="0.00" pitch="0.0" roll="0.0" yaw="-21.1"/>
  </route>
  <route id="25" town="Town07">
    <waypoint x="-15.66" y="-80.35" z="0.00" pitch="0.0" roll="0.0" yaw="-111.4"/>
    <waypoint x="-27.33" y="-110.15" z="0.00" pitch="0.0" roll="0.0" yaw="-111.4"/>
    <waypoint x="-39.21" y="-139.85" z="0.00" pitch="0.0" roll="0.0" yaw="-121.3"/>
    <waypoint x="-66.25" y="-154.09" z="0.00" pitch="0.0" roll="0.0" yaw="-165.0"/>
    <waypoint x="-109.14" y="-165.49" z="0.00" pitch="0.0" roll="0.0" yaw="-168.6"/>
  </route>
  <route id="26" town="Town07">
    <waypoint x="16.61" y="-169.39" z="0.00" pitch="0.0" roll="0.0" yaw="158.9"/>
    <waypoint x="-19.78" y="-155.37" z="0.00" pitch="0.0" roll="0.0" yaw="158.9"/>
    <waypoint x="-35.16" y="-144.23" z="0.00" pitch="0.0" roll="0.0" yaw="105.8"/>
    <waypoint x="-30.23" y="-125.81" z="0.00" pitch="0.0" roll="0.0" yaw="68.6"/>
    <waypoint x="-15.03" y="-86.98" z="0.00" pitch="0.0" roll="0.0" yaw="68.6"/>
  </route>
  <route id="27" town="Town07">
    <waypoint x="29.21" y="-174.22" z="0.00" pitch="0.0" roll="0.0" yaw="160.3"/>
    <waypoint x="-2.52" y="-162.02" z="0.00" pitch="0.0" roll="0.0" yaw="158.9"/>
    <waypoint x="-34.38" y="-150.20" z="0.00" pitch="0.0" roll="0.0" yaw="167.3"/>
    <waypoint x="-67.39" y="-154.40" z="0.00" pitch="0.0" roll="0.0" yaw="-165.0"/>
    <waypoint x="-96.54" y="-162.18" z="0.00" pitch="0.0" roll="0.0" yaw="-165.0"/>
  </route>
  <route id="28" town="Town07">
    <waypoint x="-106.08" y="-167.84" z="0.00" pitch="0.0" roll="0.0" yaw="15.0"/>
    <waypoint x="-75.17" y="-159.58" z="0.00" pitch="0.0" roll="0.0" yaw="15.0"/>
    <waypoint x="-44.77" y="-150.00" z="0.00" pitch="0.0" roll="0.0" yaw="34.7"/>
    <waypoint x="-29.44" y="-123.77" z="0.00" pitch="0.0" roll="0.0" yaw="68.6"/>
    <waypoint x="-17.93" y="-94.36" z="0.00" pitch="0.0" roll="0.0" yaw="68.7"/>
  </route>
  <route id="29" town="Town07">
    <waypoint x="-104.73" y="-167.47" z="0.00" pitch="0.0" roll="0.0" yaw="15.0"/>
    <waypoint x="-74.78" y="-159.47" z="0.00" pitch="0.0" roll="0.0" yaw="15.0"/>
    <waypoint x="-44.67" y="-152.29" z="0.00" pitch="0.0" roll="0.0" yaw="2.9"/>
    <waypoint x="-15.23" y="-160.34" z="0.00" pitch="0.0" roll="0.0" yaw="-21.1"/>
    <waypoint x="15.72" y="-172.26" z="0.00" pitch="0.0" roll="0.0" yaw="-21.1"/>
  </route>
  <route id="30" town="Town07">
    <waypoint x="161.71" y="-90.95" z="0.00" pitch="0.0" roll="0.0" yaw="-131.5"/>
    <waypoint x="139.16" y="-116.40" z="0.00" pitch="0.0" roll="0.0" yaw="-131.5"/>
    <waypoint x="115.74" y="-139.52" z="0.00" pitch="0.0" roll="0.0" yaw="-143.9"/>
    <waypoint x="86.93" y="-155.30" z="0.00" pitch="0.0" roll="0.0" yaw="-153.9"/>
    <waypoint x="56.45" y="-170.26" z="0.00" pitch="0.0" roll="0.0" yaw="-153.8"/>
  </route>
  <route id="31" town="Town07">
    <waypoint x="168.72" y="-83.04" z="0.00" pitch="0.0" roll="0.0" yaw="-131.5"/>
    <waypoint x="144.18" y="-110.73" z="0.00" pitch="0.0" roll="0.0" yaw="-131.5"/>
    <waypoint x="122.78" y="-139.37" z="0.00" pitch="0.0" roll="0.0" yaw="-111.0"/>
    <waypoint x="121.84" y="-174.78" z="0.00" pitch="0.0" roll="0.0" yaw="-83.1"/>
    <waypoint x="124.60" y="-198.73" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
    <waypoint x="115.12" y="-220.70" z="0.00" pitch="0.0" roll="0.0" yaw="-138.8"/>
  </route>
  <route id="32" town="Town07">
    <waypoint x="54.88" y="-174.37" z="0.00" pitch="0.0" roll="0.0" yaw="26.1"/>
    <waypoint x="87.20" y="-158.51" z="0.00" pitch="0.0" roll="0.0" yaw="26.2"/>
    <waypoint x="117.84" y="-141.71" z="0.00" pitch="0.0" roll="0.0" yaw="36.2"/>
    <waypoint x="142.69" y="-116.94" z="0.00" pitch="0.0" roll="0.0" yaw="48.5"/>
    <waypoint x="159.15" y="-98.36" z="0.00" pitch="0.0" roll="0.0" yaw="48.5"/>
    <waypoint x="174.46" y="-81.08" z="0.00" pitch="0.0" roll="0.0" yaw="48.5"/>
  </route>
  <route id="33" town="Town07">
    <waypoint x="53.72" y="-174.94" z="0.00" pitch="0.0" roll="0.0" yaw="26.2"/>
    <waypoint x="81.55" y="-161.28" z="0.00" pitch="0.0" roll="0.0" yaw="26.2"/>
    <waypoint x="108.99" y="-150.32" z="0.00" pitch="0.0" roll="0.0" yaw="-12.8"/>
    <waypoint x="116.11" y="-153.80" z="0.00" pitch="0.0" roll="0.0" yaw="-40.4"/>
    <waypoint x="120.12" y="-160.48" z="0.00" pitch="0.0" roll="0.0" yaw="-83.2"/>
    <waypoint x="121.76" y="-174.09" z="0.00" pitch="0.0" roll="0.0" yaw="-83.1"/>
    <waypoint x="124.51" y="-197.22" z="0.00" pitch="0.0" roll="0.0" yaw="-85.5"/>
    <waypoint x="118.01" y="-217.70" z="0.00" pitch="0.0" roll="0.0" yaw="-129.3"/>
  </route>
  <route id="34" town="Town07">
    <waypoint x="126.28" y="-208.50" z="0.00" pitch="0.0" roll="0.0" yaw="73.5"/>
    <waypoint x="124.98" y="-175.78" z="0.00" pitch="0.0" roll="0.0" yaw="96.8"/>
    <waypoint x="124.39" y="-144.06" z="0.00" pitch="0.0" roll="0.0" yaw="73.9"/>
    <waypoint x="141.87" y="-117.87" z="0.00" pitch="0.0" roll="0.0" yaw="48.4"/>
    <waypoint x="169.55" y="-86.63" z="0.00" pitch="0.0" roll="0.0" yaw="48.5"/>
  </route>
  <route id="35" town="Town07">
    <waypoint x="126.13" y="-209.00" z="0.00" pitch="0.0" roll="0.0" yaw="71.7"/>
    <waypoint x="125.28" y="-178.29" z="0.00" pitch="0.0" roll="0.0" yaw="96.9"/>
    <waypoint x="123.37" y="-162.40" z="0.00" pitch="0.0" roll="0.0" yaw="96.9"/>
    <waypoint x="120.37" y="-154.11" z="0.00" pitch="0.0" roll="0.0" yaw="130.0"/>
    <waypoint x="114.97" y="-149.72" z="0.00" pitch="0.0" roll="0.0" yaw="150.2"/>
    <waypoint x="99.77" y="-148.99" z="0.00" pitch="0.0" roll="0.0" yaw="-153.8"/>
    <waypoint x="87.42" y="-155.06" z="0.00" pitch="0.0" roll="0.0" yaw="-153.8"/>
    <waypoint x="58.43" y="-169.29" z="0.00" pitch="0.0" roll="0.0" yaw="-153.8"/>
  </route>
  <route id="36" town="Town07">
    <waypoint x="-125.40" y="-164.07" z="0.00" pitch="0.0" roll="0.0" yaw="158.9"/>
    <waypoint x="-161.78" y="-141.20" z="0.00" pitch="0.0" roll="0.0" yaw="147.1"/>
    <waypoint x="-194.06" y="-113.40" z="0.00" pitch="0.0" roll="0.0" yaw="123.9"/>
    <waypoint x="-207.67" y="-73.76" z="0.00" pitch="0.0" roll="0.0" yaw="101.3"/>
    <waypoint x="-212.54" y="-49.54" z="0.00" pitch="0.0" roll="0.0" yaw="101.4"/>
    <waypoint x="-215.85" y="-25.07" z="0.00" pitch="0.0" roll="0.0" yaw="81.5"/>
  </route>
  <route id="37" town="Town07">
    <waypoint x="-128.75" y="-162.48" z="0.00" pitch="0.0" roll="0.0" yaw="151.3"/>
    <waypoint x="-159.01" y="-142.99" z="0.00" pitch="0.0" roll="0.0" yaw="147.1"/>
    <waypoint x="-174.13" y="-133.21" z="0.00" pitch="0.0" roll="0.0" yaw="147.1"/>
    <waypoint x="-190.29" y="-134.63" z="0.00" pitch="0.0" roll="0.0" yaw="-150.0"/>
    <waypoint x="-200.29" y="-148.50" z="0.00" pitch="0.0" roll="0.0" yaw="-87.2"/>
    <waypoint x="-199.44" y="-165.58" z="0.00" pitch="0.0" roll="0.0" yaw="-87.2"/>
    <waypoint x="-197.02" y="-202.93" z="0.00" pitch="0.0" roll="0.0" yaw="-76.8"/>
  </route>
  <route id="38" town="Town07">
    <waypoint x="-219.02" y="-31.28" z="0.00" pitch="0.0" roll="0.0" yaw="-85.1"/>
    <waypoint x="-210.39" y="-75.44" z="0.00" pitch="0.0" roll="0.0" yaw="-78.6"/>
    <waypoint x="-195.61" y="-116.42" z="0.00" pitch="0.0" roll="0.0" yaw="-54.7"/>
    <waypoint x="-161.83" y="-144.74" z="0.00" pitch="0.0" roll="0.0" yaw="-32.8"/>
    <waypoint x="-132.14" y="-163.93" z="0.00" pitch="0.0" roll="0.0" yaw="-32.5"/>
  </route>
  <route id="39" town="Town07">
    <waypoint x="-216.55" y="-44.79" z="0.00" pitch="0.0" roll="0.0" yaw="-78.6"/>
    <waypoint x="-208.67" y="-84.01" z="0.00" pitch="0.0" roll="0.0" yaw="-78.7"/>
    <waypoint x="-202.29" y="-123.48" z="0.00" pitch="0.0" roll="0.0" yaw="-83.7"/>
    <waypoint x="-199.56" y="-163.25" z="0.00" pitch="0.0" roll="0.0" yaw="-87.2"/>
    <waypoint x="-198.05" y="-193.66" z="0.00" pitch="0.0" roll="0.0" yaw="-87.2"/>
  </route>
  <route id="40" town="Town07">
    <waypoint x="-192.77" y="-206.31" z="0.00" pitch="0.0" roll="0.0" yaw="112.8"/>
    <waypoint x="-196.09" y="-172.62" z="0.00" pitch="0.0" roll="0.0" yaw="92.8"/>
    <waypoint x="-196.98" y="-154.64" z="0.00" pitch="0.0" roll="0.0" yaw="92.8"/>
    <waypoint x="-197.03" y="-145.68" z="0.00" pitch="0.0" roll="0.0" yaw="73.9"/>
    <waypoint x="-192.50" y="-139.24" z="0.00" pitch="0.0" roll="0.0" yaw="40.3"/>
    <waypoint x="-176.78" y="-135.15" z="0.00" pitch="0.0" roll="0.0" yaw="-21.0"/>
    <waypoint x="-163.46" y="-143.69" z="0.00" pitch="0.0" roll="0.0" yaw="-32.9"/>
    <waypoint x="-142.32" y="-157.36" z="0.00" pitch="0.0" roll="0.0" yaw="-32.9"/>
    <waypoint x="-121.21" y="-168.44" z="0.00" pitch="0.0" roll="0.0" yaw="-11.5"/>
  </route>
  <route id="41" town="Town07">
    <waypoint x="-194.56" y="-199.96" z="0.00" pitch="0.0" roll="0.0" yaw="99.5"/>
    <waypoint x="-196.86" y="-157.03" z="0.00" pitch="0.0" roll="0.0" yaw="92.9"/>
    <waypoint x="-200.28" y="-115.18" z="0.00" pitch="0.0" roll="0.0" yaw="97.5"/>
    <waypoint x="-207.72" y="-73.52" z="0.00" pitch="0.0" roll="0.0" yaw="101.4"/>
    <waypoint x="-213.71" y="-43.67" z="0.00" pitch="0.0" roll="0.0" yaw="101.3"/>
  </route>
  <route id="42" town="Town07">
    <waypoint x="3.78" y="109.96" z="0.00" pitch="0.0" roll="0.0" yaw="121.0"/>
    <waypoint x="-1.15" y="124.97" z="0.00" pitch="0.0" roll="0.0" yaw="92.8"/>
    <waypoint x="2.14" y="139.43" z="0.00" pitch="0.0" roll="0.0" yaw="62.2"/>
    <waypoint x="12.21" y="151.79" z="0.00" pitch="0.0" roll="0.0" yaw="57.0"/>
    <waypoint x="13.21" y="166.27" z="0.00" pitch="0.0" roll="0.0" yaw="107.5"/>
    <waypoint x="3.25" y="177.96" z="0.00" pitch="0.0" roll="0.0" yaw="164.5"/>
    <waypoint x="-11.36" y="181.10" z="0.00" pitch="0.0" roll="0.0" yaw="167.9"/>
    <waypoint x="-34.88" y="186.15" z="0.00" pitch="0.0" roll="0.0" yaw="167.9"/>
    <waypoint x="-59.17" y="189.80" z="0.00" pitch="0.0" roll="0.0" yaw="-173.8"/>
  </route>
  <route id="43" town="Town07">
    <waypoint x="8.33" y="102.36" z="0.00" pitch="0.0" roll="0.0" yaw="120.9"/>
    <waypoint x="-0.55" y="120.16" z="0.00" pitch="0.0" roll="0.0" yaw="102.4"/>
    <waypoint x="2.20" y="139.56" z="0.00" pitch="0.0" roll="0.0" yaw="62.2"/>
    <waypoint x="31.11" y="166.71" z="0.00" pitch="0.0" roll="0.0" yaw="30.6"/>
    <waypoint x="67.35" y="179.86" z="0.00" pitch="0.0" roll="0.0" yaw="14.7"/>
    <waypoint x="89.94" y="185.37" z="0.00" pitch="0.0" roll="0.0" yaw="5.6"/>
    <waypoint x="110.71" y="178.84" z="0.00" pitch="0.0" roll="0.0" yaw="-40.0"/>
  </route>
  <route id="44" town="Town07">
    <waypoint x="-44.96" y="185.24" z="0.00" pitch="0.0" roll="0.0" yaw="-12.1"/>
    <waypoint x="-0.96" y="175.81" z="0.00" pitch="0.0" roll="0.0" yaw="-12.1"/>
    <waypoint x="8.81" y="169.77" z="0.00" pitch="0.0" roll="0.0" yaw="-58.2"/>
    <waypoint x="11.59" y="159.27" z="0.00" pitch="0.0" roll="0.0" yaw="-93.9"/>
    <waypoint x="0.09" y="141.93" z="0.00" pitch="0.0" roll="0.0" yaw="-119.6"/>
    <waypoint x="-3.94" y="129.94" z="0.00" pitch="0.0" roll="0.0" yaw="-96.7"/>
    <waypoint x="-3.36" y="119.01" z="0.00" pitch="0.0" roll="0.0" yaw="-77.7"/>
    <waypoint x="7.53" y="97.86" z="0.00" pitch="0.0" roll="0.0" yaw="-59.1"/>
  </route>
  <route id="45" town="Town07">
    <waypoint x="-55.10" y="186.94" z="0.00" pitch="0.0" roll="0.0" yaw="-1.4"/>
    <waypoint x="-13.96" y="178.59" z="0.00" pitch="0.0" roll="0.0" yaw="-12.1"/>
    <waypoint x="26.49" y="172.67" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="66.78" y="179.70" z="0.00" pitch="0.0" roll="0.0" yaw="14.8"/>
    <waypoint x="107.85" y="180.94" z="0.00" pitch="0.0" roll="0.0" yaw="-32.5"/>
  </route>
  <route id="46" town="Town07">
    <waypoint x="109.54" y="183.42" z="0.00" pitch="0.0" roll="0.0" yaw="147.5"/>
    <waypoint x="88.53" y="188.24" z="0.00" pitch="0.0" roll="0.0" yaw="-172.5"/>
    <waypoint x="69.13" y="183.43" z="0.00" pitch="0.0" roll="0.0" yaw="-165.3"/>
    <waypoint x="30.60" y="169.89" z="0.00" pitch="0.0" roll="0.0" yaw="-150.0"/>
    <waypoint x="0.42" y="142.48" z="0.00" pitch="0.0" roll="0.0" yaw="-121.5"/>
    <waypoint x="-3.66" y="120.44" z="0.00" pitch="0.0" roll="0.0" yaw="-79.6"/>
    <waypoint x="5.58" y="101.11" z="0.00" pitch="0.0" roll="0.0" yaw="-59.0"/>
  </route>
  <route id="47" town="Town07">
    <waypoint x="106.67" y="185.07" z="0.00" pitch="0.0" roll="0.0" yaw="153.3"/>
    <waypoint x="66.89" y="182.84" z="0.00" pitch="0.0" roll="0.0" yaw="-165.3"/>
    <waypoint x="27.67" y="175.68" z="0.00" pitch="0.0" roll="0.0" yaw="-178.7"/>
    <waypoint x="-10.45" y="180.91" z="0.00" pitch="0.0" roll="0.0" yaw="167.9"/>
    <waypoint x="-53.60" y="189.87" z="0.00" pitch="0.0" roll="0.0" yaw="174.8"/>
  </route>
</routes>
