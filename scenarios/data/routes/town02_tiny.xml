<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town02">
    <waypoint x="7.81" y="-97.78" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-70.56" y="-97.97" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
  </route>
  <route id="1" town="Town02">
    <waypoint x="8.67" y="-97.78" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-28.32" y="-60.83" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
  </route>
  <route id="2" town="Town02">
    <waypoint x="-65.81" y="-101.43" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="12.74" y="-101.30" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
  </route>
  <route id="3" town="Town02">
    <waypoint x="-71.78" y="-101.48" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-28.27" y="-64.09" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
  </route>
  <route id="4" town="Town02">
    <waypoint x="-31.85" y="-58.29" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="5.22" y="-101.26" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
  </route>
  <route id="5" town="Town02">
    <waypoint x="-31.79" y="-62.81" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-63.53" y="-97.91" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
  </route>
  <route id="6" town="Town02">
    <waypoint x="101.54" y="-80.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
    <waypoint x="101.26" y="-5.15" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
  </route>
  <route id="7" town="Town02">
    <waypoint x="101.49" y="-76.45" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
    <waypoint x="61.63" y="-38.97" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
  </route>
  <route id="8" town="Town02">
    <waypoint x="97.75" y="-5.29" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="98.03" y="-80.08" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
  </route>
  <route id="9" town="Town02">
    <waypoint x="97.75" y="-7.18" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="59.98" y="-38.99" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
  </route>
  <route id="10" town="Town02">
    <waypoint x="58.60" y="-42.51" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="97.98" y="-75.31" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
  </route>
  <route id="11" town="Town02">
    <waypoint x="61.17" y="-42.48" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="101.26" y="-3.94" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
  </route>
  <route id="12" town="Town02">
    <waypoint x="74.67" y="101.98" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="1.62" y="101.65" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
  </route>
  <route id="13" town="Town02">
    <waypoint x="79.97" y="101.93" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="38.20" y="66.78" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="14" town="Town02">
    <waypoint x="2.02" y="98.16" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="75.93" y="98.47" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
  </route>
  <route id="15" town="Town02">
    <waypoint x="5.24" y="98.21" z="0.00" pitch="0.0" roll="0.0" yaw="0.9"/>
    <waypoint x="38.23" y="62.10" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="16" town="Town02">
    <waypoint x="41.73" y="62.15" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="76.38" y="98.46" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
  </route>
  <route id="17" town="Town02">
    <waypoint x="41.73" y="62.11" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-0.12" y="101.62" z="0.00" pitch="0.0" roll="0.0" yaw="-179.1"/>
  </route>
  <route id="18" town="Town02">
    <waypoint x="8.60" y="101.77" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-64.75" y="101.43" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
  </route>
  <route id="19" town="Town02">
    <waypoint x="11.12" y="101.81" z="0.00" pitch="0.0" roll="0.0" yaw="-179.1"/>
    <waypoint x="-31.39" y="65.59" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
  </route>
  <route id="20" town="Town02">
    <waypoint x="-66.04" y="97.94" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="5.15" y="98.21" z="0.00" pitch="0.0" roll="0.0" yaw="0.9"/>
  </route>
  <route id="21" town="Town02">
    <waypoint x="-64.58" y="97.93" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="-31.37" y="64.03" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
  </route>
  <route id="22" town="Town02">
    <waypoint x="-27.84" y="61.86" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="10.20" y="98.30" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
  </route>
  <route id="23" town="Town02">
    <waypoint x="-27.84" y="62.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-64.53" y="101.43" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
  </route>
  <route id="24" town="Town02">
    <waypoint x="-102.00" y="53.58" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-102.03" y="-22.91" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
  </route>
  <route id="25" town="Town02">
    <waypoint x="-101.99" y="55.27" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-63.86" y="17.58" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
  </route>
  <route id="26" town="Town02">
    <waypoint x="-98.53" y="-22.87" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="-98.50" y="53.54" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
  </route>
  <route id="27" town="Town02">
    <waypoint x="-98.56" y="-14.48" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="-62.50" y="17.58" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
  </route>
  <route id="28" town="Town02">
    <waypoint x="-59.26" y="21.10" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-98.49" y="55.05" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
  </route>
  <route id="29" town="Town02">
    <waypoint x="-61.15" y="21.09" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-102.05" y="-16.42" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
  </route>
  <route id="30" town="Town02">
    <waypoint x="-28.12" y="-19.21" z="0.00" pitch="0.0" roll="0.0" yaw="88.7"/>
    <waypoint x="-27.75" y="55.78" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
  </route>
  <route id="31" town="Town02">
    <waypoint x="-28.11" y="-18.55" z="0.00" pitch="0.0" roll="0.0" yaw="88.7"/>
    <waypoint x="-71.98" y="21.04" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
  </route>
  <route id="32" town="Town02">
    <waypoint x="-31.32" y="60.95" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-31.69" y="-22.23" z="0.00" pitch="0.0" roll="0.0" yaw="-91.3"/>
  </route>
  <route id="33" town="Town02">
    <waypoint x="-31.23" y="53.93" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-70.04" y="21.05" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
  </route>
  <route id="34" town="Town02">
    <waypoint x="-62.32" y="17.58" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-31.62" y="-19.17" z="0.00" pitch="0.0" roll="0.0" yaw="-91.3"/>
  </route>
  <route id="35" town="Town02">
    <waypoint x="-66.42" y="17.57" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-27.72" y="53.49" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
  </route>
  <route id="36" town="Town02">
    <waypoint x="-28.04" y="-81.31" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-27.68" y="0.45" z="0.00" pitch="0.0" roll="0.0" yaw="88.7"/>
  </route>
  <route id="37" town="Town02">
    <waypoint x="-28.04" y="-81.08" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="4.02" y="-42.35" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
  </route>
  <route id="38" town="Town02">
    <waypoint x="-31.17" y="1.34" z="0.00" pitch="0.0" roll="0.0" yaw="-91.3"/>
    <waypoint x="-31.54" y="-81.24" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
  </route>
  <route id="39" town="Town02">
    <waypoint x="-31.35" y="-7.06" z="0.00" pitch="0.0" roll="0.0" yaw="-91.3"/>
    <waypoint x="8.71" y="-42.40" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
  </route>
  <route id="40" town="Town02">
    <waypoint x="5.98" y="-38.87" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-31.64" y="-73.57" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
  </route>
  <route id="41" town="Town02">
    <waypoint x="8.99" y="-38.90" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-27.67" y="1.17" z="0.00" pitch="0.0" roll="0.0" yaw="88.7"/>
  </route>
  <route id="42" town="Town02">
    <waypoint x="2.40" y="-42.34" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="74.31" y="-42.33" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
  </route>
  <route id="43" town="Town02">
    <waypoint x="5.96" y="-42.37" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="42.13" y="-6.75" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="44" town="Town02">
    <waypoint x="73.82" y="-38.83" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="1.96" y="-38.83" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
  </route>
  <route id="45" town="Town02">
    <waypoint x="78.91" y="-38.77" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="42.10" y="-1.71" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="46" town="Town02">
    <waypoint x="38.63" y="-7.27" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-0.63" y="-38.81" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
  </route>
  <route id="47" town="Town02">
    <waypoint x="38.61" y="-3.17" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="78.30" y="-42.28" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
  </route>
</routes>
