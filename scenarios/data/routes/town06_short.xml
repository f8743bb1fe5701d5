<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town06">
    <waypoint x="-36.85" y="-198.25" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-77.85" y="-198.25" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-118.70" y="-198.25" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-136.70" y="-197.01" z="0.00" pitch="0.0" roll="0.0" yaw="157.7"/>
    <waypoint x="-147.92" y="-183.87" z="0.00" pitch="0.0" roll="0.0" yaw="103.3"/>
    <waypoint x="-148.46" y="-149.89" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="-148.51" y="-132.90" z="0.00" pitch="0.0" roll="0.0" yaw="86.3"/>
    <waypoint x="-137.91" y="-122.64" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-105.91" y="-122.45" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-73.86" y="-122.26" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-41.92" y="-122.07" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-9.92" y="-121.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="20.87" y="-121.69" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="37.08" y="-121.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="50.04" y="-113.46" z="0.00" pitch="0.0" roll="0.0" yaw="59.2"/>
    <waypoint x="51.85" y="-81.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="59.03" y="-53.27" z="0.00" pitch="0.0" roll="0.0" yaw="44.5"/>
    <waypoint x="67.74" y="-48.04" z="0.00" pitch="0.0" roll="0.0" yaw="19.3"/>
  </route>
  <route id="1" town="Town06">
    <waypoint x="-734.95" y="6.86" z="0.00" pitch="0.0" roll="0.0" yaw="-101.3"/>
    <waypoint x="-732.65" y="-14.25" z="0.00" pitch="0.0" roll="0.0" yaw="-67.3"/>
    <waypoint x="-729.55" y="-19.88" z="0.00" pitch="0.0" roll="0.0" yaw="-56.0"/>
    <waypoint x="-725.50" y="-19.12" z="0.00" pitch="0.0" roll="0.0" yaw="-52.2"/>
    <waypoint x="-714.06" y="-28.61" z="0.00" pitch="0.0" roll="0.0" yaw="-26.1"/>
    <waypoint x="-699.53" y="-31.87" z="0.00" pitch="0.0" roll="0.0" yaw="-2.8"/>
    <waypoint x="-670.25" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-636.53" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-602.02" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="2" town="Town06">
    <waypoint x="-51.69" y="174.84" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-51.58" y="132.84" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-51.76" y="91.04" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-56.60" y="55.90" z="0.00" pitch="0.0" roll="0.0" yaw="-128.7"/>
    <waypoint x="-71.78" y="47.10" z="0.00" pitch="0.0" roll="0.0" yaw="-172.2"/>
    <waypoint x="-88.77" y="46.71" z="0.00" pitch="0.0" roll="0.0" yaw="-175.7"/>
    <waypoint x="-123.94" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-127.88" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="3" town="Town06">
    <waypoint x="-674.73" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-712.42" y="29.36" z="0.00" pitch="0.0" roll="0.0" yaw="-158.3"/>
    <waypoint x="-726.76" y="17.32" z="0.00" pitch="0.0" roll="0.0" yaw="-122.1"/>
    <waypoint x="-731.87" y="0.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-725.39" y="-19.27" z="0.00" pitch="0.0" roll="0.0" yaw="-52.2"/>
    <waypoint x="-708.26" y="-30.70" z="0.00" pitch="0.0" roll="0.0" yaw="-13.9"/>
    <waypoint x="-667.56" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-636.35" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-605.36" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="4" town="Town06">
    <waypoint x="19.73" y="201.75" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-12.27" y="201.75" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-42.45" y="197.79" z="0.00" pitch="0.0" roll="0.0" yaw="-145.8"/>
    <waypoint x="-51.67" y="169.48" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-51.58" y="129.84" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-51.76" y="91.04" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-58.58" y="53.65" z="0.00" pitch="0.0" roll="0.0" yaw="-135.5"/>
    <waypoint x="-94.72" y="45.95" z="0.00" pitch="0.0" roll="0.0" yaw="-170.5"/>
    <waypoint x="-131.34" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-162.49" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-192.49" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-222.09" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-250.49" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-278.81" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="5" town="Town06">
    <waypoint x="631.08" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="674.08" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="676.00" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="702.99" y="-35.32" z="0.00" pitch="0.0" roll="0.0" yaw="6.1"/>
    <waypoint x="716.40" y="-31.63" z="0.00" pitch="0.0" roll="0.0" yaw="28.5"/>
    <waypoint x="726.78" y="-23.48" z="0.00" pitch="0.0" roll="0.0" yaw="48.5"/>
    <waypoint x="730.71" y="-18.04" z="0.00" pitch="0.0" roll="0.0" yaw="59.8"/>
    <waypoint x="728.28" y="-14.70" z="0.00" pitch="0.0" roll="0.0" yaw="61.7"/>
    <waypoint x="731.70" y="-3.27" z="0.00" pitch="0.0" roll="0.0" yaw="84.3"/>
    <waypoint x="730.94" y="7.65" z="0.00" pitch="0.0" roll="0.0" yaw="103.2"/>
    <waypoint x="718.99" y="25.60" z="0.00" pitch="0.0" roll="0.0" yaw="142.9"/>
    <waypoint x="698.32" y="31.92" z="0.00" pitch="0.0" roll="0.0" yaw="177.9"/>
    <waypoint x="676.88" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="673.76" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="6" town="Town06">
    <waypoint x="34.32" y="122.59" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="5.32" y="122.57" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-21.41" y="122.55" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-42.49" y="121.31" z="0.00" pitch="0.0" roll="0.0" yaw="-153.4"/>
    <waypoint x="-51.72" y="105.04" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-52.15" y="66.09" z="0.00" pitch="0.0" roll="0.0" yaw="-99.0"/>
    <waypoint x="-65.83" y="48.75" z="0.00" pitch="0.0" roll="0.0" yaw="-156.1"/>
    <waypoint x="-87.57" y="46.80" z="0.00" pitch="0.0" roll="0.0" yaw="-176.8"/>
    <waypoint x="-131.68" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-166.71" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="7" town="Town06">
    <waypoint x="-50.40" y="187.41" z="0.00" pitch="0.0" roll="0.0" yaw="-108.6"/>
    <waypoint x="-51.64" y="154.56" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-51.62" y="122.56" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-51.76" y="91.04" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-58.08" y="54.17" z="0.00" pitch="0.0" roll="0.0" yaw="-133.3"/>
    <waypoint x="-93.02" y="46.22" z="0.00" pitch="0.0" roll="0.0" yaw="-171.5"/>
    <waypoint x="-130.00" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-169.77" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-210.03" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-220.03" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="8" town="Town06">
    <waypoint x="-51.68" y="171.35" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-51.58" y="130.35" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-51.76" y="91.04" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-56.91" y="55.52" z="0.00" pitch="0.0" roll="0.0" yaw="-128.7"/>
    <waypoint x="-91.24" y="46.46" z="0.00" pitch="0.0" roll="0.0" yaw="-172.9"/>
    <waypoint x="-126.62" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-146.50" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="9" town="Town06">
    <waypoint x="168.62" y="61.89" z="0.00" pitch="0.0" roll="0.0" yaw="145.6"/>
    <waypoint x="152.80" y="87.56" z="0.00" pitch="0.0" roll="0.0" yaw="98.4"/>
    <waypoint x="149.41" y="116.75" z="0.00" pitch="0.0" roll="0.0" yaw="130.3"/>
    <waypoint x="121.81" y="122.66" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="89.32" y="122.64" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="58.32" y="122.61" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="26.82" y="122.59" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-6.68" y="122.56" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-40.63" y="122.04" z="0.00" pitch="0.0" roll="0.0" yaw="-161.5"/>
    <waypoint x="-51.57" y="110.03" z="0.00" pitch="0.0" roll="0.0" yaw="-99.1"/>
    <waypoint x="-51.75" y="93.77" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-51.77" y="84.01" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
  </route>
  <route id="10" town="Town06">
    <waypoint x="-164.33" y="-65.14" z="0.00" pitch="0.0" roll="0.0" yaw="-42.8"/>
    <waypoint x="-153.23" y="-83.78" z="0.00" pitch="0.0" roll="0.0" yaw="-75.7"/>
    <waypoint x="-152.11" y="-104.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-149.98" y="-115.24" z="0.00" pitch="0.0" roll="0.0" yaw="-55.7"/>
    <waypoint x="-141.55" y="-122.02" z="0.00" pitch="0.0" roll="0.0" yaw="-18.4"/>
    <waypoint x="-121.23" y="-122.54" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-89.63" y="-122.35" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-57.63" y="-122.16" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-26.50" y="-121.97" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="6.37" y="-121.78" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="39.36" y="-121.79" z="0.00" pitch="0.0" roll="0.0" yaw="-10.9"/>
    <waypoint x="48.21" y="-134.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="48.22" y="-149.14" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="48.24" y="-179.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="42.70" y="-193.09" z="0.00" pitch="0.0" roll="0.0" yaw="-137.1"/>
    <waypoint x="28.89" y="-198.25" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="11" town="Town06">
    <waypoint x="-665.39" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-707.33" y="34.70" z="0.00" pitch="0.0" roll="0.0" yaw="-169.3"/>
    <waypoint x="-726.19" y="24.14" z="0.00" pitch="0.0" roll="0.0" yaw="-133.4"/>
    <waypoint x="-734.95" y="6.85" z="0.00" pitch="0.0" roll="0.0" yaw="-101.3"/>
    <waypoint x="-735.59" y="-1.47" z="0.00" pitch="0.0" roll="0.0" yaw="-88.1"/>
    <waypoint x="-731.77" y="-2.61" z="0.00" pitch="0.0" roll="0.0" yaw="-86.2"/>
    <waypoint x="-724.19" y="-20.76" z="0.00" pitch="0.0" roll="0.0" yaw="-48.5"/>
    <waypoint x="-707.36" y="-30.91" z="0.00" pitch="0.0" roll="0.0" yaw="-12.3"/>
    <waypoint x="-669.06" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-625.43" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-581.53" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-548.70" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="12" town="Town06">
    <waypoint x="51.74" y="-178.61" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="51.71" y="-133.61" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="51.84" y="-90.21" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="58.10" y="-54.21" z="0.00" pitch="0.0" roll="0.0" yaw="46.8"/>
    <waypoint x="94.01" y="-46.07" z="0.00" pitch="0.0" roll="0.0" yaw="9.1"/>
    <waypoint x="130.57" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="167.77" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="204.59" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="13" town="Town06">
    <waypoint x="44.96" y="122.60" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="9.96" y="122.57" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-22.87" y="122.55" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-42.81" y="121.15" z="0.00" pitch="0.0" roll="0.0" yaw="-153.4"/>
    <waypoint x="-51.72" y="104.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-52.15" y="66.09" z="0.00" pitch="0.0" roll="0.0" yaw="-99.0"/>
    <waypoint x="-65.24" y="49.01" z="0.00" pitch="0.0" roll="0.0" yaw="-156.1"/>
    <waypoint x="-85.93" y="46.86" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-127.60" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-135.21" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="14" town="Town06">
    <waypoint x="14.86" y="-201.75" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="35.79" y="-200.96" z="0.00" pitch="0.0" roll="0.0" yaw="14.2"/>
    <waypoint x="50.17" y="-188.09" z="0.00" pitch="0.0" roll="0.0" yaw="68.6"/>
    <waypoint x="51.72" y="-148.55" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="51.83" y="-106.29" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="52.28" y="-65.62" z="0.00" pitch="0.0" roll="0.0" yaw="78.8"/>
    <waypoint x="66.57" y="-48.46" z="0.00" pitch="0.0" roll="0.0" yaw="21.7"/>
    <waypoint x="88.37" y="-46.74" z="0.00" pitch="0.0" roll="0.0" yaw="4.3"/>
    <waypoint x="130.84" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="158.09" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="185.05" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="15" town="Town06">
    <waypoint x="559.14" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="600.14" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="640.24" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="674.14" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="676.00" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="706.96" y="-38.53" z="0.00" pitch="0.0" roll="0.0" yaw="9.6"/>
    <waypoint x="731.83" y="-23.17" z="0.00" pitch="0.0" roll="0.0" yaw="54.2"/>
    <waypoint x="736.47" y="14.83" z="0.00" pitch="0.0" roll="0.0" yaw="112.6"/>
    <waypoint x="723.86" y="31.31" z="0.00" pitch="0.0" roll="0.0" yaw="142.9"/>
    <waypoint x="706.55" y="38.60" z="0.00" pitch="0.0" roll="0.0" yaw="171.5"/>
    <waypoint x="667.75" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="634.59" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="601.59" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="569.71" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="557.45" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="16" town="Town06">
    <waypoint x="42.39" y="201.75" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-1.61" y="201.75" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-43.22" y="197.23" z="0.00" pitch="0.0" roll="0.0" yaw="-143.0"/>
    <waypoint x="-51.69" y="180.50" z="0.00" pitch="0.0" roll="0.0" yaw="-91.4"/>
    <waypoint x="-51.66" y="162.50" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-51.60" y="126.50" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-51.76" y="91.04" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-57.45" y="54.87" z="0.00" pitch="0.0" roll="0.0" yaw="-131.0"/>
    <waypoint x="-93.08" y="46.21" z="0.00" pitch="0.0" roll="0.0" yaw="-171.5"/>
    <waypoint x="-129.56" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-158.24" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="17" town="Town06">
    <waypoint x="-555.08" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-599.08" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-642.53" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-685.08" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-725.08" y="30.35" z="0.00" pitch="0.0" roll="0.0" yaw="-140.9"/>
    <waypoint x="-726.54" y="29.08" z="0.00" pitch="0.0" roll="0.0" yaw="-137.2"/>
    <waypoint x="-730.22" y="30.76" z="0.00" pitch="0.0" roll="0.0" yaw="-135.3"/>
    <waypoint x="-735.69" y="24.20" z="0.00" pitch="0.0" roll="0.0" yaw="-124.0"/>
    <waypoint x="-742.62" y="6.56" z="0.00" pitch="0.0" roll="0.0" yaw="-99.4"/>
    <waypoint x="-732.04" y="-28.86" z="0.00" pitch="0.0" roll="0.0" yaw="-48.5"/>
    <waypoint x="-714.67" y="-40.49" z="0.00" pitch="0.0" roll="0.0" yaw="-18.6"/>
    <waypoint x="-695.92" y="-43.11" z="0.00" pitch="0.0" roll="0.0" yaw="-1.3"/>
    <waypoint x="-656.46" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-648.62" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
</routes>
