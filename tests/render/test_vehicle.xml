<!-- A small stand-in vehicle for the renderer's tests: a capsule hull
     that surges, heaves and pitches (slide x, slide z, hinge y), two
     hinged elevators and a mast. World z up, mean sea surface at z = 0. -->
<mujoco model="render_test_vehicle">
  <compiler autolimits="true"/>
  <option timestep="0.01" gravity="0 0 0"/>
  <worldbody>
    <body name="hull" pos="0 0 -3.5">
      <joint name="surge" type="slide" axis="1 0 0"/>
      <joint name="heave" type="slide" axis="0 0 1"/>
      <joint name="pitch" type="hinge" axis="0 1 0"/>
      <geom name="hull" type="capsule" fromto="-2.5 0 0 2.5 0 0" size="0.495"
            rgba="0.95 0.75 0.1 1" mass="2500"/>
      <geom name="mast" type="cylinder" fromto="0.8 0 0.4 0.8 0 3.2" size="0.08"
            rgba="0.3 0.3 0.3 1" mass="10"/>
      <body name="bow_fin" pos="1.9 0 0">
        <joint name="bow" type="hinge" axis="0 1 0" range="-30 30"/>
        <geom name="bow_fin" type="box" size="0.18 0.9 0.02" rgba="0.85 0.2 0.15 1" mass="5"/>
      </body>
      <body name="stern_fin" pos="-2.4 0 0">
        <joint name="stern" type="hinge" axis="0 1 0" range="-25 25"/>
        <geom name="stern_fin" type="box" size="0.2 1.0 0.02" rgba="0.85 0.2 0.15 1" mass="5"/>
      </body>
    </body>
  </worldbody>
</mujoco>
