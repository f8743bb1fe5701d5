<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town01">
    <waypoint x="197.07" y="13.32" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="197.55" y="-79.18" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="186.24" y="-161.91" z="0.00" pitch="0.0" roll="0.0" yaw="-160.2"/>
    <waypoint x="98.61" y="-162.39" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="60.84" y="-131.40" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="22.34" y="-97.42" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-54.33" y="-97.89" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-92.95" y="-132.08" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="-132.25" y="-162.78" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-198.56" y="-128.13" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-199.09" y="0.19" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-198.63" y="89.58" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-175.01" y="163.54" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="-54.69" y="164.38" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="31.83" y="164.00" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
  </route>
  <route id="1" town="Town01">
    <waypoint x="131.59" y="62.95" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="22.95" y="62.49" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-52.00" y="61.78" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-92.22" y="-5.41" z="0.00" pitch="0.0" roll="0.0" yaw="-91.5"/>
    <waypoint x="-164.64" y="-38.08" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-202.44" y="-82.18" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="-180.94" y="-166.59" z="0.00" pitch="0.0" roll="0.0" yaw="-2.9"/>
    <waypoint x="-89.45" y="-132.05" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-15.97" y="-101.16" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="61.16" y="-69.19" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="129.14" y="-41.09" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="200.62" y="-5.09" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="200.94" y="101.26" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="169.81" y="166.88" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="81.88" y="167.28" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-6.04" y="167.67" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-130.09" y="167.57" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-201.87" y="141.08" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-202.21" y="74.84" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
  </route>
  <route id="2" town="Town01">
    <waypoint x="102.05" y="-37.63" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="61.19" y="-5.32" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="22.95" y="62.49" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-52.00" y="61.78" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-87.82" y="130.66" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="-47.27" y="164.35" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="51.63" y="163.91" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="150.54" y="163.47" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="197.47" y="104.05" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="197.03" y="27.17" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="197.55" y="-79.18" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="186.24" y="-161.91" z="0.00" pitch="0.0" roll="0.0" yaw="-160.2"/>
    <waypoint x="98.61" y="-162.39" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="10.03" y="-162.20" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
  </route>
  <route id="3" town="Town01">
    <waypoint x="57.65" y="-65.39" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="57.34" y="-131.35" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="99.14" y="-165.90" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="188.85" y="-164.62" z="0.00" pitch="0.0" roll="0.0" yaw="25.6"/>
    <waypoint x="201.05" y="-79.71" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="200.62" y="-5.09" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="200.94" y="101.26" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="169.81" y="166.88" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="81.88" y="167.28" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-6.04" y="167.67" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-130.81" y="167.56" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-201.89" y="137.47" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-202.35" y="46.26" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-202.44" y="-82.18" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="-180.94" y="-166.59" z="0.00" pitch="0.0" roll="0.0" yaw="-2.9"/>
    <waypoint x="-89.45" y="-132.05" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-89.68" y="-69.53" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-87.88" y="25.93" z="0.00" pitch="0.0" roll="0.0" yaw="88.5"/>
    <waypoint x="-14.49" y="58.64" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="96.67" y="59.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="153.57" y="59.49" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="4" town="Town01">
    <waypoint x="-193.97" y="-156.79" z="0.00" pitch="0.0" roll="0.0" yaw="131.4"/>
    <waypoint x="-198.93" y="-83.07" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-199.09" y="0.19" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-198.63" y="89.58" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-175.01" y="163.54" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="-47.27" y="164.35" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="51.63" y="163.91" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="150.54" y="163.47" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="197.47" y="104.05" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="197.03" y="27.17" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="197.55" y="-79.18" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="186.24" y="-161.91" z="0.00" pitch="0.0" roll="0.0" yaw="-160.2"/>
    <waypoint x="98.61" y="-162.39" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="21.73" y="-162.16" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-53.98" y="-162.39" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-89.45" y="-132.05" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-89.68" y="-69.53" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-87.88" y="25.93" z="0.00" pitch="0.0" roll="0.0" yaw="88.5"/>
    <waypoint x="-14.49" y="58.64" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="57.82" y="26.96" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="57.66" y="-69.20" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="21.02" y="-97.43" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-40.44" y="-97.81" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
  </route>
  <route id="5" town="Town01">
    <waypoint x="8.64" y="62.35" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-50.89" y="61.79" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-87.40" y="95.36" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="-130.81" y="167.56" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-201.89" y="137.47" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-202.35" y="46.26" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-164.61" y="-41.58" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-93.18" y="-69.52" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-54.31" y="-101.39" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="22.36" y="-100.92" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="61.16" y="-69.19" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="61.32" y="26.95" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="129.20" y="59.45" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="197.03" y="27.17" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="197.55" y="-79.18" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="186.24" y="-161.91" z="0.00" pitch="0.0" roll="0.0" yaw="-160.2"/>
    <waypoint x="98.61" y="-162.39" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="21.73" y="-162.16" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-53.98" y="-162.39" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-130.51" y="-162.77" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-198.48" y="-136.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-199.02" y="-72.01" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
  </route>
  <route id="6" town="Town01">
    <waypoint x="162.38" y="59.50" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="197.12" y="-5.10" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="197.55" y="-79.18" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="186.24" y="-161.91" z="0.00" pitch="0.0" roll="0.0" yaw="-160.2"/>
    <waypoint x="98.61" y="-162.39" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="21.73" y="-162.16" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-53.98" y="-162.39" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-132.25" y="-162.78" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-198.56" y="-128.13" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-164.61" y="-41.58" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-88.72" y="-5.51" z="0.00" pitch="0.0" roll="0.0" yaw="88.5"/>
    <waypoint x="-51.97" y="58.28" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="22.99" y="58.99" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="57.69" y="-5.31" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="57.66" y="-69.20" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-12.45" y="-97.64" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-66.40" y="-97.97" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
  </route>
  <route id="7" town="Town01">
    <waypoint x="-93.17" y="-64.51" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-92.95" y="-132.08" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="-53.97" y="-165.89" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="21.74" y="-165.66" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="99.14" y="-165.90" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="188.85" y="-164.62" z="0.00" pitch="0.0" roll="0.0" yaw="25.6"/>
    <waypoint x="201.05" y="-79.71" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="200.62" y="-5.09" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="200.94" y="101.26" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="169.81" y="166.88" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="81.88" y="167.28" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-6.04" y="167.67" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-130.81" y="167.56" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-201.89" y="137.47" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-202.35" y="46.26" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-164.61" y="-41.58" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-88.72" y="-5.51" z="0.00" pitch="0.0" roll="0.0" yaw="88.5"/>
    <waypoint x="-51.97" y="58.28" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="22.99" y="58.99" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="57.69" y="-5.31" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="57.66" y="-69.20" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="20.36" y="-97.43" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-43.08" y="-97.83" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
  </route>
  <route id="8" town="Town01">
    <waypoint x="61.18" y="-74.42" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="129.14" y="-41.09" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="197.55" y="-79.18" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="186.24" y="-161.91" z="0.00" pitch="0.0" roll="0.0" yaw="-160.2"/>
    <waypoint x="98.61" y="-162.39" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="60.84" y="-131.40" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="22.34" y="-97.42" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-54.33" y="-97.89" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-92.95" y="-132.08" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="-132.25" y="-162.78" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-198.56" y="-128.13" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-199.08" y="0.33" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-198.63" y="90.29" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-198.52" y="112.78" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
  </route>
  <route id="9" town="Town01">
    <waypoint x="-89.67" y="-64.31" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-164.64" y="-38.08" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-199.09" y="0.19" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-198.63" y="89.58" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-175.01" y="163.54" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="-47.27" y="164.35" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="51.63" y="163.91" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="150.54" y="163.47" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="197.47" y="104.05" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="163.51" y="63.00" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="94.87" y="62.89" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="57.69" y="-5.31" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="94.58" y="-41.14" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="163.70" y="-41.03" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="197.55" y="-79.18" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="186.24" y="-161.91" z="0.00" pitch="0.0" roll="0.0" yaw="-160.2"/>
    <waypoint x="98.61" y="-162.39" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="60.84" y="-131.40" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="-1.59" y="-97.57" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-15.96" y="-97.66" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
  </route>
</routes>
