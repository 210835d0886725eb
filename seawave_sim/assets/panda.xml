<!--
  Franka Emika Panda with its parallel gripper, written for SeaWave from the published kinematics.

  Kinematics: Franka's published modified (Craig) DH table; each child body frame below is that
  table's frame i (translate a along x, rotate alpha about x, translate d along z; the joint then
  rotates about the body's z axis). Joint limits and torque limits: Franka's datasheet.
  Link masses: Franka's published identified values; the inertia tensors are computed by MuJoCo
  from the collision capsules (which carry those masses), close enough for a position-servoed arm
  with gravity compensation. Gripper: fingers travel 0..40 mm each (80 mm opening), 70 N force.

  Geometry is primitive capsules and boxes (no meshes) so that the model is self-contained,
  renders fast in software, and collision checking for the planner stays cheap.
  This file is a fragment: the scene builder includes it inside <worldbody>.
-->
<mujoco model="panda">
  <compiler angle="radian" autolimits="true"/>
  <default>
    <default class="panda">
      <joint damping="1" armature="0.1" frictionloss="0.1"/>
      <geom contype="1" conaffinity="1" group="2" condim="3" friction="1 0.005 0.0001" rgba="0.95 0.95 0.95 1"/>
      <default class="panda_dark">
        <geom rgba="0.15 0.15 0.17 1"/>
      </default>
      <default class="finger_pad">
        <geom condim="4" friction="1.5 0.01 0.001" solref="0.01 1" solimp="0.95 0.99 0.001" priority="1" rgba="0.2 0.2 0.22 1"/>
      </default>
    </default>
  </default>

  <worldbody>
    <body gravcomp="1" name="panda_link0" childclass="panda">
      <geom name="link0_c" type="cylinder" size="0.075 0.07" pos="-0.04 0 0.07" mass="0.63"/>
      <body gravcomp="1" name="panda_link1" pos="0 0 0.333">
        <joint name="joint1" axis="0 0 1" range="-2.8973 2.8973"/>
        <geom name="link1_c" type="capsule" fromto="0 0 -0.2 0 0 -0.06" size="0.06" mass="4.97"/>
        <geom name="link1_s" type="sphere" size="0.06" mass="0.001"/>
        <body gravcomp="1" name="panda_link2" quat="0.7071068 -0.7071068 0 0">
          <joint name="joint2" axis="0 0 1" range="-1.7628 1.7628"/>
          <geom name="link2_c" type="capsule" fromto="0 0 0 0 -0.2 0" size="0.06" mass="0.647"/>
          <body gravcomp="1" name="panda_link3" pos="0 -0.316 0" quat="0.7071068 0.7071068 0 0">
            <joint name="joint3" axis="0 0 1" range="-2.8973 2.8973"/>
            <geom name="link3_c" type="capsule" fromto="0 0 -0.12 0 0 0" size="0.055" mass="3.23"/>
            <geom name="link3_e" type="capsule" fromto="0 0 0 0.0825 0 0" size="0.055" mass="0.001"/>
            <body gravcomp="1" name="panda_link4" pos="0.0825 0 0" quat="0.7071068 0.7071068 0 0">
              <joint name="joint4" axis="0 0 1" range="-3.0718 -0.0698"/>
              <geom name="link4_c" type="capsule" fromto="0 0 0 -0.0825 0.08 0" size="0.055" class="panda_dark" mass="3.59"/>
              <body gravcomp="1" name="panda_link5" pos="-0.0825 0.384 0" quat="0.7071068 -0.7071068 0 0">
                <joint name="joint5" axis="0 0 1" range="-2.8973 2.8973"/>
                <geom name="link5_c" type="capsule" fromto="0 0 -0.26 0 0 -0.1" size="0.05" mass="1.23"/>
                <geom name="link5_b" type="capsule" fromto="0 0.06 -0.1 0 0.06 0" size="0.035" mass="0.001"/>
                <body gravcomp="1" name="panda_link6" quat="0.7071068 0.7071068 0 0">
                  <joint name="joint6" axis="0 0 1" range="-0.0175 3.7525"/>
                  <geom name="link6_c" type="capsule" fromto="0 0 -0.03 0.088 0 0" size="0.05" class="panda_dark" mass="1.67"/>
                  <body gravcomp="1" name="panda_link7" pos="0.088 0 0" quat="0.7071068 0.7071068 0 0">
                    <joint name="joint7" axis="0 0 1" range="-2.8973 2.8973"/>
                    <geom name="link7_c" type="cylinder" size="0.045 0.03" pos="0 0 0.06" class="panda_dark" mass="0.735"/>
                    <site name="flange" pos="0 0 0.107" size="0.005" rgba="1 0 0 0" group="4"/>
                    <!-- hand: rotated -45 deg about the flange z axis, as on the real robot -->
                    <body gravcomp="1" name="panda_hand" pos="0 0 0.107" quat="0.9238795 0 0 -0.3826834">
                      <geom name="hand_palm" type="box" size="0.025 0.09 0.022" pos="0 0 0.035" mass="0.73"/>
                      <geom name="hand_base" type="cylinder" size="0.04 0.01" pos="0 0 0.01" class="panda_dark" mass="0.001"/>
                      <site name="tcp" pos="0 0 0.1034" size="0.006" rgba="0 1 0 0" group="4"/>
                      <!-- eye-in-hand camera, 7 cm ahead of the palm, looking down along the fingers (10 deg back,
                           so the fingertips are in view); image up = away from the robot, as the front camera -->
                      <camera name="wrist" pos="0.07 0 0.02" xyaxes="0 1 0 0.985 0 0.174" fovy="80"/>
                      <body gravcomp="1" name="panda_leftfinger" pos="0 0 0.0584">
                        <joint name="finger_left" type="slide" axis="0 1 0" range="0 0.04" damping="10" armature="0.05" frictionloss="0"/>
                        <geom name="left_finger" type="box" size="0.01 0.006 0.02" pos="0 0.012 0.02" mass="0.015" class="panda_dark"/>
                        <geom name="left_pad" type="box" size="0.0085 0.004 0.012" pos="0 0.004 0.035" mass="0.001" class="finger_pad"/>
                      </body>
                      <body gravcomp="1" name="panda_rightfinger" pos="0 0 0.0584">
                        <joint name="finger_right" type="slide" axis="0 -1 0" range="0 0.04" damping="10" armature="0.05" frictionloss="0"/>
                        <geom name="right_finger" type="box" size="0.01 0.006 0.02" pos="0 -0.012 0.02" mass="0.015" class="panda_dark"/>
                        <geom name="right_pad" type="box" size="0.0085 0.004 0.012" pos="0 -0.004 0.035" mass="0.001" class="finger_pad"/>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <contact>
    <exclude body1="panda_link0" body2="panda_link1"/>
    <exclude body1="panda_link1" body2="panda_link2"/>
    <exclude body1="panda_link2" body2="panda_link3"/>
    <exclude body1="panda_link3" body2="panda_link4"/>
    <exclude body1="panda_link4" body2="panda_link5"/>
    <exclude body1="panda_link5" body2="panda_link6"/>
    <exclude body1="panda_link6" body2="panda_link7"/>
    <exclude body1="panda_link7" body2="panda_hand"/>
    <exclude body1="panda_link5" body2="panda_link7"/>
    <exclude body1="panda_hand" body2="panda_leftfinger"/>
    <exclude body1="panda_hand" body2="panda_rightfinger"/>
    <exclude body1="panda_leftfinger" body2="panda_rightfinger"/>
  </contact>

  <equality>
    <!-- both fingers move together, as the real gripper's single drive makes them -->
    <joint joint1="finger_left" joint2="finger_right" polycoef="0 1 0 0 0" solref="0.005 1"/>
  </equality>

  <actuator>
    <!-- joint position servos (the real arm runs an impedance controller); forcerange = datasheet torque limits -->
    <position name="act1" joint="joint1" kp="4500" kv="450" forcerange="-87 87" ctrlrange="-2.8973 2.8973"/>
    <position name="act2" joint="joint2" kp="4500" kv="450" forcerange="-87 87" ctrlrange="-1.7628 1.7628"/>
    <position name="act3" joint="joint3" kp="3500" kv="350" forcerange="-87 87" ctrlrange="-2.8973 2.8973"/>
    <position name="act4" joint="joint4" kp="3500" kv="350" forcerange="-87 87" ctrlrange="-3.0718 -0.0698"/>
    <position name="act5" joint="joint5" kp="2000" kv="200" forcerange="-12 12" ctrlrange="-2.8973 2.8973"/>
    <position name="act6" joint="joint6" kp="2000" kv="200" forcerange="-12 12" ctrlrange="-0.0175 3.7525"/>
    <position name="act7" joint="joint7" kp="2000" kv="200" forcerange="-12 12" ctrlrange="-2.8973 2.8973"/>
    <!-- gripper: target finger travel in metres, force-limited to the real gripper's 70 N -->
    <position name="act_gripper" joint="finger_left" kp="4000" kv="60" forcerange="-70 70" ctrlrange="0 0.04"/>
  </actuator>
</mujoco>
