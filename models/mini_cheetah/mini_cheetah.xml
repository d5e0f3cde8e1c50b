<!-- Mini Cheetah, written from the published facts restated in docs/MODEL.md.
     Leg order FR, FL, HR, HL; right legs mirror the left ones in y.
     Rotors (0.055 kg each) are welded child bodies of the link that carries them, so they
     move with it (lumped); their reflected inertia I_rotor * gear^2 is the joint armature.
     This file holds the robot only: the scenes add ground, light and terrain. -->
<mujoco model="mini_cheetah">
  <!-- the published thigh inertia breaks the triangle inequality by about 4%: let the compiler
       raise its smallest principal moment to the bound -->
  <compiler angle="radian" autolimits="true" balanceinertia="true"/>
  <option timestep="0.0005"/>

  <default>
    <!-- robot geoms collide with the terrain but never with each other -->
    <geom contype="2" conaffinity="1" condim="3" friction="0.8 0.02 0.01"/>
    <joint type="hinge" damping="0.01" frictionloss="0.2" limited="true"/>
    <default class="abad">
      <!-- armature = 63e-6 kg m^2 * 6^2 -->
      <joint axis="1 0 0" range="-2.0944 2.0944" armature="0.002268"/>
      <motor ctrlrange="-17 17"/>
    </default>
    <default class="hip">
      <joint axis="0 -1 0" range="-2.0944 2.0944" armature="0.002268"/>
      <motor ctrlrange="-17 17"/>
    </default>
    <default class="knee">
      <!-- armature = 63e-6 kg m^2 * 9.33^2 -->
      <joint axis="0 -1 0" range="-2.7053 2.7053" armature="0.0054840807"/>
      <motor ctrlrange="-26 26"/>
    </default>
    <default class="visual">
      <geom contype="0" conaffinity="0" group="1" rgba="0.25 0.25 0.28 1" mass="0"/>
    </default>
    <default class="collision">
      <geom group="3" rgba="0.8 0.3 0.3 0.4" mass="0"/>
    </default>
    <default class="foot">
      <geom type="sphere" size="0.015" group="3" rgba="0.1 0.1 0.1 1" mass="0"/>
    </default>
    <default class="touch">
      <site type="sphere" size="0.019" group="4" rgba="0 1 0 0.2"/>
    </default>
  </default>

  <worldbody>
    <body name="body" pos="0 0 0.3">
      <freejoint name="root"/>
      <inertial pos="0 0 0" mass="3.3" diaginertia="0.011253 0.036203 0.042673"/>
      <geom name="body_collision" class="collision" type="box" size="0.19 0.049 0.05"/>
      <geom class="visual" type="box" size="0.19 0.07 0.05" rgba="0.6 0.6 0.65 1"/>
      <site name="imu" pos="0 0 0" size="0.01"/>
      <body name="FR_abad" pos="0.19 -0.049 0">
        <inertial pos="0 -0.036 0" mass="0.54" fullinertia="381e-6 560e-6 444e-6 -5.8e-05 0.45e-6 -9.5e-07"/>
        <joint name="FR_abad" class="abad"/>
        <geom class="visual" type="cylinder" size="0.045 0.025" pos="0 -0.030 0" zaxis="0 1 0"/>
        <body name="FR_hip_rotor" pos="0 -0.040 0">
          <inertial pos="0 0 0" mass="0.055" diaginertia="33e-6 63e-6 33e-6"/>
        </body>
        <body name="FR_hip" pos="0 -0.062 0">
          <inertial pos="0 0.016 -0.02" mass="0.634" fullinertia="1983e-6 2103e-6 408e-6 -0.000245 -13e-6 1.5e-06"/>
          <joint name="FR_hip" class="hip"/>
          <geom class="visual" type="capsule" size="0.022" fromto="0 0 0 0 0 -0.209"/>
          <body name="FR_knee_rotor" pos="0 0 0">
            <inertial pos="0 0 0" mass="0.055" diaginertia="33e-6 63e-6 33e-6"/>
          </body>
          <body name="FR_knee" pos="0 0 -0.209">
            <inertial pos="0 0 -0.061" mass="0.064" diaginertia="245e-6 248e-6 6e-6"/>
            <joint name="FR_knee" class="knee"/>
            <geom class="visual" type="capsule" size="0.012" fromto="0 0 0 0 -0.004 -0.195"/>
            <geom name="FR_knee_collision" class="collision" type="sphere" size="0.02"/>
            <geom name="FR_foot" class="foot" pos="0 -0.004 -0.195"/>
            <site name="FR_foot" pos="0 -0.004 -0.195" size="0.005"/>
            <site name="FR_foot_touch" class="touch" pos="0 -0.004 -0.195"/>
          </body>
        </body>
      </body>
      <body name="FR_abad_rotor" pos="0.125 -0.049 0">
        <inertial pos="0 0 0" mass="0.055" diaginertia="63e-6 33e-6 33e-6"/>
      </body>
      <body name="FL_abad" pos="0.19 0.049 0">
        <inertial pos="0 0.036 0" mass="0.54" fullinertia="381e-6 560e-6 444e-6 5.8e-05 0.45e-6 9.5e-07"/>
        <joint name="FL_abad" class="abad"/>
        <geom class="visual" type="cylinder" size="0.045 0.025" pos="0 0.030 0" zaxis="0 1 0"/>
        <body name="FL_hip_rotor" pos="0 0.040 0">
          <inertial pos="0 0 0" mass="0.055" diaginertia="33e-6 63e-6 33e-6"/>
        </body>
        <body name="FL_hip" pos="0 0.062 0">
          <inertial pos="0 -0.016 -0.02" mass="0.634" fullinertia="1983e-6 2103e-6 408e-6 0.000245 -13e-6 -1.5e-06"/>
          <joint name="FL_hip" class="hip"/>
          <geom class="visual" type="capsule" size="0.022" fromto="0 0 0 0 0 -0.209"/>
          <body name="FL_knee_rotor" pos="0 0 0">
            <inertial pos="0 0 0" mass="0.055" diaginertia="33e-6 63e-6 33e-6"/>
          </body>
          <body name="FL_knee" pos="0 0 -0.209">
            <inertial pos="0 0 -0.061" mass="0.064" diaginertia="245e-6 248e-6 6e-6"/>
            <joint name="FL_knee" class="knee"/>
            <geom class="visual" type="capsule" size="0.012" fromto="0 0 0 0 0.004 -0.195"/>
            <geom name="FL_knee_collision" class="collision" type="sphere" size="0.02"/>
            <geom name="FL_foot" class="foot" pos="0 0.004 -0.195"/>
            <site name="FL_foot" pos="0 0.004 -0.195" size="0.005"/>
            <site name="FL_foot_touch" class="touch" pos="0 0.004 -0.195"/>
          </body>
        </body>
      </body>
      <body name="FL_abad_rotor" pos="0.125 0.049 0">
        <inertial pos="0 0 0" mass="0.055" diaginertia="63e-6 33e-6 33e-6"/>
      </body>
      <body name="HR_abad" pos="-0.19 -0.049 0">
        <inertial pos="0 -0.036 0" mass="0.54" fullinertia="381e-6 560e-6 444e-6 -5.8e-05 0.45e-6 -9.5e-07"/>
        <joint name="HR_abad" class="abad"/>
        <geom class="visual" type="cylinder" size="0.045 0.025" pos="0 -0.030 0" zaxis="0 1 0"/>
        <body name="HR_hip_rotor" pos="0 -0.040 0">
          <inertial pos="0 0 0" mass="0.055" diaginertia="33e-6 63e-6 33e-6"/>
        </body>
        <body name="HR_hip" pos="0 -0.062 0">
          <inertial pos="0 0.016 -0.02" mass="0.634" fullinertia="1983e-6 2103e-6 408e-6 -0.000245 -13e-6 1.5e-06"/>
          <joint name="HR_hip" class="hip"/>
          <geom class="visual" type="capsule" size="0.022" fromto="0 0 0 0 0 -0.209"/>
          <body name="HR_knee_rotor" pos="0 0 0">
            <inertial pos="0 0 0" mass="0.055" diaginertia="33e-6 63e-6 33e-6"/>
          </body>
          <body name="HR_knee" pos="0 0 -0.209">
            <inertial pos="0 0 -0.061" mass="0.064" diaginertia="245e-6 248e-6 6e-6"/>
            <joint name="HR_knee" class="knee"/>
            <geom class="visual" type="capsule" size="0.012" fromto="0 0 0 0 -0.004 -0.195"/>
            <geom name="HR_knee_collision" class="collision" type="sphere" size="0.02"/>
            <geom name="HR_foot" class="foot" pos="0 -0.004 -0.195"/>
            <site name="HR_foot" pos="0 -0.004 -0.195" size="0.005"/>
            <site name="HR_foot_touch" class="touch" pos="0 -0.004 -0.195"/>
          </body>
        </body>
      </body>
      <body name="HR_abad_rotor" pos="-0.125 -0.049 0">
        <inertial pos="0 0 0" mass="0.055" diaginertia="63e-6 33e-6 33e-6"/>
      </body>
      <body name="HL_abad" pos="-0.19 0.049 0">
        <inertial pos="0 0.036 0" mass="0.54" fullinertia="381e-6 560e-6 444e-6 5.8e-05 0.45e-6 9.5e-07"/>
        <joint name="HL_abad" class="abad"/>
        <geom class="visual" type="cylinder" size="0.045 0.025" pos="0 0.030 0" zaxis="0 1 0"/>
        <body name="HL_hip_rotor" pos="0 0.040 0">
          <inertial pos="0 0 0" mass="0.055" diaginertia="33e-6 63e-6 33e-6"/>
        </body>
        <body name="HL_hip" pos="0 0.062 0">
          <inertial pos="0 -0.016 -0.02" mass="0.634" fullinertia="1983e-6 2103e-6 408e-6 0.000245 -13e-6 -1.5e-06"/>
          <joint name="HL_hip" class="hip"/>
          <geom class="visual" type="capsule" size="0.022" fromto="0 0 0 0 0 -0.209"/>
          <body name="HL_knee_rotor" pos="0 0 0">
            <inertial pos="0 0 0" mass="0.055" diaginertia="33e-6 63e-6 33e-6"/>
          </body>
          <body name="HL_knee" pos="0 0 -0.209">
            <inertial pos="0 0 -0.061" mass="0.064" diaginertia="245e-6 248e-6 6e-6"/>
            <joint name="HL_knee" class="knee"/>
            <geom class="visual" type="capsule" size="0.012" fromto="0 0 0 0 0.004 -0.195"/>
            <geom name="HL_knee_collision" class="collision" type="sphere" size="0.02"/>
            <geom name="HL_foot" class="foot" pos="0 0.004 -0.195"/>
            <site name="HL_foot" pos="0 0.004 -0.195" size="0.005"/>
            <site name="HL_foot_touch" class="touch" pos="0 0.004 -0.195"/>
          </body>
        </body>
      </body>
      <body name="HL_abad_rotor" pos="-0.125 0.049 0">
        <inertial pos="0 0 0" mass="0.055" diaginertia="63e-6 33e-6 33e-6"/>
      </body>
    </body>
  </worldbody>

  <actuator>
    <motor name="FR_abad" joint="FR_abad" class="abad"/>
    <motor name="FR_hip" joint="FR_hip" class="hip"/>
    <motor name="FR_knee" joint="FR_knee" class="knee"/>
    <motor name="FL_abad" joint="FL_abad" class="abad"/>
    <motor name="FL_hip" joint="FL_hip" class="hip"/>
    <motor name="FL_knee" joint="FL_knee" class="knee"/>
    <motor name="HR_abad" joint="HR_abad" class="abad"/>
    <motor name="HR_hip" joint="HR_hip" class="hip"/>
    <motor name="HR_knee" joint="HR_knee" class="knee"/>
    <motor name="HL_abad" joint="HL_abad" class="abad"/>
    <motor name="HL_hip" joint="HL_hip" class="hip"/>
    <motor name="HL_knee" joint="HL_knee" class="knee"/>
  </actuator>

  <sensor>
    <gyro name="imu_gyro" site="imu"/>
    <accelerometer name="imu_accel" site="imu"/>
    <framequat name="imu_quat" objtype="site" objname="imu"/>
    <touch name="FR_touch" site="FR_foot_touch"/>
    <touch name="FL_touch" site="FL_foot_touch"/>
    <touch name="HR_touch" site="HR_foot_touch"/>
    <touch name="HL_touch" site="HL_foot_touch"/>
  </sensor>
</mujoco>
