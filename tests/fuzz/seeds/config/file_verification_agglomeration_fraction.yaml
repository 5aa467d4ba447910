# Shows: with the iwadate_horio rule (seed 000 Eqs. 14-16, Table 1 cohesion: v_cr = 5.2 cm/s
# at 1 um) the fraction of first-step DSMC collisions in a Maxwellian box that agglomerate
# is 1 - exp(-v_cr^2 / (4 theta)) (derivation in docs/dsmc.md) within 0.01 absolute
# (1e5 first-step events over 100 redrawn Maxwellian states: binomial sd 0.0013). Here v_cr/sqrt(theta) = 1; sweep theta with
# --set box.granular_temperature=... (scripts/dsmc_agglomeration_fraction.py). About 3 s.
run: {seed: 1}
particles:
  diameter: 1 um
  density: 1600 kg/m^3
  restitution: 0.6
  real_per_parcel: 100
  drag: {model: none}
cohesion: {hamaker: 1e-19 J, contact_distance: 0.4 nm, limiting_contact_pressure: 5e9 Pa}
collision: {scheme: ntc, subcells: [2, 2]}
box:
  parcels: 200000
  solids_fraction: 0.01
  granular_temperature: 2.714e-3 m^2/s^2
  cells: [10, 10]
  collision_time_fraction: 0.01
verification: {replicas: 100, tolerance: 0.01}
