# Seed 002's parameter study (secs. 3.3-3.5) on inputs/cylinder_wake.yaml: particle size
# 2, 5, 10, 20 um (rho_p = 2500 kg/m^3, gamma = 0.1 J/m^2); density 2500, 5000, 7500,
# 10000 kg/m^3 (d = 20 um); surface energy 0.01, 0.1, 1 J/m^2 (d = 20 um, rho_p = 2500).
# The three studies share the base case (20 um, 2500, 0.1), so 4 + 3 + 2 = 9 distinct cases.
# The DEM step follows each case's diameter (Rayleigh rule, docs/dem.md): the 2 um case takes
# ~10x the DEM steps of the 20 um one. Expect hours per case (inputs/cylinder_wake.yaml).
#   riser sweep inputs/sweep_cylinder_wake.yaml -j 2
# A quick look (coarse grid, 2 ms, fewer particles; minutes per case):
#   riser sweep inputs/sweep_cylinder_wake.yaml -j 2 --out runs/cylinder_wake_quick \
#     --set run.end_time=2ms --set particles.inlet.number_flux=1e6
base: cylinder_wake.yaml
output: runs/cylinder_wake_sweep
cases:
  # size study (seed 002 Figs. 7-12)
  - {particles.diameter: 2 um}
  - {particles.diameter: 5 um}
  - {particles.diameter: 10 um}
  - {particles.diameter: 20 um}
  # density study at 20 um (Figs. 13-16)
  - {particles.density: 5000 kg/m^3}
  - {particles.density: 7500 kg/m^3}
  - {particles.density: 10000 kg/m^3}
  # surface-energy study at 20 um, 2500 kg/m^3 (Figs. 17-20)
  - {collision.contact.surface_energy: 0.01 J/m^2}
  - {collision.contact.surface_energy: 1 J/m^2}
