# The 2 x 2 design of seed 000 secs. 3.3-3.4: Hamaker constant 1e-19 vs 1e-18 J and
# restitution 0.5 vs 0.8, at 46 cm/s and the solid mass flux 0.45 kg/m^2/s those sections
# use (docs/seed-errata.md #2), on the base case of Table 1.
#   riser sweep inputs/sweep_hamaker_restitution.yaml -j 2
# A reduced version for a quick look (about a minute per case on one core):
#   riser sweep inputs/sweep_hamaker_restitution.yaml -j 2 --out runs/sweep_quick \
#     --set geometry.height=0.25 --set geometry.ny=50 --set geometry.nx=20 --set run.end_time=0.5 \
#     --set gas.time_step=1e-4 --set particles.time_step=1e-4 --set particles.real_per_parcel=500 \
#     --set postproc.window=[0.2,0.5]
base: base_case.yaml
output: runs/sweep_hamaker_restitution
set:
  particles.inlet.mass_flux: 0.45 kg/m^2/s
axes:
  cohesion.hamaker: [1e-19, 1e-18]
  particles.restitution: [0.5, 0.8]
