# Base case of seed 000 (Table 1 and sec. 3.1): 1 um, 1600 kg/m^3 cohesive particles in a
# 50 mm x 1000 mm riser at 46 cm/s superficial gas velocity, 40 x 150 cells, DSMC
# collisions with the Iwadate-Horio agglomeration rule, 10 s from an empty riser,
# statistics over the last 6 s. Every value is Table 1's unless a comment says otherwise.
# Time steps: 1e-4 s for gas and particles instead of Table 1's 1e-5 s and 1e-7 s. The
# independence study (docs/validation.md, scripts/independence_study.py) found the collision
# frequency, the agglomerating fraction and the profiles unchanged within their statistical
# error from 1e-7 to 1e-4 s (the drag step is exact for dt >> tau_p = 6 us), which makes
# the 10 s run 1e5 steps of ~3e5 parcels instead of 1e8. Table 1's steps: --set
# gas.time_step=1e-5s --set particles.time_step=1e-7s. `riser config` prints the cost.

run:
  end_time: 10 s              # sec. 2.4: 10.0 s of real time
  seed: 1
  series_interval: 1 ms
  sample_interval: 5 ms       # 200 Hz frames: agglomerates of 16-27 Hz (sec. 3.1) are resolved
  parcel_snapshot_interval: 0.1 s
  checkpoint_interval: 0.5 s  # a stopped run continues with riser run --restart

geometry:
  width: 50 mm                # Table 1: diameter of riser 50 mm (2D: the width)
  height: 1000 mm             # Table 1: height of riser
  nx: 40                      # Table 1: grid number (nx, ny) = (40, 150)
  ny: 150
  # depth: one particle diameter by default (sec. 2.2, pseudo-3D porosity)

boundaries:
  left: {type: wall}          # sec. 2.4: no-slip walls for the gas, Eq. (17) for particles
  right: {type: wall}
  bottom: {type: inlet, gas_velocity: 46 cm/s}   # Table 1: superficial gas velocity
  top: {type: outlet, pressure: 0 Pa}

gas:
  model: kfix
  density: 1.2 kg/m^3         # Table 1
  viscosity: 1.5e-5 Pa s      # Table 1
  time_step: 1e-4 s           # Table 1: 1e-5 s (see the header)
  subgrid: {model: deardorff, c_t: 0.1}   # sec. 2.1: C_t = 0.1
  initial: {from_inlet: false}            # sec. 2.4: gas and particles initially at rest

particles:
  diameter: 1 um              # Table 1
  density: 1600 kg/m^3        # Table 1
  restitution: 0.6            # Table 1: particle restitution coefficient
  wall_restitution: 0.6       # Table 1: particle-wall restitution coefficient
  real_per_parcel: 100        # Table 1: number of real particles per simulated particle
  time_step: 1e-4 s           # Table 1: 1e-7 s (see the header)
  drag: {model: di_felice}    # Eqs. (7)-(10), with the pi/8 prefactor (docs/seed-errata.md #10)
  # Table 1 gives an inlet particle flux of 1e6 1/s, the text (sec. 3.1) 0.245 kg/m^2/s;
  # they disagree (docs/seed-errata.md #1). We take the mass flux; `riser config` prints
  # the number flux it implies (1.46e7 real particles/s through the 50 mm x 1 um inlet).
  inlet: {mass_flux: 0.245 kg/m^2/s, velocity: 46 cm/s}

cohesion:
  hamaker: 1e-19 J            # Table 1
  contact_distance: 0.4 nm    # Table 1: particle inter-contact distance z0
  limiting_contact_pressure: 5e9 Pa   # Table 1
  force_law: {model: van_der_waals, cutoff_distance: 0.4 nm}   # Eq. (11), s_cut = 4e-10 m

collision:
  model: dsmc
  scheme: ntc
  subcells: [2, 2]

agglomeration:
  model: iwadate_horio        # Eqs. (14)-(16)

postproc:
  sigma_factor: 1             # sec. 3.1: mean + 1 sigma
  window: [4, 10]             # sec. 2.4: averages over the last 6.0 s
