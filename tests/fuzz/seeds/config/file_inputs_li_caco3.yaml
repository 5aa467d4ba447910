# Li et al. CaCO3 riser of seed 000 sec. 3.2 and Table 2: 4.3 um, 2539 kg/m^3 stearic-acid
# coated CaCO3 particles at 1.89 m/s superficial gas velocity and G_s = 1.229 kg/m^2/s in a
# 3.25 m riser of 75 mm internal diameter. Figs. 15-16 compare e = 0.5 with a higher e.
# Table 2 says "Diameter of riser 75.0 cm", which contradicts the text's 75 mm internal
# diameter glass tube; we use 75 mm (docs/seed-errata.md #4).
# The paper gives no grid for this case; 40 x 200 cells keeps dx close to the base case's.

run:
  end_time: 10 s
  seed: 1
  series_interval: 1 ms
  sample_interval: 5 ms
  parcel_snapshot_interval: 0.1 s
  checkpoint_interval: 0.5 s  # a stopped run continues with riser run --restart

geometry:
  width: 75 mm                # sec. 3.2 text: 75 mm internal diameter
  height: 3.25 m              # Table 2
  nx: 40
  ny: 200

boundaries:
  left: {type: wall}
  right: {type: wall}
  bottom: {type: inlet, gas_velocity: 1.89 m/s}   # Table 2
  top: {type: outlet, pressure: 0 Pa}

gas:
  model: kfix
  density: 1.2 kg/m^3
  viscosity: 1.5e-5 Pa s
  time_step: 1e-4 s           # as base_case.yaml (independence study, docs/validation.md)
  subgrid: {model: deardorff, c_t: 0.1}

particles:
  diameter: 4.3 um            # Table 2
  density: 2539 kg/m^3        # Table 2
  restitution: 0.5            # Table 2
  wall_restitution: 0.5       # Table 2
  real_per_parcel: 100        # Table 2
  time_step: 1e-4 s           # as base_case.yaml; tau_p = 1.7e-4 s here
  drag: {model: di_felice}
  inlet: {mass_flux: 1.229 kg/m^2/s, velocity: 1.89 m/s}   # Table 2 (its 1e6 1/s is inconsistent too)

cohesion:
  # Table 2 uses A = 1.198e-19 J. Eq. (22) with Table 2's own inputs gives 8.3e-20 J
  # (docs/seed-errata.md #9): both are recorded, the explicit value is used.
  hamaker:
    value: 1.198e-19 J
    lifshitz: {dielectric: 6.14, refractive_index: 1.545, absorption_frequency: 3e15 Hz, temperature: 300 K}
  contact_distance: 0.4 nm    # Table 2: 4.0e-10 m
  limiting_contact_pressure: 5e9 Pa   # Table 2

collision:
  model: dsmc
  scheme: ntc
  subcells: [2, 2]

agglomeration:
  model: iwadate_horio
