<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town01">
    <waypoint x="-56.02" y="-162.40" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-126.46" y="-162.75" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
  </route>
  <route id="1" town="Town01">
    <waypoint x="-49.40" y="-162.38" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-89.47" y="-129.67" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
  </route>
  <route id="2" town="Town01">
    <waypoint x="-132.64" y="-166.29" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="-57.37" y="-165.90" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
  </route>
  <route id="3" town="Town01">
    <waypoint x="-129.16" y="-166.26" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-89.52" y="-123.52" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
  </route>
  <route id="4" town="Town01">
    <waypoint x="-93.01" y="-125.52" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="-55.29" y="-165.89" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
  </route>
  <route id="5" town="Town01">
    <waypoint x="-92.97" y="-129.08" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="-131.33" y="-162.78" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
  </route>
  <route id="6" town="Town01">
    <waypoint x="21.10" y="-165.67" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="96.28" y="-165.87" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
  </route>
  <route id="7" town="Town01">
    <waypoint x="25.19" y="-165.65" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="60.88" y="-128.24" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
  </route>
  <route id="8" town="Town01">
    <waypoint x="100.07" y="-162.40" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="18.03" y="-162.18" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
  </route>
  <route id="9" town="Town01">
    <waypoint x="97.09" y="-162.38" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="60.91" y="-125.57" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
  </route>
  <route id="10" town="Town01">
    <waypoint x="57.35" y="-130.72" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="25.50" y="-162.15" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
  </route>
  <route id="11" town="Town01">
    <waypoint x="57.37" y="-129.08" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="92.90" y="-165.84" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
  </route>
  <route id="12" town="Town01">
    <waypoint x="201.07" y="-81.95" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="200.60" y="3.46" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
  </route>
  <route id="13" town="Town01">
    <waypoint x="201.02" y="-75.78" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="158.64" y="-37.54" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="14" town="Town01">
    <waypoint x="197.12" y="-4.90" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="197.49" y="-72.25" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
  </route>
  <route id="15" town="Town01">
    <waypoint x="197.11" y="-1.21" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="163.59" y="-37.53" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="16" town="Town01">
    <waypoint x="163.49" y="-41.03" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="197.54" y="-77.85" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
  </route>
  <route id="17" town="Town01">
    <waypoint x="165.90" y="-41.03" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="200.62" y="-3.90" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
  </route>
  <route id="18" town="Town01">
    <waypoint x="200.54" y="23.01" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="200.97" y="103.53" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
  </route>
  <route id="19" town="Town01">
    <waypoint x="200.54" y="23.48" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="158.25" y="62.99" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="20" town="Town01">
    <waypoint x="197.47" y="104.01" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="197.03" y="28.29" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="21" town="Town01">
    <waypoint x="197.41" y="99.03" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="160.16" y="63.00" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="22" town="Town01">
    <waypoint x="160.05" y="59.50" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="197.04" y="24.22" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
  </route>
  <route id="23" town="Town01">
    <waypoint x="161.88" y="59.50" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="200.97" y="104.15" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
  </route>
  <route id="24" town="Town01">
    <waypoint x="-52.30" y="167.87" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-127.65" y="167.60" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
  </route>
  <route id="25" town="Town01">
    <waypoint x="-47.28" y="167.85" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-91.34" y="132.94" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
  </route>
  <route id="26" town="Town01">
    <waypoint x="-124.59" y="164.13" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="-55.05" y="164.39" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
  </route>
  <route id="27" town="Town01">
    <waypoint x="-125.87" y="164.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="-91.30" y="129.32" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
  </route>
  <route id="28" town="Town01">
    <waypoint x="-87.79" y="128.04" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="-50.34" y="164.36" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
  </route>
  <route id="29" town="Town01">
    <waypoint x="-87.77" y="126.83" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="-125.53" y="167.62" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
  </route>
  <route id="30" town="Town01">
    <waypoint x="-202.59" y="-1.59" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-202.51" y="-73.18" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
  </route>
  <route id="31" town="Town01">
    <waypoint x="-202.61" y="-5.36" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-160.97" y="-41.54" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
  </route>
  <route id="32" town="Town01">
    <waypoint x="-199.01" y="-73.95" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-199.09" y="-0.03" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
  </route>
  <route id="33" town="Town01">
    <waypoint x="-198.96" y="-79.56" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-167.60" y="-41.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
  </route>
  <route id="34" town="Town01">
    <waypoint x="-158.13" y="-38.02" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-199.09" y="-0.37" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
  </route>
  <route id="35" town="Town01">
    <waypoint x="-160.40" y="-38.04" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-202.45" y="-80.41" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
  </route>
  <route id="36" town="Town01">
    <waypoint x="-89.39" y="-137.93" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-89.66" y="-58.59" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="37" town="Town01">
    <waypoint x="-89.37" y="-140.78" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-58.34" y="-101.42" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
  </route>
  <route id="38" town="Town01">
    <waypoint x="-93.16" y="-57.46" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-92.91" y="-135.79" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
  </route>
  <route id="39" town="Town01">
    <waypoint x="-93.16" y="-57.61" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-50.06" y="-101.37" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
  </route>
  <route id="40" town="Town01">
    <waypoint x="-49.94" y="-97.87" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-92.90" y="-136.98" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
  </route>
  <route id="41" town="Town01">
    <waypoint x="-53.37" y="-97.89" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-89.66" y="-57.33" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="42" town="Town01">
    <waypoint x="-89.70" y="-80.69" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-88.56" y="0.38" z="0.00" pitch="0.0" roll="0.0" yaw="88.5"/>
  </route>
  <route id="43" town="Town01">
    <waypoint x="-89.70" y="-79.12" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-128.17" y="-37.75" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
  </route>
  <route id="44" town="Town01">
    <waypoint x="-91.99" y="3.29" z="0.00" pitch="0.0" roll="0.0" yaw="-91.5"/>
    <waypoint x="-93.20" y="-78.23" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="45" town="Town01">
    <waypoint x="-92.12" y="-1.67" z="0.00" pitch="0.0" roll="0.0" yaw="-91.5"/>
    <waypoint x="-131.77" y="-37.78" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
  </route>
  <route id="46" town="Town01">
    <waypoint x="-129.27" y="-41.26" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-93.20" y="-81.34" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="47" town="Town01">
    <waypoint x="-125.93" y="-41.23" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-88.64" y="-2.63" z="0.00" pitch="0.0" roll="0.0" yaw="88.5"/>
  </route>
  <route id="48" town="Town01">
    <waypoint x="-88.00" y="21.22" z="0.00" pitch="0.0" roll="0.0" yaw="88.5"/>
    <waypoint x="-87.38" y="94.37" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
  </route>
  <route id="49" town="Town01">
    <waypoint x="-87.96" y="22.98" z="0.00" pitch="0.0" roll="0.0" yaw="88.5"/>
    <waypoint x="-54.36" y="58.26" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
  </route>
  <route id="50" town="Town01">
    <waypoint x="-90.89" y="94.48" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
    <waypoint x="-91.52" y="20.56" z="0.00" pitch="0.0" roll="0.0" yaw="-91.5"/>
  </route>
  <route id="51" town="Town01">
    <waypoint x="-90.98" y="102.56" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
    <waypoint x="-49.73" y="58.30" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
  </route>
  <route id="52" town="Town01">
    <waypoint x="-51.00" y="61.79" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-91.61" y="17.41" z="0.00" pitch="0.0" roll="0.0" yaw="-91.5"/>
  </route>
  <route id="53" town="Town01">
    <waypoint x="-49.57" y="61.80" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-87.40" y="95.54" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
  </route>
  <route id="54" town="Town01">
    <waypoint x="19.99" y="58.96" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="99.99" y="59.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="55" town="Town01">
    <waypoint x="21.48" y="58.98" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="57.81" y="24.84" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
  </route>
  <route id="56" town="Town01">
    <waypoint x="93.57" y="62.89" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="22.76" y="62.49" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
  </route>
  <route id="57" town="Town01">
    <waypoint x="96.29" y="62.89" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="57.79" y="19.67" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
  </route>
  <route id="58" town="Town01">
    <waypoint x="61.29" y="18.93" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="21.75" y="62.48" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
  </route>
  <route id="59" town="Town01">
    <waypoint x="61.31" y="25.05" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="101.46" y="59.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="60" town="Town01">
    <waypoint x="61.20" y="-80.94" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="61.21" y="-0.95" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
  </route>
  <route id="61" town="Town01">
    <waypoint x="61.18" y="-75.09" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="97.85" y="-41.14" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="62" town="Town01">
    <waypoint x="57.70" y="-3.15" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="57.68" y="-75.64" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
  </route>
  <route id="63" town="Town01">
    <waypoint x="57.69" y="-4.43" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="94.05" y="-41.14" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="64" town="Town01">
    <waypoint x="99.13" y="-37.63" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="57.70" y="-80.95" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
  </route>
  <route id="65" town="Town01">
    <waypoint x="100.91" y="-37.63" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="61.22" y="1.35" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
  </route>
  <route id="66" town="Town01">
    <waypoint x="60.70" y="-141.63" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
    <waypoint x="61.15" y="-65.51" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
  </route>
  <route id="67" town="Town01">
    <waypoint x="60.82" y="-132.67" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
    <waypoint x="22.66" y="-97.42" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
  </route>
  <route id="68" town="Town01">
    <waypoint x="57.62" y="-58.91" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="57.30" y="-134.25" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
  </route>
  <route id="69" town="Town01">
    <waypoint x="57.62" y="-57.45" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="23.56" y="-97.41" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
  </route>
  <route id="70" town="Town01">
    <waypoint x="26.11" y="-100.90" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="57.33" y="-132.23" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
  </route>
  <route id="71" town="Town01">
    <waypoint x="17.49" y="-100.95" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="61.14" y="-62.57" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
  </route>
</routes>
