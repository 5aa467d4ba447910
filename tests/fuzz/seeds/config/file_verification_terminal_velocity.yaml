# Shows: one parcel falling from rest in quiescent gas reaches the terminal velocity of its
# drag law (the root of D(v) v = m g; for stokes, Stokes' law) within 0.5 %, with a particle step
# longer than the relaxation time m/D (exact exponential integrator). 100 um particle,
# Re ~ 3, so the inertial parts of the laws matter. Vary the law with
# --set particles.drag.model=beetstra. Runs in milliseconds.
particles:
  diameter: 100 um
  density: 1600 kg/m^3
  time_step: 1e-3 s
  drag: {model: di_felice}
collision: {scheme: none}
verification: {gas_density: 1.2 kg/m^3, gas_viscosity: 1.5e-5 Pa s, relaxation_times: 60, tolerance: 0.005}
