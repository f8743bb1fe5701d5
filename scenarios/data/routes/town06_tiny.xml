<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town06">
    <waypoint x="-737.52" y="-21.26" z="0.00" pitch="0.0" roll="0.0" yaw="-59.8"/>
    <waypoint x="-669.94" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-659.89" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="1" town="Town06">
    <waypoint x="-736.54" y="-14.67" z="0.00" pitch="0.0" roll="0.0" yaw="-67.4"/>
    <waypoint x="-671.38" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-662.75" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="2" town="Town06">
    <waypoint x="-734.01" y="-10.58" z="0.00" pitch="0.0" roll="0.0" yaw="-73.0"/>
    <waypoint x="-662.37" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="3" town="Town06">
    <waypoint x="-730.83" y="-8.07" z="0.00" pitch="0.0" roll="0.0" yaw="-74.9"/>
    <waypoint x="-657.92" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="4" town="Town06">
    <waypoint x="-336.57" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-255.24" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="5" town="Town06">
    <waypoint x="-341.12" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-257.94" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="6" town="Town06">
    <waypoint x="-337.19" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-257.75" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="7" town="Town06">
    <waypoint x="-343.79" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-261.89" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="8" town="Town06">
    <waypoint x="-337.80" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-260.06" y="-46.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="9" town="Town06">
    <waypoint x="58.41" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="143.50" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="10" town="Town06">
    <waypoint x="55.95" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="132.16" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="144.32" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="11" town="Town06">
    <waypoint x="59.61" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="143.44" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="12" town="Town06">
    <waypoint x="64.51" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="142.48" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="13" town="Town06">
    <waypoint x="61.69" y="-51.09" z="0.00" pitch="0.0" roll="0.0" yaw="35.3"/>
    <waypoint x="141.37" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="14" town="Town06">
    <waypoint x="657.50" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="732.08" y="-28.81" z="0.00" pitch="0.0" roll="0.0" yaw="48.5"/>
    <waypoint x="737.66" y="-21.01" z="0.00" pitch="0.0" roll="0.0" yaw="61.7"/>
  </route>
  <route id="15" town="Town06">
    <waypoint x="665.00" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="734.53" y="-18.91" z="0.00" pitch="0.0" roll="0.0" yaw="61.7"/>
  </route>
  <route id="16" town="Town06">
    <waypoint x="658.00" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="729.07" y="-20.58" z="0.00" pitch="0.0" roll="0.0" yaw="54.2"/>
    <waypoint x="734.01" y="-10.58" z="0.00" pitch="0.0" roll="0.0" yaw="73.0"/>
  </route>
  <route id="17" town="Town06">
    <waypoint x="661.26" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="730.53" y="-9.13" z="0.00" pitch="0.0" roll="0.0" yaw="73.0"/>
  </route>
  <route id="18" town="Town06">
    <waypoint x="736.83" y="22.44" z="0.00" pitch="0.0" roll="0.0" yaw="122.1"/>
    <waypoint x="658.45" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="19" town="Town06">
    <waypoint x="736.33" y="15.16" z="0.00" pitch="0.0" roll="0.0" yaw="112.6"/>
    <waypoint x="667.85" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="655.71" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="20" town="Town06">
    <waypoint x="731.74" y="16.17" z="0.00" pitch="0.0" roll="0.0" yaw="116.5"/>
    <waypoint x="664.07" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="21" town="Town06">
    <waypoint x="731.17" y="6.65" z="0.00" pitch="0.0" roll="0.0" yaw="101.3"/>
    <waypoint x="667.66" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="655.32" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="22" town="Town06">
    <waypoint x="338.06" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="259.82" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="23" town="Town06">
    <waypoint x="339.31" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="262.08" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="24" town="Town06">
    <waypoint x="343.83" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="259.32" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="25" town="Town06">
    <waypoint x="339.77" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="261.34" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="26" town="Town06">
    <waypoint x="337.07" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="261.89" y="46.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="27" town="Town06">
    <waypoint x="-57.67" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-144.57" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="28" town="Town06">
    <waypoint x="-63.09" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-139.16" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="29" town="Town06">
    <waypoint x="-57.98" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-135.45" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="30" town="Town06">
    <waypoint x="-62.41" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-141.41" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="31" town="Town06">
    <waypoint x="-63.14" y="50.11" z="0.00" pitch="0.0" roll="0.0" yaw="-149.3"/>
    <waypoint x="-135.82" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="32" town="Town06">
    <waypoint x="-662.54" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-733.65" y="26.97" z="0.00" pitch="0.0" roll="0.0" yaw="-129.6"/>
    <waypoint x="-739.78" y="16.64" z="0.00" pitch="0.0" roll="0.0" yaw="-112.6"/>
  </route>
  <route id="33" town="Town06">
    <waypoint x="-661.99" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-734.09" y="19.69" z="0.00" pitch="0.0" roll="0.0" yaw="-120.2"/>
  </route>
  <route id="34" town="Town06">
    <waypoint x="-658.68" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-733.05" y="13.28" z="0.00" pitch="0.0" roll="0.0" yaw="-112.7"/>
  </route>
  <route id="35" town="Town06">
    <waypoint x="-659.97" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-731.41" y="5.41" z="0.00" pitch="0.0" roll="0.0" yaw="-99.4"/>
  </route>
  <route id="36" town="Town06">
    <waypoint x="-114.86" y="-119.00" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-151.90" y="-162.94" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
  </route>
  <route id="37" town="Town06">
    <waypoint x="-148.40" y="-162.65" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="-111.16" y="-122.48" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
  </route>
  <route id="38" town="Town06">
    <waypoint x="-154.39" y="-80.03" z="0.00" pitch="0.0" roll="0.0" yaw="-70.1"/>
    <waypoint x="-115.20" y="-122.50" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
  </route>
  <route id="39" town="Town06">
    <waypoint x="-153.54" y="-82.64" z="0.00" pitch="0.0" roll="0.0" yaw="-74.3"/>
    <waypoint x="-151.91" y="-162.14" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="40" town="Town06">
    <waypoint x="14.98" y="-121.73" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="48.22" y="-156.19" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="41" town="Town06">
    <waypoint x="9.63" y="-121.76" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="51.85" y="-86.68" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="42" town="Town06">
    <waypoint x="51.72" y="-153.67" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="11.79" y="-118.25" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
  </route>
  <route id="43" town="Town06">
    <waypoint x="51.73" y="-160.53" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="51.85" y="-84.85" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="44" town="Town06">
    <waypoint x="117.68" y="119.16" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="152.26" y="157.23" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
  </route>
  <route id="45" town="Town06">
    <waypoint x="148.79" y="154.65" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
    <waypoint x="113.77" y="122.65" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="46" town="Town06">
    <waypoint x="153.10" y="85.76" z="0.00" pitch="0.0" roll="0.0" yaw="101.3"/>
    <waypoint x="117.89" y="122.66" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="47" town="Town06">
    <waypoint x="153.33" y="84.70" z="0.00" pitch="0.0" roll="0.0" yaw="102.7"/>
    <waypoint x="152.26" y="156.62" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
  </route>
  <route id="48" town="Town06">
    <waypoint x="-7.83" y="122.56" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-48.14" y="155.58" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
  </route>
  <route id="49" town="Town06">
    <waypoint x="-9.97" y="122.56" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-51.77" y="84.95" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="50" town="Town06">
    <waypoint x="-51.64" y="154.67" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-11.57" y="119.06" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="51" town="Town06">
    <waypoint x="-51.65" y="158.98" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-51.76" y="87.37" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
  </route>
</routes>
