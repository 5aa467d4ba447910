#pragma once
// Lid-driven cavity (unit square, lid u = 1 at the top, ν = 1/Re) run to steady state, and
// its centreline profiles compared with Ghia, Ghia & Shin (1982), tests/data/ghia1982_*.csv.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "GasTestUtil.hpp"

namespace riser::gas::test {

struct Profile {
  std::vector<double> s, value;  // coordinate along the line, velocity
  /// Linear interpolation.
  double at(double x) const {
    for (std::size_t k = 0; k + 1 < s.size(); ++k) {
      if (x >= s[k] && x <= s[k + 1]) return value[k] + (value[k + 1] - value[k]) * (x - s[k]) / (s[k + 1] - s[k]);
    }
    return x < s.front() ? value.front() : value.back();
  }
};

struct CavityResult {
  Profile u_vertical;    // u(x = 0.5, y)
  Profile v_horizontal;  // v(x, y = 0.5)
  int steps = 0;
  double seconds = 0.0;
};

/// Ghia reference column for Re (100, 400, 1000) from one of the two CSV files.
inline Profile readGhia(const std::string& file, int re) {
  std::ifstream in(file);
  std::string line;
  Profile p;
  int column = re == 100 ? 2 : re == 400 ? 3 : 4;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) { header = false; continue; }
    std::stringstream ss(line);
    std::string cell;
    std::vector<double> row;
    while (std::getline(ss, cell, ',')) row.push_back(std::stod(cell));
    p.s.push_back(row[1]);
    p.value.push_back(row[column]);
  }
  // ascending coordinate
  std::vector<std::size_t> idx(p.s.size());
  for (std::size_t k = 0; k < idx.size(); ++k) idx[k] = k;
  std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return p.s[a] < p.s[b]; });
  Profile sorted;
  for (std::size_t k : idx) { sorted.s.push_back(p.s[k]); sorted.value.push_back(p.value[k]); }
  return sorted;
}

inline CavityResult runCavity(int re, int n, Convection scheme, double dt, int max_steps) {
  const core::Grid grid = core::Grid::uniform(n, n, 1.0, 1.0, 1.0);
  core::Boundaries bc;
  bc.left = wall();
  bc.right = wall();
  bc.bottom = wall();
  bc.top = wall(1.0);
  GasParams p = laminar(1.0, 1.0 / re, dt);
  p.solver.convection = scheme;
  p.solver.momentum_sweeps = 4;
  p.solver.max_iterations = 4;
  GasSolver gas(grid, bc, p);
  const auto t0 = std::chrono::steady_clock::now();
  CavityResult r;
  r.steps = runToSteady(gas, 1.0, 1e-7 * dt, max_steps);  // |du/dt| < 1e-7 U^2/L
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // u at x = 0.5 (odd n: mean of the two faces of the middle column; even n: the face itself)
  const int mid = n / 2;
  r.u_vertical.s.push_back(0.0);
  r.u_vertical.value.push_back(0.0);
  for (int j = 0; j < n; ++j) {
    const double u = n % 2 ? 0.5 * (gas.u()[mid + (n + 1) * j] + gas.u()[mid + 1 + (n + 1) * j]) : gas.u()[mid + (n + 1) * j];
    r.u_vertical.s.push_back(grid.yCentre(j));
    r.u_vertical.value.push_back(u);
  }
  r.u_vertical.s.push_back(1.0);
  r.u_vertical.value.push_back(1.0);
  r.v_horizontal.s.push_back(0.0);
  r.v_horizontal.value.push_back(0.0);
  for (int i = 0; i < n; ++i) {
    const double v = n % 2 ? 0.5 * (gas.v()[i + n * mid] + gas.v()[i + n * (mid + 1)]) : gas.v()[i + n * mid];
    r.v_horizontal.s.push_back(grid.xCentre(i));
    r.v_horizontal.value.push_back(v);
  }
  r.v_horizontal.s.push_back(1.0);
  r.v_horizontal.value.push_back(0.0);
  return r;
}

/// Max |ours − Ghia| over the Ghia points of one profile.
inline double maxDeviation(const Profile& ours, const Profile& ghia) {
  double d = 0.0;
  for (std::size_t k = 0; k < ghia.s.size(); ++k) d = std::max(d, std::abs(ours.at(ghia.s[k]) - ghia.value[k]));
  return d;
}

inline void writeProfiles(const std::string& file, const CavityResult& r) {
  std::ofstream out(file);
  out << "line,coordinate,velocity\n";
  for (std::size_t k = 0; k < r.u_vertical.s.size(); ++k) out << "u_vertical," << r.u_vertical.s[k] << ',' << r.u_vertical.value[k] << '\n';
  for (std::size_t k = 0; k < r.v_horizontal.s.size(); ++k) out << "v_horizontal," << r.v_horizontal.s[k] << ',' << r.v_horizontal.value[k] << '\n';
}

}  // namespace riser::gas::test
