#include "particles/Porosity.hpp"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include <omp.h>

#include "core/Constants.hpp"

namespace riser::particles {

void computePorosity(const Parcels& parcels, const core::Grid& grid, std::span<double> eps_g, double min_porosity) {
  PorosityScratch scratch;
  computePorosity(parcels, grid, eps_g, scratch, min_porosity);
}

void computePorosity(const Parcels& parcels, const core::Grid& grid, std::span<double> eps_g,
                     PorosityScratch& scratch, double min_porosity) {
  if (eps_g.size() != grid.cells()) throw std::invalid_argument("computePorosity: eps_g must have one value per cell");
  const std::size_t n = parcels.size(), cells = grid.cells();
  scratch.cell.resize(n);  // within capacity after the first steps: no allocation
  scratch.volume.resize(n);
  const auto x = parcels.x(), y = parcels.y(), d = parcels.diameter(), w = parcels.weight();
  const double inv_volume = 1.0 / grid.cellVolume();
  const double dx = grid.dx, dy = grid.dy;
  const int nx = grid.nx, ny = grid.ny;
  std::uint32_t* cell = scratch.cell.data();
  double* volume = scratch.volume.data();
  double* eps = eps_g.data();
#pragma omp parallel
  {
    // Pass 1 (reads x, y, d, w; writes cell, volume): the cell of each parcel, as
    // core::Grid::column/row compute it (truncation, then clamping), inlined so that the loop
    // vectorises, and its solid volume (the division there would stall pass 2's chain).
#pragma omp for schedule(static)
    for (std::size_t k = 0; k < n; ++k) {
      const int i = std::clamp(static_cast<int>(x[k] / dx), 0, nx - 1);
      const int j = std::clamp(static_cast<int>(y[k] / dy), 0, ny - 1);
      cell[k] = static_cast<std::uint32_t>(i + nx * j);
      volume[k] = core::sphereVolume(d[k], w[k]);
    }  // implied barrier: every cell index is written
    // Pass 2 (reads cell, volume; writes eps of the thread's own cells): each thread owns a
    // contiguous cell range and adds its parcels' solid volume in ascending parcel order,
    // which is the serial loop's order per cell, so the sums are bit-identical for any
    // thread count. The parcels are nearly in cell order (sorted by bin at the start of the
    // sub-step), so the range boundaries are the cells of the parcels at the even parcel
    // splits: each thread adds about n / threads volumes and skips the rest on a branch
    // that is predicted.
    const auto t = static_cast<std::size_t>(omp_get_thread_num()),
               threads = static_cast<std::size_t>(omp_get_num_threads());
    const auto boundary = [&](std::size_t b) -> std::size_t {
      if (b == 0 || n == 0) return 0;
      if (b >= threads) return cells;
      return cell[n * b / threads];
    };
    // Thread t owns [B_t, B_t+1) with B_t the running maximum of boundary(0..t): the raw
    // boundaries are non-decreasing only if the split parcels are in cell order, the running
    // maximum keeps the ranges disjoint and covering either way.
    std::size_t lo = 0;
    for (std::size_t b = 0; b <= t; ++b) lo = std::max(lo, boundary(b));
    const std::size_t hi = std::max(lo, boundary(t + 1));
    std::fill(eps + lo, eps + hi, 0.0);  // first the solid volume per cell
    const auto span = static_cast<std::uint32_t>(hi - lo), base = static_cast<std::uint32_t>(lo);
    // The running sum of a run of parcels in one cell stays in a register (parcels of a cell
    // are mostly consecutive): adding into eps[c] in memory chained every add through a
    // store and a reload. The additions per cell are the same, in the same order.
    constexpr std::uint32_t NONE = ~std::uint32_t{0};
    std::uint32_t current = NONE;
    double sum = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint32_t c = cell[k];
      if (c - base >= span) continue;
      if (c != current) {
        if (current != NONE) eps[current] = sum;
        current = c;
        sum = eps[c];
      }
      sum += volume[k];
    }
    if (current != NONE) eps[current] = sum;
    for (std::size_t c = lo; c < hi; ++c) eps[c] = std::max(min_porosity, 1.0 - eps[c] * inv_volume);
  }
}

double porosity2D(double real_particles, double diameter, double cell_area) {
  return 1.0 - real_particles * core::PI * diameter * diameter / 4.0 / cell_area;  // seed 000 Eq. (12)
}

double porosityPseudo3D(double eps_2d) { return 1.0 - 2.0 / 3.0 * (1.0 - eps_2d); }  // seed 000 Eq. (13)

}  // namespace riser::particles
