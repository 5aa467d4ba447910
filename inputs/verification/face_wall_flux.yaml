# Shows: in an elastic slab of depth 7.5 d with walls at its front and back faces (periodic in
# x and y, elastic walls e_w = 1, DSMC collisions in sub-cells three layers deep), the
# parcels hit the walls at the kinetic-theory wall flux n sqrt(theta_z/(2 pi)) per unit area
# (n the centres' density, filling [d/2, depth - d/2]) within 4 Poisson sigma (2e5 hits:
# sigma 0.22 %). Vary with --set box.depth=20um. Runs in about 2 s on one core.
run: {seed: 13}
particles:
  diameter: 1 um
  density: 1600 kg/m^3
  real_per_parcel: 100
  wall_restitution: 1.0
  drag: {model: none}
collision: {scheme: ntc, subcells: [2, 2, 3]}
box:
  shape: slab
  depth: 7.5 um
  front_back: wall
  parcels: 50000
  solids_fraction: 0.01
  granular_temperature: 1e-4 m^2/s^2
  cells: [8, 8]
  collision_time_fraction: 0.02
verification: {crossings_per_parcel: 4, samples: 10, sigmas: 4}
