# Shows: inelastic hard spheres in a 3D periodic cube sheared at gamma with Lees-Edwards images
# reach the steady temperature of uniform shear flow, theta/(gamma d)^2 = 20.5 at e = 0.9 and
# phi = 0.05 (the Grad solution of the Boltzmann equation with the collision rate times the
# Carnahan-Starling chi, which is what this DSMC solves; docs/dsmc.md, "Simple shear"), and keep
# the linear mean profile u_x = gamma (y - L_y/2). gamma is chosen so that theta ~ 1e-4 m^2/s^2;
# for e = 0.97 use --set particles.restitution=0.97 --set 'box.shear_rate=1198 1/s'. Prints the
# shear stress P_xy (kinetic + collisional transfer) and the normal stresses. About 10-20 s on one core.
run: {seed: 21}
particles:
  diameter: 1 um
  density: 1600 kg/m^3
  restitution: 0.9
  real_per_parcel: 1
  drag: {model: none}
collision: {scheme: ntc, subcells: [1, 1, 3], enskog: true}
box:
  shape: cube
  parcels: 20000
  solids_fraction: 0.05
  granular_temperature: 1e-4 m^2/s^2
  cells: [3, 3]
  collision_time_fraction: 0.02
  shear_rate: 2209 1/s
verification: {transient_collisions: 100, block_collisions: 30, blocks: 10, profile_bins: 8, sigmas: 4,
               theory_accuracy: 0.016}
