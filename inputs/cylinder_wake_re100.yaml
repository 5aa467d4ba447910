# Periodic vortex shedding behind a cylinder at Re = 100, gas only: the benchmark 2D-2 of
# Schaefer & Turek (1996, "Benchmark computations of laminar flow around a cylinder", Notes on
# Numerical Fluid Mechanics 52, 547), the unsteady-wake verification of issue #22
# (docs/cylinder-wake.md sec. 6; the tests GasShedding.* run the same flow, tests/gas).
# Its exact geometry and units: a channel H = 0.41 m wide and L = 2.2 m long with no-slip
# walls, a cylinder D = 0.1 m whose centre is 0.2 m from the inlet and 0.2 m from one wall
# (0.21 m from the other: the asymmetry that starts the shedding), a parabolic inflow of mean
# U = 1 m/s (peak 1.5 m/s), nu = 1e-3 m^2/s: Re = U D / nu = 100, blockage D/H = 0.24.
# Published (Schaefer & Turek Table 4, the band of the best solutions): St = D f / U =
# 0.295-0.305, C_D,max = 3.22-3.24, C_L,max = 0.99-1.01, with C = 2 F / (rho U^2 D).
# The channel is vertical (flow in +y, the riser's orientation): the benchmark's x is our y.
# 8 s (80 D/U) from plug flow: the shedding grows out of the asymmetry by t ~ 3 s and is
# periodic from ~4 s (T = 0.35 s). D/dx = 10 (41 x 220 cells), dt = 2 ms: St = 0.2845; D/dx = 20
# (--set geometry.nx=82 --set geometry.ny=440): St = 0.2926, 33 min; this input as is: 5 min on
# one loaded core. The lift is /time_series/obstacle_0_force_x (every step), the drag _force_y;
# C = F / (0.5 rho U^2 D depth) with depth 1 m. Figures and the Strouhal number:
#   /usr/bin/python3 scripts/cylinder_wake_re100.py runs/cylinder_wake_re100
# Run: build/app/riser run inputs/cylinder_wake_re100.yaml --out runs/cylinder_wake_re100

run:
  end_time: 8 s             # 80 D/U: ~12 periods after the growth of the shedding
  seed: 1                   # no random numbers are drawn (no particles)
  series_interval: 2 ms     # every gas step: the force on the cylinder (the lift gives St)
  sample_interval: 0.5 s    # cell fields (vorticity, velocity), 17 frames
  parcel_snapshot_interval: 0 s   # no parcels
  checkpoint_interval: 0 s
  post: false               # riser post analyses particles; there are none

geometry:
  width: 0.41 m             # Schaefer & Turek: H = 0.41 m
  height: 2.2 m             # L = 2.2 m
  nx: 41                    # dx = dy = 0.01 m = D/10
  ny: 220
  depth: 1 m                # the benchmark's forces are per metre of span
  obstacles:
    - {shape: circle, centre: [0.2 m, 0.2 m], diameter: 0.1 m}   # 0.2 m from the left wall and the inlet

boundaries:
  left: {type: wall}        # no-slip channel walls
  right: {type: wall}
  bottom: {type: inlet, gas_velocity: 1 m/s, profile: parabolic}   # mean 1 m/s, peak 1.5 m/s (2D-2)
  top: {type: outlet, pressure: 0 Pa}    # the benchmark's "do nothing" outflow

gas:
  model: kfix
  density: 1 kg/m^3         # Schaefer & Turek: rho = 1, nu = 1e-3 m^2/s
  viscosity: 1e-3 Pa s
  gravity: 0 m/s^2          # the force is then the hydrodynamic one alone
  time_step: 2 ms           # CFL 0.3 at the peak inflow; implicit Euler: St 1.1 % and C_L,max 19 % below dt -> 0 (docs/cylinder-wake.md sec. 6)
  subgrid: {model: none}    # laminar at Re = 100
  initial: {from_inlet: true}    # the parabola in every row
  solver:
    pressure_solver: auto   # eigen: LDLT factorised once

particles:                  # none enter and none start in the domain
  diameter: 2 um
  density: 2500 kg/m^3
  time_step: 2 ms           # a whole fraction of gas.time_step (Case::substeps)

collision: {model: none}
agglomeration: {model: none, tracking: {enabled: false}}   # no particles, so no bonds to track
