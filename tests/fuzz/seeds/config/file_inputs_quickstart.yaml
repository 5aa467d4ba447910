# Quickstart: a short, coarse version of the seed 000 base case (Table 1) that runs in
# about a minute on 2 cores and still shows the physics: gas and 1 um cohesive particles
# enter at the bottom of a 50 mm wide riser, parcels collide by DSMC and agglomerate by the
# Iwadate-Horio critical-velocity rule, the gas feels the particles through drag.
# Shorter riser (0.25 m), coarser grid (20 x 50), gas and particle steps of 1e-4 s (the
# exact exponential drag integrator is stable for dt >> tau_p = 6 us), and 500 real
# particles per parcel instead of 100, so about 1.6e4 parcels are in the riser at the end.
# Takes about a minute on 2 cores (8000 steps).
# Run: ./run.sh   (or: build/app/riser run inputs/quickstart.yaml)

run:
  end_time: 0.8 s
  seed: 1
  series_interval: 1 ms
  sample_interval: 5 ms
  parcel_snapshot_interval: 0.1 s

geometry:
  width: 50 mm
  height: 250 mm
  nx: 20
  ny: 50

boundaries:
  left: {type: wall}
  right: {type: wall}
  bottom: {type: inlet, gas_velocity: 46 cm/s}
  top: {type: outlet, pressure: 0 Pa}

gas:
  model: kfix
  density: 1.2 kg/m^3
  viscosity: 1.5e-5 Pa s
  time_step: 1e-4 s
  subgrid: {model: deardorff, c_t: 0.1}
  initial: {from_inlet: true}

particles:
  diameter: 1 um
  density: 1600 kg/m^3
  restitution: 0.6
  wall_restitution: 0.6
  real_per_parcel: 500
  time_step: 1e-4 s
  drag: {model: di_felice}
  inlet: {mass_flux: 0.245 kg/m^2/s, velocity: 46 cm/s}

cohesion:
  hamaker: 1e-19 J
  contact_distance: 0.4 nm
  limiting_contact_pressure: 5e9 Pa

collision:
  model: dsmc
  scheme: ntc
  subcells: [2, 2]

agglomeration:
  model: iwadate_horio
