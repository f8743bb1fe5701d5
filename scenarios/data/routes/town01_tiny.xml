<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town01">
    <waypoint x="-29.14" y="-162.32" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-60.14" y="-162.41" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-90.14" y="-162.51" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-120.19" y="-162.70" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-154.00" y="-162.93" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
  </route>
  <route id="1" town="Town01">
    <waypoint x="-15.89" y="-162.28" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-46.89" y="-162.37" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-76.89" y="-162.46" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="-88.89" y="-153.56" z="0.00" pitch="0.0" roll="0.0" yaw="107.1"/>
    <waypoint x="-89.38" y="-139.14" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-89.58" y="-117.86" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
  </route>
  <route id="2" town="Town01">
    <waypoint x="-166.38" y="-166.52" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="-131.38" y="-166.28" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="-96.38" y="-166.05" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-62.64" y="-165.92" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-31.85" y="-165.82" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
  </route>
  <route id="3" town="Town01">
    <waypoint x="-159.43" y="-166.47" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="-114.43" y="-166.16" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="-102.44" y="-165.96" z="0.00" pitch="0.0" roll="0.0" yaw="8.9"/>
    <waypoint x="-93.19" y="-160.42" z="0.00" pitch="0.0" roll="0.0" yaw="48.4"/>
    <waypoint x="-89.38" y="-139.14" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-89.58" y="-117.86" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
  </route>
  <route id="4" town="Town01">
    <waypoint x="-93.08" y="-117.89" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="-92.79" y="-149.89" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="-84.58" y="-163.87" z="0.00" pitch="0.0" roll="0.0" yaw="-32.6"/>
    <waypoint x="-69.99" y="-165.94" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-38.98" y="-165.85" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-27.67" y="-165.81" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
  </route>
  <route id="5" town="Town01">
    <waypoint x="-93.08" y="-117.89" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="-92.89" y="-138.89" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="-96.33" y="-158.89" z="0.00" pitch="0.0" roll="0.0" yaw="-132.7"/>
    <waypoint x="-106.27" y="-162.61" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-116.27" y="-162.68" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-136.33" y="-162.81" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-163.75" y="-163.00" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
  </route>
  <route id="6" town="Town01">
    <waypoint x="-8.46" y="-165.75" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="24.54" y="-165.66" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="56.54" y="-165.58" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="88.96" y="-165.81" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="125.91" y="-166.12" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
  </route>
  <route id="7" town="Town01">
    <waypoint x="-0.28" y="-165.73" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="40.72" y="-165.61" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="50.55" y="-164.44" z="0.00" pitch="0.0" roll="0.0" yaw="25.9"/>
    <waypoint x="58.05" y="-158.01" z="0.00" pitch="0.0" roll="0.0" yaw="56.7"/>
    <waypoint x="60.74" y="-138.61" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="61.03" y="-116.96" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
  </route>
  <route id="8" town="Town01">
    <waypoint x="133.47" y="-162.69" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="99.47" y="-162.40" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="64.47" y="-162.11" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="31.44" y="-162.13" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="8.47" y="-162.20" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-14.60" y="-162.27" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
  </route>
  <route id="9" town="Town01">
    <waypoint x="127.51" y="-162.64" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="84.51" y="-162.27" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="73.51" y="-162.18" z="0.00" pitch="0.0" roll="0.0" yaw="179.5"/>
    <waypoint x="63.75" y="-158.06" z="0.00" pitch="0.0" roll="0.0" yaw="132.5"/>
    <waypoint x="60.74" y="-138.61" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="61.03" y="-116.96" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
  </route>
  <route id="10" town="Town01">
    <waypoint x="57.53" y="-116.92" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="57.24" y="-138.92" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="57.09" y="-149.92" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="52.29" y="-159.38" z="0.00" pitch="0.0" roll="0.0" yaw="-140.9"/>
    <waypoint x="10.43" y="-162.20" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="0.35" y="-162.23" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
  </route>
  <route id="11" town="Town01">
    <waypoint x="57.53" y="-116.92" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="57.12" y="-147.92" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="63.06" y="-162.03" z="0.00" pitch="0.0" roll="0.0" yaw="-39.7"/>
    <waypoint x="78.14" y="-165.72" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="108.53" y="-165.98" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
    <waypoint x="119.16" y="-166.07" z="0.00" pitch="0.0" roll="0.0" yaw="-0.5"/>
  </route>
  <route id="12" town="Town01">
    <waypoint x="201.35" y="-116.68" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="201.07" y="-81.68" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="200.79" y="-46.68" z="0.00" pitch="0.0" roll="0.0" yaw="90.4"/>
    <waypoint x="200.64" y="-11.33" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="200.57" y="13.32" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="200.50" y="38.13" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
  </route>
  <route id="13" town="Town01">
    <waypoint x="201.25" y="-104.35" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="200.89" y="-59.35" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="199.72" y="-47.51" z="0.00" pitch="0.0" roll="0.0" yaw="112.6"/>
    <waypoint x="192.45" y="-39.48" z="0.00" pitch="0.0" roll="0.0" yaw="150.7"/>
    <waypoint x="171.86" y="-37.52" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="126.32" y="-37.59" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="14" town="Town01">
    <waypoint x="197.05" y="21.44" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="197.18" y="-23.56" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="197.45" y="-67.24" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="197.70" y="-97.25" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
  </route>
  <route id="15" town="Town01">
    <waypoint x="197.02" y="28.82" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="197.15" y="-16.18" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="197.12" y="-27.18" z="0.00" pitch="0.0" roll="0.0" yaw="-93.6"/>
    <waypoint x="190.98" y="-35.90" z="0.00" pitch="0.0" roll="0.0" yaw="-148.5"/>
    <waypoint x="169.78" y="-37.52" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="136.21" y="-37.58" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="16" town="Town01">
    <waypoint x="136.01" y="-41.08" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="177.01" y="-41.01" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="195.16" y="-46.41" z="0.00" pitch="0.0" roll="0.0" yaw="-54.2"/>
    <waypoint x="197.44" y="-65.78" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="197.79" y="-108.46" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
  </route>
  <route id="17" town="Town01">
    <waypoint x="140.83" y="-41.07" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="182.83" y="-41.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="194.09" y="-37.85" z="0.00" pitch="0.0" roll="0.0" yaw="36.2"/>
    <waypoint x="200.00" y="-29.95" z="0.00" pitch="0.0" roll="0.0" yaw="72.1"/>
    <waypoint x="200.64" y="-10.06" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="200.54" y="23.42" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
  </route>
  <route id="18" town="Town01">
    <waypoint x="200.63" y="-7.29" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="200.54" y="24.71" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="200.46" y="56.71" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="200.78" y="89.03" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="201.10" y="113.71" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="201.40" y="137.77" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
  </route>
  <route id="19" town="Town01">
    <waypoint x="200.63" y="-6.35" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="200.54" y="24.65" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="198.71" y="54.33" z="0.00" pitch="0.0" roll="0.0" yaw="119.8"/>
    <waypoint x="186.02" y="63.02" z="0.00" pitch="0.0" roll="0.0" yaw="177.2"/>
    <waypoint x="171.53" y="63.01" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="149.02" y="62.98" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="125.82" y="62.94" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="20" town="Town01">
    <waypoint x="197.92" y="138.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="197.46" y="102.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="197.02" y="67.71" z="0.00" pitch="0.0" roll="0.0" yaw="-90.5"/>
    <waypoint x="197.01" y="33.30" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="197.10" y="3.28" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
  </route>
  <route id="21" town="Town01">
    <waypoint x="197.79" y="128.73" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="197.24" y="85.73" z="0.00" pitch="0.0" roll="0.0" yaw="-90.7"/>
    <waypoint x="191.95" y="65.45" z="0.00" pitch="0.0" roll="0.0" yaw="-140.9"/>
    <waypoint x="172.17" y="63.01" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="129.64" y="62.95" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
  </route>
  <route id="22" town="Town01">
    <waypoint x="129.41" y="59.45" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="160.41" y="59.50" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="190.19" y="58.27" z="0.00" pitch="0.0" roll="0.0" yaw="-26.8"/>
    <waypoint x="196.98" y="44.88" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="197.02" y="31.26" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="197.12" y="-4.86" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
  </route>
  <route id="23" town="Town01">
    <waypoint x="133.08" y="59.45" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="178.08" y="59.52" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="198.26" y="67.40" z="0.00" pitch="0.0" roll="0.0" yaw="56.7"/>
    <waypoint x="200.78" y="89.24" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="201.10" y="113.91" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="201.42" y="139.01" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
  </route>
  <route id="24" town="Town01">
    <waypoint x="-22.61" y="167.74" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-55.61" y="167.89" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-88.61" y="168.00" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-120.33" y="167.68" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-157.28" y="167.25" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
  </route>
  <route id="25" town="Town01">
    <waypoint x="-12.57" y="167.70" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="-46.57" y="167.85" z="0.00" pitch="0.0" roll="0.0" yaw="179.8"/>
    <waypoint x="-80.50" y="167.37" z="0.00" pitch="0.0" roll="0.0" yaw="-161.9"/>
    <waypoint x="-91.55" y="154.25" z="0.00" pitch="0.0" roll="0.0" yaw="-92.3"/>
    <waypoint x="-91.41" y="138.11" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
    <waypoint x="-91.04" y="107.61" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
  </route>
  <route id="26" town="Town01">
    <waypoint x="-151.21" y="163.82" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="-106.21" y="164.35" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="-61.03" y="164.41" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-28.11" y="164.27" z="0.00" pitch="0.0" roll="0.0" yaw="-0.2"/>
  </route>
  <route id="27" town="Town01">
    <waypoint x="-153.76" y="163.79" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="-110.76" y="164.30" z="0.00" pitch="0.0" roll="0.0" yaw="0.7"/>
    <waypoint x="-99.84" y="163.79" z="0.00" pitch="0.0" roll="0.0" yaw="-21.4"/>
    <waypoint x="-92.22" y="156.27" z="0.00" pitch="0.0" roll="0.0" yaw="-67.2"/>
    <waypoint x="-91.38" y="136.29" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
    <waypoint x="-90.96" y="100.36" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
  </route>
  <route id="28" town="Town01">
    <waypoint x="-87.42" y="97.77" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="-87.95" y="141.77" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="-83.12" y="162.13" z="0.00" pitch="0.0" roll="0.0" yaw="39.5"/>
    <waypoint x="-63.11" y="164.42" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="-18.67" y="164.22" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
  </route>
  <route id="29" town="Town01">
    <waypoint x="-87.40" y="95.34" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="-87.79" y="128.34" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="-90.26" y="159.90" z="0.00" pitch="0.0" roll="0.0" yaw="123.6"/>
    <waypoint x="-104.36" y="167.87" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-119.27" y="167.70" z="0.00" pitch="0.0" roll="0.0" yaw="-179.3"/>
    <waypoint x="-153.06" y="167.30" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
  </route>
  <route id="30" town="Town01">
    <waypoint x="-202.44" y="28.97" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-202.61" y="-4.03" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-202.75" y="-36.03" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-202.56" y="-68.17" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="-202.31" y="-98.19" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
  </route>
  <route id="31" town="Town01">
    <waypoint x="-202.48" y="21.42" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-202.70" y="-21.58" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="-200.93" y="-33.25" z="0.00" pitch="0.0" roll="0.0" yaw="-60.4"/>
    <waypoint x="-193.88" y="-40.16" z="0.00" pitch="0.0" roll="0.0" yaw="-29.4"/>
    <waypoint x="-174.01" y="-41.66" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-128.91" y="-41.26" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
  </route>
  <route id="32" town="Town01">
    <waypoint x="-198.79" y="-99.76" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-199.16" y="-55.76" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-199.15" y="-13.12" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-198.92" y="32.10" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
  </route>
  <route id="33" town="Town01">
    <waypoint x="-198.70" y="-110.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-199.07" y="-65.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-199.17" y="-53.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-194.50" y="-44.48" z="0.00" pitch="0.0" roll="0.0" yaw="39.9"/>
    <waypoint x="-172.81" y="-41.65" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-142.18" y="-41.37" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
  </route>
  <route id="34" town="Town01">
    <waypoint x="-123.21" y="-37.71" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-155.21" y="-37.99" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-187.21" y="-38.28" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-199.16" y="-28.16" z="0.00" pitch="0.0" roll="0.0" yaw="100.5"/>
    <waypoint x="-199.15" y="-13.23" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
    <waypoint x="-198.93" y="31.43" z="0.00" pitch="0.0" roll="0.0" yaw="89.7"/>
  </route>
  <route id="35" town="Town01">
    <waypoint x="-127.74" y="-37.75" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-160.74" y="-38.04" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-192.59" y="-39.34" z="0.00" pitch="0.0" roll="0.0" yaw="-157.3"/>
    <waypoint x="-202.64" y="-52.18" z="0.00" pitch="0.0" roll="0.0" yaw="-98.0"/>
    <waypoint x="-202.56" y="-67.25" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="-202.19" y="-112.65" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
  </route>
  <route id="36" town="Town01">
    <waypoint x="-89.32" y="-146.24" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-89.67" y="-107.24" z="0.00" pitch="0.0" roll="0.0" yaw="90.4"/>
    <waypoint x="-89.68" y="-69.53" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-89.66" y="-57.17" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="37" town="Town01">
    <waypoint x="-89.32" y="-146.24" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-89.52" y="-124.24" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-89.62" y="-113.24" z="0.00" pitch="0.0" roll="0.0" yaw="90.5"/>
    <waypoint x="-84.57" y="-103.91" z="0.00" pitch="0.0" roll="0.0" yaw="35.9"/>
    <waypoint x="-43.27" y="-101.33" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-33.20" y="-101.26" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
  </route>
  <route id="38" town="Town01">
    <waypoint x="-93.16" y="-57.17" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-93.21" y="-99.17" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-92.88" y="-139.17" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="-92.82" y="-146.27" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
  </route>
  <route id="39" town="Town01">
    <waypoint x="-93.16" y="-57.17" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-93.20" y="-79.17" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-92.68" y="-90.11" z="0.00" pitch="0.0" roll="0.0" yaw="-71.9"/>
    <waypoint x="-86.17" y="-98.75" z="0.00" pitch="0.0" roll="0.0" yaw="-35.9"/>
    <waypoint x="-45.06" y="-101.34" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-16.64" y="-101.16" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
  </route>
  <route id="40" town="Town01">
    <waypoint x="-16.38" y="-97.66" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-49.38" y="-97.86" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-81.34" y="-98.47" z="0.00" pitch="0.0" roll="0.0" yaw="-166.1"/>
    <waypoint x="-92.76" y="-110.15" z="0.00" pitch="0.0" roll="0.0" yaw="-103.0"/>
    <waypoint x="-93.01" y="-124.98" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
    <waypoint x="-92.82" y="-146.27" z="0.00" pitch="0.0" roll="0.0" yaw="-89.5"/>
  </route>
  <route id="41" town="Town01">
    <waypoint x="-23.24" y="-97.70" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-68.24" y="-97.98" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-80.22" y="-97.85" z="0.00" pitch="0.0" roll="0.0" yaw="169.6"/>
    <waypoint x="-88.55" y="-91.15" z="0.00" pitch="0.0" roll="0.0" yaw="117.0"/>
    <waypoint x="-89.68" y="-69.53" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-89.66" y="-57.17" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="42" town="Town01">
    <waypoint x="-89.70" y="-81.88" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-89.52" y="-37.88" z="0.00" pitch="0.0" roll="0.0" yaw="89.1"/>
    <waypoint x="-88.43" y="5.38" z="0.00" pitch="0.0" roll="0.0" yaw="88.5"/>
    <waypoint x="-87.71" y="31.99" z="0.00" pitch="0.0" roll="0.0" yaw="88.5"/>
  </route>
  <route id="43" town="Town01">
    <waypoint x="-89.70" y="-81.88" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-89.74" y="-50.88" z="0.00" pitch="0.0" roll="0.0" yaw="98.5"/>
    <waypoint x="-100.20" y="-38.38" z="0.00" pitch="0.0" roll="0.0" yaw="158.1"/>
    <waypoint x="-115.09" y="-37.63" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-145.07" y="-37.90" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-156.96" y="-38.01" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
  </route>
  <route id="44" town="Town01">
    <waypoint x="-91.06" y="37.70" z="0.00" pitch="0.0" roll="0.0" yaw="-91.5"/>
    <waypoint x="-92.03" y="1.71" z="0.00" pitch="0.0" roll="0.0" yaw="-91.5"/>
    <waypoint x="-92.96" y="-34.27" z="0.00" pitch="0.0" roll="0.0" yaw="-91.1"/>
    <waypoint x="-93.18" y="-69.52" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-93.20" y="-81.87" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="45" town="Town01">
    <waypoint x="-91.33" y="27.78" z="0.00" pitch="0.0" roll="0.0" yaw="-91.5"/>
    <waypoint x="-92.48" y="-15.20" z="0.00" pitch="0.0" roll="0.0" yaw="-91.5"/>
    <waypoint x="-98.33" y="-35.30" z="0.00" pitch="0.0" roll="0.0" yaw="-144.9"/>
    <waypoint x="-118.52" y="-37.66" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-164.15" y="-38.07" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
  </route>
  <route id="46" town="Town01">
    <waypoint x="-159.18" y="-41.53" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-114.18" y="-41.12" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-102.21" y="-41.34" z="0.00" pitch="0.0" roll="0.0" yaw="-16.4"/>
    <waypoint x="-94.11" y="-48.31" z="0.00" pitch="0.0" roll="0.0" yaw="-62.9"/>
    <waypoint x="-93.18" y="-69.52" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-93.20" y="-81.87" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="47" town="Town01">
    <waypoint x="-152.50" y="-41.47" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-108.50" y="-41.07" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-97.03" y="-38.51" z="0.00" pitch="0.0" roll="0.0" yaw="32.6"/>
    <waypoint x="-90.12" y="-30.16" z="0.00" pitch="0.0" roll="0.0" yaw="66.9"/>
    <waypoint x="-88.83" y="-9.43" z="0.00" pitch="0.0" roll="0.0" yaw="88.5"/>
    <waypoint x="-87.88" y="25.95" z="0.00" pitch="0.0" roll="0.0" yaw="88.5"/>
  </route>
  <route id="48" town="Town01">
    <waypoint x="-88.82" y="-9.20" z="0.00" pitch="0.0" roll="0.0" yaw="88.5"/>
    <waypoint x="-87.93" y="23.79" z="0.00" pitch="0.0" roll="0.0" yaw="88.5"/>
    <waypoint x="-87.12" y="56.78" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="-87.31" y="88.54" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="-87.70" y="121.04" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
  </route>
  <route id="49" town="Town01">
    <waypoint x="-88.73" y="-5.68" z="0.00" pitch="0.0" roll="0.0" yaw="88.5"/>
    <waypoint x="-87.57" y="37.30" z="0.00" pitch="0.0" roll="0.0" yaw="88.5"/>
    <waypoint x="-87.09" y="48.28" z="0.00" pitch="0.0" roll="0.0" yaw="78.2"/>
    <waypoint x="-80.44" y="56.67" z="0.00" pitch="0.0" roll="0.0" yaw="31.1"/>
    <waypoint x="-60.03" y="58.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="-28.02" y="58.51" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
  </route>
  <route id="50" town="Town01">
    <waypoint x="-91.20" y="121.29" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
    <waypoint x="-90.68" y="77.29" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
    <waypoint x="-91.19" y="33.01" z="0.00" pitch="0.0" roll="0.0" yaw="-91.5"/>
    <waypoint x="-92.36" y="-10.60" z="0.00" pitch="0.0" roll="0.0" yaw="-91.5"/>
  </route>
  <route id="51" town="Town01">
    <waypoint x="-91.40" y="137.45" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
    <waypoint x="-90.99" y="103.45" z="0.00" pitch="0.0" roll="0.0" yaw="-89.3"/>
    <waypoint x="-90.08" y="69.51" z="0.00" pitch="0.0" roll="0.0" yaw="-71.3"/>
    <waypoint x="-78.16" y="58.35" z="0.00" pitch="0.0" roll="0.0" yaw="-13.0"/>
    <waypoint x="-62.05" y="58.19" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="-18.75" y="58.59" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
  </route>
  <route id="52" town="Town01">
    <waypoint x="-21.25" y="62.07" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-52.25" y="61.78" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-82.77" y="59.22" z="0.00" pitch="0.0" roll="0.0" yaw="-147.5"/>
    <waypoint x="-90.84" y="46.13" z="0.00" pitch="0.0" roll="0.0" yaw="-91.5"/>
    <waypoint x="-91.22" y="31.96" z="0.00" pitch="0.0" roll="0.0" yaw="-91.5"/>
    <waypoint x="-91.88" y="7.15" z="0.00" pitch="0.0" roll="0.0" yaw="-91.5"/>
    <waypoint x="-92.53" y="-16.91" z="0.00" pitch="0.0" roll="0.0" yaw="-91.5"/>
  </route>
  <route id="53" town="Town01">
    <waypoint x="-18.39" y="62.10" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-49.39" y="61.80" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-79.28" y="62.33" z="0.00" pitch="0.0" roll="0.0" yaw="158.5"/>
    <waypoint x="-87.15" y="75.04" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="-87.32" y="89.12" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
    <waypoint x="-87.73" y="123.37" z="0.00" pitch="0.0" roll="0.0" yaw="90.7"/>
  </route>
  <route id="54" town="Town01">
    <waypoint x="-11.73" y="58.66" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="21.27" y="58.97" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="54.27" y="59.28" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="86.80" y="59.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="132.27" y="59.45" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="55" town="Town01">
    <waypoint x="-8.75" y="58.69" z="0.00" pitch="0.0" roll="0.0" yaw="0.6"/>
    <waypoint x="36.25" y="59.11" z="0.00" pitch="0.0" roll="0.0" yaw="0.5"/>
    <waypoint x="48.24" y="59.06" z="0.00" pitch="0.0" roll="0.0" yaw="-10.2"/>
    <waypoint x="56.67" y="52.51" z="0.00" pitch="0.0" roll="0.0" yaw="-63.0"/>
    <waypoint x="57.84" y="31.47" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="57.70" y="-3.42" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
  </route>
  <route id="56" town="Town01">
    <waypoint x="119.45" y="62.93" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="74.45" y="62.86" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="29.73" y="62.55" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-6.16" y="62.21" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
  </route>
  <route id="57" town="Town01">
    <waypoint x="124.87" y="62.94" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="79.87" y="62.87" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="68.02" y="61.79" z="0.00" pitch="0.0" roll="0.0" yaw="-157.8"/>
    <waypoint x="59.93" y="54.58" z="0.00" pitch="0.0" roll="0.0" yaw="-119.7"/>
    <waypoint x="57.85" y="33.62" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="57.75" y="9.97" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="57.66" y="-13.76" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
  </route>
  <route id="58" town="Town01">
    <waypoint x="61.15" y="-15.22" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="61.29" y="19.78" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="59.96" y="53.54" z="0.00" pitch="0.0" roll="0.0" yaw="116.1"/>
    <waypoint x="45.57" y="62.70" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="29.22" y="62.55" z="0.00" pitch="0.0" roll="0.0" yaw="-179.4"/>
    <waypoint x="-8.18" y="62.19" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
  </route>
  <route id="59" town="Town01">
    <waypoint x="61.20" y="-2.97" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="61.37" y="39.03" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="67.63" y="57.74" z="0.00" pitch="0.0" roll="0.0" yaw="31.3"/>
    <waypoint x="87.29" y="59.38" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="111.32" y="59.42" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="135.20" y="59.46" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="60" town="Town01">
    <waypoint x="61.20" y="-80.94" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="61.08" y="-37.94" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="61.23" y="4.05" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="61.33" y="29.54" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
  </route>
  <route id="61" town="Town01">
    <waypoint x="61.20" y="-80.94" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="61.13" y="-60.94" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="61.26" y="-50.95" z="0.00" pitch="0.0" roll="0.0" yaw="79.5"/>
    <waypoint x="66.11" y="-43.59" z="0.00" pitch="0.0" roll="0.0" yaw="39.5"/>
    <waypoint x="102.85" y="-41.13" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="128.40" y="-41.09" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="62" town="Town01">
    <waypoint x="57.81" y="25.14" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="57.68" y="-6.86" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="57.58" y="-37.86" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="57.66" y="-69.20" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="57.70" y="-80.95" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
  </route>
  <route id="63" town="Town01">
    <waypoint x="57.80" y="22.58" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="57.63" y="-21.42" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="59.16" y="-32.15" z="0.00" pitch="0.0" roll="0.0" yaw="-60.5"/>
    <waypoint x="66.89" y="-39.75" z="0.00" pitch="0.0" roll="0.0" yaw="-26.1"/>
    <waypoint x="88.18" y="-41.15" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="120.79" y="-41.10" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
  </route>
  <route id="64" town="Town01">
    <waypoint x="130.96" y="-37.58" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="97.96" y="-37.64" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="65.43" y="-39.96" z="0.00" pitch="0.0" roll="0.0" yaw="-146.9"/>
    <waypoint x="57.61" y="-54.14" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="57.66" y="-69.20" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="57.70" y="-80.95" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
  </route>
  <route id="65" town="Town01">
    <waypoint x="134.53" y="-37.58" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="102.53" y="-37.63" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="71.53" y="-37.63" z="0.00" pitch="0.0" roll="0.0" yaw="176.3"/>
    <waypoint x="61.13" y="-26.91" z="0.00" pitch="0.0" roll="0.0" yaw="93.5"/>
    <waypoint x="61.16" y="-12.19" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="61.26" y="11.09" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="61.35" y="34.15" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
  </route>
  <route id="66" town="Town01">
    <waypoint x="60.65" y="-145.83" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="61.15" y="-106.83" z="0.00" pitch="0.0" roll="0.0" yaw="89.5"/>
    <waypoint x="61.16" y="-69.19" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="61.12" y="-57.44" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
  </route>
  <route id="67" town="Town01">
    <waypoint x="60.65" y="-145.83" z="0.00" pitch="0.0" roll="0.0" yaw="89.3"/>
    <waypoint x="61.08" y="-112.83" z="0.00" pitch="0.0" roll="0.0" yaw="89.2"/>
    <waypoint x="52.59" y="-99.05" z="0.00" pitch="0.0" roll="0.0" yaw="150.3"/>
    <waypoint x="37.91" y="-97.32" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="5.73" y="-97.52" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-6.19" y="-97.60" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
  </route>
  <route id="68" town="Town01">
    <waypoint x="57.62" y="-57.45" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="57.71" y="-98.45" z="0.00" pitch="0.0" roll="0.0" yaw="-90.3"/>
    <waypoint x="57.24" y="-138.57" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="57.15" y="-145.78" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
  </route>
  <route id="69" town="Town01">
    <waypoint x="57.62" y="-57.45" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="57.70" y="-79.45" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="56.56" y="-90.25" z="0.00" pitch="0.0" roll="0.0" yaw="-116.7"/>
    <waypoint x="49.26" y="-96.76" z="0.00" pitch="0.0" roll="0.0" yaw="-163.0"/>
    <waypoint x="7.08" y="-97.52" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-4.39" y="-97.59" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
  </route>
  <route id="70" town="Town01">
    <waypoint x="0.70" y="-101.06" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="38.70" y="-100.82" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="48.67" y="-101.08" z="0.00" pitch="0.0" roll="0.0" yaw="-16.6"/>
    <waypoint x="55.71" y="-106.39" z="0.00" pitch="0.0" roll="0.0" yaw="-54.8"/>
    <waypoint x="57.43" y="-124.13" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
    <waypoint x="57.15" y="-145.78" z="0.00" pitch="0.0" roll="0.0" yaw="-90.8"/>
  </route>
  <route id="71" town="Town01">
    <waypoint x="-16.54" y="-101.16" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="18.46" y="-100.95" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="52.19" y="-99.20" z="0.00" pitch="0.0" roll="0.0" yaw="29.9"/>
    <waypoint x="61.22" y="-84.69" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="61.16" y="-69.19" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="61.12" y="-57.44" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
  </route>
</routes>
