# Seed 002: micron particles agglomerating in the wake of a cylinder (LES-DEM, secs. 2-3),
# the particle side of issue #22 (docs/cylinder-wake.md). A channel 7.5 D wide and 12.5 D
# long (D = 2 mm) with free-slip (symmetry) sides, the gas entering uniformly at 9 m/s
# (Re = U D / nu = 1232 with these air properties; the seed quotes 1216, docs/seed-errata.md),
# the cylinder 2.5 D downstream of the inlet on the axis, an outlet 10 D behind it. Resolved
# DEM particles (Hertz-Mindlin with JKR adhesion, seed 002 Eqs. 8-19) enter through the inlet
# at 7.2e6 per second with the inlet gas velocity; with a residence time of about L/U = 2.8 ms
# that holds ~2e4 particles, the seed's ~2.2e4 (the slower wake holds the rest).
# The channel is vertical (flow in +y, the riser's orientation; the seed's x), so the seed's
# inlet and outlet are our bottom and top. Gravity is off: across the seed's horizontal
# channel it would lie in our flow direction; the 20 um particles settle at 0.03 m/s, 0.3 %
# of U, so it changes nothing seen here.
# Particle properties not in the text copy of the seed (its Table 1 is lost): rho_p = 2500
# kg/m^3 from Table 2's Stokes numbers (St = rho_p d^2 U / (18 mu D) = 0.14, 0.87, 3.49, 13.97
# for 2, 5, 10, 20 um with mu = 1.7894e-5 Pa s); the elastic and frictional constants below are
# our assumption (docs/seed-errata.md, seed 002).
# DEM step: seed 002 Eq. (20) as docs/dem.md corrects it, dt_R = pi R sqrt(rho/G) /
# (0.1631 nu + 0.8766) = 1.70e-7 s for 20 um, x 0.2, capped at t_c/20 of a 9 m/s impact
# (2.0e-8 s): 500 DEM steps per gas step. Cost: ~2e4 particles x 1e6 DEM steps for the 20 ms
# below, about 10 h on one core. CI runs it reduced (tests/app/CylinderWakeTest.cpp).
# Outputs: run.h5 /time_series (parcels, injected, exited, collisions, obstacle_contacts, the
# agglomeration rate eta = agglomerated_fraction, seed 002 Eq. 22), parcel snapshots (P(A),
# the distribution across the channel), velocity, vorticity and obstacle mask fields (run.xmf).
# Run: build/app/riser run inputs/cylinder_wake.yaml --out runs/cylinder_wake

run:
  end_time: 20 ms           # ~7 residence times: the particle number levels off after ~3 ms
  seed: 1
  series_interval: 0.1 ms
  sample_interval: 1 ms
  parcel_snapshot_interval: 1 ms
  checkpoint_interval: 2 ms

geometry:
  width: 15 mm              # 7.5 D (seed 002 Fig. 1)
  height: 25 mm             # 12.5 D along the flow
  nx: 75                    # dx = dy = 0.2 mm = D/10 (as inputs/cylinder_wake_re40.yaml); odd: the axis is a column of v faces
  ny: 125
  depth: 2 mm               # seed 002: the span is D (the DEM centres lie on its mid-plane, docs/dem.md)
  obstacles:
    - {shape: circle, centre: [7.5 mm, 5 mm], diameter: 2 mm}   # 2.5 D behind the inlet, on the axis

boundaries:
  left: {type: wall, slip: true}    # seed 002: symmetry (free-slip) sides
  right: {type: wall, slip: true}
  bottom: {type: inlet, gas_velocity: 9 m/s}
  top: {type: outlet, pressure: 0 Pa}

gas:
  model: kfix
  density: 1.225 kg/m^3     # air (the seed's Fluent defaults, which reproduce its Stokes numbers)
  viscosity: 1.7894e-5 Pa s
  gravity: 0 m/s^2          # see the header
  time_step: 1e-5 s         # CFL = U dt / dx = 0.45
  subgrid: {model: deardorff}   # the seed's LES (Smagorinsky-type) in our 2D solver
  initial: {from_inlet: true}
  solver:
    pressure_solver: auto   # the obstacle rules out the FFT solver: eigen
    max_nonconverged_fraction: 1   # the impulsive start

particles:
  diameter: 20 um           # seed 002 secs. 3.4-3.5 base (the size study sweeps 2-20 um)
  density: 2500 kg/m^3      # from Table 2's Stokes numbers
  time_step: 1e-5 s         # the DSMC particle step (the DEM path steps in collision's own)
  drag: {model: stokes}     # seed 002 Eq. (6): Stokes drag (particle Re = |u_g - v| d / nu < 12 here)
  inlet: {number_flux: 7.2e6 1/s, with_gas_velocity: true}   # seed 002 sec. 2: "the local fluid velocity"

collision:
  model: dem
  time_step_rule: rayleigh  # seed 002 Eq. (20), corrected (docs/dem.md)
  rayleigh_fraction: 0.2
  impact_speed: 9 m/s       # the fastest impact, on the cylinder: t_c falls with speed (Hertz)
  contact:
    model: hertz_mindlin
    young_modulus: 2.6e8 Pa # G = 1e8 Pa: assumed (docs/seed-errata.md)
    poisson_ratio: 0.3
    restitution: 0.5
    wall_restitution: 0.5   # the cylinder and the sides are walls of the same material
    friction: 0.5
    wall_friction: 0.5
    damping: seed002        # Eqs. (14)-(15)
    surface_energy: 0.1 J/m^2   # seed 002: 0.01, 0.1, 1 J/m^2 (sweep); 0.1 the middle value

agglomeration: {model: none, tracking: {enabled: false}}   # DEM agglomerates are its JKR contacts
