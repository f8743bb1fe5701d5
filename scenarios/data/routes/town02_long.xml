<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town02">
    <waypoint x="17.77" y="-38.99" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-27.93" y="-10.44" z="0.00" pitch="0.0" roll="0.0" yaw="88.7"/>
    <waypoint x="-64.73" y="21.07" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-102.03" y="-23.81" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-72.50" y="-101.49" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-28.19" y="-69.77" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="5.10" y="-42.36" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="42.12" y="-5.37" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="41.71" y="64.97" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="4.80" y="101.70" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-31.30" y="59.39" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-64.73" y="21.07" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-102.03" y="-23.81" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-72.50" y="-101.49" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-28.19" y="-69.77" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="5.10" y="-42.36" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="69.98" y="-42.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="98.05" y="-82.27" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="12.43" y="-97.80" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-28.19" y="-69.77" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-27.67" y="1.27" z="0.00" pitch="0.0" roll="0.0" yaw="88.7"/>
  </route>
  <route id="1" town="Town02">
    <waypoint x="35.46" y="-101.42" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="101.48" y="-75.32" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
    <waypoint x="69.94" y="-38.88" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="5.13" y="-38.86" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-27.93" y="-10.44" z="0.00" pitch="0.0" roll="0.0" yaw="88.7"/>
    <waypoint x="-64.73" y="21.07" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-102.03" y="-23.81" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-72.50" y="-101.49" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-28.19" y="-69.77" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-27.93" y="-10.44" z="0.00" pitch="0.0" roll="0.0" yaw="88.7"/>
    <waypoint x="-27.80" y="59.44" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-66.58" y="101.44" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="-101.99" y="55.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-64.71" y="17.57" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-31.43" y="-10.36" z="0.00" pitch="0.0" roll="0.0" yaw="-91.3"/>
    <waypoint x="-31.69" y="-69.82" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="11.28" y="-101.29" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="99.44" y="-93.10" z="0.00" pitch="0.0" roll="0.0" yaw="60.4"/>
    <waypoint x="101.43" y="-70.64" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
  </route>
  <route id="2" town="Town02">
    <waypoint x="95.56" y="-97.78" z="0.00" pitch="0.0" roll="0.0" yaw="41.3"/>
    <waypoint x="69.94" y="-38.88" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="41.92" y="29.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="4.80" y="101.70" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-31.30" y="59.39" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-64.73" y="21.07" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-97.38" y="89.78" z="0.00" pitch="0.0" roll="0.0" yaw="69.3"/>
    <waypoint x="4.86" y="98.21" z="0.00" pitch="0.0" roll="0.0" yaw="0.9"/>
    <waypoint x="77.16" y="98.46" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="97.95" y="36.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="98.05" y="-82.27" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="12.43" y="-97.80" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-28.19" y="-69.77" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-27.93" y="-10.44" z="0.00" pitch="0.0" roll="0.0" yaw="88.7"/>
    <waypoint x="-27.80" y="59.44" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="4.86" y="98.21" z="0.00" pitch="0.0" roll="0.0" yaw="0.9"/>
    <waypoint x="38.42" y="29.78" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="16.82" y="-38.98" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="11.04" y="-38.92" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
  </route>
  <route id="3" town="Town02">
    <waypoint x="-66.24" y="-97.93" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-98.39" y="-61.65" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="-98.49" y="54.74" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-65.69" y="97.94" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="4.86" y="98.21" z="0.00" pitch="0.0" roll="0.0" yaw="0.9"/>
    <waypoint x="38.42" y="29.78" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="69.98" y="-42.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="98.05" y="-82.27" z="0.00" pitch="0.0" roll="0.0" yaw="-89.4"/>
    <waypoint x="12.43" y="-97.80" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-71.61" y="-97.98" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-98.53" y="-22.88" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="-64.71" y="17.57" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-27.80" y="59.44" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="4.86" y="98.21" z="0.00" pitch="0.0" roll="0.0" yaw="0.9"/>
    <waypoint x="38.42" y="29.78" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="69.98" y="-42.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="101.27" y="-2.18" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="101.65" y="78.27" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="38.21" y="64.95" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="38.62" y="-5.39" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="5.13" y="-38.86" z="0.00" pitch="0.0" roll="0.0" yaw="179.4"/>
    <waypoint x="-27.93" y="-10.44" z="0.00" pitch="0.0" roll="0.0" yaw="88.7"/>
    <waypoint x="-64.73" y="21.07" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-102.03" y="-23.81" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-72.50" y="-101.49" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-28.09" y="-77.17" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
  </route>
  <route id="4" town="Town02">
    <waypoint x="-31.34" y="62.11" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-64.73" y="21.07" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-97.38" y="89.78" z="0.00" pitch="0.0" roll="0.0" yaw="69.3"/>
    <waypoint x="4.86" y="98.21" z="0.00" pitch="0.0" roll="0.0" yaw="0.9"/>
    <waypoint x="77.16" y="98.46" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="97.95" y="36.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="69.94" y="-38.88" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="41.92" y="29.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="4.80" y="101.70" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-31.30" y="59.39" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="-31.43" y="-10.36" z="0.00" pitch="0.0" roll="0.0" yaw="-91.3"/>
    <waypoint x="5.10" y="-42.36" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="42.12" y="-5.37" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="41.71" y="64.97" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="77.16" y="98.46" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="97.95" y="36.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="72.43" y="-38.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="63.55" y="-38.95" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
  </route>
  <route id="5" town="Town02">
    <waypoint x="38.58" y="1.92" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="69.98" y="-42.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="101.27" y="-2.18" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="101.65" y="78.27" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="4.80" y="101.70" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-66.58" y="101.44" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="-101.99" y="55.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-64.71" y="17.57" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-31.43" y="-10.36" z="0.00" pitch="0.0" roll="0.0" yaw="-91.3"/>
    <waypoint x="-31.69" y="-69.82" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="13.34" y="-101.30" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="101.56" y="-83.16" z="0.00" pitch="0.0" roll="0.0" yaw="90.6"/>
    <waypoint x="69.94" y="-38.88" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="41.92" y="29.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="4.80" y="101.70" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-66.58" y="101.44" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="-101.99" y="55.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-64.71" y="17.57" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-27.80" y="59.44" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
    <waypoint x="-66.58" y="101.44" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="-101.99" y="55.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-64.71" y="17.57" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-31.43" y="-10.36" z="0.00" pitch="0.0" roll="0.0" yaw="-91.3"/>
    <waypoint x="5.10" y="-42.36" z="0.00" pitch="0.0" roll="0.0" yaw="-0.6"/>
    <waypoint x="41.99" y="17.56" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="41.91" y="31.07" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
</routes>
