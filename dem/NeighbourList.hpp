#pragma once
/// \file The DEM neighbour list: a Verlet list with a skin, built from a 3D cell list.
///
/// A pair (i, j) is listed when, at the build, its centres were closer than
/// r_i + r_j + reach_extra + skin. While no particle has moved more than skin/2 since the
/// build, every pair that can interact (centre
/// distance < r_i + r_j + reach_extra) is listed, because two displacements of at most skin/2
/// close a gap of at most skin (Verlet 1967; Allen & Tildesley, Computer Simulation of
/// Liquids, 2nd ed., section 5.3.2). The list is a superset of the interacting pairs: the
/// contact loop still tests the distance, so the forces do not depend on when the list was
/// built, and neither a restart nor the thread count changes a result.
///
/// The cells of the build are at least one list range wide (the 27-cell stencil, half of it
/// visited: 13 neighbours and the own cell). A direction with one cell (the monolayer's z, a
/// small periodic box) visits no neighbours in it; a periodic direction that would have two
/// cells gets one (two would list a pair twice through both images). Under Lees-Edwards
/// shear the row across the y faces is displaced by the offset, which changes every step:
/// a cell of the top row is paired with every cell of the bottom row (one x cell if y has
/// only one), so the list holds for any offset, and the caller adds the images' drift
/// (gamma L_y dt per step) to its displacement bound.

#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "particles/LeesEdwards.hpp"

namespace riser::dem {

/// d - L round(d/L) for |d| < 1.5 L without a libm call: the same value except where d/L
/// rounds to a tie 0.5, i.e. at |d| = L/2, beyond every interaction range (L >= 2 ranges).
inline double minimumImage(double d, double length) {
  if (d > 0.5 * length) return d - length;
  if (d < -0.5 * length) return d + length;
  return d;
}

/// The box the list is built in.
struct NeighbourBox {
  double width = 1.0, height = 1.0, depth = 1.0;  ///< m
  bool periodic_x = false, periodic_y = false, periodic_z = false;
  /// Lees-Edwards images across the y faces (periodic x and y), or nullptr; not owned.
  const particles::LeesEdwards* shear = nullptr;
};

/// Separation r_b - r_a of two centres and the x-velocity of b's image relative to b: the
/// minimum image in each periodic direction, across the y faces the sliding image of
/// particles/LeesEdwards.hpp (x shifted by the offset, then the minimum image in x, which
/// then may need more than one period).
struct Separation {
  double dx = 0.0, dy = 0.0, dz = 0.0, du = 0.0;
};
inline Separation separation(const NeighbourBox& box, double xa, double ya, double za, double xb, double yb,
                             double zb) {
  Separation s{xb - xa, yb - ya, zb - za, 0.0};
  if (box.shear) {
    const particles::LeesEdwardsImage image = box.shear->nearestImage(ya, yb);
    s.dy += image.dy;
    s.du = image.du;
    s.dx += image.dx;
    s.dx -= box.width * std::round(s.dx / box.width);
  } else {
    if (box.periodic_x) s.dx = minimumImage(s.dx, box.width);
    if (box.periodic_y) s.dy = minimumImage(s.dy, box.height);
  }
  if (box.periodic_z) s.dz = minimumImage(s.dz, box.depth);
  return s;
}

/// One listed pair (storage indices at the build).
struct NeighbourPair {
  std::uint32_t i = 0, j = 0;
};

class NeighbourList {
 public:
  /// Positions and diameters are the particles' own arrays (SoA, storage order).
  struct View {
    std::span<const double> x, y, z, diameter;
  };

  /// Lists every pair closer than r_i + r_j + reach_extra + skin; cells at least
  /// max(min_cell, largest pair range) wide. Throws std::invalid_argument if a periodic
  /// direction is shorter than two list ranges (the minimum image would be ambiguous).
  void build(const NeighbourBox& box, const View& p, double reach_extra, double skin, double min_cell);
  /// True when the list must be rebuilt: never built, invalidated, or `moved` (the caller's
  /// bound on every particle's displacement since the build, e.g. the sum over steps of the
  /// largest speed times dt) has reached (a hair under) skin/2.
  bool needsBuild(double moved) const { return !m_valid || moved >= 0.499 * m_skin; }
  /// Forget the list (particles added or removed: indices and the largest diameter change).
  void invalidate() { m_valid = false; }
  std::span<const NeighbourPair> pairs() const { return m_pairs; }
  /// Builds since construction (a diagnostic for the benchmark).
  std::uint64_t builds() const { return m_builds; }
  /// Cells of the last build per direction.
  int cells(int axis) const { return m_n[axis]; }

 private:
  void bin(const NeighbourBox& box, const View& p);
  void cellPairs(int cx, int cy, int cz, const NeighbourBox& box, const View& p, double reach_extra);

  std::vector<NeighbourPair> m_pairs;
  // Particles of cell c are m_items[m_start[c] .. m_start[c + 1]); no allocation after growth.
  std::vector<std::uint32_t> m_start, m_items, m_cell_of, m_cursor;
  int m_n[3] = {1, 1, 1};
  double m_cell[3] = {1.0, 1.0, 1.0};
  double m_skin = 0.0;
  bool m_valid = false;
  std::uint64_t m_builds = 0;
};

}  // namespace riser::dem
