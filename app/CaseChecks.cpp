#include "app/CaseChecks.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "app/Case.hpp"
#include "core/Constants.hpp"
#include "gas/FlowLimits.hpp"

namespace riser::app {
namespace {

/// A configured velocity: where it is written and the cell size along it.
struct Velocity {
  core::Node node;
  const char* key;
  double value;  ///< m/s
  double cell;   ///< m, the cell size along the velocity
};

/// Every gas velocity the input sets: the inlet, moving walls (tangential) and the initial field.
std::vector<Velocity> gasVelocities(const Case& c) {
  const core::Node root = c.config.root();
  const core::Node sides = root.child("boundaries");
  std::vector<Velocity> out;
  if (c.boundaries.bottom.kind == core::BoundaryKind::Inlet) {
    // The peak of the profile (1.5 x the mean when parabolic) is what the limits apply to.
    out.push_back(
        {sides.child("bottom"), "gas_velocity", c.boundaries.bottom.peakInletVelocity(), c.grid.dy});
  }
  struct Wall {
    const char* side;
    const core::Boundary& b;
    double cell;  // a wall moves along itself: the side walls along y
  };
  const Wall walls[] = {{"left", c.boundaries.left, c.grid.dy},
                        {"right", c.boundaries.right, c.grid.dy},
                        {"bottom", c.boundaries.bottom, c.grid.dx},
                        {"top", c.boundaries.top, c.grid.dx}};
  for (const Wall& w : walls) {
    if (w.b.kind == core::BoundaryKind::Wall)
      out.push_back({sides.child(w.side), "velocity", w.b.wall_velocity, w.cell});
  }
  const core::Node initial = root.child("gas").child("initial");
  out.push_back({initial, "velocity_x", c.gas.initial.velocity_x, c.grid.dx});
  out.push_back({initial, "velocity_y", c.gas.initial.velocity_y, c.grid.dy});
  return out;
}

/// The constant-density gas holds below Mach 0.3; the SIMPLEC step converges below CFL 0.7.
void checkGasVelocity(const Velocity& v, const gas::GasParams& gas) {
  const double speed = std::abs(v.value), c = gas::speedOfSound(gas.temperature);
  if (speed > gas::MAX_MACH * c) {
    v.node.fail(v.key,
                fmt::format("{:g} m/s is Mach {:.3g}: the incompressible gas model holds up to Mach {} "
                            "(|u| <= {:.4g} m/s at the speed of sound c = sqrt(gamma R T / M) = {:.4g} m/s "
                            "of dry air, gamma = {:g}, M = {:g} g/mol, T = gas.temperature = {:g} K)",
                            v.value, speed / c, gas::MAX_MACH, gas::MAX_MACH * c, c,
                            core::AIR_HEAT_CAPACITY_RATIO, core::AIR_MOLAR_MASS * 1e3, gas.temperature));
  }
  // A run that accepts non-converged steps (max_nonconverged_fraction = 1) marches to a steady
  // state and does not ask each step to converge, so the Courant bound does not apply to it.
  const double cfl = speed * gas.time_step / v.cell;
  if (cfl > gas::MAX_CFL && gas.solver.max_nonconverged_fraction < 1.0) {
    v.node.fail(v.key, fmt::format("{:g} m/s gives a gas Courant number |u| gas.time_step / cell = {:.3g} "
                                   "({:g} s, {:g} m cells): the gas step converges up to {}; allowed: |u| <= "
                                   "{:.4g} m/s, or a shorter gas.time_step (or gas.solver.max_nonconverged_fraction = 1 "
                                   "when only the steady state matters)",
                                   v.value, cfl, gas.time_step, v.cell, gas::MAX_CFL,
                                   gas::MAX_CFL * v.cell / gas.time_step));
  }
}

/// DSMC samples collision partners in the cell a parcel is in at the start of a step, and a
/// wall rebound mirrors one crossing: a parcel may cross at most one cell per particle step.
void checkParcelVelocity(const Velocity& v, double time_step) {
  const double cells = std::abs(v.value) * time_step / v.cell;
  if (cells > 1.0) {
    v.node.fail(v.key,
                fmt::format("{:g} m/s moves a parcel {:.3g} cells per particles.time_step ({:g} s, {:g} m "
                            "cells); allowed: |u| <= {:.4g} m/s (one cell per step), or a shorter step",
                            v.value, cells, time_step, v.cell, v.cell / time_step));
  }
}

void checkParcelVelocities(const Case& c) {
  const core::Node particles = c.config.root().child("particles");
  const auto& p = c.particles;
  const double cell = std::min(c.grid.dx, c.grid.dy);
  if (p.inlet.enabled && p.inlet.with_gas_velocity &&
      c.boundaries.bottom.profile != core::InletProfile::Uniform) {
    // Entering particles take one velocity (InletParams::entryVelocity), the uniform inlet's.
    particles.child("inlet").fail(
        "with_gas_velocity",
        "entering particles take the gas velocity of a uniform inlet only; "
        "boundaries.bottom.profile is parabolic: give particles.inlet.velocity instead");
  }
  if (p.inlet.enabled) {  // the inlet's own velocity, or the gas's (with_gas_velocity)
    const double v = p.inlet.entryVelocity(c.boundaries.bottom.gas_velocity);
    checkParcelVelocity({particles.child("inlet"), p.inlet.with_gas_velocity ? "with_gas_velocity" : "velocity", v,
                         c.grid.dy},
                        p.time_step);
  }
  const double initial = std::hypot(p.initial.velocity_x, p.initial.velocity_y);
  checkParcelVelocity({particles.child("initial"), "velocity", initial, cell}, p.time_step);
  // The initial velocities are Gaussian about the mean: three standard deviations.
  const double spread = 3.0 * std::sqrt(p.initial.granular_temperature);
  checkParcelVelocity({particles.child("initial"), "granular_temperature", spread, cell}, p.time_step);
}

/// Parcels are counted in 64-bit integers and held in memory (~170 B each): an inlet or an
/// initial fill of more than 1e9 parcels is a mistake of units or of real_per_parcel.
void checkParcelCounts(const Case& c) {
  constexpr double MAX_PARCELS = 1e9;
  const core::Node particles = c.config.root().child("particles");
  const auto& p = c.particles;
  const double initial = p.initialParcels(c.grid.volume());
  if (initial > MAX_PARCELS) {
    particles.child("initial").fail("solids_fraction",
                                    fmt::format("places {:.3g} parcels; allowed: <= {:g} (raise "
                                                "particles.real_per_parcel)",
                                                initial, MAX_PARCELS));
  }
  if (!p.inlet.enabled || c.boundaries.bottom.kind != core::BoundaryKind::Inlet) return;
  const double per_step = p.inlet.realRate(c.grid.crossSection(), p.mass()) / p.real_per_parcel * p.time_step;
  if (per_step > MAX_PARCELS) {
    particles.child("inlet").fail(
        p.inlet.by_mass ? "mass_flux" : "number_flux",
        fmt::format("injects {:.3g} parcels per particle step; allowed: <= {:g} (raise "
                    "particles.real_per_parcel)",
                    per_step, MAX_PARCELS));
  }
}

/// The run samples at whole gas steps: an interval that is not a multiple would be rounded
/// silently, one shorter than a step would sample every step.
void checkWholeGasSteps(const core::Node& run, const char* key, double interval, double gas_step) {
  if (interval == 0.0) return;  // "none" where the key allows it
  const double steps = interval / gas_step;
  if (steps < 1.0 - 1e-9 || std::abs(steps - std::round(steps)) > 1e-6 * steps) {
    run.fail(key, fmt::format("{:g} s must be a whole multiple of gas.time_step ({:g} s); nearest: {:g} s",
                              interval, gas_step, std::max(1.0, std::round(steps)) * gas_step));
  }
}

void checkRunTiming(const Case& c) {
  const core::Node run = c.config.root().child("run");
  const double dt = c.gas.time_step;
  // The run counts gas steps in a long, rounded from end_time / dt.
  if (c.run.end_time / dt > 9007199254740992.0) {
    run.fail("end_time",
             fmt::format("is {:.3g} gas steps of {:g} s; allowed: <= 2^53", c.run.end_time / dt, dt));
  }
  checkWholeGasSteps(run, "end_time", c.run.end_time, dt);
  checkWholeGasSteps(run, "series_interval", c.run.series_interval, dt);
  checkWholeGasSteps(run, "sample_interval", c.run.sample_interval, dt);
  checkWholeGasSteps(run, "parcel_snapshot_interval", c.run.parcel_snapshot_interval, dt);
  checkWholeGasSteps(run, "checkpoint_interval", c.run.checkpoint_interval, dt);
}

/// A profile height above the domain would sample the top row silently (Grid::row clamps).
/// postproc.window is not checked against run.end_time: a run made in legs keeps the window
/// of the whole run, and a window with fewer than two frames is an error of `riser post`.
void checkPostprocessing(const Case& c) {
  const core::Node post = c.config.root().child("postproc");
  for (double h : c.post.profile_heights) {
    if (h > c.grid.height) {
      post.fail("profile_heights",
                fmt::format("{:g} m is above the domain (geometry.height = {:g} m)", h, c.grid.height));
    }
  }
}

}  // namespace

void checkAcrossSections(const Case& c) {
  checkRunTiming(c);
  for (const Velocity& v : gasVelocities(c)) checkGasVelocity(v, c.gas);
  checkParcelVelocities(c);
  checkParcelCounts(c);
  checkPostprocessing(c);
}

}  // namespace riser::app
