<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town06">
    <waypoint x="-742.60" y="6.69" z="0.00" pitch="0.0" roll="0.0" yaw="-99.4"/>
    <waypoint x="-741.65" y="-11.15" z="0.00" pitch="0.0" roll="0.0" yaw="-74.9"/>
    <waypoint x="-734.17" y="-26.30" z="0.00" pitch="0.0" roll="0.0" yaw="-52.2"/>
    <waypoint x="-705.37" y="-42.50" z="0.00" pitch="0.0" roll="0.0" yaw="-6.9"/>
    <waypoint x="-671.63" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-629.77" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="1" town="Town06">
    <waypoint x="-735.72" y="16.56" z="0.00" pitch="0.0" roll="0.0" yaw="-114.5"/>
    <waypoint x="-739.33" y="-1.91" z="0.00" pitch="0.0" roll="0.0" yaw="-88.1"/>
    <waypoint x="-734.45" y="-19.07" z="0.00" pitch="0.0" roll="0.0" yaw="-61.7"/>
    <waypoint x="-721.66" y="-32.87" z="0.00" pitch="0.0" roll="0.0" yaw="-33.4"/>
    <waypoint x="-704.86" y="-38.83" z="0.00" pitch="0.0" roll="0.0" yaw="-7.4"/>
    <waypoint x="-668.88" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-635.51" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="2" town="Town06">
    <waypoint x="-729.24" y="20.34" z="0.00" pitch="0.0" roll="0.0" yaw="-124.0"/>
    <waypoint x="-735.52" y="2.65" z="0.00" pitch="0.0" roll="0.0" yaw="-93.8"/>
    <waypoint x="-732.36" y="-14.88" z="0.00" pitch="0.0" roll="0.0" yaw="-65.5"/>
    <waypoint x="-721.12" y="-28.69" z="0.00" pitch="0.0" roll="0.0" yaw="-37.2"/>
    <waypoint x="-704.55" y="-35.14" z="0.00" pitch="0.0" roll="0.0" yaw="-7.1"/>
    <waypoint x="-668.68" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-634.73" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="3" town="Town06">
    <waypoint x="-724.05" y="20.92" z="0.00" pitch="0.0" roll="0.0" yaw="-131.5"/>
    <waypoint x="-731.51" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-99.4"/>
    <waypoint x="-729.57" y="-11.89" z="0.00" pitch="0.0" roll="0.0" yaw="-67.4"/>
    <waypoint x="-718.62" y="-25.87" z="0.00" pitch="0.0" roll="0.0" yaw="-35.2"/>
    <waypoint x="-703.84" y="-31.51" z="0.00" pitch="0.0" roll="0.0" yaw="-6.7"/>
    <waypoint x="-670.97" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-625.84" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="4" town="Town06">
    <waypoint x="-363.15" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-332.15" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-301.15" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-270.08" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-245.15" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-220.48" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="5" town="Town06">
    <waypoint x="-372.24" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-338.24" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-304.24" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-270.98" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-225.87" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="6" town="Town06">
    <waypoint x="-364.37" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-333.37" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-302.37" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-270.92" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-225.51" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="7" town="Town06">
    <waypoint x="-377.58" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-340.58" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-304.58" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-268.45" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-233.79" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="8" town="Town06">
    <waypoint x="-365.59" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-331.59" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-313.59" y="-31.96" z="0.00" pitch="0.0" roll="0.0" yaw="-6.6"/>
    <waypoint x="-298.98" y="-40.19" z="0.00" pitch="0.0" roll="0.0" yaw="-38.4"/>
    <waypoint x="-267.53" y="-46.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-230.12" y="-47.05" z="0.00" pitch="0.0" roll="0.0" yaw="-6.0"/>
  </route>
  <route id="9" town="Town06">
    <waypoint x="26.82" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="61.82" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="95.82" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="129.50" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="153.82" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="177.00" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="10" town="Town06">
    <waypoint x="21.90" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="57.90" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="93.90" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="129.77" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="153.90" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="178.63" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="11" town="Town06">
    <waypoint x="29.23" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="63.23" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="96.23" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="129.48" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="153.23" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="176.88" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="12" town="Town06">
    <waypoint x="39.02" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="84.02" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="129.16" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="174.96" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="13" town="Town06">
    <waypoint x="51.85" y="-77.03" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="53.98" y="-60.34" z="0.00" pitch="0.0" roll="0.0" yaw="65.1"/>
    <waypoint x="64.97" y="-49.16" z="0.00" pitch="0.0" roll="0.0" yaw="26.2"/>
    <waypoint x="96.55" y="-45.64" z="0.00" pitch="0.0" roll="0.0" yaw="10.0"/>
    <waypoint x="128.79" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="172.75" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="14" town="Town06">
    <waypoint x="624.99" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="662.99" y="-43.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="700.99" y="-42.90" z="0.00" pitch="0.0" roll="0.0" yaw="3.9"/>
    <waypoint x="719.35" y="-38.55" z="0.00" pitch="0.0" roll="0.0" yaw="26.9"/>
    <waypoint x="733.70" y="-26.91" z="0.00" pitch="0.0" roll="0.0" yaw="52.2"/>
    <waypoint x="742.50" y="7.26" z="0.00" pitch="0.0" roll="0.0" yaw="99.4"/>
  </route>
  <route id="15" town="Town06">
    <waypoint x="640.00" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="672.00" y="-39.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="703.98" y="-38.93" z="0.00" pitch="0.0" roll="0.0" yaw="6.5"/>
    <waypoint x="731.13" y="-24.11" z="0.00" pitch="0.0" roll="0.0" yaw="52.2"/>
    <waypoint x="738.39" y="-8.72" z="0.00" pitch="0.0" roll="0.0" yaw="76.8"/>
    <waypoint x="738.62" y="7.66" z="0.00" pitch="0.0" roll="0.0" yaw="101.3"/>
  </route>
  <route id="16" town="Town06">
    <waypoint x="626.01" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="662.01" y="-35.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="697.01" y="-35.66" z="0.00" pitch="0.0" roll="0.0" yaw="1.5"/>
    <waypoint x="714.61" y="-32.50" z="0.00" pitch="0.0" roll="0.0" yaw="24.3"/>
    <waypoint x="727.83" y="-22.23" z="0.00" pitch="0.0" roll="0.0" yaw="52.2"/>
    <waypoint x="735.61" y="-0.91" z="0.00" pitch="0.0" roll="0.0" yaw="88.1"/>
    <waypoint x="729.24" y="20.35" z="0.00" pitch="0.0" roll="0.0" yaw="124.0"/>
  </route>
  <route id="17" town="Town06">
    <waypoint x="632.51" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="666.51" y="-31.88" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="700.51" y="-31.82" z="0.00" pitch="0.0" roll="0.0" yaw="3.6"/>
    <waypoint x="716.66" y="-27.17" z="0.00" pitch="0.0" roll="0.0" yaw="31.5"/>
    <waypoint x="727.60" y="-15.94" z="0.00" pitch="0.0" roll="0.0" yaw="59.8"/>
    <waypoint x="731.78" y="2.47" z="0.00" pitch="0.0" roll="0.0" yaw="93.8"/>
    <waypoint x="725.44" y="19.20" z="0.00" pitch="0.0" roll="0.0" yaw="127.8"/>
  </route>
  <route id="18" town="Town06">
    <waypoint x="742.94" y="-3.97" z="0.00" pitch="0.0" roll="0.0" yaw="84.3"/>
    <waypoint x="740.86" y="13.78" z="0.00" pitch="0.0" roll="0.0" yaw="108.9"/>
    <waypoint x="733.08" y="27.65" z="0.00" pitch="0.0" roll="0.0" yaw="129.6"/>
    <waypoint x="704.63" y="42.59" z="0.00" pitch="0.0" roll="0.0" yaw="173.9"/>
    <waypoint x="671.15" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="626.89" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="19" town="Town06">
    <waypoint x="736.15" y="-15.60" z="0.00" pitch="0.0" roll="0.0" yaw="67.4"/>
    <waypoint x="739.26" y="2.96" z="0.00" pitch="0.0" roll="0.0" yaw="93.8"/>
    <waypoint x="733.92" y="19.98" z="0.00" pitch="0.0" roll="0.0" yaw="120.2"/>
    <waypoint x="704.81" y="38.84" z="0.00" pitch="0.0" roll="0.0" yaw="172.6"/>
    <waypoint x="670.24" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="645.83" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="621.41" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="20" town="Town06">
    <waypoint x="734.34" y="-9.46" z="0.00" pitch="0.0" roll="0.0" yaw="74.9"/>
    <waypoint x="734.85" y="7.37" z="0.00" pitch="0.0" roll="0.0" yaw="101.3"/>
    <waypoint x="728.19" y="21.77" z="0.00" pitch="0.0" roll="0.0" yaw="127.8"/>
    <waypoint x="700.49" y="35.52" z="0.00" pitch="0.0" roll="0.0" yaw="176.5"/>
    <waypoint x="669.54" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="638.15" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="21" town="Town06">
    <waypoint x="722.05" y="-23.02" z="0.00" pitch="0.0" roll="0.0" yaw="44.7"/>
    <waypoint x="731.17" y="-6.67" z="0.00" pitch="0.0" roll="0.0" yaw="78.7"/>
    <waypoint x="730.23" y="10.10" z="0.00" pitch="0.0" roll="0.0" yaw="108.8"/>
    <waypoint x="720.13" y="24.71" z="0.00" pitch="0.0" roll="0.0" yaw="141.0"/>
    <waypoint x="704.73" y="31.38" z="0.00" pitch="0.0" roll="0.0" yaw="172.0"/>
    <waypoint x="670.11" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="644.76" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="620.65" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="22" town="Town06">
    <waypoint x="366.13" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="334.13" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="302.13" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="271.61" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="229.65" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="23" town="Town06">
    <waypoint x="368.61" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="334.61" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="301.61" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="268.54" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="234.16" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="24" town="Town06">
    <waypoint x="377.67" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="341.67" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="306.67" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="271.44" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="228.63" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="25" town="Town06">
    <waypoint x="369.54" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="335.54" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="301.54" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="268.17" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="232.68" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="26" town="Town06">
    <waypoint x="364.14" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="330.14" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="313.15" y="32.01" z="0.00" pitch="0.0" roll="0.0" yaw="173.4"/>
    <waypoint x="299.41" y="39.84" z="0.00" pitch="0.0" roll="0.0" yaw="141.6"/>
    <waypoint x="268.45" y="46.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="233.79" y="46.88" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
  </route>
  <route id="27" town="Town06">
    <waypoint x="-25.35" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-60.35" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-95.35" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-129.86" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-154.35" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-179.15" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="28" town="Town06">
    <waypoint x="-36.18" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-68.18" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-100.18" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-132.08" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-168.32" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="29" town="Town06">
    <waypoint x="-25.96" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-60.96" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-95.96" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-130.22" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-160.90" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="30" town="Town06">
    <waypoint x="-34.81" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-66.81" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-97.81" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-128.80" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-172.83" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="31" town="Town06">
    <waypoint x="-51.80" y="73.49" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-55.65" y="57.25" z="0.00" pitch="0.0" roll="0.0" yaw="-124.1"/>
    <waypoint x="-68.22" y="47.88" z="0.00" pitch="0.0" roll="0.0" yaw="-163.1"/>
    <waypoint x="-99.98" y="45.00" z="0.00" pitch="0.0" roll="0.0" yaw="-169.4"/>
    <waypoint x="-130.41" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-161.64" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="32" town="Town06">
    <waypoint x="-635.08" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-669.08" y="43.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-703.07" y="42.74" z="0.00" pitch="0.0" roll="0.0" yaw="-174.8"/>
    <waypoint x="-732.13" y="28.76" z="0.00" pitch="0.0" roll="0.0" yaw="-131.5"/>
    <waypoint x="-742.62" y="6.57" z="0.00" pitch="0.0" roll="0.0" yaw="-99.4"/>
    <waypoint x="-739.81" y="-16.56" z="0.00" pitch="0.0" roll="0.0" yaw="-67.4"/>
  </route>
  <route id="33" town="Town06">
    <waypoint x="-633.98" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-667.98" y="39.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-701.97" y="39.12" z="0.00" pitch="0.0" roll="0.0" yaw="-175.2"/>
    <waypoint x="-718.30" y="34.87" z="0.00" pitch="0.0" roll="0.0" yaw="-151.4"/>
    <waypoint x="-730.85" y="24.46" z="0.00" pitch="0.0" roll="0.0" yaw="-127.8"/>
    <waypoint x="-738.93" y="-5.90" z="0.00" pitch="0.0" roll="0.0" yaw="-80.6"/>
  </route>
  <route id="34" town="Town06">
    <waypoint x="-627.36" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-663.36" y="35.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-699.36" y="35.58" z="0.00" pitch="0.0" roll="0.0" yaw="-177.3"/>
    <waypoint x="-717.59" y="30.97" z="0.00" pitch="0.0" roll="0.0" yaw="-150.4"/>
    <waypoint x="-729.68" y="19.70" z="0.00" pitch="0.0" roll="0.0" yaw="-124.0"/>
    <waypoint x="-735.59" y="1.56" z="0.00" pitch="0.0" roll="0.0" yaw="-91.9"/>
    <waypoint x="-732.12" y="-15.40" z="0.00" pitch="0.0" roll="0.0" yaw="-63.5"/>
  </route>
  <route id="35" town="Town06">
    <waypoint x="-629.94" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-663.94" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-697.94" y="31.94" z="0.00" pitch="0.0" roll="0.0" yaw="-178.6"/>
    <waypoint x="-714.43" y="28.44" z="0.00" pitch="0.0" roll="0.0" yaw="-151.6"/>
    <waypoint x="-726.05" y="18.36" z="0.00" pitch="0.0" roll="0.0" yaw="-125.9"/>
    <waypoint x="-731.50" y="-4.88" z="0.00" pitch="0.0" roll="0.0" yaw="-80.6"/>
    <waypoint x="-720.14" y="-24.70" z="0.00" pitch="0.0" roll="0.0" yaw="-39.0"/>
  </route>
  <route id="36" town="Town06">
    <waypoint x="-86.63" y="-118.83" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-130.63" y="-119.09" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-142.48" y="-120.16" z="0.00" pitch="0.0" roll="0.0" yaw="-156.7"/>
    <waypoint x="-150.41" y="-127.52" z="0.00" pitch="0.0" roll="0.0" yaw="-120.3"/>
    <waypoint x="-151.96" y="-148.13" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-151.86" y="-173.23" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-145.04" y="-195.79" z="0.00" pitch="0.0" roll="0.0" yaw="-42.3"/>
  </route>
  <route id="37" town="Town06">
    <waypoint x="-140.89" y="-194.70" z="0.00" pitch="0.0" roll="0.0" yaw="143.4"/>
    <waypoint x="-148.33" y="-180.09" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="-148.39" y="-165.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="-148.52" y="-134.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="-145.14" y="-126.06" z="0.00" pitch="0.0" roll="0.0" yaw="45.3"/>
    <waypoint x="-139.11" y="-122.73" z="0.00" pitch="0.0" roll="0.0" yaw="11.5"/>
    <waypoint x="-124.10" y="-122.55" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-79.25" y="-122.29" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
  </route>
  <route id="38" town="Town06">
    <waypoint x="-177.87" y="-57.08" z="0.00" pitch="0.0" roll="0.0" yaw="-18.5"/>
    <waypoint x="-162.81" y="-66.63" z="0.00" pitch="0.0" roll="0.0" yaw="-45.7"/>
    <waypoint x="-154.37" y="-80.08" z="0.00" pitch="0.0" roll="0.0" yaw="-70.1"/>
    <waypoint x="-150.90" y="-113.61" z="0.00" pitch="0.0" roll="0.0" yaw="-62.8"/>
    <waypoint x="-137.50" y="-122.63" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-121.63" y="-122.54" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-87.33" y="-122.34" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
  </route>
  <route id="39" town="Town06">
    <waypoint x="-172.82" y="-59.22" z="0.00" pitch="0.0" roll="0.0" yaw="-27.1"/>
    <waypoint x="-153.08" y="-84.38" z="0.00" pitch="0.0" roll="0.0" yaw="-77.2"/>
    <waypoint x="-152.13" y="-116.30" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-151.97" y="-147.86" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-151.86" y="-172.30" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-146.15" y="-194.65" z="0.00" pitch="0.0" roll="0.0" yaw="-48.0"/>
  </route>
  <route id="40" town="Town06">
    <waypoint x="-12.74" y="-121.89" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="29.26" y="-121.64" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="40.21" y="-122.03" z="0.00" pitch="0.0" roll="0.0" yaw="-17.3"/>
    <waypoint x="47.76" y="-129.54" z="0.00" pitch="0.0" roll="0.0" yaw="-72.3"/>
    <waypoint x="48.22" y="-149.10" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="47.46" y="-185.27" z="0.00" pitch="0.0" roll="0.0" yaw="-105.7"/>
  </route>
  <route id="41" town="Town06">
    <waypoint x="-23.45" y="-121.96" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="9.55" y="-121.76" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="42.38" y="-120.47" z="0.00" pitch="0.0" roll="0.0" yaw="23.0"/>
    <waypoint x="51.83" y="-107.34" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="51.84" y="-92.10" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="53.65" y="-61.08" z="0.00" pitch="0.0" roll="0.0" yaw="67.4"/>
  </route>
  <route id="42" town="Town06">
    <waypoint x="51.73" y="-180.33" z="0.00" pitch="0.0" roll="0.0" yaw="88.7"/>
    <waypoint x="51.71" y="-138.33" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="50.64" y="-127.49" z="0.00" pitch="0.0" roll="0.0" yaw="113.2"/>
    <waypoint x="44.08" y="-120.12" z="0.00" pitch="0.0" roll="0.0" yaw="149.6"/>
    <waypoint x="24.06" y="-118.17" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-19.12" y="-118.43" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
  </route>
  <route id="43" town="Town06">
    <waypoint x="47.36" y="-193.09" z="0.00" pitch="0.0" roll="0.0" yaw="54.3"/>
    <waypoint x="51.72" y="-159.04" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="51.73" y="-125.04" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="51.84" y="-91.18" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="55.33" y="-57.82" z="0.00" pitch="0.0" roll="0.0" yaw="58.2"/>
  </route>
  <route id="44" town="Town06">
    <waypoint x="91.66" y="119.14" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="134.66" y="119.17" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="145.21" y="121.35" z="0.00" pitch="0.0" roll="0.0" yaw="34.3"/>
    <waypoint x="151.96" y="129.80" z="0.00" pitch="0.0" roll="0.0" yaw="71.7"/>
    <waypoint x="152.34" y="150.22" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="151.08" y="186.18" z="0.00" pitch="0.0" roll="0.0" yaw="106.2"/>
  </route>
  <route id="45" town="Town06">
    <waypoint x="148.45" y="181.14" z="0.00" pitch="0.0" roll="0.0" yaw="-85.2"/>
    <waypoint x="148.96" y="140.14" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="148.06" y="129.30" z="0.00" pitch="0.0" roll="0.0" yaw="-117.7"/>
    <waypoint x="140.67" y="122.96" z="0.00" pitch="0.0" roll="0.0" yaw="-162.2"/>
    <waypoint x="121.23" y="122.66" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="83.86" y="122.63" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="46" town="Town06">
    <waypoint x="167.62" y="62.62" z="0.00" pitch="0.0" roll="0.0" yaw="142.7"/>
    <waypoint x="154.37" y="80.99" z="0.00" pitch="0.0" roll="0.0" yaw="108.4"/>
    <waypoint x="152.52" y="101.77" z="0.00" pitch="0.0" roll="0.0" yaw="89.1"/>
    <waypoint x="151.43" y="113.58" z="0.00" pitch="0.0" roll="0.0" yaw="116.7"/>
    <waypoint x="143.85" y="121.31" z="0.00" pitch="0.0" roll="0.0" yaw="153.0"/>
    <waypoint x="123.29" y="122.66" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="92.11" y="122.64" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="47" town="Town06">
    <waypoint x="169.39" y="61.36" z="0.00" pitch="0.0" roll="0.0" yaw="147.0"/>
    <waypoint x="152.79" y="87.62" z="0.00" pitch="0.0" roll="0.0" yaw="98.4"/>
    <waypoint x="152.67" y="118.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="152.34" y="149.91" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="151.40" y="184.99" z="0.00" pitch="0.0" roll="0.0" yaw="103.3"/>
  </route>
  <route id="48" town="Town06">
    <waypoint x="26.89" y="122.59" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-6.11" y="122.56" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-38.11" y="122.57" z="0.00" pitch="0.0" roll="0.0" yaw="176.1"/>
    <waypoint x="-48.09" y="134.43" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="-48.12" y="149.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="-47.93" y="183.11" z="0.00" pitch="0.0" roll="0.0" yaw="80.0"/>
  </route>
  <route id="49" town="Town06">
    <waypoint x="22.61" y="122.58" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-10.39" y="122.56" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-43.12" y="120.99" z="0.00" pitch="0.0" roll="0.0" yaw="-153.4"/>
    <waypoint x="-51.71" y="107.33" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-51.75" y="91.74" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-55.72" y="57.15" z="0.00" pitch="0.0" roll="0.0" yaw="-124.1"/>
  </route>
  <route id="50" town="Town06">
    <waypoint x="-51.66" y="181.32" z="0.00" pitch="0.0" roll="0.0" yaw="-94.3"/>
    <waypoint x="-51.60" y="139.32" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-50.51" y="128.48" z="0.00" pitch="0.0" roll="0.0" yaw="-66.8"/>
    <waypoint x="-43.97" y="121.10" z="0.00" pitch="0.0" roll="0.0" yaw="-30.5"/>
    <waypoint x="-23.89" y="119.05" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="19.42" y="119.08" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="51" town="Town06">
    <waypoint x="-49.47" y="189.60" z="0.00" pitch="0.0" roll="0.0" yaw="-117.2"/>
    <waypoint x="-51.64" y="156.94" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-51.60" y="124.94" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-51.75" y="92.95" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-53.47" y="61.41" z="0.00" pitch="0.0" roll="0.0" yaw="-112.7"/>
  </route>
</routes>
