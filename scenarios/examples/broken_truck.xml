<!--
  A broken-down truck in the right lane of a Town05 street (road 13, eastbound,
  north-west of the town centre), and a pedestrian who steps out from in front of it
  into the road when the ego comes within 20 m of the truck.

  Route: town05_tiny.xml route 180 (suite town05_tiny, routes subset 180) drives
  this lane and reaches the truck 37 m after its start.

  Frame: origin at the truck's centre on the lane's centre line, x along the
  driving direction, y to the left, z up from the road surface; metres. The truck
  is 8 m long: its rear is at x = -4.

  Classes: the truck is "vehicle" (10) and static (it does not move); the
  pedestrian is "pedestrian" (4), a scripted actor (a mocap body).
-->
<mujoco model="broken_truck">
  <custom>
    <text name="mjtown" data='{
      "name": "broken_truck",
      "description": "A truck broken down in the right lane; a pedestrian steps out from in front of it when the ego is within 20 m.",
      "town": "Town05",
      "placement": {"lane": "nearest", "x": -90.0, "y": 40.3, "s": 0.0, "offset": 0.0},
      "actors": [
        {
          "body": "walker",
          "path": [[4.8, -1.2], [4.8, 5.5]],
          "speed": 1.4,
          "trigger": {"distance": 20.0, "point": [0.0, 0.0]}
        }
      ]
    }'/>
  </custom>
  <worldbody>
    <body name="truck" childclass="truck">
      <geom name="cab" type="box" size="1.1 1.25 1.5" pos="2.9 0 1.9" rgba="0.85 0.85 0.82 1"/>
      <geom name="cargo" type="box" size="2.9 1.25 1.7" pos="-1.1 0 2.0" rgba="0.75 0.75 0.78 1"/>
      <geom name="chassis" type="box" size="4.0 1.1 0.25" pos="0 0 0.6" rgba="0.15 0.15 0.15 1"/>
      <geom name="hazard_l" type="box" size="0.02 0.1 0.05" pos="-4.01 1.0 0.9" rgba="1 0.55 0 1" contype="0" conaffinity="0"/>
      <geom name="hazard_r" type="box" size="0.02 0.1 0.05" pos="-4.01 -1.0 0.9" rgba="1 0.55 0 1" contype="0" conaffinity="0"/>
    </body>

    <!-- The pedestrian: origin at the feet; it faces along its path. -->
    <body name="walker" childclass="person">
      <geom name="torso" type="capsule" size="0.2 0.45" pos="0 0 1.05"/>
      <geom name="head" type="sphere" size="0.12" pos="0 0 1.7" rgba="0.85 0.65 0.5 1"/>
      <geom name="legs" type="box" size="0.1 0.18 0.3" pos="0 0 0.3" rgba="0.2 0.2 0.25 1"/>
    </body>
  </worldbody>
</mujoco>
