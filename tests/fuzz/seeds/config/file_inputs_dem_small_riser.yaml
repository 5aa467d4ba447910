# Small DEM riser: seed 001's glass beads resolved one by one with soft-sphere contacts
# (collision.model: dem) instead of DSMC parcels, with the same gas coupling, walls, inlet
# and outputs as the DSMC inputs (docs/dem.md). Particles: seed 001 Table 1 (d = 0.85 mm,
# rho = 2500 kg/m^3, k_n = 1600 N/m, e_n = 0.96, e_t = 0.33, mu_fr = 0.15, e_w = 0.86,
# Beetstra drag, G_s = 32 kg/m^2/s, gas 1.8e-5 Pa s, slab depth Y = 6 mm, gas step 5e-5 s).
# Reduced from the seed's 70 mm x 1.57 m riser (U = 5.55-6.74 m/s) to 20 mm x 100 mm with
# 2.5 mm cells (~3 diameters, as the seed) and U = 8 m/s, so that the beads (terminal
# velocity ~6 m/s) rise through it in ~0.05 s; about 250 particles are resident.
# The DEM step is automatic: t_c / 50 = 1.0 us (seed 001's 5 us gives only 10 steps per
# contact and is rejected, docs/dem.md). Takes about 30 s on one core.
# Run: build/app/riser run inputs/dem_small_riser.yaml

run:
  end_time: 0.2 s
  seed: 1
  series_interval: 5 ms
  sample_interval: 10 ms
  parcel_snapshot_interval: 50 ms

geometry:
  width: 20 mm
  height: 100 mm
  depth: 6 mm
  nx: 8
  ny: 40

boundaries:
  left: {type: wall}
  right: {type: wall}
  bottom: {type: inlet, gas_velocity: 8 m/s}
  top: {type: outlet, pressure: 0 Pa}

gas:
  model: kfix
  density: 1.18 kg/m^3
  viscosity: 1.8e-5 Pa s
  time_step: 5e-5 s
  initial: {from_inlet: true}

particles:
  diameter: 0.85 mm
  density: 2500 kg/m^3
  time_step: 5e-5 s   # the DSMC particle step; the DEM path uses collision.time_step
  drag: {model: beetstra}
  inlet: {mass_flux: 32 kg/m^2/s, velocity: 1 m/s}

collision:
  model: dem
  steps_per_contact: 50
  contact:
    model: linear_spring_dashpot
    normal_stiffness: 1600 N/m
    restitution: 0.96
    tangential_restitution: 0.33
    friction: 0.15
    wall_restitution: 0.86
