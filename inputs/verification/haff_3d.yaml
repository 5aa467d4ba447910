# Shows: a freely cooling granular gas of inelastic hard spheres in a 3D periodic cube follows
# Haff's law theta(t)/theta0 = 1/(1 + t/tau)^2 with tau = tau0/(1 + 3 a2/16), tau0 =
# 6/((1 - e^2) nu0) and a2 the homogeneous cooling state's Sonine coefficient (van Noije &
# Ernst 1998, d = 3; docs/dsmc.md) within 3 % up to t = 10 tau0, here for e = 0.9; vary with
# --set particles.restitution=0.7. Cubic sub-cells of L/3 (about 740 parcels each; with 90 the
# box's removal of each sub-cell's mean costs 1.1 % of theta as parcels mix, docs/dsmc.md); the
# particle step adapts to 2 % of the current collision time. About 5-15 s on one core.
run: {seed: 11}
particles:
  diameter: 1 um
  density: 1600 kg/m^3
  restitution: 0.9
  real_per_parcel: 100
  drag: {model: none}
collision: {scheme: ntc, subcells: [1, 1, 3]}
box:
  shape: cube
  parcels: 20000
  solids_fraction: 0.01
  granular_temperature: 1e-4 m^2/s^2
  cells: [3, 3]
  collision_time_fraction: 0.02
verification: {tau0_multiples: 10, samples: 20, tolerance: 0.03}
