<!--
  DOLPHIN Mk II-like semi-submersible survey vehicle in six degrees of
  freedom, for auvdive: the hull, mast, bow and stern planes and thruster of
  models/dolphin_mk2.xml (whose header gives how every number shared with
  it was chosen; they are kept here unchanged so that the vertical plane
  identifies as the vertical-plane model does), plus a rudder.

  Joints of the hull body, in this order: slides along world x, y, z
  (surge, sway, heave), then hinges about the body's z, y, x axes through
  the body origin (yaw, pitch, roll): MuJoCo composes them as
  Rz(yaw) Ry(pitch) Rx(roll), the SNAME z-y-x Euler angles (with MuJoCo's
  y to port and z up; src/physics/hydrodynamics_6dof.h converts).

  Added mass: NOT joint armature. The hull joints carry none; the
  body-frame added mass M_A (numeric "added_mass" below, scaled to the
  wetted hull, plus the wetted mast's sway added mass) is written into
  MuJoCo's mass matrix as J^T M_A J inside every evaluation of the
  dynamics, and the matrix refactored, so that it stays implicit in the
  acceleration at every attitude (src/physics/hydrodynamics_6dof.h).

  What is new here and where the numbers come from (SI, radians):
  - added_mass [a_x a_y a_z a_p a_q a_r]: the vertical model's armature
    a_x = 142.295, a_z = 2703.61, a_q = 4181.31 kg (m^2); by the hull's axial
    symmetry a_y = a_z and a_r = a_q; a hull of revolution has no roll
    added inertia, a_p = 0 (the mast's comes from its strips in the code).
  - Rudder: an upper and a lower blade on one vertical hinge at the stern
    planes' station (x = -1.32871 m), each blade the same size as one stern
    fin (0.261 x 0.261 m, AR 2, total 0.136531 m^2, CL_alpha 2.60258 /rad):
    the cruciform tail's vertical pair is its horizontal pair turned by 90
    deg, so the rudder's yaw authority N_dr equals the stern planes' pitch
    authority M_ds (tail volume S x / (V^(2/3) L) the same in both planes).
    Positive rudder (hinge about MuJoCo +z, leading edge to port, trailing
    edge to starboard) turns the nose to starboard. Blade centres at
    +-0.510197 m from the axis (like the stern fins' spans).
  - Elevator halves: each plane's two fins act at their own span
    (fin_span_y), so rolling moves them through the water (roll damping).
  - Mast side loads: chord 0.30 m (along x), side drag Cd 1.0 on the chord
    (a 3:1 faired strut broadside), added mass rho pi (c/2)^2 per metre
    (an ellipse moving along its minor axis), Froude-Krylov on its
    section; on mast_segments segments of the wetted length.
  - roll_damping 100 N m s/rad, linear, for the hull's skin friction and
    the fin roots: a damping ratio of about 0.05 at the roll resonance
    (W BG / (I_xx + mast added inertia) = 1121 / 905 -> 1.11 rad/s); the
    fins, rudder and mast add their own (quadratic) roll damping.
  - bg: the vertical model's BG = 0.0393558 m (perturb.bg scales it by
    moving the centre of gravity vertically).
  - Mass: the rudder body's 0.5 kg is taken off the hull and the hull's
    centre of gravity moved so that the vehicle's mass (2903.67723 kg),
    centre of gravity and pitch inertia are the vertical model's.
-->
<mujoco model="dolphin_mk2_6dof">
  <compiler angle="radian" autolimits="true"/>
  <!-- no contacts and no constraint solver: the servos and the slew limiter bound the elevators -->
  <option timestep="0.001" integrator="Euler" gravity="0 0 -9.81">
    <flag contact="disable" constraint="disable"/>
  </option>

  <custom>
    <numeric name="water_density" data="1025"/>
    <!-- hull strips: station forward of the CG, equivalent diameter, length -->
    <numeric name="hull_strip_x" data="2.15294 1.85594 1.55894 1.26194 0.964938 0.667938 0.370938 0.0739384 -0.223062 -0.520062 -0.817062 -1.11406 -1.41106 -1.70806 -2.00506 -2.30206 -2.59906 -2.89606 -3.19306 -3.49006"/>
    <numeric name="hull_strip_diameter" data="0.471765 0.766575 0.91249 0.978552 0.989999 0.99 0.99 0.99 0.99 0.9671 0.892104 0.815096 0.738093 0.661098 0.584113 0.507142 0.430195 0.353287 0.276447 0.199759"/>
    <numeric name="hull_strip_length" data="0.297 0.297 0.297 0.297 0.297 0.297 0.297 0.297 0.297 0.297 0.297 0.297 0.297 0.297 0.297 0.297 0.297 0.297 0.297 0.297"/>
    <numeric name="hull_axis_z" data="0.00458757"/>
    <numeric name="hull_cross_flow_cd" data="0.65"/>
    <numeric name="hull_inertia_cm" data="1.95"/>
    <numeric name="hull_axial_cd" data="0.2"/>
    <numeric name="hull_frontal_area" data="0.769769"/>
    <numeric name="hull_reference_length" data="5.94"/>
    <!-- Z'w Z'q M'w M'q -->
    <numeric name="hull_linear_coefficients" data="-0.0403446 -0.0132464 -0.023005 -0.0021707"/>
    <!-- mast: x, base z, top z (z up, body frame) -->
    <numeric name="mast_geometry" data="0 0.499588 3.00459"/>
    <numeric name="mast_section_area" data="0.0225"/>
    <numeric name="mast_thickness" data="0.1"/>
    <numeric name="mast_axial_cd" data="0.05"/>
    <!-- elevators [bow, stern] -->
    <numeric name="fin_area" data="0.232979 0.136531"/>
    <numeric name="fin_lift_slope" data="2.60258 2.60258"/>
    <numeric name="fin_aspect_ratio" data="2 2"/>
    <numeric name="fin_efficiency" data="0.9 0.9"/>
    <numeric name="fin_cd0" data="0.01 0.01"/>
    <numeric name="fin_stall_angle" data="0.40 0.40"/>
    <numeric name="fin_stall_width" data="0.12 0.12"/>
    <!-- 6-DOF: body-frame added mass [a_x a_y a_z a_p a_q a_r] -->
    <numeric name="added_mass" data="142.295 2703.61 2703.61 0 4181.31 4181.31"/>
    <numeric name="bg" data="0.0393558"/>
    <numeric name="roll_damping" data="100"/>
    <numeric name="mast_chord" data="0.3"/>
    <numeric name="mast_side_cd" data="1.0"/>
    <numeric name="mast_segments" data="4"/>
    <!-- elevator fins' span positions |y| [bow, stern] -->
    <numeric name="fin_span_y" data="0.665653 0.510197"/>
    <!-- rudder: total area of both blades, lift slope, AR, e, cd0, stall, width, blade |z| -->
    <numeric name="rudder_area" data="0.136531"/>
    <numeric name="rudder_lift_slope" data="2.60258"/>
    <numeric name="rudder_aspect_ratio" data="2"/>
    <numeric name="rudder_efficiency" data="0.9"/>
    <numeric name="rudder_cd0" data="0.01"/>
    <numeric name="rudder_stall" data="0.40 0.12"/>
    <numeric name="rudder_blade_z" data="0.510197"/>
    <!-- thruster speed loop: kp [N s/m], ki [N/m]; force limit [N] -->
    <numeric name="thruster_gains" data="3000 1000"/>
    <numeric name="thruster_max_force" data="3000"/>
  </custom>

  <asset>
    <mesh name="tail" vertex="0.0000 0.4950 0.0000 0.0000 0.4573 0.1894 0.0000 0.3500 0.3500 0.0000 0.1894 0.4573 0.0000 0.0000 0.4950 0.0000 -0.1894 0.4573 0.0000 -0.3500 0.3500 0.0000 -0.4573 0.1894 0.0000 -0.4950 0.0000 0.0000 -0.4573 -0.1894 0.0000 -0.3500 -0.3500 0.0000 -0.1894 -0.4573 0.0000 -0.0000 -0.4950 0.0000 0.1894 -0.4573 0.0000 0.3500 -0.3500 0.0000 0.4573 -0.1894 -3.2000 0.0800 0.0000 -3.2000 0.0739 0.0306 -3.2000 0.0566 0.0566 -3.2000 0.0306 0.0739 -3.2000 0.0000 0.0800 -3.2000 -0.0306 0.0739 -3.2000 -0.0566 0.0566 -3.2000 -0.0739 0.0306 -3.2000 -0.0800 0.0000 -3.2000 -0.0739 -0.0306 -3.2000 -0.0566 -0.0566 -3.2000 -0.0306 -0.0739 -3.2000 -0.0000 -0.0800 -3.2000 0.0306 -0.0739 -3.2000 0.0566 -0.0566 -3.2000 0.0739 -0.0306"/>
    <material name="hull_paint" rgba="0.95 0.75 0.15 1"/>
    <material name="fin_paint" rgba="0.15 0.15 0.18 1"/>
  </asset>

  <default>
    <geom contype="0" conaffinity="0" density="0"/>
  </default>

  <worldbody>
    <light pos="0 0 20" dir="0 0 -1" directional="true"/>
    <body name="hull" pos="0 0 0">
      <joint name="surge" type="slide" axis="1 0 0"/>
      <joint name="sway" type="slide" axis="0 1 0"/>
      <joint name="heave" type="slide" axis="0 0 1"/>
      <joint name="yaw" type="hinge" axis="0 0 1"/>
      <joint name="pitch" type="hinge" axis="0 1 0"/>
      <joint name="roll" type="hinge" axis="1 0 0"/>
      <inertial pos="0.000330974 0 -7.90367e-07" mass="2902.17723" diaginertia="256.016 4644.99726 4644.99726"/>
      <geom name="nose" type="ellipsoid" size="1.2 0.495 0.495" pos="1.10144 0 0.00458757" material="hull_paint"/>
      <geom name="midbody" type="cylinder" size="0.495" fromto="1.10144 0 0.00458757 -0.438562 0 0.00458757" material="hull_paint"/>
      <geom name="tail" type="mesh" mesh="tail" pos="-0.438562 0 0.00458757" material="hull_paint"/>
      <geom name="mast" type="box" size="0.15 0.05 1.2525" pos="0 0 1.75209" material="hull_paint"/>
      <!-- the thrust line sits above the axis so that thrust balances the mast drag moment at 1.832 m/s, 3.5 m --><site name="thruster" pos="-3.2 0 0.133388"/>
      <body name="bow_plane" pos="0.736336 0 0.00458757">
        <joint name="bow_plane" type="hinge" axis="0 1 0" range="-0.56 0.56" damping="19" armature="0.02"/>
        <inertial pos="0 0 0" mass="0.5" diaginertia="0.03 0.01 0.03"/>
        <geom type="box" size="0.170653 0.170653 0.02" pos="0 0.665653 0" material="fin_paint"/>
        <geom type="box" size="0.170653 0.170653 0.02" pos="0 -0.665653 0" material="fin_paint"/>
      </body>
      <body name="rudder" pos="-1.32871 0 0.00458757">
        <joint name="rudder" type="hinge" axis="0 0 1" range="-0.56 0.56" damping="19" armature="0.02"/>
        <inertial pos="0 0 0" mass="0.5" diaginertia="0.02 0.02 0.01"/>
        <geom type="box" size="0.130638 0.02 0.130638" pos="0 0 0.510197" material="fin_paint"/>
        <geom type="box" size="0.130638 0.02 0.130638" pos="0 0 -0.510197" material="fin_paint"/>
      </body>
      <body name="stern_plane" pos="-1.32871 0 0.00458757">
        <joint name="stern_plane" type="hinge" axis="0 1 0" range="-0.47 0.47" damping="19" armature="0.02"/>
        <inertial pos="0 0 0" mass="0.5" diaginertia="0.02 0.01 0.02"/>
        <geom type="box" size="0.130638 0.130638 0.02" pos="0 0.510197 0" material="fin_paint"/>
        <geom type="box" size="0.130638 0.130638 0.02" pos="0 -0.510197 0" material="fin_paint"/>
      </body>
    </body>
  </worldbody>

  <actuator>
    <!-- position servos; the slew limit (5 deg/s) is applied to their reference.
         kp 2000 N m/rad with the hinge damping 19 N m s/rad on 0.03 kg m^2
         (fin plus armature) is an overdamped servo (damping ratio 1.2, lag
         about 10 ms): its impulse response is positive, so the fin never
         moves faster than its slew-limited reference; only the coupling
         to the hull's pitch acceleration moves it off (by under 3e-4 of
         the rate limit in sea state 3). -->
    <position name="bow_servo" joint="bow_plane" kp="2000" ctrlrange="-0.5236 0.5236"/>
    <position name="stern_servo" joint="stern_plane" kp="2000" ctrlrange="-0.4363 0.4363"/>
    <position name="rudder_servo" joint="rudder" kp="2000" ctrlrange="-0.5236 0.5236"/>
    <general name="thruster" site="thruster" gear="1 0 0 0 0 0" ctrlrange="-3000 3000"/>
  </actuator>
</mujoco>

