# Steady wake of a circular cylinder at Re = U D / nu = 40, gas only: the verification case
# of the obstacles in the gas solver (docs/gas.md sec. 4a and 8.7; the test
# GasWake.Re40DragAndRecirculationMatchDennisChang runs the same flow in units D = U = 1).
# The seed 002 cylinder (D = 2 mm) in air, at the speed that gives Re = 40, in a channel
# 30 D wide with free-slip sides (the seed's symmetry sides), the cylinder 20 D above the
# inlet and 15 D below the outlet (an inlet 10 D upstream would raise C_D by 3 %: sec. 8.7).
# The channel is vertical (flow in +y, the riser's orientation), so no new boundary types are
# needed: inlet below, outlet above.
# The run marches to the steady state (t = 80 D/U) in 533 steps of CFL 1.5 on 301 x 350
# cells (D/dx = 10); 10 min on one loaded core (592 s). Outputs: the force on the cylinder in
# run.h5 /time_series/obstacle_0_force_{x,y} (drag along y: C_D = F_y / (0.5 rho U^2 D depth)
# = 1.586 at the end, of which about 2.5 % is the resolution D/dx = 10 (the test's D/dx = 16
# in a 60 D channel gives 1.542; Dennis & Chang 1970: 1.52), the velocity, vorticity and
# obstacle mask fields (run.xmf for ParaView).
# Run: build/app/riser run inputs/cylinder_wake_re40.yaml --out runs/cylinder_wake_re40

run:
  end_time: 0.533 s         # 533 gas steps, 80 D/U: C_D steady to 1e-4 after 60 D/U (docs/gas.md sec. 8.7)
  seed: 1                   # no random numbers are drawn (no particles)
  series_interval: 10 ms    # the obstacle force, 53 samples
  sample_interval: 0.1 s    # cell fields, 6 frames
  parcel_snapshot_interval: 0 s   # no parcels
  checkpoint_interval: 0 s
  post: false               # riser post analyses particles; there are none

geometry:
  width: 60.2 mm            # 301 cells of D/10: odd, so that the axis x = W/2 is a column of v faces
  height: 70 mm             # 20 D upstream + 15 D downstream of the centre
  nx: 301
  ny: 350                   # dx = dy = 0.2 mm = D/10
  depth: 2 mm               # seed 002: L_z = d (the force is per this depth)
  obstacles:
    - {shape: circle, centre: [30.1 mm, 40 mm], diameter: 2 mm}   # seed 002: d = 0.002 m, on the axis

boundaries:
  left: {type: wall, slip: true}    # seed 002: symmetry (free-slip) sides
  right: {type: wall, slip: true}
  bottom: {type: inlet, gas_velocity: 0.3 m/s}   # Re = 0.3 m/s x 2 mm / 1.5e-5 m^2/s = 40
  top: {type: outlet, pressure: 0 Pa}

gas:
  model: kfix
  density: 1.2 kg/m^3       # air at 20 C (rho 1.204)
  viscosity: 1.8e-5 Pa s    # air at 20 C (1.81e-5); nu = 1.5e-5 m^2/s
  gravity: 0 m/s^2          # the force is then the hydrodynamic one alone (no hydrostatic buoyancy)
  time_step: 1e-3 s         # CFL = U dt/dx = 1.5: the steady state, not the transient, is the target
  subgrid: {model: none}    # laminar at Re = 40
  initial: {from_inlet: true}   # plug flow, as Wake.hpp starts
  solver:
    pressure_solver: auto   # eigen: LDLT factorised once (the obstacle makes the coefficients non-uniform)
    max_iterations: 3       # time-marching to a steady state: each step need not converge
    momentum_sweeps: 2
    max_nonconverged_fraction: 1   # the early steps of the transient end at max_iterations by design

particles:                  # none enter and none start in the domain
  diameter: 2 um            # seed 002's smallest particle (only the default depth would use it)
  density: 2500 kg/m^3      # seed 002
  time_step: 1e-4 s         # a whole fraction of gas.time_step (Case::substeps)

collision: {model: none}
agglomeration: {model: none, tracking: {enabled: false}}   # no particles, so no bonds to track
