<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town06">
    <waypoint x="-36.85" y="-198.25" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-118.70" y="-198.25" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-148.46" y="-149.89" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="-73.86" y="-122.26" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="20.87" y="-121.69" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="59.03" y="-53.27" z="0.00" pitch="0.0" roll="0.0" yaw="44.5"/>
    <waypoint x="67.74" y="-48.04" z="0.00" pitch="0.0" roll="0.0" yaw="19.3"/>
  </route>
  <route id="1" town="Town06">
    <waypoint x="-734.95" y="6.86" z="0.00" pitch="0.0" roll="0.0" yaw="-101.3"/>
    <waypoint x="-732.65" y="-14.25" z="0.00" pitch="0.0" roll="0.0" yaw="-67.3"/>
    <waypoint x="-670.25" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-602.02" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="2" town="Town06">
    <waypoint x="-51.69" y="174.84" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-51.76" y="91.04" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-123.94" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-127.88" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="3" town="Town06">
    <waypoint x="-674.73" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-731.87" y="0.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-667.56" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-605.36" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="4" town="Town06">
    <waypoint x="19.73" y="201.75" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-51.67" y="169.48" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-51.76" y="91.04" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-131.34" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-222.09" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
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
    <waypoint x="-21.41" y="122.55" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-52.15" y="66.09" z="0.00" pitch="0.0" roll="0.0" yaw="-99.0"/>
    <waypoint x="-131.68" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-166.71" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="7" town="Town06">
    <waypoint x="-50.40" y="187.41" z="0.00" pitch="0.0" roll="0.0" yaw="-108.6"/>
    <waypoint x="-51.76" y="91.04" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-130.00" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-210.03" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-220.03" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="8" town="Town06">
    <waypoint x="-51.68" y="171.35" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-51.76" y="91.04" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-126.62" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-146.50" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="9" town="Town06">
    <waypoint x="168.62" y="61.89" z="0.00" pitch="0.0" roll="0.0" yaw="145.6"/>
    <waypoint x="121.81" y="122.66" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="26.82" y="122.59" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-51.75" y="93.77" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-51.77" y="84.01" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
  </route>
  <route id="10" town="Town06">
    <waypoint x="-164.33" y="-65.14" z="0.00" pitch="0.0" roll="0.0" yaw="-42.8"/>
    <waypoint x="-121.23" y="-122.54" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-26.50" y="-121.97" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="48.22" y="-149.14" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="28.89" y="-198.25" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="11" town="Town06">
    <waypoint x="-665.39" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-734.95" y="6.85" z="0.00" pitch="0.0" roll="0.0" yaw="-101.3"/>
    <waypoint x="-669.06" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-581.53" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-548.70" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="12" town="Town06">
    <waypoint x="51.74" y="-178.61" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="51.84" y="-90.21" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="130.57" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="204.59" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="13" town="Town06">
    <waypoint x="44.96" y="122.60" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-22.87" y="122.55" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-52.15" y="66.09" z="0.00" pitch="0.0" roll="0.0" yaw="-99.0"/>
    <waypoint x="-127.60" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-135.21" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="14" town="Town06">
    <waypoint x="14.86" y="-201.75" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="51.72" y="-148.55" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="52.28" y="-65.62" z="0.00" pitch="0.0" roll="0.0" yaw="78.8"/>
    <waypoint x="130.84" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="185.05" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="15" town="Town06">
    <waypoint x="559.14" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="640.24" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="731.83" y="-23.17" z="0.00" pitch="0.0" roll="0.0" yaw="54.2"/>
    <waypoint x="667.75" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="569.71" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="557.45" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="16" town="Town06">
    <waypoint x="42.39" y="201.75" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-43.22" y="197.23" z="0.00" pitch="0.0" roll="0.0" yaw="-143.0"/>
    <waypoint x="-51.76" y="91.04" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-129.56" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-158.24" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="17" town="Town06">
    <waypoint x="-555.08" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-642.53" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-725.08" y="30.35" z="0.00" pitch="0.0" roll="0.0" yaw="-140.9"/>
    <waypoint x="-735.69" y="24.20" z="0.00" pitch="0.0" roll="0.0" yaw="-124.0"/>
    <waypoint x="-742.62" y="6.56" z="0.00" pitch="0.0" roll="0.0" yaw="-99.4"/>
    <waypoint x="-732.04" y="-28.86" z="0.00" pitch="0.0" roll="0.0" yaw="-48.5"/>
    <waypoint x="-656.46" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-648.62" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
</routes>
