<!--
  A lane closure on a four-lane two-way street of Town05 (road 14, the westbound
  lanes, north of the town centre): a barrier and a works truck close the right lane for
  14 m behind a taper of cones, with a warning sign on the right shoulder. The ego
  must change to the left lane and back before its right turn, or stop.

  Route: town05_tiny.xml route 185 (suite town05_tiny, routes subset 185), which
  drives the right lane (lane 45) of this stretch and turns right at its end;
  the frame is 25 m along that route.

  Frame: origin on the closed lane's centre line (lane 45), x along the driving
  direction, y to the left (towards the open lane 44), z up on the road surface;
  metres. The lane is 3.5 m wide: everything between y = -1.75 and y = 1.75 stays
  in the closed lane.

  Classes: cones and the barrier are "static" (19); the truck is "vehicle" (10);
  the sign's plate is "traffic_sign" (12) on a "pole" (5).
-->
<mujoco model="lane_closure">
  <custom>
    <text name="mjtown" data='{
      "name": "lane_closure",
      "description": "Cones, a barrier and a parked works truck close the right lane for 14 m; the ego changes to the left lane or stops.",
      "town": "Town05",
      "placement": {"route": "town05_tiny.xml", "id": 185, "s": 25.0, "offset": 0.0}
    }'/>
  </custom>
  <asset>
    <material name="hazard_orange" rgba="1 0.45 0 1" specular="0.2"/>
    <material name="stripes" rgba="0.95 0.95 0.95 1" specular="0.1"/>
  </asset>
  <worldbody>
    <!-- Warning sign 20 m before the closure, on the right edge of the road. -->
    <body name="sign" pos="-20 -2.2 0">
      <geom name="sign_pole" class="pole" type="cylinder" size="0.05 1.0" pos="0 0 1.0" rgba="0.6 0.6 0.62 1"/>
      <geom name="sign_plate" class="sign" type="box" size="0.03 0.45 0.4" pos="0 0 2.2"/>
    </body>

    <!-- Taper: cones from the right edge to the left edge of the closed lane. -->
    <geom name="cone_0" class="cone" type="cylinder" size="0.18 0.35" pos="-10 -1.4 0.35" material="hazard_orange"/>
    <geom name="cone_1" class="cone" type="cylinder" size="0.18 0.35" pos="-8 -0.7 0.35" material="hazard_orange"/>
    <geom name="cone_2" class="cone" type="cylinder" size="0.18 0.35" pos="-6 0.0 0.35" material="hazard_orange"/>
    <geom name="cone_3" class="cone" type="cylinder" size="0.18 0.35" pos="-4 0.7 0.35" material="hazard_orange"/>
    <geom name="cone_4" class="cone" type="cylinder" size="0.18 0.35" pos="-2 1.4 0.35" material="hazard_orange"/>
    <geom name="cone_5" class="cone" type="cylinder" size="0.18 0.35" pos="4 1.4 0.35" material="hazard_orange"/>
    <geom name="cone_6" class="cone" type="cylinder" size="0.18 0.35" pos="8 1.4 0.35" material="hazard_orange"/>
    <geom name="cone_7" class="cone" type="cylinder" size="0.18 0.35" pos="12 1.4 0.35" material="hazard_orange"/>

    <!-- The barrier across the closed lane, with white stripes. -->
    <body name="barrier" pos="0 0 0">
      <geom name="barrier_board" class="barrier" type="box" size="0.1 1.5 0.25" pos="0 0 0.85" material="hazard_orange"/>
      <geom name="barrier_leg_l" class="barrier" type="box" size="0.1 0.08 0.3" pos="0 1.35 0.3" rgba="0.3 0.3 0.3 1"/>
      <geom name="barrier_leg_r" class="barrier" type="box" size="0.1 0.08 0.3" pos="0 -1.35 0.3" rgba="0.3 0.3 0.3 1"/>
      <geom name="barrier_stripe" class="barrier" type="box" size="0.02 1.5 0.06" pos="-0.1 0 0.85" material="stripes" contype="0" conaffinity="0"/>
    </body>

    <!-- The works truck parked in the closed lane behind the barrier. -->
    <body name="works_truck" pos="7 0 0" childclass="truck">
      <geom name="truck_cab" type="box" size="0.9 1.1 1.2" pos="2.4 0 1.5" rgba="0.95 0.75 0.1 1"/>
      <geom name="truck_bed" type="box" size="2.2 1.1 0.6" pos="-0.7 0 1.1" rgba="0.85 0.85 0.8 1"/>
      <geom name="truck_chassis" type="box" size="3.3 1.0 0.25" pos="0 0 0.55" rgba="0.15 0.15 0.15 1"/>
    </body>
  </worldbody>
</mujoco>
