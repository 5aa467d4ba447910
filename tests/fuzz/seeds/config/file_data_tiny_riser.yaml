# A tiny riser for tests: 10 x 20 cells, 20 ms, about a thousand parcels. Seconds to run.
run:
  end_time: 20 ms
  seed: 3
  series_interval: 1 ms
  sample_interval: 2 ms
  parcel_snapshot_interval: 10 ms
  post: false
geometry: {width: 10 mm, height: 40 mm, nx: 10, ny: 20}
boundaries:
  bottom: {type: inlet, gas_velocity: 0.46 m/s}
  top: {type: outlet}
gas:
  time_step: 1e-4 s
  initial: {from_inlet: true}
particles:
  diameter: 1 um
  density: 1600 kg/m^3
  restitution: 0.6
  real_per_parcel: 20
  time_step: 5e-5 s
  inlet: {mass_flux: 0.245 kg/m^2/s, velocity: 0.46 m/s}
cohesion: {hamaker: 1e-19 J}
collision: {model: dsmc, subcells: [2, 2]}
agglomeration: {model: iwadate_horio}
