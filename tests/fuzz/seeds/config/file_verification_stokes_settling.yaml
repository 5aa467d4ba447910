# Shows: the base-case 1 um particle (seed 000 Table 1) settles at Stokes' velocity
# m g/(3 pi mu d) = 5.8e-5 m/s within 5 % (Re = 5e-6 < 1e-3) with the di_felice law
# (whose own small-Re limit is 0.96 x Stokes: (0.63 + 4.8/sqrt(Re))^2 -> 23.04/Re), at the
# seed's particle step 1e-7 s. Runs in milliseconds.
particles:
  diameter: 1 um
  density: 1600 kg/m^3
  time_step: 1e-7 s
  drag: {model: di_felice}
collision: {scheme: none}
verification: {gas_density: 1.2 kg/m^3, gas_viscosity: 1.5e-5 Pa s, relaxation_times: 60, tolerance: 0.05}
