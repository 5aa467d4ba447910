# Tracers in a developing channel (issue #18, item 1; tests/app/TracerChannelTest.cpp): the
# quickstart riser's cross-section (50 mm, 20 columns, walls, uniform inlet at 0.46 m/s) over
# 0.1 m, started filled at the inlet concentration, collisions off and particles 100 times
# lighter than seed 000's (mass loading 4e-3: the gas does not feel them; St = 5e-7). Tracers
# of an incompressible gas keep a uniform concentration, so every column must stay at the
# inlet's. About 1-2 min on 2 cores.
run:
  end_time: 1.2 s
  seed: 7
  series_interval: 10 ms
  sample_interval: 10 ms
  parcel_snapshot_interval: 0 s   # none
  checkpoint_interval: 10 s
  post: false
geometry: {width: 50 mm, height: 100 mm, nx: 20, ny: 20}
boundaries:
  left: {type: wall}
  right: {type: wall}
  bottom: {type: inlet, gas_velocity: 46 cm/s}
  top: {type: outlet, pressure: 0 Pa}
gas:
  time_step: 1e-4 s
  initial: {from_inlet: true}
particles:
  diameter: 1 um
  density: 16 kg/m^3
  restitution: 0.6
  real_per_parcel: 80
  time_step: 1e-4 s
  inlet: {mass_flux: 0.00243 kg/m^2/s, velocity: 46 cm/s}   # rho_s eps_s U: the initial concentration
  initial: {solids_fraction: 3.3e-4, velocity: [0, 0.46]}
cohesion: {hamaker: 1e-19 J}
collision: {model: none}
agglomeration: {model: none}
