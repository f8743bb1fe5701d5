<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town06">
    <waypoint x="-742.60" y="6.69" z="0.00" pitch="0.0" roll="0.0" yaw="-99.4"/>
    <waypoint x="-671.63" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-629.77" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="1" town="Town06">
    <waypoint x="-735.72" y="16.56" z="0.00" pitch="0.0" roll="0.0" yaw="-114.5"/>
    <waypoint x="-668.88" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-635.51" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="2" town="Town06">
    <waypoint x="-729.24" y="20.34" z="0.00" pitch="0.0" roll="0.0" yaw="-124.0"/>
    <waypoint x="-668.68" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-634.73" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="3" town="Town06">
    <waypoint x="-724.05" y="20.92" z="0.00" pitch="0.0" roll="0.0" yaw="-131.5"/>
    <waypoint x="-670.97" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-625.84" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="4" town="Town06">
    <waypoint x="-363.15" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-270.08" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-220.48" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="5" town="Town06">
    <waypoint x="-372.24" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-270.98" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-225.87" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="6" town="Town06">
    <waypoint x="-364.37" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-270.92" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-225.51" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="7" town="Town06">
    <waypoint x="-377.58" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-268.45" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-233.79" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="8" town="Town06">
    <waypoint x="-365.59" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-267.53" y="-46.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-230.12" y="-47.05" z="0.00" pitch="0.0" roll="0.0" yaw="-6.0"/>
  </route>
  <route id="9" town="Town06">
    <waypoint x="26.82" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="129.50" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="177.00" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="10" town="Town06">
    <waypoint x="21.90" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="129.77" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="178.63" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="11" town="Town06">
    <waypoint x="29.23" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="129.48" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="176.88" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="12" town="Town06">
    <waypoint x="39.02" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="129.16" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="174.96" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="13" town="Town06">
    <waypoint x="51.85" y="-77.03" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="128.79" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="172.75" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="14" town="Town06">
    <waypoint x="624.99" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="733.70" y="-26.91" z="0.00" pitch="0.0" roll="0.0" yaw="52.2"/>
    <waypoint x="742.50" y="7.26" z="0.00" pitch="0.0" roll="0.0" yaw="99.4"/>
  </route>
  <route id="15" town="Town06">
    <waypoint x="640.00" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="731.13" y="-24.11" z="0.00" pitch="0.0" roll="0.0" yaw="52.2"/>
    <waypoint x="738.62" y="7.66" z="0.00" pitch="0.0" roll="0.0" yaw="101.3"/>
  </route>
  <route id="16" town="Town06">
    <waypoint x="626.01" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="727.83" y="-22.23" z="0.00" pitch="0.0" roll="0.0" yaw="52.2"/>
    <waypoint x="729.24" y="20.35" z="0.00" pitch="0.0" roll="0.0" yaw="124.0"/>
  </route>
  <route id="17" town="Town06">
    <waypoint x="632.51" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="727.60" y="-15.94" z="0.00" pitch="0.0" roll="0.0" yaw="59.8"/>
    <waypoint x="725.44" y="19.20" z="0.00" pitch="0.0" roll="0.0" yaw="127.8"/>
  </route>
  <route id="18" town="Town06">
    <waypoint x="742.94" y="-3.97" z="0.00" pitch="0.0" roll="0.0" yaw="84.3"/>
    <waypoint x="671.15" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="626.89" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="19" town="Town06">
    <waypoint x="736.15" y="-15.60" z="0.00" pitch="0.0" roll="0.0" yaw="67.4"/>
    <waypoint x="670.24" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="621.41" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="20" town="Town06">
    <waypoint x="734.34" y="-9.46" z="0.00" pitch="0.0" roll="0.0" yaw="74.9"/>
    <waypoint x="669.54" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="638.15" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="21" town="Town06">
    <waypoint x="722.05" y="-23.02" z="0.00" pitch="0.0" roll="0.0" yaw="44.7"/>
    <waypoint x="670.11" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="620.65" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="22" town="Town06">
    <waypoint x="366.13" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="271.61" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="229.65" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="23" town="Town06">
    <waypoint x="368.61" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="268.54" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="234.16" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="24" town="Town06">
    <waypoint x="377.67" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="271.44" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="228.63" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="25" town="Town06">
    <waypoint x="369.54" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="268.17" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="232.68" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="26" town="Town06">
    <waypoint x="364.14" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="268.45" y="46.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="233.79" y="46.88" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
  </route>
  <route id="27" town="Town06">
    <waypoint x="-25.35" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-129.86" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-179.15" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="28" town="Town06">
    <waypoint x="-36.18" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-132.08" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-168.32" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="29" town="Town06">
    <waypoint x="-25.96" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-130.22" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-160.90" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="30" town="Town06">
    <waypoint x="-34.81" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-128.80" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-172.83" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="31" town="Town06">
    <waypoint x="-51.80" y="73.49" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-130.41" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-161.64" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="32" town="Town06">
    <waypoint x="-635.08" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-732.13" y="28.76" z="0.00" pitch="0.0" roll="0.0" yaw="-131.5"/>
    <waypoint x="-739.81" y="-16.56" z="0.00" pitch="0.0" roll="0.0" yaw="-67.4"/>
  </route>
  <route id="33" town="Town06">
    <waypoint x="-633.98" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-730.85" y="24.46" z="0.00" pitch="0.0" roll="0.0" yaw="-127.8"/>
    <waypoint x="-738.93" y="-5.90" z="0.00" pitch="0.0" roll="0.0" yaw="-80.6"/>
  </route>
  <route id="34" town="Town06">
    <waypoint x="-627.36" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-729.68" y="19.70" z="0.00" pitch="0.0" roll="0.0" yaw="-124.0"/>
    <waypoint x="-732.12" y="-15.40" z="0.00" pitch="0.0" roll="0.0" yaw="-63.5"/>
  </route>
  <route id="35" town="Town06">
    <waypoint x="-629.94" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-726.05" y="18.36" z="0.00" pitch="0.0" roll="0.0" yaw="-125.9"/>
    <waypoint x="-720.14" y="-24.70" z="0.00" pitch="0.0" roll="0.0" yaw="-39.0"/>
  </route>
  <route id="36" town="Town06">
    <waypoint x="-86.63" y="-118.83" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-151.96" y="-148.13" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-145.04" y="-195.79" z="0.00" pitch="0.0" roll="0.0" yaw="-42.3"/>
  </route>
  <route id="37" town="Town06">
    <waypoint x="-140.89" y="-194.70" z="0.00" pitch="0.0" roll="0.0" yaw="143.4"/>
    <waypoint x="-124.10" y="-122.55" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-79.25" y="-122.29" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
  </route>
  <route id="38" town="Town06">
    <waypoint x="-177.87" y="-57.08" z="0.00" pitch="0.0" roll="0.0" yaw="-18.5"/>
    <waypoint x="-121.63" y="-122.54" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-87.33" y="-122.34" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
  </route>
  <route id="39" town="Town06">
    <waypoint x="-172.82" y="-59.22" z="0.00" pitch="0.0" roll="0.0" yaw="-27.1"/>
    <waypoint x="-151.97" y="-147.86" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-146.15" y="-194.65" z="0.00" pitch="0.0" roll="0.0" yaw="-48.0"/>
  </route>
  <route id="40" town="Town06">
    <waypoint x="-12.74" y="-121.89" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="48.22" y="-149.10" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="47.46" y="-185.27" z="0.00" pitch="0.0" roll="0.0" yaw="-105.7"/>
  </route>
  <route id="41" town="Town06">
    <waypoint x="-23.45" y="-121.96" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="51.84" y="-92.10" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="53.65" y="-61.08" z="0.00" pitch="0.0" roll="0.0" yaw="67.4"/>
  </route>
  <route id="42" town="Town06">
    <waypoint x="51.73" y="-180.33" z="0.00" pitch="0.0" roll="0.0" yaw="88.7"/>
    <waypoint x="24.06" y="-118.17" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-19.12" y="-118.43" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
  </route>
  <route id="43" town="Town06">
    <waypoint x="47.36" y="-193.09" z="0.00" pitch="0.0" roll="0.0" yaw="54.3"/>
    <waypoint x="51.84" y="-91.18" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="55.33" y="-57.82" z="0.00" pitch="0.0" roll="0.0" yaw="58.2"/>
  </route>
  <route id="44" town="Town06">
    <waypoint x="91.66" y="119.14" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="152.34" y="150.22" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="151.08" y="186.18" z="0.00" pitch="0.0" roll="0.0" yaw="106.2"/>
  </route>
  <route id="45" town="Town06">
    <waypoint x="148.45" y="181.14" z="0.00" pitch="0.0" roll="0.0" yaw="-85.2"/>
    <waypoint x="121.23" y="122.66" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="83.86" y="122.63" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="46" town="Town06">
    <waypoint x="167.62" y="62.62" z="0.00" pitch="0.0" roll="0.0" yaw="142.7"/>
    <waypoint x="123.29" y="122.66" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="92.11" y="122.64" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="47" town="Town06">
    <waypoint x="169.39" y="61.36" z="0.00" pitch="0.0" roll="0.0" yaw="147.0"/>
    <waypoint x="152.34" y="149.91" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="151.40" y="184.99" z="0.00" pitch="0.0" roll="0.0" yaw="103.3"/>
  </route>
  <route id="48" town="Town06">
    <waypoint x="26.89" y="122.59" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-48.12" y="149.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="-47.93" y="183.11" z="0.00" pitch="0.0" roll="0.0" yaw="80.0"/>
  </route>
  <route id="49" town="Town06">
    <waypoint x="22.61" y="122.58" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-51.75" y="91.74" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-55.72" y="57.15" z="0.00" pitch="0.0" roll="0.0" yaw="-124.1"/>
  </route>
  <route id="50" town="Town06">
    <waypoint x="-51.66" y="181.32" z="0.00" pitch="0.0" roll="0.0" yaw="-94.3"/>
    <waypoint x="-23.89" y="119.05" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="19.42" y="119.08" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="51" town="Town06">
    <waypoint x="-49.47" y="189.60" z="0.00" pitch="0.0" roll="0.0" yaw="-117.2"/>
    <waypoint x="-51.75" y="92.95" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-53.47" y="61.41" z="0.00" pitch="0.0" roll="0.0" yaw="-112.7"/>
  </route>
</routes>
