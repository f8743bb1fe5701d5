<?xml version="1.0" encoding="utf-8"?>
<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north, z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->
<routes>
  <route id="0" town="Town04">
    <waypoint x="214.02" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="182.02" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="151.02" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="121.12" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="76.69" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="1" town="Town04">
    <waypoint x="229.89" y="246.06" z="0.00" pitch="0.0" roll="0.0" yaw="173.3"/>
    <waypoint x="192.91" y="246.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="155.91" y="246.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="120.17" y="246.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="95.91" y="246.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="71.05" y="246.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="2" town="Town04">
    <waypoint x="214.27" y="242.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="182.27" y="242.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="151.27" y="242.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="121.63" y="242.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="79.79" y="242.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="3" town="Town04">
    <waypoint x="216.19" y="268.00" z="2.97" pitch="0.0" roll="0.0" yaw="-112.5"/>
    <waypoint x="204.51" y="256.18" z="1.96" pitch="0.0" roll="0.0" yaw="-156.0"/>
    <waypoint x="187.80" y="254.12" z="0.98" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="153.88" y="252.96" z="0.02" pitch="0.0" roll="0.0" yaw="-170.0"/>
    <waypoint x="120.72" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="97.08" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="74.33" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="4" town="Town04">
    <waypoint x="-86.19" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-118.19" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-150.19" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-182.28" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-219.11" y="250.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="5" town="Town04">
    <waypoint x="-76.40" y="246.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-111.40" y="246.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-146.40" y="246.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-180.35" y="246.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-211.39" y="246.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="6" town="Town04">
    <waypoint x="-78.62" y="242.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-112.62" y="242.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-146.62" y="242.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-179.51" y="242.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-203.62" y="242.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-227.04" y="242.57" z="0.00" pitch="0.0" roll="0.0" yaw="-175.4"/>
  </route>
  <route id="7" town="Town04">
    <waypoint x="-81.56" y="242.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-115.56" y="242.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-147.70" y="247.17" z="0.01" pitch="0.0" roll="0.0" yaw="150.6"/>
    <waypoint x="-179.41" y="254.12" z="0.52" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-202.96" y="255.54" z="1.86" pitch="0.0" roll="0.0" yaw="160.5"/>
    <waypoint x="-212.68" y="262.35" z="2.57" pitch="0.0" roll="0.0" yaw="130.7"/>
    <waypoint x="-217.62" y="272.45" z="3.25" pitch="0.0" roll="0.0" yaw="100.9"/>
  </route>
  <route id="8" town="Town04">
    <waypoint x="227.53" y="-229.21" z="0.00" pitch="0.0" roll="0.0" yaw="-173.9"/>
    <waypoint x="190.55" y="-229.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="154.55" y="-229.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="119.11" y="-229.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="86.43" y="-229.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="9" town="Town04">
    <waypoint x="223.63" y="-233.28" z="0.00" pitch="0.0" roll="0.0" yaw="-177.5"/>
    <waypoint x="188.63" y="-233.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="154.63" y="-233.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="120.94" y="-233.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="75.67" y="-233.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="10" town="Town04">
    <waypoint x="221.87" y="-237.10" z="0.00" pitch="0.0" roll="0.0" yaw="-178.9"/>
    <waypoint x="186.87" y="-237.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="152.87" y="-237.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="118.87" y="-237.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="85.47" y="-237.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="11" town="Town04">
    <waypoint x="210.68" y="-237.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="179.68" y="-237.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="149.91" y="-231.45" z="0.00" pitch="0.0" roll="0.0" yaw="149.8"/>
    <waypoint x="121.15" y="-225.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="99.12" y="-225.86" z="0.00" pitch="0.0" roll="0.0" yaw="176.9"/>
    <waypoint x="88.63" y="-222.88" z="0.00" pitch="0.0" roll="0.0" yaw="149.6"/>
    <waypoint x="80.57" y="-215.26" z="0.00" pitch="0.0" roll="0.0" yaw="122.2"/>
  </route>
  <route id="12" town="Town04">
    <waypoint x="-71.06" y="-229.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-107.06" y="-229.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-143.06" y="-229.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-179.34" y="-229.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-202.06" y="-229.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-226.05" y="-229.36" z="0.00" pitch="0.0" roll="0.0" yaw="175.3"/>
  </route>
  <route id="13" town="Town04">
    <waypoint x="-83.82" y="-233.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-115.82" y="-233.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-147.82" y="-233.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-178.89" y="-233.38" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-223.31" y="-233.30" z="0.00" pitch="0.0" roll="0.0" yaw="177.5"/>
  </route>
  <route id="14" town="Town04">
    <waypoint x="-75.76" y="-237.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-110.76" y="-237.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-145.76" y="-237.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-180.97" y="-237.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-213.88" y="-237.12" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="15" town="Town04">
    <waypoint x="-87.29" y="-222.02" z="0.00" pitch="0.0" roll="0.0" yaw="-147.2"/>
    <waypoint x="-119.53" y="-225.88" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-151.36" y="-228.01" z="0.00" pitch="0.0" roll="0.0" yaw="-169.4"/>
    <waypoint x="-182.15" y="-229.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    <waypoint x="-218.60" y="-229.62" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
  </route>
  <route id="16" town="Town04">
    <waypoint x="-18.37" y="-78.31" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-60.37" y="-78.02" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-102.53" y="-78.03" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-124.37" y="-78.13" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-144.63" y="-70.84" z="0.00" pitch="0.0" roll="0.0" yaw="126.6"/>
  </route>
  <route id="17" town="Town04">
    <waypoint x="-18.37" y="-78.31" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-59.37" y="-78.02" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-76.17" y="-88.23" z="0.00" pitch="0.0" roll="0.0" yaw="-115.5"/>
    <waypoint x="-77.19" y="-107.50" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-77.13" y="-131.07" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-77.07" y="-155.43" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
  </route>
  <route id="18" town="Town04">
    <waypoint x="-147.48" y="-72.88" z="0.00" pitch="0.0" roll="0.0" yaw="-53.4"/>
    <waypoint x="-132.28" y="-81.54" z="0.00" pitch="0.0" roll="0.0" yaw="-5.1"/>
    <waypoint x="-115.29" y="-81.59" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-81.29" y="-81.45" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-47.46" y="-81.61" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="-18.40" y="-81.81" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
  </route>
  <route id="19" town="Town04">
    <waypoint x="-148.73" y="-70.99" z="0.00" pitch="0.0" roll="0.0" yaw="-59.1"/>
    <waypoint x="-135.49" y="-80.96" z="0.00" pitch="0.0" roll="0.0" yaw="-13.6"/>
    <waypoint x="-120.55" y="-81.62" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="-88.55" y="-81.48" z="0.00" pitch="0.0" roll="0.0" yaw="-3.5"/>
    <waypoint x="-80.70" y="-85.39" z="0.00" pitch="0.0" roll="0.0" yaw="-47.1"/>
    <waypoint x="-77.26" y="-92.43" z="0.00" pitch="0.0" roll="0.0" yaw="-86.2"/>
    <waypoint x="-77.19" y="-107.32" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-77.13" y="-131.43" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="-77.07" y="-154.37" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
  </route>
  <route id="20" town="Town04">
    <waypoint x="-57.15" y="-81.54" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="-14.15" y="-81.84" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="27.43" y="-81.74" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="56.83" y="-81.54" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
  </route>
  <route id="21" town="Town04">
    <waypoint x="-57.15" y="-81.54" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="-17.15" y="-81.82" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="-6.59" y="-79.66" z="0.00" pitch="0.0" roll="0.0" yaw="32.7"/>
    <waypoint x="0.06" y="-72.36" z="0.00" pitch="0.0" roll="0.0" yaw="63.7"/>
    <waypoint x="1.38" y="-53.22" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="1.42" y="-8.38" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="22" town="Town04">
    <waypoint x="56.81" y="-78.04" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="13.81" y="-78.34" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="-28.06" y="-78.24" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-57.13" y="-78.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
  </route>
  <route id="23" town="Town04">
    <waypoint x="56.81" y="-78.04" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="18.81" y="-78.30" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="2.52" y="-71.41" z="0.00" pitch="0.0" roll="0.0" yaw="117.1"/>
    <waypoint x="1.38" y="-52.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="1.40" y="-27.61" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="1.42" y="-3.48" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
  </route>
  <route id="24" town="Town04">
    <waypoint x="-2.08" y="-5.29" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-2.10" y="-37.29" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-2.22" y="-68.29" z="0.00" pitch="0.0" roll="0.0" yaw="-100.7"/>
    <waypoint x="-13.25" y="-78.34" z="0.00" pitch="0.0" roll="0.0" yaw="-176.6"/>
    <waypoint x="-28.06" y="-78.24" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-57.13" y="-78.04" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
  </route>
  <route id="25" town="Town04">
    <waypoint x="-2.09" y="-12.97" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-2.11" y="-43.97" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="0.39" y="-74.43" z="0.00" pitch="0.0" roll="0.0" yaw="-56.9"/>
    <waypoint x="13.79" y="-81.84" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="27.43" y="-81.74" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="56.83" y="-81.54" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
  </route>
  <route id="26" town="Town04">
    <waypoint x="17.62" y="-81.81" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="61.62" y="-81.51" z="0.00" pitch="0.0" roll="0.0" yaw="0.4"/>
    <waypoint x="104.17" y="-81.54" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="136.65" y="-80.59" z="0.00" pitch="0.0" roll="0.0" yaw="18.7"/>
  </route>
  <route id="27" town="Town04">
    <waypoint x="138.14" y="-76.21" z="0.00" pitch="0.0" roll="0.0" yaw="-152.8"/>
    <waypoint x="107.45" y="-78.06" z="0.00" pitch="0.0" roll="0.0" yaw="179.7"/>
    <waypoint x="77.45" y="-77.95" z="0.00" pitch="0.0" roll="0.0" yaw="-179.9"/>
    <waypoint x="47.01" y="-78.11" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="17.60" y="-78.31" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
  </route>
  <route id="28" town="Town04">
    <waypoint x="76.91" y="-156.50" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="76.93" y="-122.50" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="76.03" y="-88.62" z="0.00" pitch="0.0" roll="0.0" yaw="111.8"/>
    <waypoint x="63.49" y="-78.14" z="0.00" pitch="0.0" roll="0.0" yaw="172.3"/>
    <waypoint x="47.01" y="-78.11" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
    <waypoint x="17.60" y="-78.31" z="0.00" pitch="0.0" roll="0.0" yaw="-179.6"/>
  </route>
  <route id="29" town="Town04">
    <waypoint x="76.92" y="-143.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="76.94" y="-101.70" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="77.26" y="-90.73" z="0.00" pitch="0.0" roll="0.0" yaw="73.4"/>
    <waypoint x="84.17" y="-82.55" z="0.00" pitch="0.0" roll="0.0" yaw="27.2"/>
    <waypoint x="103.97" y="-81.54" z="0.00" pitch="0.0" roll="0.0" yaw="-0.3"/>
    <waypoint x="135.88" y="-80.83" z="0.00" pitch="0.0" roll="0.0" yaw="15.8"/>
  </route>
  <route id="30" town="Town04">
    <waypoint x="-144.80" y="-70.61" z="0.00" pitch="0.0" roll="0.0" yaw="126.6"/>
    <waypoint x="-148.30" y="-37.35" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-148.34" y="-4.35" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="-148.31" y="27.34" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="-148.27" y="60.40" z="0.00" pitch="0.0" roll="0.0" yaw="88.9"/>
  </route>
  <route id="31" town="Town04">
    <waypoint x="-146.44" y="74.35" z="0.00" pitch="0.0" roll="0.0" yaw="-130.8"/>
    <waypoint x="-151.80" y="40.64" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-151.83" y="6.64" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-151.81" y="-27.63" z="0.00" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-151.48" y="-63.49" z="0.00" pitch="0.0" roll="0.0" yaw="-81.8"/>
  </route>
  <route id="32" town="Town04">
    <waypoint x="151.30" y="-64.00" z="0.00" pitch="0.0" roll="0.0" yaw="78.4"/>
    <waypoint x="151.62" y="-33.02" z="0.00" pitch="0.0" roll="0.0" yaw="90.2"/>
    <waypoint x="151.54" y="-2.03" z="0.00" pitch="0.0" roll="0.0" yaw="90.1"/>
    <waypoint x="151.60" y="27.51" z="0.00" pitch="0.0" roll="0.0" yaw="89.8"/>
    <waypoint x="151.62" y="61.61" z="0.00" pitch="0.0" roll="0.0" yaw="94.0"/>
  </route>
  <route id="33" town="Town04">
    <waypoint x="145.66" y="69.18" z="0.00" pitch="0.0" roll="0.0" yaw="-60.4"/>
    <waypoint x="148.13" y="36.63" z="0.00" pitch="0.0" roll="0.0" yaw="-90.2"/>
    <waypoint x="148.04" y="3.63" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="148.10" y="-27.98" z="0.00" pitch="0.0" roll="0.0" yaw="-89.8"/>
    <waypoint x="147.65" y="-64.30" z="0.00" pitch="0.0" roll="0.0" yaw="-104.5"/>
  </route>
  <route id="34" town="Town04">
    <waypoint x="-18.26" y="81.99" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-61.26" y="82.06" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-102.88" y="81.96" z="0.00" pitch="0.0" roll="0.0" yaw="-179.7"/>
    <waypoint x="-135.01" y="81.26" z="0.00" pitch="0.0" roll="0.0" yaw="-167.8"/>
  </route>
  <route id="35" town="Town04">
    <waypoint x="-138.09" y="76.45" z="0.00" pitch="0.0" roll="0.0" yaw="26.4"/>
    <waypoint x="-107.38" y="78.44" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="-77.38" y="78.56" z="0.00" pitch="0.0" roll="0.0" yaw="0.1"/>
    <waypoint x="-47.81" y="78.54" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-18.27" y="78.49" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="36" town="Town04">
    <waypoint x="-76.81" y="148.82" z="2.82" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-76.79" y="117.82" z="1.11" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-75.24" y="87.09" z="0.03" pitch="0.0" roll="0.0" yaw="-62.8"/>
    <waypoint x="-62.52" y="78.56" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-47.81" y="78.54" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-18.27" y="78.49" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
  </route>
  <route id="37" town="Town04">
    <waypoint x="-76.81" y="142.67" z="2.48" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-76.79" y="102.67" z="0.31" pitch="0.0" roll="0.0" yaw="-89.9"/>
    <waypoint x="-76.78" y="92.67" z="0.04" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-81.52" y="84.23" z="0.01" pitch="0.0" roll="0.0" yaw="-142.4"/>
    <waypoint x="-101.26" y="81.97" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-124.00" y="81.87" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="-145.17" y="75.69" z="0.00" pitch="0.0" roll="0.0" yaw="-136.5"/>
  </route>
  <route id="38" town="Town04">
    <waypoint x="-57.66" y="78.56" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-14.66" y="78.48" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="27.40" y="78.26" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="56.43" y="78.05" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
  </route>
  <route id="39" town="Town04">
    <waypoint x="-57.66" y="78.56" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-18.66" y="78.49" z="0.00" pitch="0.0" roll="0.0" yaw="-0.1"/>
    <waypoint x="-8.01" y="76.74" z="0.00" pitch="0.0" roll="0.0" yaw="-31.4"/>
    <waypoint x="-2.48" y="69.85" z="0.00" pitch="0.0" roll="0.0" yaw="-73.4"/>
    <waypoint x="-2.04" y="52.29" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-2.06" y="26.90" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-2.08" y="2.67" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
  </route>
  <route id="40" town="Town04">
    <waypoint x="56.46" y="81.55" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="13.46" y="81.86" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-28.11" y="82.01" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-57.65" y="82.06" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="41" town="Town04">
    <waypoint x="56.46" y="81.55" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="15.46" y="81.85" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="-1.13" y="71.43" z="0.00" pitch="0.0" roll="0.0" yaw="-112.4"/>
    <waypoint x="-2.04" y="52.52" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    <waypoint x="-2.06" y="28.55" z="0.00" pitch="0.0" roll="0.0" yaw="-90.1"/>
    <waypoint x="-2.07" y="4.06" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
  </route>
  <route id="42" town="Town04">
    <waypoint x="1.43" y="10.36" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="1.45" y="42.36" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="-0.18" y="73.07" z="0.00" pitch="0.0" roll="0.0" yaw="119.6"/>
    <waypoint x="-12.74" y="81.95" z="0.00" pitch="0.0" roll="0.0" yaw="176.9"/>
    <waypoint x="-28.11" y="82.01" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="-57.65" y="82.06" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
  </route>
  <route id="43" town="Town04">
    <waypoint x="1.44" y="19.91" z="0.00" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="1.47" y="59.91" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    <waypoint x="1.94" y="69.86" z="0.00" pitch="0.0" roll="0.0" yaw="73.1"/>
    <waypoint x="8.40" y="77.20" z="0.00" pitch="0.0" roll="0.0" yaw="26.6"/>
    <waypoint x="27.40" y="78.26" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="56.43" y="78.05" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
  </route>
  <route id="44" town="Town04">
    <waypoint x="17.72" y="78.33" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="60.72" y="78.02" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="102.75" y="78.04" z="0.00" pitch="0.0" roll="0.0" yaw="0.3"/>
    <waypoint x="127.72" y="78.15" z="0.00" pitch="0.0" roll="0.0" yaw="0.2"/>
    <waypoint x="139.26" y="75.60" z="0.00" pitch="0.0" roll="0.0" yaw="-32.0"/>
    <waypoint x="146.92" y="66.59" z="0.00" pitch="0.0" roll="0.0" yaw="-68.9"/>
  </route>
  <route id="45" town="Town04">
    <waypoint x="17.72" y="78.33" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="58.72" y="78.03" z="0.00" pitch="0.0" roll="0.0" yaw="-0.4"/>
    <waypoint x="75.52" y="88.25" z="0.03" pitch="0.0" roll="0.0" yaw="64.3"/>
    <waypoint x="76.60" y="106.71" z="0.49" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="76.66" y="150.66" z="2.90" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
  <route id="46" town="Town04">
    <waypoint x="137.27" y="80.39" z="0.00" pitch="0.0" roll="0.0" yaw="159.5"/>
    <waypoint x="106.42" y="81.56" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="76.42" y="81.45" z="0.00" pitch="0.0" roll="0.0" yaw="179.9"/>
    <waypoint x="46.78" y="81.62" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
    <waypoint x="17.74" y="81.83" z="0.00" pitch="0.0" roll="0.0" yaw="179.6"/>
  </route>
  <route id="47" town="Town04">
    <waypoint x="138.27" y="80.00" z="0.00" pitch="0.0" roll="0.0" yaw="156.6"/>
    <waypoint x="95.49" y="81.51" z="0.00" pitch="0.0" roll="0.0" yaw="-179.8"/>
    <waypoint x="84.59" y="82.19" z="0.01" pitch="0.0" roll="0.0" yaw="157.7"/>
    <waypoint x="77.54" y="88.99" z="0.03" pitch="0.0" roll="0.0" yaw="116.7"/>
    <waypoint x="76.61" y="108.90" z="0.60" pitch="0.0" roll="0.0" yaw="89.9"/>
    <waypoint x="76.65" y="141.85" z="2.42" pitch="0.0" roll="0.0" yaw="89.9"/>
  </route>
</routes>
