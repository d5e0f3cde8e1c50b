<!-- A second quadruped of our own, not the Mini Cheetah: longer legs, a heavier and wider
     body, other names and other joint-axis signs. It exists to show that the controller
     takes every robot fact from the MJCF and robot.yaml: nothing in src/ knows it. -->
<mujoco model="test_quadruped">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.0005"/>

  <default>
    <geom contype="2" conaffinity="1" condim="3" friction="0.8 0.02 0.01"/>
    <joint type="hinge" damping="0.01" frictionloss="0.2" limited="true"/>
    <default class="hx">
      <joint axis="1 0 0" range="-1.5 1.5" armature="0.0025"/>
      <motor ctrlrange="-17 17"/>
    </default>
    <default class="hy">
      <!-- the hip and knee turn about +y here (the Mini Cheetah's about -y) -->
      <joint axis="0 1 0" range="-2.5 2.5" armature="0.0025"/>
      <motor ctrlrange="-17 17"/>
    </default>
    <default class="kn">
      <joint axis="0 1 0" range="-2.8 -0.2" armature="0.006"/>
      <motor ctrlrange="-26 26"/>
    </default>
    <default class="visual">
      <geom contype="0" conaffinity="0" group="1" rgba="0.3 0.35 0.3 1" mass="0"/>
    </default>
    <default class="collision">
      <geom group="3" rgba="0.8 0.3 0.3 0.4" mass="0"/>
    </default>
  </default>

  <worldbody>
    <body name="trunk" pos="0 0 0.37">
      <freejoint name="floating"/>
      <inertial pos="0.01 0 0.005" mass="5.0" diaginertia="0.022 0.085 0.095"/>
      <geom name="trunk_collision" class="collision" type="box" size="0.23 0.07 0.05"/>
      <geom class="visual" type="box" size="0.23 0.09 0.05"/>
      <site name="imu" pos="0 0 0" size="0.01"/>
      <body name="rf_hx" pos="0.23 -0.07 0">
        <inertial pos="0 -0.03 0" mass="0.6" diaginertia="5e-4 6e-4 5e-4"/>
        <joint name="rf_hx" class="hx"/>
        <body name="rf_hy" pos="0 -0.075 0">
          <inertial pos="0 0 -0.05" mass="0.8" diaginertia="4e-3 4e-3 6e-4"/>
          <joint name="rf_hy" class="hy"/>
          <geom class="visual" type="capsule" size="0.024" fromto="0 0 0 0 0 -0.24"/>
          <body name="rf_kn" pos="0 0 -0.24">
            <inertial pos="0 0 -0.08" mass="0.1" diaginertia="5e-4 5e-4 1e-5"/>
            <joint name="rf_kn" class="kn"/>
            <geom class="visual" type="capsule" size="0.013" fromto="0 0 0 0 0 -0.23"/>
            <geom name="rf_kn_collision" class="collision" type="sphere" size="0.022"/>
            <geom name="rf_foot" type="sphere" size="0.02" pos="0 0 -0.23" group="3" mass="0"/>
            <site name="rf_foot" pos="0 0 -0.23" size="0.005"/>
            <site name="rf_foot_touch" type="sphere" size="0.024" pos="0 0 -0.23" group="4"/>
          </body>
        </body>
      </body>
      <body name="lf_hx" pos="0.23 0.07 0">
        <inertial pos="0 0.03 0" mass="0.6" diaginertia="5e-4 6e-4 5e-4"/>
        <joint name="lf_hx" class="hx"/>
        <body name="lf_hy" pos="0 0.075 0">
          <inertial pos="0 0 -0.05" mass="0.8" diaginertia="4e-3 4e-3 6e-4"/>
          <joint name="lf_hy" class="hy"/>
          <geom class="visual" type="capsule" size="0.024" fromto="0 0 0 0 0 -0.24"/>
          <body name="lf_kn" pos="0 0 -0.24">
            <inertial pos="0 0 -0.08" mass="0.1" diaginertia="5e-4 5e-4 1e-5"/>
            <joint name="lf_kn" class="kn"/>
            <geom class="visual" type="capsule" size="0.013" fromto="0 0 0 0 0 -0.23"/>
            <geom name="lf_kn_collision" class="collision" type="sphere" size="0.022"/>
            <geom name="lf_foot" type="sphere" size="0.02" pos="0 0 -0.23" group="3" mass="0"/>
            <site name="lf_foot" pos="0 0 -0.23" size="0.005"/>
            <site name="lf_foot_touch" type="sphere" size="0.024" pos="0 0 -0.23" group="4"/>
          </body>
        </body>
      </body>
      <body name="rh_hx" pos="-0.23 -0.07 0">
        <inertial pos="0 -0.03 0" mass="0.6" diaginertia="5e-4 6e-4 5e-4"/>
        <joint name="rh_hx" class="hx"/>
        <body name="rh_hy" pos="0 -0.075 0">
          <inertial pos="0 0 -0.05" mass="0.8" diaginertia="4e-3 4e-3 6e-4"/>
          <joint name="rh_hy" class="hy"/>
          <geom class="visual" type="capsule" size="0.024" fromto="0 0 0 0 0 -0.24"/>
          <body name="rh_kn" pos="0 0 -0.24">
            <inertial pos="0 0 -0.08" mass="0.1" diaginertia="5e-4 5e-4 1e-5"/>
            <joint name="rh_kn" class="kn"/>
            <geom class="visual" type="capsule" size="0.013" fromto="0 0 0 0 0 -0.23"/>
            <geom name="rh_kn_collision" class="collision" type="sphere" size="0.022"/>
            <geom name="rh_foot" type="sphere" size="0.02" pos="0 0 -0.23" group="3" mass="0"/>
            <site name="rh_foot" pos="0 0 -0.23" size="0.005"/>
            <site name="rh_foot_touch" type="sphere" size="0.024" pos="0 0 -0.23" group="4"/>
          </body>
        </body>
      </body>
      <body name="lh_hx" pos="-0.23 0.07 0">
        <inertial pos="0 0.03 0" mass="0.6" diaginertia="5e-4 6e-4 5e-4"/>
        <joint name="lh_hx" class="hx"/>
        <body name="lh_hy" pos="0 0.075 0">
          <inertial pos="0 0 -0.05" mass="0.8" diaginertia="4e-3 4e-3 6e-4"/>
          <joint name="lh_hy" class="hy"/>
          <geom class="visual" type="capsule" size="0.024" fromto="0 0 0 0 0 -0.24"/>
          <body name="lh_kn" pos="0 0 -0.24">
            <inertial pos="0 0 -0.08" mass="0.1" diaginertia="5e-4 5e-4 1e-5"/>
            <joint name="lh_kn" class="kn"/>
            <geom class="visual" type="capsule" size="0.013" fromto="0 0 0 0 0 -0.23"/>
            <geom name="lh_kn_collision" class="collision" type="sphere" size="0.022"/>
            <geom name="lh_foot" type="sphere" size="0.02" pos="0 0 -0.23" group="3" mass="0"/>
            <site name="lh_foot" pos="0 0 -0.23" size="0.005"/>
            <site name="lh_foot_touch" type="sphere" size="0.024" pos="0 0 -0.23" group="4"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <motor name="rf_hx" joint="rf_hx" class="hx"/>
    <motor name="rf_hy" joint="rf_hy" class="hy"/>
    <motor name="rf_kn" joint="rf_kn" class="kn"/>
    <motor name="lf_hx" joint="lf_hx" class="hx"/>
    <motor name="lf_hy" joint="lf_hy" class="hy"/>
    <motor name="lf_kn" joint="lf_kn" class="kn"/>
    <motor name="rh_hx" joint="rh_hx" class="hx"/>
    <motor name="rh_hy" joint="rh_hy" class="hy"/>
    <motor name="rh_kn" joint="rh_kn" class="kn"/>
    <motor name="lh_hx" joint="lh_hx" class="hx"/>
    <motor name="lh_hy" joint="lh_hy" class="hy"/>
    <motor name="lh_kn" joint="lh_kn" class="kn"/>
  </actuator>

  <sensor>
    <gyro name="imu_gyro" site="imu"/>
    <accelerometer name="imu_accel" site="imu"/>
    <framequat name="imu_quat" objtype="site" objname="imu"/>
    <touch name="rf_touch" site="rf_foot_touch"/>
    <touch name="lf_touch" site="lf_foot_touch"/>
    <touch name="rh_touch" site="rh_foot_touch"/>
    <touch name="lh_touch" site="lh_foot_touch"/>
  </sensor>
</mujoco>
