# Shows: the one-layer slab (seed 000's monolayer: centres on one plane, 3D velocities and 3D
# collisions) sheared with Lees-Edwards images reaches the steady temperature of uniform shear
# flow of 3D inelastic hard spheres, theta/(gamma d)^2 = 20.5 at e = 0.9 and phi = 0.05 (the
# d = 3 Grad solution with the Enskog-rate chi: the DSMC's collisions are those of spheres,
# whatever the centres' plane; docs/dsmc.md, "Simple shear"), and keeps the linear mean profile.
# About 10-20 s on one core.
run: {seed: 23}
particles:
  diameter: 1 um
  density: 1600 kg/m^3
  restitution: 0.9
  real_per_parcel: 1
  drag: {model: none}
collision: {scheme: ntc, subcells: [1, 1], enskog: true}
box:
  parcels: 20000
  solids_fraction: 0.05
  granular_temperature: 1e-4 m^2/s^2
  cells: [4, 4]
  collision_time_fraction: 0.02
  shear_rate: 2209 1/s
verification: {transient_collisions: 100, block_collisions: 30, blocks: 10, profile_bins: 8, sigmas: 4,
               theory_accuracy: 0.016}
