#pragma once
// Shared set-ups of the DEM tests: a periodic square box and two-particle collisions.

#include <cmath>
#include <limits>
#include <memory>

#include "core/Boundaries.hpp"
#include "core/Constants.hpp"
#include "core/Grid.hpp"
#include "dem/DemStep.hpp"
#include "dem/HertzMindlin.hpp"
#include "dem/LinearSpringDashpot.hpp"

namespace riser::dem::test {

/// Seed 001 Table 1 particle: d = 0.85 mm glass, rho = 2500 kg/m^3.
inline constexpr double DIAMETER = 0.85e-3;
inline constexpr double DENSITY = 2500.0;
inline double particleMass(double d = DIAMETER) { return DENSITY * core::PI * d * d * d / 6.0; }

/// All-periodic square box of side `side`, no gravity.
inline DemStepSetup periodicSetup(double side, std::unique_ptr<ContactLaw> law, double steps_per_contact) {
  DemStepSetup s;
  s.grid = core::Grid::uniform(4, 4, side, side, DIAMETER);
  s.sides = core::Boundaries::periodicBox();
  s.dem.steps_per_contact = steps_per_contact;
  s.contact = std::move(law);
  s.reference_diameter = DIAMETER;
  s.reference_density = DENSITY;
  return s;
}

inline std::unique_ptr<ContactLaw> linearLaw(double e_n, double mu = 0.15, double e_t = 0.33, double k_n = 1600.0) {
  LinearSpringDashpotParams p;
  p.normal_stiffness = k_n;
  p.restitution = e_n;
  p.friction = mu;
  p.tangential_restitution = e_t;
  return std::make_unique<LinearSpringDashpot>(p);
}

inline std::unique_ptr<ContactLaw> hertzLaw(double e_n, bool exact = true, double mu = 0.15) {
  HertzMindlinParams p;
  p.restitution = e_n;
  p.exact_damping = exact;
  p.friction = mu;
  return std::make_unique<HertzMindlin>(p);
}

/// Overlap of particles 0 and 1 along x (both on the same y), m.
inline double overlapAlongX(const DemStep& dem) {
  const auto x = dem.parcels().x();
  const auto d = dem.parcels().diameter();
  return 0.5 * (d[0] + d[1]) - std::abs(x[1] - x[0]);
}

/// JKR hysteresis of `law` for `pair`: W = -int_{delta_c}^{0} F d delta, the work against the
/// attraction while the neck stretches from 0 to the break overlap delta_c < 0 (loading and
/// unloading at delta > 0 follow the same curve). Simpson's rule on 2000 intervals (exact to 1e-8).
inline double jkrHysteresisWork(const HertzMindlin& law, const PairProperties& pair) {
  const double dc = law.breakOverlap(pair);
  const int n = 2000;
  double w = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double weight = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    w -= weight * law.normalForce(dc * (1.0 - static_cast<double>(k) / n), 0.0, pair);
  }
  return w * (-dc) / (3.0 * n);
}

/// The impact speed below which `sticks(v)` holds, by bisection in [0.3, 3] v_guess down to
/// tolerance x v_guess; NaN if that interval does not bracket it.
template <class Sticks>
double stickingVelocity(Sticks sticks, double v_guess, double tolerance) {
  double lo = 0.3 * v_guess, hi = 3.0 * v_guess;
  if (!sticks(lo) || sticks(hi)) return std::numeric_limits<double>::quiet_NaN();
  while (hi - lo > tolerance * v_guess) {
    const double mid = 0.5 * (lo + hi);
    (sticks(mid) ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace riser::dem::test
