# Shows: a freely cooling granular gas of inelastic hard spheres follows Haff's law
# theta(t)/theta0 = 1/(1 + t/tau)^2 with tau = tau0/(1 + 3 a2/16), tau0 = 6/((1 - e^2) nu0)
# and a2 the homogeneous cooling state's Sonine coefficient (van Noije & Ernst 1998; derivation
# in docs/dsmc.md) within 3 % up to t = 10 tau0, for e = 0.3 to 0.95. Vary e with
# --set particles.restitution=0.95.
# The particle step adapts to 2 % of the current collision time. About 2-8 s on one core.
run: {seed: 11}
particles:
  diameter: 1 um
  density: 1600 kg/m^3
  restitution: 0.6
  real_per_parcel: 100
  drag: {model: none}
collision: {scheme: ntc, subcells: [2, 2]}
box:
  parcels: 20000
  solids_fraction: 0.01
  granular_temperature: 1e-4 m^2/s^2
  cells: [3, 3]
  collision_time_fraction: 0.02
verification: {tau0_multiples: 10, samples: 20, tolerance: 0.03}
