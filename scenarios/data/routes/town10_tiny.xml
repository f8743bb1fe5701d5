<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town10">
    <waypoint x="-24.25" y="-148.17" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-67.25" y="-148.01" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-78.24" y="-147.79" z="0.00" pitch="0.0" roll="0.0" yaw="169.1"/>
    <waypoint x="-86.60" y="-141.14" z="0.00" pitch="0.0" roll="0.0" yaw="116.6"/>
    <waypoint x="-87.70" y="-121.17" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="-87.44" y="-89.64" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
  </route>
  <route id="1" town="Town10">
    <waypoint x="-21.29" y="-148.19" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-54.29" y="-148.06" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-87.29" y="-147.94" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-119.84" y="-148.03" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-156.19" y="-147.29" z="0.00" pitch="0.0" roll="0.0" yaw="164.1"/>
  </route>
  <route id="2" town="Town10">
    <waypoint x="-90.91" y="-86.41" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="-91.28" y="-131.41" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="-89.42" y="-143.05" z="0.00" pitch="0.0" roll="0.0" yaw="-60.8"/>
    <waypoint x="-81.41" y="-150.36" z="0.00" pitch="0.0" roll="0.0" yaw="-22.5"/>
    <waypoint x="-60.92" y="-151.53" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="-28.59" y="-151.66" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
  </route>
  <route id="3" town="Town10">
    <waypoint x="-90.83" y="-77.39" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="-91.09" y="-108.39" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="-91.54" y="-138.37" z="0.00" pitch="0.0" roll="0.0" yaw="-101.0"/>
    <waypoint x="-103.02" y="-147.97" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-117.32" y="-148.02" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-141.02" y="-148.12" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-164.34" y="-143.14" z="0.00" pitch="0.0" roll="0.0" yaw="141.3"/>
  </route>
  <route id="4" town="Town10">
    <waypoint x="-155.80" y="-151.00" z="0.00" pitch="0.0" roll="0.0" yaw="-13.6"/>
    <waypoint x="-124.85" y="-151.55" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-94.57" y="-148.35" z="0.00" pitch="0.0" roll="0.0" yaw="36.0"/>
    <waypoint x="-87.81" y="-134.60" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="-87.70" y="-120.76" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="-87.42" y="-87.99" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
  </route>
  <route id="5" town="Town10">
    <waypoint x="-66.01" y="-151.51" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="-33.01" y="-151.64" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="0.99" y="-151.73" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="32.93" y="-151.55" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="66.58" y="-151.33" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
  </route>
  <route id="6" town="Town10">
    <waypoint x="-62.65" y="-151.52" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="-31.65" y="-151.64" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="-16.65" y="-151.70" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
    <waypoint x="-3.52" y="-145.35" z="0.00" pitch="0.0" roll="0.0" yaw="46.3"/>
    <waypoint x="1.78" y="-116.77" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="1.60" y="-81.54" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="7" town="Town10">
    <waypoint x="73.21" y="-147.79" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="37.21" y="-148.03" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="2.21" y="-148.22" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-32.60" y="-148.14" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-66.53" y="-148.01" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
  </route>
  <route id="8" town="Town10">
    <waypoint x="71.98" y="-147.80" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="40.98" y="-148.00" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="11.47" y="-146.13" z="0.00" pitch="0.0" roll="0.0" yaw="143.3"/>
    <waypoint x="5.36" y="-131.93" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="5.29" y="-117.52" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="5.11" y="-84.59" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="9" town="Town10">
    <waypoint x="-5.46" y="-70.25" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-5.29" y="-103.25" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-5.24" y="-135.24" z="0.00" pitch="0.0" roll="0.0" yaw="-96.3"/>
    <waypoint x="-14.96" y="-148.06" z="0.00" pitch="0.0" roll="0.0" yaw="-168.2"/>
    <waypoint x="-29.68" y="-148.15" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-71.68" y="-147.99" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
  </route>
  <route id="10" town="Town10">
    <waypoint x="-1.89" y="-84.88" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-1.65" y="-129.88" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="8.52" y="-149.13" z="0.00" pitch="0.0" roll="0.0" yaw="-30.0"/>
    <waypoint x="30.30" y="-151.57" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="73.23" y="-151.29" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
  </route>
  <route id="11" town="Town10">
    <waypoint x="88.51" y="-83.25" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="88.49" y="-125.25" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="83.72" y="-145.66" z="0.00" pitch="0.0" roll="0.0" yaw="-141.2"/>
    <waypoint x="64.62" y="-147.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="21.69" y="-148.13" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
  </route>
  <route id="12" town="Town10">
    <waypoint x="88.50" y="-91.25" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="88.48" y="-133.25" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="90.56" y="-143.83" z="0.00" pitch="0.0" roll="0.0" yaw="-56.2"/>
    <waypoint x="98.00" y="-150.30" z="0.00" pitch="0.0" roll="0.0" yaw="-23.3"/>
    <waypoint x="117.71" y="-151.36" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="149.20" y="-151.58" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
  </route>
  <route id="13" town="Town10">
    <waypoint x="162.78" y="-144.36" z="0.00" pitch="0.0" roll="0.0" yaw="-146.9"/>
    <waypoint x="129.50" y="-147.94" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="96.50" y="-147.73" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="64.62" y="-147.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="21.69" y="-148.13" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
  </route>
  <route id="14" town="Town10">
    <waypoint x="-111.38" y="-47.34" z="0.00" pitch="0.0" roll="0.0" yaw="-178.5"/>
    <waypoint x="-142.37" y="-48.13" z="0.00" pitch="0.0" roll="0.0" yaw="-178.5"/>
    <waypoint x="-158.36" y="-48.59" z="0.00" pitch="0.0" roll="0.0" yaw="-172.1"/>
    <waypoint x="-171.12" y="-55.86" z="0.00" pitch="0.0" roll="0.0" yaw="-131.0"/>
    <waypoint x="-176.57" y="-85.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-176.67" y="-121.59" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
  </route>
  <route id="15" town="Town10">
    <waypoint x="-176.35" y="27.84" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-176.40" y="-8.16" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-173.21" y="-42.47" z="0.00" pitch="0.0" roll="0.0" yaw="-54.7"/>
    <waypoint x="-158.55" y="-51.96" z="0.00" pitch="0.0" roll="0.0" yaw="-5.3"/>
    <waypoint x="-141.96" y="-51.62" z="0.00" pitch="0.0" roll="0.0" yaw="1.5"/>
    <waypoint x="-111.29" y="-50.84" z="0.00" pitch="0.0" roll="0.0" yaw="1.5"/>
  </route>
  <route id="16" town="Town10">
    <waypoint x="-176.36" y="21.61" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-176.41" y="-13.39" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-176.47" y="-48.39" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-176.56" y="-83.15" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-176.63" y="-108.39" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-175.49" y="-132.78" z="0.00" pitch="0.0" roll="0.0" yaw="-72.9"/>
  </route>
  <route id="17" town="Town10">
    <waypoint x="-172.31" y="-131.20" z="0.00" pitch="0.0" roll="0.0" yaw="104.8"/>
    <waypoint x="-173.09" y="-92.28" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-172.99" y="-54.28" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-172.92" y="-16.08" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-172.86" y="20.33" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="18" town="Town10">
    <waypoint x="-152.09" y="-55.38" z="0.00" pitch="0.0" roll="0.0" yaw="1.5"/>
    <waypoint x="-119.10" y="-54.54" z="0.00" pitch="0.0" roll="0.0" yaw="1.5"/>
    <waypoint x="-87.11" y="-53.87" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="-55.23" y="-53.84" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-21.84" y="-53.92" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="19" town="Town10">
    <waypoint x="-152.09" y="-55.38" z="0.00" pitch="0.0" roll="0.0" yaw="1.5"/>
    <waypoint x="-109.10" y="-54.28" z="0.00" pitch="0.0" roll="0.0" yaw="1.5"/>
    <waypoint x="-98.43" y="-56.17" z="0.00" pitch="0.0" roll="0.0" yaw="-27.1"/>
    <waypoint x="-91.04" y="-63.92" z="0.00" pitch="0.0" roll="0.0" yaw="-71.7"/>
    <waypoint x="-90.88" y="-83.48" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="-91.20" y="-120.94" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
  </route>
  <route id="20" town="Town10">
    <waypoint x="-152.18" y="-51.88" z="0.00" pitch="0.0" roll="0.0" yaw="1.5"/>
    <waypoint x="-119.19" y="-51.04" z="0.00" pitch="0.0" roll="0.0" yaw="1.5"/>
    <waypoint x="-87.20" y="-50.37" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="-55.22" y="-50.34" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-21.83" y="-50.42" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="21" town="Town10">
    <waypoint x="-152.18" y="-51.88" z="0.00" pitch="0.0" roll="0.0" yaw="1.5"/>
    <waypoint x="-107.19" y="-50.73" z="0.00" pitch="0.0" roll="0.0" yaw="1.5"/>
    <waypoint x="-89.24" y="-38.21" z="0.00" pitch="0.0" roll="0.0" yaw="64.4"/>
    <waypoint x="-87.82" y="-16.93" z="0.00" pitch="0.0" roll="0.0" yaw="91.3"/>
    <waypoint x="-88.87" y="28.31" z="0.00" pitch="0.0" roll="0.0" yaw="91.3"/>
  </route>
  <route id="22" town="Town10">
    <waypoint x="-24.00" y="-43.41" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-57.00" y="-43.34" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-90.00" y="-43.40" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-121.69" y="-44.10" z="0.00" pitch="0.0" roll="0.0" yaw="-178.5"/>
    <waypoint x="-152.36" y="-44.89" z="0.00" pitch="0.0" roll="0.0" yaw="-178.5"/>
  </route>
  <route id="23" town="Town10">
    <waypoint x="-21.81" y="-43.42" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-65.81" y="-43.32" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-85.59" y="-36.13" z="0.00" pitch="0.0" roll="0.0" yaw="124.7"/>
    <waypoint x="-87.87" y="-14.91" z="0.00" pitch="0.0" roll="0.0" yaw="91.3"/>
    <waypoint x="-88.64" y="18.28" z="0.00" pitch="0.0" roll="0.0" yaw="91.3"/>
  </route>
  <route id="24" town="Town10">
    <waypoint x="-26.10" y="-46.91" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-58.10" y="-46.83" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-90.10" y="-46.90" z="0.00" pitch="0.0" roll="0.0" yaw="-179.2"/>
    <waypoint x="-121.60" y="-47.60" z="0.00" pitch="0.0" roll="0.0" yaw="-178.5"/>
    <waypoint x="-152.27" y="-48.38" z="0.00" pitch="0.0" roll="0.0" yaw="-178.5"/>
  </route>
  <route id="25" town="Town10">
    <waypoint x="-21.82" y="-46.92" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-53.82" y="-46.84" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-83.44" y="-52.07" z="0.00" pitch="0.0" roll="0.0" yaw="-138.7"/>
    <waypoint x="-90.73" y="-65.83" z="0.00" pitch="0.0" roll="0.0" yaw="-92.7"/>
    <waypoint x="-90.86" y="-80.82" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="-91.07" y="-105.83" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="-91.27" y="-129.95" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
  </route>
  <route id="26" town="Town10">
    <waypoint x="-87.77" y="-129.22" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="-87.47" y="-93.22" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="-89.81" y="-57.72" z="0.00" pitch="0.0" roll="0.0" yaw="122.6"/>
    <waypoint x="-104.93" y="-47.27" z="0.00" pitch="0.0" roll="0.0" yaw="174.6"/>
    <waypoint x="-121.60" y="-47.60" z="0.00" pitch="0.0" roll="0.0" yaw="-178.5"/>
    <waypoint x="-152.27" y="-48.38" z="0.00" pitch="0.0" roll="0.0" yaw="-178.5"/>
  </route>
  <route id="27" town="Town10">
    <waypoint x="-87.75" y="-127.40" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="-87.48" y="-94.40" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="-85.89" y="-61.66" z="0.00" pitch="0.0" roll="0.0" yaw="59.5"/>
    <waypoint x="-71.51" y="-53.81" z="0.00" pitch="0.0" roll="0.0" yaw="2.1"/>
    <waypoint x="-55.97" y="-53.84" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-24.80" y="-53.91" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="28" town="Town10">
    <waypoint x="-92.18" y="20.08" z="0.00" pitch="0.0" roll="0.0" yaw="-88.6"/>
    <waypoint x="-91.16" y="-23.91" z="0.00" pitch="0.0" roll="0.0" yaw="-88.7"/>
    <waypoint x="-92.32" y="-35.66" z="0.00" pitch="0.0" roll="0.0" yaw="-118.7"/>
    <waypoint x="-100.77" y="-42.42" z="0.00" pitch="0.0" roll="0.0" yaw="-159.1"/>
    <waypoint x="-121.69" y="-44.10" z="0.00" pitch="0.0" roll="0.0" yaw="-178.5"/>
    <waypoint x="-152.36" y="-44.89" z="0.00" pitch="0.0" roll="0.0" yaw="-178.5"/>
  </route>
  <route id="29" town="Town10">
    <waypoint x="-92.25" y="23.02" z="0.00" pitch="0.0" roll="0.0" yaw="-88.7"/>
    <waypoint x="-91.44" y="-11.97" z="0.00" pitch="0.0" roll="0.0" yaw="-88.7"/>
    <waypoint x="-90.74" y="-46.96" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="-90.87" y="-81.23" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="-91.12" y="-111.94" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
  </route>
  <route id="30" town="Town10">
    <waypoint x="-66.36" y="-53.82" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-33.36" y="-53.89" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-0.36" y="-54.07" z="0.00" pitch="0.0" roll="0.0" yaw="-0.8"/>
    <waypoint x="32.68" y="-54.87" z="0.00" pitch="0.0" roll="0.0" yaw="-1.6"/>
    <waypoint x="67.64" y="-55.81" z="0.00" pitch="0.0" roll="0.0" yaw="-1.6"/>
  </route>
  <route id="31" town="Town10">
    <waypoint x="-66.36" y="-53.82" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-24.36" y="-53.91" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-13.46" y="-54.67" z="0.00" pitch="0.0" roll="0.0" yaw="-22.1"/>
    <waypoint x="-6.41" y="-61.46" z="0.00" pitch="0.0" roll="0.0" yaw="-62.9"/>
    <waypoint x="-5.40" y="-81.33" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-5.23" y="-114.60" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="32" town="Town10">
    <waypoint x="-61.84" y="-50.33" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-17.84" y="-50.43" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-0.31" y="-39.02" z="0.00" pitch="0.0" roll="0.0" yaw="62.0"/>
    <waypoint x="1.62" y="-18.40" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="1.90" y="25.76" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
  </route>
  <route id="33" town="Town10">
    <waypoint x="67.80" y="-45.31" z="0.00" pitch="0.0" roll="0.0" yaw="178.4"/>
    <waypoint x="25.82" y="-44.18" z="0.00" pitch="0.0" roll="0.0" yaw="178.4"/>
    <waypoint x="6.95" y="-37.96" z="0.00" pitch="0.0" roll="0.0" yaw="124.6"/>
    <waypoint x="5.12" y="-18.00" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="5.27" y="5.64" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="5.42" y="28.26" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
  </route>
  <route id="34" town="Town10">
    <waypoint x="67.83" y="-48.82" z="0.00" pitch="0.0" roll="0.0" yaw="178.4"/>
    <waypoint x="33.84" y="-47.90" z="0.00" pitch="0.0" roll="0.0" yaw="178.4"/>
    <waypoint x="-0.15" y="-47.08" z="0.00" pitch="0.0" roll="0.0" yaw="179.2"/>
    <waypoint x="-32.95" y="-46.89" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-66.34" y="-46.82" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="35" town="Town10">
    <waypoint x="64.64" y="-48.73" z="0.00" pitch="0.0" roll="0.0" yaw="178.4"/>
    <waypoint x="19.66" y="-47.51" z="0.00" pitch="0.0" roll="0.0" yaw="178.4"/>
    <waypoint x="8.11" y="-49.81" z="0.00" pitch="0.0" roll="0.0" yaw="-149.5"/>
    <waypoint x="0.39" y="-57.49" z="0.00" pitch="0.0" roll="0.0" yaw="-121.7"/>
    <waypoint x="-1.91" y="-79.22" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-1.68" y="-124.16" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="36" town="Town10">
    <waypoint x="5.30" y="-119.76" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="5.07" y="-75.76" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="5.16" y="-63.77" z="0.00" pitch="0.0" roll="0.0" yaw="78.7"/>
    <waypoint x="11.84" y="-55.47" z="0.00" pitch="0.0" roll="0.0" yaw="27.4"/>
    <waypoint x="32.68" y="-54.87" z="0.00" pitch="0.0" roll="0.0" yaw="-1.6"/>
    <waypoint x="67.64" y="-55.81" z="0.00" pitch="0.0" roll="0.0" yaw="-1.6"/>
  </route>
  <route id="37" town="Town10">
    <waypoint x="5.32" y="-124.89" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="5.13" y="-87.89" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="4.97" y="-51.89" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="5.14" y="-15.49" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="5.37" y="19.79" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
  </route>
  <route id="38" town="Town10">
    <waypoint x="1.75" y="-111.25" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="1.52" y="-66.25" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="-10.87" y="-48.33" z="0.00" pitch="0.0" roll="0.0" yaw="155.2"/>
    <waypoint x="-32.51" y="-46.89" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-64.57" y="-46.82" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="39" town="Town10">
    <waypoint x="1.77" y="-114.65" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="1.60" y="-81.65" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="1.47" y="-49.65" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="1.63" y="-17.18" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="1.82" y="12.97" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
  </route>
  <route id="40" town="Town10">
    <waypoint x="-5.13" y="21.11" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-5.34" y="-12.89" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-5.53" y="-46.89" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-5.41" y="-79.94" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-5.28" y="-104.89" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-5.16" y="-128.40" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="41" town="Town10">
    <waypoint x="24.34" y="-54.64" z="0.00" pitch="0.0" roll="0.0" yaw="-1.6"/>
    <waypoint x="57.33" y="-55.54" z="0.00" pitch="0.0" roll="0.0" yaw="-1.6"/>
    <waypoint x="90.32" y="-56.24" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="122.97" y="-55.91" z="0.00" pitch="0.0" roll="0.0" yaw="0.9"/>
    <waypoint x="153.30" y="-55.42" z="0.00" pitch="0.0" roll="0.0" yaw="0.9"/>
  </route>
  <route id="42" town="Town10">
    <waypoint x="21.12" y="-51.05" z="0.00" pitch="0.0" roll="0.0" yaw="-1.6"/>
    <waypoint x="55.11" y="-51.97" z="0.00" pitch="0.0" roll="0.0" yaw="-1.6"/>
    <waypoint x="90.10" y="-52.74" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="122.91" y="-52.41" z="0.00" pitch="0.0" roll="0.0" yaw="0.9"/>
    <waypoint x="153.24" y="-51.92" z="0.00" pitch="0.0" roll="0.0" yaw="0.9"/>
  </route>
  <route id="43" town="Town10">
    <waypoint x="153.13" y="-44.92" z="0.00" pitch="0.0" roll="0.0" yaw="-179.1"/>
    <waypoint x="120.13" y="-45.45" z="0.00" pitch="0.0" roll="0.0" yaw="-179.1"/>
    <waypoint x="88.14" y="-45.72" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="56.27" y="-45.00" z="0.00" pitch="0.0" roll="0.0" yaw="178.4"/>
    <waypoint x="21.31" y="-44.05" z="0.00" pitch="0.0" roll="0.0" yaw="178.4"/>
  </route>
  <route id="44" town="Town10">
    <waypoint x="153.13" y="-44.92" z="0.00" pitch="0.0" roll="0.0" yaw="-179.1"/>
    <waypoint x="112.14" y="-45.58" z="0.00" pitch="0.0" roll="0.0" yaw="-179.1"/>
    <waypoint x="93.43" y="-38.41" z="0.00" pitch="0.0" roll="0.0" yaw="126.0"/>
    <waypoint x="91.61" y="-19.75" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="91.02" y="24.79" z="0.00" pitch="0.0" roll="0.0" yaw="90.8"/>
  </route>
  <route id="45" town="Town10">
    <waypoint x="153.18" y="-48.42" z="0.00" pitch="0.0" roll="0.0" yaw="-179.1"/>
    <waypoint x="120.18" y="-48.95" z="0.00" pitch="0.0" roll="0.0" yaw="-179.1"/>
    <waypoint x="88.19" y="-49.22" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="56.18" y="-48.50" z="0.00" pitch="0.0" roll="0.0" yaw="178.4"/>
    <waypoint x="21.22" y="-47.55" z="0.00" pitch="0.0" roll="0.0" yaw="178.4"/>
  </route>
  <route id="46" town="Town10">
    <waypoint x="153.18" y="-48.42" z="0.00" pitch="0.0" roll="0.0" yaw="-179.1"/>
    <waypoint x="122.18" y="-48.92" z="0.00" pitch="0.0" roll="0.0" yaw="-179.1"/>
    <waypoint x="107.19" y="-49.18" z="0.00" pitch="0.0" roll="0.0" yaw="-176.8"/>
    <waypoint x="94.23" y="-56.04" z="0.00" pitch="0.0" roll="0.0" yaw="-133.4"/>
    <waypoint x="88.51" y="-84.89" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="88.49" y="-118.55" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="47" town="Town10">
    <waypoint x="91.98" y="-127.22" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="92.00" y="-95.22" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="93.76" y="-63.59" z="0.00" pitch="0.0" roll="0.0" yaw="55.3"/>
    <waypoint x="108.39" y="-56.14" z="0.00" pitch="0.0" roll="0.0" yaw="0.9"/>
    <waypoint x="122.97" y="-55.91" z="0.00" pitch="0.0" roll="0.0" yaw="0.9"/>
    <waypoint x="153.30" y="-55.42" z="0.00" pitch="0.0" roll="0.0" yaw="0.9"/>
  </route>
  <route id="48" town="Town10">
    <waypoint x="87.46" y="29.19" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="87.91" y="-4.81" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
    <waypoint x="86.70" y="-38.46" z="0.00" pitch="0.0" roll="0.0" yaw="-125.4"/>
    <waypoint x="71.93" y="-45.43" z="0.00" pitch="0.0" roll="0.0" yaw="178.4"/>
    <waypoint x="56.27" y="-45.00" z="0.00" pitch="0.0" roll="0.0" yaw="178.4"/>
    <waypoint x="21.31" y="-44.05" z="0.00" pitch="0.0" roll="0.0" yaw="178.4"/>
  </route>
  <route id="49" town="Town10">
    <waypoint x="87.59" y="19.07" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="88.03" y="-13.93" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
    <waypoint x="92.96" y="-44.75" z="0.00" pitch="0.0" roll="0.0" yaw="-49.8"/>
    <waypoint x="107.46" y="-52.64" z="0.00" pitch="0.0" roll="0.0" yaw="-1.4"/>
    <waypoint x="122.91" y="-52.41" z="0.00" pitch="0.0" roll="0.0" yaw="0.9"/>
    <waypoint x="153.24" y="-51.92" z="0.00" pitch="0.0" roll="0.0" yaw="0.9"/>
  </route>
  <route id="50" town="Town10">
    <waypoint x="87.46" y="29.19" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="87.95" y="-7.81" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
    <waypoint x="88.42" y="-44.80" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="88.51" y="-82.25" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="88.49" y="-125.15" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="51" town="Town10">
    <waypoint x="112.86" y="-56.07" z="0.00" pitch="0.0" roll="0.0" yaw="0.9"/>
    <waypoint x="154.85" y="-55.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.9"/>
    <waypoint x="172.92" y="-63.65" z="0.00" pitch="0.0" roll="0.0" yaw="-65.5"/>
    <waypoint x="173.72" y="-83.89" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="173.47" y="-118.66" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="52" town="Town10">
    <waypoint x="112.80" y="-52.57" z="0.00" pitch="0.0" roll="0.0" yaw="0.9"/>
    <waypoint x="143.80" y="-52.07" z="0.00" pitch="0.0" roll="0.0" yaw="0.9"/>
    <waypoint x="159.79" y="-51.71" z="0.00" pitch="0.0" roll="0.0" yaw="7.5"/>
    <waypoint x="172.36" y="-44.13" z="0.00" pitch="0.0" roll="0.0" yaw="49.2"/>
    <waypoint x="177.02" y="-15.12" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="176.56" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
  </route>
  <route id="53" town="Town10">
    <waypoint x="173.10" y="17.86" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
    <waypoint x="173.53" y="-16.14" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
    <waypoint x="173.87" y="-49.14" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="173.73" y="-81.74" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="173.57" y="-105.13" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="173.06" y="-128.93" z="0.00" pitch="0.0" roll="0.0" yaw="-101.2"/>
  </route>
  <route id="54" town="Town10">
    <waypoint x="177.01" y="-113.16" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="177.33" y="-68.16" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="165.11" y="-50.06" z="0.00" pitch="0.0" roll="0.0" yaw="153.4"/>
    <waypoint x="143.08" y="-48.58" z="0.00" pitch="0.0" roll="0.0" yaw="-179.1"/>
    <waypoint x="112.75" y="-49.07" z="0.00" pitch="0.0" roll="0.0" yaw="-179.1"/>
  </route>
  <route id="55" town="Town10">
    <waypoint x="176.95" y="-121.74" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="177.20" y="-86.74" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="177.38" y="-52.74" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="177.06" y="-18.54" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="176.51" y="25.25" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
  </route>
  <route id="56" town="Town10">
    <waypoint x="-113.73" y="55.63" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-153.72" y="54.95" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-171.53" y="61.70" z="0.00" pitch="0.0" roll="0.0" yaw="123.6"/>
    <waypoint x="-172.95" y="81.09" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="-173.08" y="111.81" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
  </route>
  <route id="57" town="Town10">
    <waypoint x="-113.67" y="52.13" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-157.66" y="51.38" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-175.16" y="38.33" z="0.00" pitch="0.0" roll="0.0" yaw="-111.4"/>
    <waypoint x="-176.36" y="17.56" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-176.41" y="-13.28" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="58" town="Town10">
    <waypoint x="-172.93" y="-22.78" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-172.88" y="8.22" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-171.01" y="37.80" z="0.00" pitch="0.0" roll="0.0" yaw="53.4"/>
    <waypoint x="-157.02" y="44.39" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="-143.12" y="44.63" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="-113.55" y="45.13" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
  </route>
  <route id="59" town="Town10">
    <waypoint x="-172.92" y="-15.81" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-172.86" y="17.19" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-172.84" y="50.19" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-172.96" y="82.87" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="-173.12" y="118.93" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="60" town="Town10">
    <waypoint x="-176.61" y="117.99" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-176.47" y="85.99" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-171.86" y="55.14" z="0.00" pitch="0.0" roll="0.0" yaw="-50.4"/>
    <waypoint x="-158.13" y="47.87" z="0.00" pitch="0.0" roll="0.0" yaw="-1.5"/>
    <waypoint x="-143.18" y="48.12" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="-113.61" y="48.63" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
  </route>
  <route id="61" town="Town10">
    <waypoint x="-176.61" y="118.42" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-176.47" y="84.42" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-176.34" y="50.42" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-176.36" y="17.25" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-176.41" y="-14.54" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="62" town="Town10">
    <waypoint x="-152.98" y="44.46" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="-120.98" y="45.00" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="-87.99" y="45.44" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-56.79" y="45.42" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-21.20" y="45.33" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="63" town="Town10">
    <waypoint x="-152.98" y="44.46" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="-110.99" y="45.17" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="-93.23" y="36.33" z="0.00" pitch="0.0" roll="0.0" yaw="-64.3"/>
    <waypoint x="-92.11" y="16.93" z="0.00" pitch="0.0" roll="0.0" yaw="-88.7"/>
    <waypoint x="-91.32" y="-16.96" z="0.00" pitch="0.0" roll="0.0" yaw="-88.7"/>
  </route>
  <route id="64" town="Town10">
    <waypoint x="-153.04" y="47.96" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="-121.04" y="48.50" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="-89.05" y="48.94" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-56.78" y="48.92" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-21.19" y="48.83" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="65" town="Town10">
    <waypoint x="-153.04" y="47.96" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="-122.04" y="48.48" z="0.00" pitch="0.0" roll="0.0" yaw="1.0"/>
    <waypoint x="-106.07" y="49.01" z="0.00" pitch="0.0" roll="0.0" yaw="11.4"/>
    <waypoint x="-93.78" y="57.11" z="0.00" pitch="0.0" roll="0.0" yaw="51.0"/>
    <waypoint x="-89.25" y="85.64" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-89.09" y="122.79" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
  </route>
  <route id="66" town="Town10">
    <waypoint x="-24.20" y="55.84" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-57.20" y="55.93" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-90.20" y="55.93" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-123.59" y="55.46" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-153.16" y="54.96" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
  </route>
  <route id="67" town="Town10">
    <waypoint x="-21.17" y="55.83" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-66.17" y="55.95" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-86.52" y="61.88" z="0.00" pitch="0.0" roll="0.0" yaw="133.4"/>
    <waypoint x="-89.26" y="83.31" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-89.13" y="113.48" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
  </route>
  <route id="68" town="Town10">
    <waypoint x="-27.99" y="52.35" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-59.99" y="52.43" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-91.99" y="52.42" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-123.53" y="51.96" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-153.10" y="51.46" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
  </route>
  <route id="69" town="Town10">
    <waypoint x="-21.18" y="52.33" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-53.18" y="52.42" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-84.18" y="48.31" z="0.00" pitch="0.0" roll="0.0" yaw="-142.4"/>
    <waypoint x="-92.39" y="35.02" z="0.00" pitch="0.0" roll="0.0" yaw="-95.5"/>
    <waypoint x="-92.18" y="19.77" z="0.00" pitch="0.0" roll="0.0" yaw="-88.6"/>
    <waypoint x="-91.20" y="-22.54" z="0.00" pitch="0.0" roll="0.0" yaw="-88.7"/>
  </route>
  <route id="70" town="Town10">
    <waypoint x="-87.83" y="-16.67" z="0.00" pitch="0.0" roll="0.0" yaw="91.3"/>
    <waypoint x="-88.57" y="15.32" z="0.00" pitch="0.0" roll="0.0" yaw="91.3"/>
    <waypoint x="-94.24" y="44.92" z="0.00" pitch="0.0" roll="0.0" yaw="132.8"/>
    <waypoint x="-108.04" y="52.20" z="0.00" pitch="0.0" roll="0.0" yaw="178.7"/>
    <waypoint x="-123.53" y="51.96" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-153.10" y="51.46" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
  </route>
  <route id="71" town="Town10">
    <waypoint x="-87.61" y="-25.98" z="0.00" pitch="0.0" roll="0.0" yaw="91.3"/>
    <waypoint x="-88.36" y="6.01" z="0.00" pitch="0.0" roll="0.0" yaw="91.3"/>
    <waypoint x="-87.69" y="37.76" z="0.00" pitch="0.0" roll="0.0" yaw="60.7"/>
    <waypoint x="-73.28" y="45.47" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-58.31" y="45.43" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-27.26" y="45.35" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="72" town="Town10">
    <waypoint x="-87.72" y="-21.35" z="0.00" pitch="0.0" roll="0.0" yaw="91.3"/>
    <waypoint x="-88.53" y="13.64" z="0.00" pitch="0.0" roll="0.0" yaw="91.3"/>
    <waypoint x="-89.24" y="47.63" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="-89.26" y="81.67" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-89.08" y="123.73" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
  </route>
  <route id="73" town="Town10">
    <waypoint x="-92.57" y="127.33" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-92.70" y="95.33" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-94.28" y="63.62" z="0.00" pitch="0.0" roll="0.0" yaw="-123.8"/>
    <waypoint x="-108.67" y="55.72" z="0.00" pitch="0.0" roll="0.0" yaw="-176.9"/>
    <waypoint x="-123.59" y="55.46" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
    <waypoint x="-153.16" y="54.96" z="0.00" pitch="0.0" roll="0.0" yaw="-179.0"/>
  </route>
  <route id="74" town="Town10">
    <waypoint x="-92.58" y="124.13" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-92.73" y="90.13" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-88.41" y="57.20" z="0.00" pitch="0.0" roll="0.0" yaw="-50.8"/>
    <waypoint x="-73.08" y="48.97" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-56.78" y="48.92" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-21.19" y="48.83" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="75" town="Town10">
    <waypoint x="-92.56" y="130.57" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-92.71" y="93.57" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-92.82" y="56.57" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-92.16" y="19.18" z="0.00" pitch="0.0" roll="0.0" yaw="-88.7"/>
    <waypoint x="-91.11" y="-26.06" z="0.00" pitch="0.0" roll="0.0" yaw="-88.6"/>
  </route>
  <route id="76" town="Town10">
    <waypoint x="-65.57" y="48.95" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-32.57" y="48.86" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="0.43" y="48.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="33.22" y="48.85" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="67.43" y="48.91" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="77" town="Town10">
    <waypoint x="67.41" y="55.91" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="33.41" y="55.85" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="0.41" y="55.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-32.69" y="55.86" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-67.25" y="55.95" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="78" town="Town10">
    <waypoint x="67.41" y="55.91" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="25.41" y="55.83" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="14.45" y="56.18" z="0.00" pitch="0.0" roll="0.0" yaw="163.5"/>
    <waypoint x="6.41" y="63.25" z="0.00" pitch="0.0" roll="0.0" yaw="117.2"/>
    <waypoint x="5.36" y="82.90" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="5.15" y="115.41" z="0.00" pitch="0.0" roll="0.0" yaw="90.4"/>
  </route>
  <route id="79" town="Town10">
    <waypoint x="67.42" y="52.41" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="33.42" y="52.35" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="0.42" y="52.30" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-32.12" y="52.36" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-64.94" y="52.45" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="80" town="Town10">
    <waypoint x="67.42" y="52.41" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="36.42" y="52.35" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="6.41" y="48.18" z="0.00" pitch="0.0" roll="0.0" yaw="-142.2"/>
    <waypoint x="-1.51" y="34.78" z="0.00" pitch="0.0" roll="0.0" yaw="-92.7"/>
    <waypoint x="-1.63" y="20.69" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-1.90" y="-21.06" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="81" town="Town10">
    <waypoint x="5.06" y="-27.08" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="5.27" y="4.92" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="6.00" y="36.86" z="0.00" pitch="0.0" roll="0.0" yaw="67.6"/>
    <waypoint x="18.33" y="45.32" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="33.23" y="45.35" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="67.43" y="45.41" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="82" town="Town10">
    <waypoint x="1.56" y="-27.13" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="1.80" y="8.87" z="0.00" pitch="0.0" roll="0.0" yaw="89.6"/>
    <waypoint x="2.00" y="44.87" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="1.87" y="80.67" z="0.00" pitch="0.0" roll="0.0" yaw="90.4"/>
    <waypoint x="1.59" y="123.82" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
  </route>
  <route id="83" town="Town10">
    <waypoint x="-5.41" y="123.99" z="0.00" pitch="0.0" roll="0.0" yaw="-89.6"/>
    <waypoint x="-5.21" y="92.99" z="0.00" pitch="0.0" roll="0.0" yaw="-89.6"/>
    <waypoint x="-5.98" y="63.14" z="0.00" pitch="0.0" roll="0.0" yaw="-116.8"/>
    <waypoint x="-19.03" y="55.83" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-33.04" y="55.86" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-68.63" y="55.95" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="84" town="Town10">
    <waypoint x="-5.37" y="118.17" z="0.00" pitch="0.0" roll="0.0" yaw="-89.6"/>
    <waypoint x="-5.15" y="84.17" z="0.00" pitch="0.0" roll="0.0" yaw="-89.6"/>
    <waypoint x="-4.99" y="50.17" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-5.15" y="16.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-5.39" y="-20.01" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="85" town="Town10">
    <waypoint x="-1.86" y="116.47" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-1.65" y="84.47" z="0.00" pitch="0.0" roll="0.0" yaw="-89.6"/>
    <waypoint x="4.08" y="55.03" z="0.00" pitch="0.0" roll="0.0" yaw="-47.0"/>
    <waypoint x="18.27" y="48.82" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="33.22" y="48.85" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="67.43" y="48.91" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="86" town="Town10">
    <waypoint x="-1.91" y="124.07" z="0.00" pitch="0.0" roll="0.0" yaw="-89.6"/>
    <waypoint x="-1.68" y="89.07" z="0.00" pitch="0.0" roll="0.0" yaw="-89.6"/>
    <waypoint x="-1.50" y="54.07" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-1.63" y="20.18" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
    <waypoint x="-1.92" y="-24.15" z="0.00" pitch="0.0" roll="0.0" yaw="-90.4"/>
  </route>
  <route id="87" town="Town10">
    <waypoint x="27.11" y="45.33" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="59.11" y="45.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="90.11" y="45.45" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="121.05" y="45.45" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="152.94" y="45.44" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="88" town="Town10">
    <waypoint x="21.82" y="45.32" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="64.82" y="45.41" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="85.14" y="39.55" z="0.00" pitch="0.0" roll="0.0" yaw="-47.9"/>
    <waypoint x="87.58" y="19.88" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="87.88" y="-2.88" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="88.20" y="-26.67" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
  </route>
  <route id="89" town="Town10">
    <waypoint x="21.82" y="48.82" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="54.82" y="48.89" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="87.82" y="48.95" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="121.05" y="48.95" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="152.94" y="48.94" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="90" town="Town10">
    <waypoint x="21.82" y="48.82" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="53.82" y="48.89" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="84.35" y="54.34" z="0.00" pitch="0.0" roll="0.0" yaw="42.4"/>
    <waypoint x="90.90" y="68.40" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="91.08" y="82.92" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="91.49" y="115.14" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
  </route>
  <route id="91" town="Town10">
    <waypoint x="152.94" y="52.44" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="119.94" y="52.45" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="87.94" y="52.45" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="56.02" y="52.39" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="21.81" y="52.32" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="92" town="Town10">
    <waypoint x="152.94" y="52.44" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="121.94" y="52.45" z="0.00" pitch="0.0" roll="0.0" yaw="180.0"/>
    <waypoint x="105.94" y="52.45" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="92.80" y="46.15" z="0.00" pitch="0.0" roll="0.0" yaw="-133.4"/>
    <waypoint x="87.62" y="17.18" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
    <waypoint x="88.10" y="-18.84" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
  </route>
  <route id="93" town="Town10">
    <waypoint x="91.51" y="-12.51" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="91.10" y="18.49" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="90.90" y="33.49" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="84.72" y="46.70" z="0.00" pitch="0.0" roll="0.0" yaw="135.4"/>
    <waypoint x="56.02" y="52.39" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="21.81" y="52.32" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="94" town="Town10">
    <waypoint x="91.53" y="-13.50" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="91.10" y="18.50" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="90.78" y="49.50" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="91.05" y="80.90" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="91.61" y="124.45" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
  </route>
  <route id="95" town="Town10">
    <waypoint x="88.13" y="126.29" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="87.72" y="94.29" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="85.76" y="62.65" z="0.00" pitch="0.0" roll="0.0" yaw="-127.4"/>
    <waypoint x="71.84" y="55.92" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="57.06" y="55.89" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="26.00" y="55.83" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="96" town="Town10">
    <waypoint x="88.12" y="125.74" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="87.69" y="91.74" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="90.33" y="58.36" z="0.00" pitch="0.0" roll="0.0" yaw="-56.6"/>
    <waypoint x="104.96" y="48.97" z="0.00" pitch="0.0" roll="0.0" yaw="-2.5"/>
    <waypoint x="120.83" y="48.95" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="152.07" y="48.94" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
  <route id="97" town="Town10">
    <waypoint x="88.14" y="127.28" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="87.68" y="91.28" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="87.29" y="56.29" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="87.57" y="20.81" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
    <waypoint x="88.13" y="-21.10" z="0.00" pitch="0.0" roll="0.0" yaw="-89.2"/>
  </route>
  <route id="98" town="Town10">
    <waypoint x="110.42" y="45.45" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="151.42" y="45.44" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="170.71" y="39.48" z="0.00" pitch="0.0" roll="0.0" yaw="-48.0"/>
    <waypoint x="173.07" y="20.39" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
    <waypoint x="173.63" y="-23.50" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
  </route>
  <route id="99" town="Town10">
    <waypoint x="177.07" y="-19.23" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="176.65" y="13.77" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="172.07" y="44.70" z="0.00" pitch="0.0" roll="0.0" yaw="128.4"/>
    <waypoint x="157.55" y="52.44" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="142.31" y="52.45" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="110.42" y="52.45" z="0.00" pitch="0.0" roll="0.0" yaw="180.0"/>
  </route>
  <route id="100" town="Town10">
    <waypoint x="176.99" y="-12.51" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="176.58" y="19.49" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="176.26" y="50.49" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="176.36" y="81.41" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="176.49" y="104.48" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="176.49" y="127.55" z="0.00" pitch="0.0" roll="0.0" yaw="95.9"/>
  </route>
  <route id="101" town="Town10">
    <waypoint x="172.91" y="128.08" z="0.00" pitch="0.0" roll="0.0" yaw="-81.9"/>
    <waypoint x="172.94" y="95.09" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="171.62" y="63.31" z="0.00" pitch="0.0" roll="0.0" yaw="-122.0"/>
    <waypoint x="157.07" y="55.94" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="142.31" y="55.95" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="110.42" y="55.95" z="0.00" pitch="0.0" roll="0.0" yaw="180.0"/>
  </route>
  <route id="102" town="Town10">
    <waypoint x="173.08" y="119.52" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="172.88" y="85.52" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="172.76" y="51.52" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="173.09" y="18.74" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
    <waypoint x="173.49" y="-12.52" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
  </route>
  <route id="103" town="Town10">
    <waypoint x="-21.83" y="152.04" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-52.83" y="151.89" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-83.54" y="150.13" z="0.00" pitch="0.0" roll="0.0" yaw="-150.3"/>
    <waypoint x="-92.49" y="137.60" z="0.00" pitch="0.0" roll="0.0" yaw="-93.2"/>
    <waypoint x="-92.59" y="122.18" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-92.70" y="97.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-92.80" y="73.27" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
  </route>
  <route id="104" town="Town10">
    <waypoint x="-23.06" y="152.03" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-55.06" y="151.88" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-86.06" y="151.74" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-117.54" y="151.72" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-161.28" y="149.19" z="0.00" pitch="0.0" roll="0.0" yaw="-154.4"/>
  </route>
  <route id="105" town="Town10">
    <waypoint x="-89.24" y="87.85" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-89.07" y="127.85" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="-83.68" y="146.04" z="0.00" pitch="0.0" roll="0.0" yaw="35.5"/>
    <waypoint x="-64.23" y="148.34" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-21.82" y="148.54" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
  </route>
  <route id="106" town="Town10">
    <waypoint x="-161.76" y="144.98" z="0.00" pitch="0.0" roll="0.0" yaw="30.2"/>
    <waypoint x="-129.35" y="148.23" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-96.35" y="148.21" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-64.23" y="148.34" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-21.82" y="148.54" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
  </route>
  <route id="107" town="Town10">
    <waypoint x="-148.77" y="148.24" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-109.77" y="148.22" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-99.91" y="147.28" z="0.00" pitch="0.0" roll="0.0" yaw="-27.0"/>
    <waypoint x="-93.19" y="140.17" z="0.00" pitch="0.0" roll="0.0" yaw="-68.1"/>
    <waypoint x="-92.59" y="121.78" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="-92.72" y="91.21" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
  </route>
  <route id="108" town="Town10">
    <waypoint x="-72.72" y="148.29" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-37.72" y="148.46" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-2.72" y="148.61" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="32.50" y="148.56" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="66.51" y="148.48" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="109" town="Town10">
    <waypoint x="-71.52" y="148.30" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-27.52" y="148.51" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-15.53" y="148.43" z="0.00" pitch="0.0" roll="0.0" yaw="-11.7"/>
    <waypoint x="-7.54" y="141.40" z="0.00" pitch="0.0" roll="0.0" yaw="-61.5"/>
    <waypoint x="-5.39" y="120.49" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
    <waypoint x="-5.12" y="78.64" z="0.00" pitch="0.0" roll="0.0" yaw="-89.7"/>
  </route>
  <route id="110" town="Town10">
    <waypoint x="72.19" y="151.96" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="37.19" y="152.05" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="3.19" y="152.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-30.32" y="152.00" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-72.73" y="151.79" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
  </route>
  <route id="111" town="Town10">
    <waypoint x="5.35" y="84.22" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="5.07" y="127.22" z="0.00" pitch="0.0" roll="0.0" yaw="90.3"/>
    <waypoint x="11.73" y="147.11" z="0.00" pitch="0.0" roll="0.0" yaw="31.9"/>
    <waypoint x="32.64" y="148.56" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="67.07" y="148.48" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="112" town="Town10">
    <waypoint x="28.44" y="148.57" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="69.44" y="148.47" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="80.35" y="147.77" z="0.00" pitch="0.0" roll="0.0" yaw="-22.4"/>
    <waypoint x="87.39" y="140.98" z="0.00" pitch="0.0" roll="0.0" yaw="-63.6"/>
    <waypoint x="88.07" y="122.01" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="87.69" y="91.47" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
  </route>
  <route id="113" town="Town10">
    <waypoint x="30.31" y="148.57" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="75.31" y="148.45" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="119.76" y="148.36" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="154.46" y="147.84" z="0.00" pitch="0.0" roll="0.0" yaw="-10.9"/>
  </route>
  <route id="114" town="Town10">
    <waypoint x="91.06" y="81.02" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="91.45" y="112.02" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="90.30" y="142.77" z="0.00" pitch="0.0" roll="0.0" yaw="115.5"/>
    <waypoint x="77.92" y="151.91" z="0.00" pitch="0.0" roll="0.0" yaw="176.8"/>
    <waypoint x="63.68" y="151.98" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="21.18" y="152.09" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="115" town="Town10">
    <waypoint x="91.17" y="89.87" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="91.67" y="129.87" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="92.26" y="139.81" z="0.00" pitch="0.0" roll="0.0" yaw="72.7"/>
    <waypoint x="98.72" y="147.16" z="0.00" pitch="0.0" roll="0.0" yaw="26.6"/>
    <waypoint x="117.81" y="148.36" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="141.50" y="148.32" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="164.71" y="142.94" z="0.00" pitch="0.0" roll="0.0" yaw="-40.7"/>
  </route>
  <route id="116" town="Town10">
    <waypoint x="151.90" y="151.72" z="0.00" pitch="0.0" roll="0.0" yaw="176.0"/>
    <waypoint x="108.90" y="151.88" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="98.09" y="150.66" z="0.00" pitch="0.0" roll="0.0" yaw="-154.3"/>
    <waypoint x="90.13" y="143.30" z="0.00" pitch="0.0" roll="0.0" yaw="-120.0"/>
    <waypoint x="88.09" y="123.52" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="87.54" y="80.17" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
  </route>
</routes>
