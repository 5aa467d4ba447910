// Periodic vortex shedding at Re = 100 (issue #22): the benchmark 2D-2 of Schäfer & Turek
// (1996) in its own geometry (Shedding.hpp, the flow of inputs/cylinder_wake_re100.yaml).
//   SheddingStarts (label gas, the CI check): the asymmetric channel sheds by itself from
//     plug flow on the coarse grid; checked: a lift oscillation of the benchmark's size,
//     periodic, at a Strouhal number near the benchmark's.
//   StrouhalAndForcesMatchSchaferTurek (labels gas;long, ~15-30 min): D/Δx = 20; St, C_D,max,
//     C_L,max against the benchmark's bands widened by the discretisation error estimated from
//     the grid and time-step study of docs/cylinder-wake.md sec. 6.
#include <gtest/gtest.h>

#include <cstdio>

#include "Shedding.hpp"

namespace riser::gas::test {
namespace {

// Schäfer & Turek (1996) Table 4, 2D-2: the band of the reference solutions.
constexpr double ST_LO = 0.295, ST_HI = 0.305, CD_MAX_LO = 3.22, CD_MAX_HI = 3.24, CL_MAX_LO = 0.99,
                 CL_MAX_HI = 1.01;
// The discretisation allowances of the D/Δx = 20, Δt = 2 ms run (docs/cylinder-wake.md sec. 6):
// space, the difference of D/Δx = 10 and 20 at Δt = 2 ms over 2^p − 1 = 3 (Richardson with
// the order p = 2 of the Shortley–Weller boundary and van Leer; the steady wake's C_D
// converged at 2.7–2.8, so p = 2 is the larger estimate); time, the distance of Δt = 2 ms to
// the Δt → 0 extrapolation of the D/Δx = 10 runs at 4, 2, 1, 0.5 ms (first order: implicit
// Euler; the differences halve with Δt).
//   St:      |0.2926 − 0.2845| / 3 = 0.0027;  0.2876 − 0.2845 = 0.0031
//   C_D,max: |3.3672 − 3.7053| / 3 = 0.113;   3.7721 − 3.7053 = 0.067
//   C_L,max: |0.9007 − 0.8406| / 3 = 0.020;   1.0390 − 0.8406 = 0.198
constexpr double ST_TOL = 0.0027 + 0.0031, CD_TOL = 0.113 + 0.067, CL_TOL = 0.020 + 0.198;

void print(const char* name, const SheddingCase& c, const SheddingResult& r) {
  std::printf(
      "%s: D/dx = %d, dt = %g s, t = %g s: St = %.4f (%d periods, spread %.1e), C_D mean %.4f max %.4f, "
      "C_L max %.4f min %.4f; %d non-converged steps (last at t = %g s); %.0f s\n",
      name, c.cells_per_diameter, c.time_step, c.end_time, r.strouhal, r.periods, r.period_spread,
      r.drag_mean, r.drag_max, r.lift_max, r.lift_min, r.nonconverged, r.last_nonconverged, r.seconds);
}

/// Peak-to-peak of the lift over [t0, t1).
double liftRange(const SheddingResult& r, double t0, double t1) {
  double lo = 1e300, hi = -1e300;
  for (std::size_t k = 0; k < r.time.size(); ++k)
    if (r.time[k] >= t0 && r.time[k] < t1) {
      lo = std::min(lo, r.lift[k]);
      hi = std::max(hi, r.lift[k]);
    }
  return hi - lo;
}

TEST(GasShedding, SheddingStarts) {
  SheddingCase c;
  c.cells_per_diameter = 10;
  c.time_step = 2e-3;  // CFL 0.3 at the peak inflow (4 ms leaves some steps unconverged)
  c.end_time = 3.5;    // the shedding grows from t ~ 1 s and is at 90 % of its amplitude by 3.5 s
  c.window = 1.0;      // three periods
  const SheddingResult r = runShedding(c);
  print("SheddingStarts", c, r);
  EXPECT_EQ(r.nonconverged, 0);
  // The impulsive start leaves a decaying lift oscillation of peak-to-peak ~0.4 at 0.5-1 s
  // (0.43 measured); the shedding grows out of it to ~1.6 (1.56 at 3-3.5 s, sec. 6) and the
  // fully developed cycle is 1.7 (D/dx = 10, dt = 2 ms).
  const double early = liftRange(r, 0.5, 1.0), late = liftRange(r, 2.5, 3.5);
  std::printf("lift peak-to-peak: %.3f at 0.5-1 s, %.3f at 2.5-3.5 s\n", early, late);
  EXPECT_GT(late, 1.0);
  EXPECT_GT(late, 3.0 * early);
  ASSERT_GE(r.periods, 2) << "no shedding";
  EXPECT_LT(r.period_spread, 0.02);
  // The frequency: within 10 % of the benchmark's 0.30 (this grid and step give 0.2845, sec. 6).
  EXPECT_NEAR(r.strouhal, 0.30, 0.03);
}

TEST(GasShedding, StrouhalAndForcesMatchSchaferTurek) {
  SheddingCase c;
  c.cells_per_diameter = 20;  // 82 x 440 cells
  c.time_step = 2e-3;         // CFL 0.6 at the peak inflow
  c.end_time = 6.0;           // the lift amplitude is within 0.1 % of its final value from t = 4.5 s
  c.window = 2.0;             // six periods
  const SheddingResult r = runShedding(c);
  print("StrouhalAndForcesMatchSchaferTurek", c, r);
  // The impulsive start (plug flow around the body) needs more than 20 iterations in its first
  // 20 steps (15 measured, to t = 0.038 s); every step after it converges.
  EXPECT_LT(r.last_nonconverged, 0.1);
  ASSERT_GE(r.periods, 5) << "no shedding";
  EXPECT_LT(r.period_spread, 0.005);
  // Measured (inputs/cylinder_wake_re100.yaml at these settings, 6 s): St = 0.2927,
  // C_D,max = 3.3669, C_L,max = 0.8994; the bands widened by the allowances above.
  EXPECT_GT(r.strouhal, ST_LO - ST_TOL);
  EXPECT_LT(r.strouhal, ST_HI + ST_TOL);
  EXPECT_GT(r.drag_max, CD_MAX_LO - CD_TOL);
  EXPECT_LT(r.drag_max, CD_MAX_HI + CD_TOL);
  EXPECT_GT(r.lift_max, CL_MAX_LO - CL_TOL);
  EXPECT_LT(r.lift_max, CL_MAX_HI + CL_TOL);
}

}  // namespace
}  // namespace riser::gas::test
