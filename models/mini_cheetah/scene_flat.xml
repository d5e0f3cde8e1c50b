<!-- Flat ground for the Mini Cheetah. The ground's friction governs every contact
     (priority 1). The experiment layer writes the slope scenes in this same form. -->
<mujoco model="mini_cheetah_flat">
  <include file="mini_cheetah.xml"/>
  <visual>
    <headlight ambient="0.4 0.4 0.4" diffuse="0.6 0.6 0.6"/>
  </visual>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.3 0.35 0.4" rgb2="0.2 0.25 0.3" width="512" height="512"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance="0.1"/>
  </asset>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="0 0 0.05" material="grid" contype="1" conaffinity="1" priority="1" friction="0.8 0.02 0.01"/>
  </worldbody>
</mujoco>
