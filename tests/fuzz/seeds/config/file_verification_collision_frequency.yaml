# Shows: in an elastic periodic box (no gas, no walls) the DSMC collision rate per particle
# equals kinetic theory, nu = 2 f_c = 2 (12/sqrt(pi)) (eps_s/d) g0 sqrt(theta) (seed 000
# Eq. 19), within 2 % (1e5 events: Poisson error 0.3 %). Vary with
# --set box.solids_fraction=0.05 --set collision.enskog=true --set collision.scheme=probability.
# Runs in about 1 s on one core.
run: {seed: 7}
particles:
  diameter: 1 um
  density: 1600 kg/m^3
  real_per_parcel: 100
  drag: {model: none}
collision: {scheme: ntc, subcells: [2, 2], enskog: false}
box:
  parcels: 50000
  solids_fraction: 0.01
  granular_temperature: 1e-4 m^2/s^2
  cells: [8, 8]
  collision_time_fraction: 0.02
verification: {collisions_per_particle: 4, tolerance: 0.02}
