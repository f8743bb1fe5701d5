<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town06">
    <waypoint x="-36.85" y="-198.25" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-98.23" y="-198.25" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-148.42" y="-158.66" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="-112.34" y="-122.48" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-29.46" y="-121.99" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="51.85" y="-87.15" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="67.74" y="-48.04" z="0.00" pitch="0.0" roll="0.0" yaw="19.3"/>
  </route>
  <route id="1" town="Town06">
    <waypoint x="-51.75" y="93.18" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-133.11" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-172.43" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="2" town="Town06">
    <waypoint x="-51.69" y="174.84" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-51.77" y="84.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-123.94" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-127.88" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="3" town="Town06">
    <waypoint x="-674.73" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-728.60" y="-14.06" z="0.00" pitch="0.0" roll="0.0" yaw="-63.6"/>
    <waypoint x="-661.34" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-605.36" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="4" town="Town06">
    <waypoint x="19.73" y="201.75" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-42.38" y="197.84" z="0.00" pitch="0.0" roll="0.0" yaw="-145.8"/>
    <waypoint x="-51.77" y="84.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-139.85" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-219.25" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-278.81" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="5" town="Town06">
    <waypoint x="631.08" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="726.78" y="-23.48" z="0.00" pitch="0.0" roll="0.0" yaw="48.5"/>
    <waypoint x="676.88" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="673.76" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="6" town="Town06">
    <waypoint x="34.32" y="122.59" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-15.84" y="122.55" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-51.77" y="84.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-143.35" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-166.71" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="7" town="Town06">
    <waypoint x="-50.40" y="187.41" z="0.00" pitch="0.0" roll="0.0" yaw="-108.6"/>
    <waypoint x="-51.77" y="84.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-136.67" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-220.03" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="8" town="Town06">
    <waypoint x="-51.68" y="171.35" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-51.77" y="84.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-133.25" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-146.50" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="9" town="Town06">
    <waypoint x="168.62" y="61.89" z="0.00" pitch="0.0" roll="0.0" yaw="145.6"/>
    <waypoint x="112.90" y="122.65" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="29.78" y="122.59" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-51.75" y="93.77" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-51.77" y="84.01" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
  </route>
  <route id="10" town="Town06">
    <waypoint x="-164.33" y="-65.14" z="0.00" pitch="0.0" roll="0.0" yaw="-42.8"/>
    <waypoint x="-112.34" y="-122.48" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-29.46" y="-121.99" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="48.22" y="-155.21" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="28.89" y="-198.25" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="11" town="Town06">
    <waypoint x="329.85" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="259.91" y="46.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="180.45" y="56.33" z="0.00" pitch="0.0" roll="0.0" yaw="164.2"/>
    <waypoint x="110.76" y="122.65" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="87.83" y="122.63" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="12" town="Town06">
    <waypoint x="51.73" y="-168.65" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="51.85" y="-84.06" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="121.64" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="123.27" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="13" town="Town06">
    <waypoint x="40.65" y="-198.95" z="0.00" pitch="0.0" roll="0.0" yaw="28.5"/>
    <waypoint x="51.85" y="-84.06" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="143.82" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="215.29" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="14" town="Town06">
    <waypoint x="605.98" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="657.50" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="735.07" y="-17.90" z="0.00" pitch="0.0" roll="0.0" yaw="63.5"/>
    <waypoint x="655.60" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="558.02" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="484.83" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="15" town="Town06">
    <waypoint x="47.24" y="-193.24" z="0.00" pitch="0.0" roll="0.0" yaw="51.4"/>
    <waypoint x="51.85" y="-84.06" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="135.46" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="181.83" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="16" town="Town06">
    <waypoint x="148.48" y="180.24" z="0.00" pitch="0.0" roll="0.0" yaw="-88.1"/>
    <waypoint x="112.90" y="122.65" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="29.78" y="122.59" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-51.76" y="89.06" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-63.51" y="49.90" z="0.00" pitch="0.0" roll="0.0" yaw="-149.3"/>
  </route>
  <route id="17" town="Town06">
    <waypoint x="-369.06" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-337.50" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-260.59" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-182.95" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-163.54" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
</routes>
