<!--
  Road works closing the right lane of a two-lane street in Town05 (road 8, the
  eastbound lanes west of the town centre).

  Route: town05_tiny.xml route 108 (suite town05_tiny, routes subset 108) drives
  the closed lane and reaches the barrier 37 m after its start.

  Frame: origin on the closed lane's centre line, x along the driving direction,
  y to the left (towards the open lane), z up from the road surface; metres. The
  lane is 3.5 m wide, so everything between y = -1.75 and y = 1.75 stays in the
  closed lane.

  Classes: cones and the barrier are "static" (19), as CARLA tags its traffic
  cones and street barriers; the warning sign's plate is "traffic_sign" (12) on a
  "pole" (5).
-->
<mujoco model="roadworks">
  <custom>
    <text name="mjtown" data='{
      "name": "roadworks",
      "description": "Road works close the right lane: a warning sign, a taper of cones and a barrier. The ego must change to the left lane.",
      "town": "Town05",
      "placement": {"lane": "nearest", "x": -90.0, "y": -51.4, "s": 0.0, "offset": 0.0}
    }'/>
  </custom>
  <asset>
    <material name="stripes" rgba="0.95 0.95 0.95 1" specular="0.1"/>
  </asset>
  <worldbody>
    <!-- Warning sign 25 m before the works, on the right shoulder. -->
    <body name="sign" pos="-25 -2.6 0">
      <geom name="sign_pole" class="pole" type="cylinder" size="0.05 1.0" pos="0 0 1.0" rgba="0.6 0.6 0.62 1"/>
      <geom name="sign_plate" class="sign" type="box" size="0.03 0.45 0.4" pos="0 0 2.2"/>
    </body>

    <!-- Taper: cones from the right edge across the lane, then along its left edge. -->
    <geom name="cone_0" class="cone" type="cylinder" size="0.18 0.35" pos="-12 -1.4 0.35"/>
    <geom name="cone_1" class="cone" type="cylinder" size="0.18 0.35" pos="-10 -0.85 0.35"/>
    <geom name="cone_2" class="cone" type="cylinder" size="0.18 0.35" pos="-8 -0.3 0.35"/>
    <geom name="cone_3" class="cone" type="cylinder" size="0.18 0.35" pos="-6 0.25 0.35"/>
    <geom name="cone_4" class="cone" type="cylinder" size="0.18 0.35" pos="-4 0.8 0.35"/>
    <geom name="cone_5" class="cone" type="cylinder" size="0.18 0.35" pos="-2 1.35 0.35"/>
    <geom name="cone_6" class="cone" type="cylinder" size="0.18 0.35" pos="4 1.35 0.35"/>
    <geom name="cone_7" class="cone" type="cylinder" size="0.18 0.35" pos="8 1.35 0.35"/>
    <geom name="cone_8" class="cone" type="cylinder" size="0.18 0.35" pos="12 1.35 0.35"/>

    <!-- The barrier across the closed lane, with its white stripes. -->
    <body name="barrier" pos="0 0 0">
      <geom name="barrier_board" class="barrier" type="box" size="0.1 1.5 0.25" pos="0 0 0.85"/>
      <geom name="barrier_leg_l" class="barrier" type="box" size="0.1 0.08 0.3" pos="0 1.35 0.3" rgba="0.3 0.3 0.3 1"/>
      <geom name="barrier_leg_r" class="barrier" type="box" size="0.1 0.08 0.3" pos="0 -1.35 0.3" rgba="0.3 0.3 0.3 1"/>
      <geom name="barrier_stripe" class="barrier" type="box" size="0.02 1.5 0.06" pos="-0.1 0 0.85" material="stripes" contype="0" conaffinity="0"/>
    </body>
  </worldbody>
</mujoco>
