<!--
  A car parked in the right lane of a four-lane two-way street of Town05 (road 32,
  the southbound lanes, south-west of the town centre); a pedestrian steps out
  from in front of it, hidden by it until then, and crosses the ego's lane when
  the ego comes within 16 m of the car.

  Route: town05_tiny.xml route 9 (suite town05_tiny, routes subset 9), which
  drives the left lane (lane 86) of this stretch, passes the car on its left and
  turns left 22 m after it; the frame is 35 m along that route.

  Frame: origin on the ego's lane centre line (lane 86), x along the driving
  direction, y to the left, z up on the road surface; metres. The parked car is
  in the right lane (lane 87), 3.5 m to the right (y = -3.5), its front at x = 2.3;
  the pedestrian crosses at x = 3.1 from y = -2.6 to y = 3.2 (into the oncoming
  lane) at 1.5 m/s.

  Classes: the parked car is "vehicle" (10) and static (it does not move); the
  pedestrian is "pedestrian" (4), a scripted actor (a mocap body).
-->
<mujoco model="pedestrian_behind_car">
  <custom>
    <text name="mjtown" data='{
      "name": "pedestrian_behind_car",
      "description": "A pedestrian steps out from in front of a car parked in the right lane and crosses the ego lane when the ego is within 16 m.",
      "town": "Town05",
      "placement": {"route": "town05_tiny.xml", "id": 9, "s": 35.0, "offset": 0.0},
      "actors": [
        {
          "body": "walker",
          "path": [[3.1, -2.6], [3.1, 3.2]],
          "speed": 1.5,
          "trigger": {"distance": 16.0, "point": [0.0, -3.5]}
        }
      ]
    }'/>
  </custom>
  <worldbody>
    <!-- The parked car: 4.6 m long, 1.9 m wide, in the right lane. -->
    <body name="parked_car" pos="0 -3.5 0" childclass="car">
      <geom name="body_lower" type="box" size="2.3 0.95 0.4" pos="0 0 0.6" rgba="0.55 0.1 0.1 1"/>
      <geom name="cabin" type="box" size="1.3 0.85 0.35" pos="-0.3 0 1.35" rgba="0.2 0.22 0.25 1"/>
      <geom name="wheel_fl" type="cylinder" size="0.33 0.12" pos="1.4 0.85 0.33" euler="90 0 0" rgba="0.05 0.05 0.05 1"/>
      <geom name="wheel_fr" type="cylinder" size="0.33 0.12" pos="1.4 -0.85 0.33" euler="90 0 0" rgba="0.05 0.05 0.05 1"/>
      <geom name="wheel_rl" type="cylinder" size="0.33 0.12" pos="-1.4 0.85 0.33" euler="90 0 0" rgba="0.05 0.05 0.05 1"/>
      <geom name="wheel_rr" type="cylinder" size="0.33 0.12" pos="-1.4 -0.85 0.33" euler="90 0 0" rgba="0.05 0.05 0.05 1"/>
    </body>

    <!-- The pedestrian: origin at the feet; it waits just ahead of the car's front
         bumper and faces along its path (across the road, to the left). -->
    <body name="walker" childclass="person">
      <geom name="torso" type="capsule" size="0.2 0.45" pos="0 0 1.05" rgba="0.2 0.4 0.7 1"/>
      <geom name="head" type="sphere" size="0.12" pos="0 0 1.7" rgba="0.85 0.65 0.5 1"/>
      <geom name="legs" type="box" size="0.1 0.18 0.3" pos="0 0 0.3" rgba="0.2 0.2 0.25 1"/>
    </body>
  </worldbody>
</mujoco>
