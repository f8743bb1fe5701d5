<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town06">
    <waypoint x="646.57" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="732.61" y="-22.05" z="0.00" pitch="0.0" roll="0.0" yaw="56.0"/>
    <waypoint x="732.86" y="27.92" z="0.00" pitch="0.0" roll="0.0" yaw="129.6"/>
    <waypoint x="658.12" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="570.62" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="481.88" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="389.38" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="259.17" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="175.83" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="84.50" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-9.50" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-142.95" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-234.77" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-257.72" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="1" town="Town06">
    <waypoint x="504.46" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="570.29" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="658.06" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="728.60" y="-14.06" z="0.00" pitch="0.0" roll="0.0" yaw="63.6"/>
    <waypoint x="657.50" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="567.50" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="477.50" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="387.50" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="259.91" y="46.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="180.45" y="56.33" z="0.00" pitch="0.0" roll="0.0" yaw="164.2"/>
    <waypoint x="152.22" y="160.51" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="94.67" y="201.75" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="5.44" y="201.75" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-51.65" y="160.33" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-51.77" y="84.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-138.84" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-195.36" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="2" town="Town06">
    <waypoint x="461.26" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="396.57" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="333.75" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="259.91" y="46.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="180.45" y="56.33" z="0.00" pitch="0.0" roll="0.0" yaw="164.2"/>
    <waypoint x="112.90" y="122.65" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="29.78" y="122.59" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-51.77" y="84.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-143.33" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-236.67" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-330.00" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-423.33" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-516.67" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-610.00" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-738.30" y="19.82" z="0.00" pitch="0.0" roll="0.0" yaw="-116.4"/>
    <waypoint x="-660.71" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-583.56" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-525.69" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="3" town="Town06">
    <waypoint x="729.82" y="11.25" z="0.00" pitch="0.0" roll="0.0" yaw="110.8"/>
    <waypoint x="657.50" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="567.50" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="477.50" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="387.50" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="259.91" y="46.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="180.45" y="56.33" z="0.00" pitch="0.0" roll="0.0" yaw="164.2"/>
    <waypoint x="112.90" y="122.65" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="29.78" y="122.59" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-51.77" y="84.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-143.28" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-236.41" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-306.25" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="4" town="Town06">
    <waypoint x="108.52" y="198.25" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="148.71" y="161.21" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="112.90" y="122.65" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="29.78" y="122.59" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-51.77" y="84.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-143.33" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-236.67" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-330.00" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-423.33" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-516.67" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-610.00" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-738.30" y="19.82" z="0.00" pitch="0.0" roll="0.0" yaw="-116.4"/>
    <waypoint x="-669.31" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-658.62" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="5" town="Town06">
    <waypoint x="113.39" y="198.25" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="148.72" y="160.00" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
    <waypoint x="112.90" y="122.65" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="29.78" y="122.59" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-51.77" y="84.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-143.33" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-236.67" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-330.00" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-423.33" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-516.67" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-610.00" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-738.30" y="19.82" z="0.00" pitch="0.0" roll="0.0" yaw="-116.4"/>
    <waypoint x="-657.50" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-567.50" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-477.50" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-387.50" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-257.25" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-166.27" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-143.53" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="6" town="Town06">
    <waypoint x="40.62" y="122.60" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-14.26" y="122.55" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-51.77" y="84.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-133.75" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-197.95" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-289.77" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-381.59" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-473.41" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-565.23" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-657.05" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-735.07" y="17.90" z="0.00" pitch="0.0" roll="0.0" yaw="-116.5"/>
    <waypoint x="-656.55" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-586.21" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="7" town="Town06">
    <waypoint x="-521.11" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-460.78" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-380.33" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-259.87" y="-46.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-180.25" y="-56.36" z="0.00" pitch="0.0" roll="0.0" yaw="-15.6"/>
    <waypoint x="-112.34" y="-122.48" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-29.46" y="-121.99" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="51.85" y="-84.06" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="144.64" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="243.21" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="341.79" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="440.36" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="529.50" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="615.50" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="734.56" y="-18.85" z="0.00" pitch="0.0" roll="0.0" yaw="61.7"/>
    <waypoint x="659.09" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="575.44" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="491.78" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="470.87" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="8" town="Town06">
    <waypoint x="602.23" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="660.56" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="729.81" y="-19.51" z="0.00" pitch="0.0" roll="0.0" yaw="56.0"/>
    <waypoint x="657.50" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="567.50" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="477.50" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="387.50" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="259.91" y="46.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="180.45" y="56.33" z="0.00" pitch="0.0" roll="0.0" yaw="164.2"/>
    <waypoint x="152.22" y="160.51" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="94.67" y="201.75" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="5.44" y="201.75" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-51.65" y="160.33" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-51.77" y="84.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-144.74" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-243.72" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-317.96" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="9" town="Town06">
    <waypoint x="-151.93" y="-157.20" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-113.50" y="-201.75" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-15.44" y="-201.75" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="51.73" y="-161.53" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="51.85" y="-84.06" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="143.61" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="238.06" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="332.50" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="426.94" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="521.39" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="612.50" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="734.56" y="-18.85" z="0.00" pitch="0.0" roll="0.0" yaw="61.7"/>
    <waypoint x="675.86" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="671.71" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
</routes>
