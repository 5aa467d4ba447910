// Steady cylinder wake at Re = 20 and 40 against Dennis & Chang (1970, J. Fluid Mech. 42,
// 471), as listed by Taira & Colonius (2007, J. Comput. Phys. 225, 2118, Table 3):
//   Re = 20: C_D = 2.05, L/D = 0.94;  Re = 40: C_D = 1.52, L/D = 2.35
// (L from the rear surface to the end of the recirculation on the axis). Tolerance: the
// issue's 5 %. The run: D/Δx = 16, the half channel x ≥ 0 (the axis a free-slip side, the
// steady wake's symmetry plane), 60 D wide, inlet 20 D upstream, outlet 15 D downstream.
// Its error budget at Re = 40 (docs/gas.md sec. 8.7): discretisation +0.6 % (C_D), +2 % (L)
// from the Richardson extrapolation of D/Δx = 10, 20, 40; the inlet 20 D upstream +1.5 %
// (C_D) from runs with 10, 20, 40 D (the wake's source-like far field decays as 1/r in 2D);
// width 60 D and outlet 15 D below 0.05 %; the published values themselves spread by more
// (Tritton 1959 measured C_D = 2.22 and 1.59; Fornberg 1980 computed 2.00 and 1.50).
// Label `long` (about 3-5 min each on one loaded core).
#include <gtest/gtest.h>

#include <cstdio>

#include "Wake.hpp"

namespace riser::gas::test {
namespace {

struct Reference {
  double re, drag, recirculation;
};

void expectDennisChang(const Reference& ref) {
  WakeCase c;
  c.re = ref.re;
  c.cells_per_diameter = 16;
  c.width = 60.0;
  c.upstream = 20.0;
  c.downstream = 15.0;
  c.half = true;
  c.cfl = 4.0;
  c.steady = 3e-4;
  c.pressure_solver = "auto";
  const WakeResult r = runWake(c);
  std::printf("Re = %g: C_D = %.4f (Dennis & Chang %.2f, %+.1f %%), L/D = %.4f (%.2f, %+.1f %%); "
              "%d steps, %.0f s\n",
              ref.re, r.drag, ref.drag, 100.0 * (r.drag / ref.drag - 1.0), r.recirculation, ref.recirculation,
              100.0 * (r.recirculation / ref.recirculation - 1.0), r.steps, r.seconds);
  EXPECT_LT(r.steps, c.max_steps) << "not steady";
  EXPECT_NEAR(r.drag, ref.drag, 0.05 * ref.drag);
  EXPECT_NEAR(r.recirculation, ref.recirculation, 0.05 * ref.recirculation);
}

TEST(GasWake, Re20DragAndRecirculationMatchDennisChang) { expectDennisChang({20.0, 2.05, 0.94}); }
TEST(GasWake, Re40DragAndRecirculationMatchDennisChang) { expectDennisChang({40.0, 1.52, 2.35}); }

}  // namespace
}  // namespace riser::gas::test
