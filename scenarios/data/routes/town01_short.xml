<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town01">
    <waypoint x="-148.06" y="-41.43" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-93.18" y="-69.52" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-92.95" y="-132.08" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="-132.60" y="-162.79" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-198.57" y="-126.39" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-198.77" y="-102.71" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
  </route>
  <route id="1" town="Town01">
    <waypoint x="-138.14" y="-41.34" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-93.18" y="-69.52" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-92.95" y="-132.08" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="-129.52" y="-162.77" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-198.44" y="-141.78" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-198.96" y="-79.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
  </route>
  <route id="2" town="Town01">
    <waypoint x="-66.18" y="-101.47" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="23.58" y="-100.91" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="57.34" y="-131.35" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="6.39" y="-162.21" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
  </route>
  <route id="3" town="Town01">
    <waypoint x="-178.40" y="-41.70" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-126.62" y="-41.24" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-87.88" y="25.93" z="0.00" pitch="0.0" roll="0.0" yaw="88.5"/>
    <waypoint x="-47.47" y="58.32" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="22.25" y="58.98" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
  </route>
  <route id="4" town="Town01">
    <waypoint x="-24.01" y="62.04" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-87.40" y="95.36" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="-66.07" y="164.43" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="-60.13" y="164.41" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
  </route>
  <route id="5" town="Town01">
    <waypoint x="-202.64" y="-10.04" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-127.78" y="-41.25" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-93.18" y="-69.52" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-92.95" y="-132.08" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="-132.47" y="-162.79" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-198.57" y="-126.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-198.76" y="-103.44" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
  </route>
  <route id="6" town="Town01">
    <waypoint x="27.92" y="-162.15" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-56.11" y="-162.40" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-89.45" y="-132.05" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-89.68" y="-69.53" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-87.88" y="25.93" z="0.00" pitch="0.0" roll="0.0" yaw="88.5"/>
    <waypoint x="-50.34" y="58.30" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="10.75" y="58.87" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
  </route>
  <route id="7" town="Town01">
    <waypoint x="104.22" y="167.18" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="38.15" y="167.47" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-49.96" y="167.86" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-91.32" y="130.62" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
    <waypoint x="-54.43" y="58.26" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-5.59" y="58.72" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
  </route>
  <route id="8" town="Town01">
    <waypoint x="115.74" y="-41.11" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="200.62" y="-5.09" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="163.51" y="63.00" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="94.87" y="62.89" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="57.69" y="-4.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
  </route>
  <route id="9" town="Town01">
    <waypoint x="57.84" y="32.92" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="94.58" y="-41.14" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="163.70" y="-41.03" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="200.53" y="27.18" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="201.24" y="125.03" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="201.44" y="140.28" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
  </route>
  <route id="10" town="Town01">
    <waypoint x="12.68" y="58.89" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="57.82" y="26.96" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="57.65" y="-65.68" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="57.68" y="-73.90" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
  </route>
  <route id="11" town="Town01">
    <waypoint x="-88.65" y="-3.05" z="0.00" pitch="0.0" roll="0.0" yaw="88.5"/>
    <waypoint x="-51.97" y="58.28" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="22.99" y="58.99" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="94.87" y="59.39" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="163.52" y="59.50" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="201.00" y="106.49" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
  </route>
  <route id="12" town="Town01">
    <waypoint x="8.06" y="-101.01" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="57.34" y="-131.35" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="114.98" y="-166.03" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="127.76" y="-166.14" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
  </route>
  <route id="13" town="Town01">
    <waypoint x="201.13" y="-88.67" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="200.62" y="-5.09" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="200.90" y="98.25" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="184.84" y="166.23" z="0.00" pitch="0.0" roll="0.0" yaw="166.5"/>
    <waypoint x="165.92" y="166.90" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
  </route>
  <route id="14" town="Town01">
    <waypoint x="150.68" y="-41.05" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="197.55" y="-79.18" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="186.24" y="-161.91" z="0.00" pitch="0.0" roll="0.0" yaw="-160.2"/>
    <waypoint x="98.61" y="-162.39" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="22.87" y="-162.16" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="5.09" y="-162.21" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
  </route>
  <route id="15" town="Town01">
    <waypoint x="4.48" y="58.81" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="94.87" y="59.39" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="163.52" y="59.50" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="200.97" y="103.42" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="159.01" y="166.93" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="134.87" y="167.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
  </route>
  <route id="16" town="Town01">
    <waypoint x="86.20" y="59.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="157.06" y="59.49" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="197.12" y="-5.10" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="129.13" y="-37.59" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="61.13" y="-21.27" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
  </route>
  <route id="17" town="Town01">
    <waypoint x="-170.40" y="-38.13" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-199.09" y="0.19" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-198.63" y="89.58" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-175.01" y="163.54" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="-65.33" y="164.43" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-58.67" y="164.40" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
  </route>
  <route id="18" town="Town01">
    <waypoint x="-89.05" y="-17.89" z="0.00" pitch="0.0" roll="0.0" yaw="88.5"/>
    <waypoint x="-87.40" y="95.36" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="-59.97" y="164.41" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-47.94" y="164.35" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
  </route>
  <route id="19" town="Town01">
    <waypoint x="85.17" y="-41.15" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="157.02" y="-41.04" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="200.62" y="-5.09" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="163.51" y="63.00" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="94.87" y="62.89" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="40.14" y="62.65" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
  </route>
  <route id="20" town="Town01">
    <waypoint x="164.75" y="-37.53" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="99.16" y="-37.63" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="61.32" y="26.95" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-3.63" y="62.24" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
  </route>
  <route id="21" town="Town01">
    <waypoint x="175.00" y="-166.54" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="201.39" y="-120.52" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="200.62" y="-5.09" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="163.51" y="63.00" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="94.87" y="62.89" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="1.39" y="62.29" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
  </route>
  <route id="22" town="Town01">
    <waypoint x="-26.10" y="-101.22" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="24.62" y="-100.91" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="57.34" y="-131.35" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="99.14" y="-165.90" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="188.85" y="-164.62" z="0.00" pitch="0.0" roll="0.0" yaw="25.6"/>
    <waypoint x="201.05" y="-79.71" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="152.76" y="-37.55" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
</routes>
