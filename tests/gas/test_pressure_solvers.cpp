// Pressure-correction solvers: every registered solver solves every supported system.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "gas/FftPressureSolver.hpp"
#include "gas/PressureSolvers.hpp"

namespace riser::gas {
namespace {

enum class Sides { Periodic, Closed, Outlet };

// Face coefficients of a 13 x 9 grid: uniform (cx ≠ cy, an anisotropic grid) or varying
// smoothly by a factor up to 4 (a porosity field).
PressureSystem makeSystem(Sides x, Sides y, bool variable) {
  PressureSystem s;
  const int nx = 13, ny = 9;
  s.resize(nx, ny, x == Sides::Periodic, y == Sides::Periodic);
  const double cx0 = 2.5, cy0 = 0.7;
  const auto w = [&](double a, double b) { return variable ? 1.0 + 3.0 * std::pow(std::sin(0.37 * a + 0.11 * b), 2) : 1.0; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const bool boundary = x != Sides::Periodic && (i == 0 || i == nx);
      s.cx[i + (nx + 1) * j] = boundary ? 0.0 : cx0 * w(i, j);
    }
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i < nx; ++i) {
      double c = cy0 * w(i + 0.5, j);
      if (y != Sides::Periodic && j == 0) c = 0.0;
      if (y != Sides::Periodic && j == ny) c = y == Sides::Outlet ? 2.0 * c : 0.0;
      s.cy[i + nx * j] = c;
    }
  return s;
}

std::vector<double> makeRhs(const PressureSystem& s) {
  std::vector<double> b(static_cast<std::size_t>(s.nx) * s.ny);
  for (std::size_t k = 0; k < b.size(); ++k) b[k] = std::sin(1.7 * k) + 0.3 * std::cos(0.2 * k * k);
  if (s.singular()) {  // compatible rhs
    const double m = std::accumulate(b.begin(), b.end(), 0.0) / b.size();
    for (double& x : b) x -= m;
  }
  return b;
}

// ‖A x − b‖ / ‖b‖: 1e-12 for direct solves (round-off of a 117-unknown system with
// condition number ~1e3), PCG is asked for 1e-13.
double relativeResidual(const PressureSystem& s, const std::vector<double>& x, const std::vector<double>& b) {
  std::vector<double> ax(b.size());
  s.apply(x, ax);
  double r = 0.0, n = 0.0;
  for (std::size_t k = 0; k < b.size(); ++k) {
    r += (ax[k] - b[k]) * (ax[k] - b[k]);
    n += b[k] * b[k];
  }
  return std::sqrt(r / n);
}

struct Case {
  Sides x, y;
  bool variable;
};

class EverySolver : public ::testing::TestWithParam<std::string> {};

TEST_P(EverySolver, SolvesEverySupportedSystem) {
  for (const Case c : {Case{Sides::Periodic, Sides::Periodic, false}, Case{Sides::Closed, Sides::Closed, false},
                       Case{Sides::Closed, Sides::Outlet, false}, Case{Sides::Periodic, Sides::Outlet, false},
                       Case{Sides::Closed, Sides::Periodic, false}, Case{Sides::Periodic, Sides::Periodic, true},
                       Case{Sides::Closed, Sides::Closed, true}, Case{Sides::Closed, Sides::Outlet, true}}) {
    const PressureSystem s = makeSystem(c.x, c.y, c.variable);
    const std::vector<double> b = makeRhs(s);
    auto solver = pressureSolvers().create(GetParam());
    solver->setCoefficients(s);
    std::vector<double> x(b.size());
    solver->solve(b, x, 1e-13);
    EXPECT_LT(relativeResidual(s, x, b), 1e-12) << GetParam() << " case " << int(c.x) << int(c.y) << c.variable;
    if (s.singular()) {  // gauge: zero mean
      EXPECT_NEAR(std::accumulate(x.begin(), x.end(), 0.0), 0.0, 1e-10);
    }
  }
}

// An obstacle as the gas solver hands it over: its solid faces carry no coefficient, so the
// cells they enclose have empty rows (outside the system) and the rest sees a Neumann hole.
// Every solver must solve the remaining system and leave the enclosed cells at 0.
TEST_P(EverySolver, SolvesASystemWithAnObstacleHole) {
  for (const Case c : {Case{Sides::Closed, Sides::Outlet, false}, Case{Sides::Closed, Sides::Closed, false},
                       Case{Sides::Periodic, Sides::Outlet, true}}) {
    PressureSystem s = makeSystem(c.x, c.y, c.variable);
    const int nx = s.nx;
    std::vector<bool> enclosed(static_cast<std::size_t>(nx) * s.ny, false);
    for (int j = 3; j <= 5; ++j)
      for (int i = 5; i <= 7; ++i) {
        enclosed[i + nx * j] = true;
        s.cx[i + (nx + 1) * j] = s.cx[i + 1 + (nx + 1) * j] = 0.0;
        s.cy[i + nx * j] = s.cy[i + nx * (j + 1)] = 0.0;
      }
    std::vector<double> b = makeRhs(s);
    double mean = 0.0;  // compatible over the coupled cells, zero in the enclosed ones
    int coupled = 0;
    for (std::size_t k = 0; k < b.size(); ++k) {
      if (enclosed[k]) b[k] = 0.0;
      else { mean += b[k]; ++coupled; }
    }
    if (s.singular())
      for (std::size_t k = 0; k < b.size(); ++k) b[k] -= enclosed[k] ? 0.0 : mean / coupled;
    auto solver = pressureSolvers().create(GetParam());
    solver->setCoefficients(s);
    std::vector<double> x(b.size());
    solver->solve(b, x, 1e-13);
    for (std::size_t k = 0; k < b.size(); ++k) if (enclosed[k]) x[k] = 0.0;  // as the gas solver does for PCG
    EXPECT_LT(relativeResidual(s, x, b), 1e-12) << GetParam() << " case " << int(c.x) << int(c.y) << c.variable;
  }
}

INSTANTIATE_TEST_SUITE_P(Gas, EverySolver, ::testing::ValuesIn(pressureSolvers().names()));

// `auto` takes the transform solve without obstacles and LDLT with them; explicit names stay.
TEST(PressureSolvers, AutoPicksByObstacles) {
  EXPECT_EQ(choosePressureSolver("auto", false).name, "fft");
  EXPECT_EQ(choosePressureSolver("auto", true).name, "eigen");
  EXPECT_EQ(choosePressureSolver("fft", true).name, "fft");
  for (const bool obstacles : {false, true}) EXPECT_TRUE(pressureSolvers().contains(choosePressureSolver("auto", obstacles).name));
}

// Uniform coefficients are detected and solved by one transform pair; varying ones by PCG,
// which with the mean-coefficient preconditioner converges in few iterations.
TEST(FftPressureSolver, DirectForUniformPcgForVariable) {
  FftPressureSolver fft;
  fft.setCoefficients(makeSystem(Sides::Closed, Sides::Outlet, false));
  EXPECT_TRUE(fft.direct());
  const PressureSystem var = makeSystem(Sides::Closed, Sides::Outlet, true);
  fft.setCoefficients(var);
  EXPECT_FALSE(fft.direct());
  const std::vector<double> b = makeRhs(var);
  std::vector<double> x(b.size());
  const PressureSolveStats st = fft.solve(b, x, 1e-13);
  EXPECT_LT(st.iterations, 40);
  std::printf("PCG with FFT preconditioner, coefficient ratio 4: %d iterations to 1e-13\n", st.iterations);
}

TEST(PressureSolvers, UnknownNameListsValidOnes) {
  try {
    pressureSolvers().create("multigrid");
    FAIL();
  } catch (const core::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), core::unknownName("multigrid", pressureSolvers().names()));
  }
}

}  // namespace
}  // namespace riser::gas
