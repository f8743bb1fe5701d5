<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town06">
    <waypoint x="646.57" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="729.83" y="-25.69" z="0.00" pitch="0.0" roll="0.0" yaw="48.5"/>
    <waypoint x="732.86" y="27.92" z="0.00" pitch="0.0" roll="0.0" yaw="129.6"/>
    <waypoint x="642.50" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="567.50" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="470.31" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="377.81" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="267.50" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="192.50" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="96.25" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="2.25" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-68.25" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-154.43" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-246.25" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-257.72" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="1" town="Town06">
    <waypoint x="504.46" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="581.26" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="669.03" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="731.87" y="0.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="668.00" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="572.00" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="476.00" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="380.00" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="268.52" y="46.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="177.71" y="57.19" z="0.00" pitch="0.0" roll="0.0" yaw="159.9"/>
    <waypoint x="152.34" y="150.21" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="98.10" y="201.75" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="2.01" y="201.75" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-51.63" y="150.03" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-52.15" y="66.09" z="0.00" pitch="0.0" roll="0.0" yaw="-99.0"/>
    <waypoint x="-129.42" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-195.36" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="2" town="Town06">
    <waypoint x="461.26" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="385.78" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="329.17" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="245.57" y="46.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="159.62" y="70.76" z="0.00" pitch="0.0" roll="0.0" yaw="125.5"/>
    <waypoint x="121.81" y="122.66" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="26.82" y="122.59" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-51.76" y="91.04" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-132.17" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-229.57" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-326.96" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-424.35" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-521.74" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-619.13" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-732.53" y="28.31" z="0.00" pitch="0.0" roll="0.0" yaw="-131.5"/>
    <waypoint x="-732.53" y="-28.31" z="0.00" pitch="0.0" roll="0.0" yaw="-48.5"/>
    <waypoint x="-646.93" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-558.76" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-525.69" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="3" town="Town06">
    <waypoint x="729.82" y="11.25" z="0.00" pitch="0.0" roll="0.0" yaw="110.8"/>
    <waypoint x="644.00" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="548.00" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="452.00" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="356.00" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="268.52" y="46.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="177.71" y="57.19" z="0.00" pitch="0.0" roll="0.0" yaw="159.9"/>
    <waypoint x="121.81" y="122.66" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="26.82" y="122.59" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-51.76" y="91.04" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-131.64" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-224.77" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-306.25" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="4" town="Town06">
    <waypoint x="108.52" y="198.25" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="148.84" y="149.69" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
    <waypoint x="74.31" y="122.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-20.68" y="122.55" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-52.15" y="66.09" z="0.00" pitch="0.0" roll="0.0" yaw="-99.0"/>
    <waypoint x="-132.17" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-229.57" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-326.96" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-424.35" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-521.74" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-619.13" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-732.53" y="28.31" z="0.00" pitch="0.0" roll="0.0" yaw="-131.5"/>
    <waypoint x="-732.53" y="-28.31" z="0.00" pitch="0.0" roll="0.0" yaw="-48.5"/>
    <waypoint x="-658.62" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="5" town="Town06">
    <waypoint x="-35.00" y="-122.02" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="21.43" y="-121.69" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="52.28" y="-65.62" z="0.00" pitch="0.0" roll="0.0" yaw="78.8"/>
    <waypoint x="131.91" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="227.21" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="322.50" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="417.79" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="513.09" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="602.50" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="668.93" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="738.19" y="-9.56" z="0.00" pitch="0.0" roll="0.0" yaw="76.8"/>
    <waypoint x="738.42" y="8.60" z="0.00" pitch="0.0" roll="0.0" yaw="103.2"/>
    <waypoint x="727.44" y="22.71" z="0.00" pitch="0.0" roll="0.0" yaw="129.7"/>
    <waypoint x="667.50" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="592.50" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="517.50" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="424.06" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="331.56" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="245.57" y="46.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="159.62" y="70.76" z="0.00" pitch="0.0" roll="0.0" yaw="125.5"/>
    <waypoint x="152.34" y="150.05" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="99.56" y="201.75" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="40.32" y="201.75" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="6" town="Town06">
    <waypoint x="40.62" y="122.60" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-20.36" y="122.55" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-52.15" y="66.09" z="0.00" pitch="0.0" roll="0.0" yaw="-99.0"/>
    <waypoint x="-129.17" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-211.07" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-307.26" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-403.45" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-499.64" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-595.83" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-667.98" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-739.37" y="0.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-668.28" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-586.21" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="7" town="Town06">
    <waypoint x="-521.11" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-442.90" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-353.52" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-268.50" y="-46.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-177.50" y="-57.21" z="0.00" pitch="0.0" roll="0.0" yaw="-19.9"/>
    <waypoint x="-121.23" y="-122.54" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-26.50" y="-121.97" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="51.84" y="-90.21" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="132.32" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="230.89" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="329.46" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="428.04" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="524.72" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="620.28" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="729.56" y="-26.01" z="0.00" pitch="0.0" roll="0.0" yaw="48.5"/>
    <waypoint x="737.87" y="-10.77" z="0.00" pitch="0.0" roll="0.0" yaw="74.9"/>
    <waypoint x="734.96" y="6.81" z="0.00" pitch="0.0" roll="0.0" yaw="101.3"/>
    <waypoint x="727.60" y="22.52" z="0.00" pitch="0.0" roll="0.0" yaw="129.7"/>
    <waypoint x="645.15" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="552.20" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="470.87" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="8" town="Town06">
    <waypoint x="-494.51" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-576.46" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-668.75" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-731.54" y="-4.60" z="0.00" pitch="0.0" roll="0.0" yaw="-82.4"/>
    <waypoint x="-726.92" y="-23.33" z="0.00" pitch="0.0" roll="0.0" yaw="-48.5"/>
    <waypoint x="-670.83" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-589.81" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-495.96" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-402.12" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-331.73" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-245.50" y="-46.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-159.34" y="-70.75" z="0.00" pitch="0.0" roll="0.0" yaw="-54.3"/>
    <waypoint x="-151.96" y="-150.26" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-97.63" y="-201.75" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-1.27" y="-201.75" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="51.72" y="-149.06" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="52.28" y="-65.62" z="0.00" pitch="0.0" roll="0.0" yaw="78.8"/>
    <waypoint x="131.39" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="211.13" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="9" town="Town06">
    <waypoint x="-151.93" y="-157.20" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-101.24" y="-201.75" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-3.18" y="-201.75" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="51.72" y="-149.28" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="52.28" y="-65.62" z="0.00" pitch="0.0" roll="0.0" yaw="78.8"/>
    <waypoint x="132.50" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="207.50" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="282.50" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="357.50" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="432.50" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="507.50" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="601.25" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="668.75" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="737.87" y="-10.77" z="0.00" pitch="0.0" roll="0.0" yaw="74.9"/>
    <waypoint x="675.86" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="671.71" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
</routes>
