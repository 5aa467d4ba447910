#pragma once
/// \file Gas porosity per cell from the parcels, seed 000 Eqs. (12)-(13).
///
/// Eq. (12) is the areal fraction of discs, 1 - eps_2D = sum_i W a_i / (dx dy), a_i = pi d^2/4;
/// Eq. (13) converts it to a volume fraction for a slab of depth d: a sphere occupies
/// pi d^3/6 of the prism a_i d = pi d^3/4 around its disc, a ratio 2/3, so
/// 1 - eps_3D = (2/3)(1 - eps_2D). For a general slab depth (grid.depth) the same volume
/// fraction is sum_i W pi d^3/6 / (dx dy depth), which is what computePorosity() returns;
/// with depth = d it is Eq. (13) exactly (tested).

#include <cstdint>
#include <span>
#include <vector>

#include "core/Grid.hpp"
#include "particles/Parcels.hpp"

namespace riser::particles {

/// eps_g per cell (size grid.cells()), from parcel positions (no sort needed), clamped to
/// at least `min_porosity` so that a packed cell cannot drive the gas solver singular.
void computePorosity(const Parcels& parcels, const core::Grid& grid, std::span<double> eps_g,
                     double min_porosity = 0.3);

/// Per-parcel scratch of computePorosity(), kept by the caller so that a step allocates nothing.
struct PorosityScratch {
  std::vector<std::uint32_t> cell;  ///< cell of each parcel
  std::vector<double> volume;       ///< solid volume of each parcel, m^3
};

/// The same with the caller's scratch. On OpenMP threads, each adding the volumes of its own
/// cells in parcel order: bit-identical for any thread count.
void computePorosity(const Parcels& parcels, const core::Grid& grid, std::span<double> eps_g,
                     PorosityScratch& scratch, double min_porosity = 0.3);

/// Seed 000 Eq. (12): 2D areal porosity of `parcels` real particles of diameter d in a cell of area dx dy.
double porosity2D(double real_particles, double diameter, double cell_area);
/// Seed 000 Eq. (13): pseudo-3D porosity from the 2D one.
double porosityPseudo3D(double eps_2d);

}  // namespace riser::particles
