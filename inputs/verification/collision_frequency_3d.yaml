# Shows: in an elastic 3D periodic cube (no gas, no walls; sub-cells through the depth) the
# DSMC collision rate per particle equals Enskog's, nu = 2 (12/sqrt(pi)) (eps_s/d) g0
# sqrt(theta) with the Carnahan-Starling g0 (seed 000 Eq. 19), within 3 % (1e5 events:
# Poisson error 0.3 %). Here eps_s = 0.05; vary with --set box.solids_fraction=0.2.
# Cubic sub-cells of L/8 through the depth (about 100 parcels each): the box removes each
# sub-cell's sampled mean velocity, which leaves the mixed gas cooler by (1 - 1/n) for n
# parcels per sub-cell, so that 12 per sub-cell measure 2.7 % low and 100 measure 0.2 %
# (docs/dsmc.md). Runs in about 1 s on one core.
run: {seed: 7}
particles:
  diameter: 1 um
  density: 1600 kg/m^3
  real_per_parcel: 100
  drag: {model: none}
collision: {scheme: ntc, subcells: [1, 1, 8], enskog: true}
box:
  shape: cube
  parcels: 50000
  solids_fraction: 0.05
  granular_temperature: 1e-4 m^2/s^2
  cells: [8, 8]
  collision_time_fraction: 0.02
verification: {collisions_per_particle: 4, tolerance: 0.03}
