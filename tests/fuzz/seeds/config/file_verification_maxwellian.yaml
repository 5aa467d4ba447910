# Shows: elastic DSMC collisions relax a uniform (kurtosis 1.8) velocity distribution to the
# Maxwellian: the kurtosis of every component is 3 +- 0.05 after 15 collisions per particle
# (2e5 parcels: standard error sqrt(24/N) = 0.011). About 4 s on one core.
run: {seed: 5}
particles:
  diameter: 1 um
  density: 1600 kg/m^3
  real_per_parcel: 100
  drag: {model: none}
collision: {scheme: ntc, subcells: [2, 2]}
box:
  parcels: 200000
  solids_fraction: 0.01
  granular_temperature: 1e-4 m^2/s^2
  cells: [10, 10]
  distribution: uniform
  collision_time_fraction: 0.05
verification: {collisions_per_particle: 15, tolerance: 0.05}
