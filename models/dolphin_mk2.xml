<!--
  DOLPHIN Mk II-like semi-submersible survey vehicle for auvdive.

  Vertical-plane model: the hull body has three joints (surge and heave
  slides along world x and z, pitch hinge about y through the body origin,
  in that order); the bow and stern elevator planes are hinged child bodies
  driven by position servos; a thruster pushes parallel to the hull axis near the
  tail. MuJoCo's frame is z-up with the mean sea surface at z = 0; the
  controllers see SNAME (src/physics/frames.h does the conversion).

  The body origin is the centre of gravity. Every hydrodynamic parameter is
  a <custom><numeric> below (positions in this file's z-up body frame);
  src/physics/vehicle_params.cc reads them, and the elevators' positions
  come from their bodies.

  How the numbers were chosen (SI units; U = 1.832 m/s, rho = 1025 kg/m^3):
  - Hull 5.94 m x 0.99 m: elliptic nose over 1.2 m, parallel middle body,
    conical tail over 3.2 m to 0.16 m at the propeller; 20 equal strips,
    displaced volume 2.776 m^3; snorkel mast 0.30 m chord x 0.10 m over the
    centre of gravity, its top 3.0 m above the hull axis (0.5 m under calm
    water at 3.5 m depth).
  - Trim for 1.832 m/s at 3.5 m: the thrust line is 0.1288 m above the
    centre of gravity so that thrust balances the nose-up moment of the mast's
    drag (at the surface, with the mast dry, the same thrust pitches the nose
    down by about 40 N m).
  - Mass = rho * (hull + mast volume) = 2903.67723 kg (neutral when submerged;
    2903.68 left 0.027 N of excess weight, 9 mm of sinking in 60 s at rest),
    centre of gravity under the centre of buoyancy, BG = 0.0393558 m.
  - Added mass as joint armature: heave a_z = Ca rho V with Ca = 0.95
    (Morison Cm = 1 + Ca = 1.95, the paper's value), pitch
    a_q = Ca rho int(A x^2 dx), surge a_x = 0.05 rho V. Effective heave mass
    m' = 5607.29 kg, pitch inertia I' = 8827.19 kg m^2 (body k^2 = 1.6 m^2).
  - Elevators where the paper's B says they act (lever x = -M_delta/Z_delta):
    bow at x = 0.736336 m (B column 2), stern at x = -1.32871 m (B column 1);
    S * CL_alpha = Bc_w m' / (1/2 rho U^2): bow 0.606347, stern 0.355332 m^2,
    with CL_alpha = pi AR / (1 + sqrt(1 + (AR/2)^2)) = 2.60258 /rad for AR 2.
  - Hull linear terms (nondimensional Z'w, Z'q, M'w, M'q on 1/2 rho L^n u)
    so that the totals (hull + fins + added-mass Coriolis and Munk terms)
    give the paper's continuous Ac: Zw = -0.400 m', (m + a_x) U + Zq = 0.526 m',
    Mw = 0.016 I', Mq = -0.403 I', M_theta = -W BG = -0.127 I'. Mq counts
    the mast's own pitch damping, its axial drag on its lever,
    -rho Cd_mast t l U zc^2 = -72 N m s at 3.5 m (l = 2.505 m, zc = -1.75 m),
    and M'q is set so that `auvdive identify` finds the paper's Mq: the
    earlier -0.00227249 left the mast out and gave 3.3 % too much damping
    (119 N m s, of which the mast's 72; the other 47 N m s were not traced).
  - Added mass is scaled to the wetted hull before every step (the armature
    here is the submerged value; src/physics/added_mass.h).
  - Cross-flow drag Cd = 0.65 (the paper's Morison value).
-->
<mujoco model="dolphin_mk2">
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
      <joint name="surge" type="slide" axis="1 0 0" armature="142.295"/>
      <joint name="heave" type="slide" axis="0 0 1" armature="2703.61"/>
      <joint name="pitch" type="hinge" axis="0 1 0" armature="4181.31"/>
      <inertial pos="0.00010204 0 0" mass="2902.67723" diaginertia="256.016 4645.88 4645.88"/>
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
    <general name="thruster" site="thruster" gear="1 0 0 0 0 0" ctrlrange="-3000 3000"/>
  </actuator>
</mujoco>

