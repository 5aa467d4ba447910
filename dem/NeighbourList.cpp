#include "dem/NeighbourList.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace riser::dem {

namespace {

/// Cells along one direction of length `length` for cells at least `edge` wide.
int cellsAlong(double length, double edge, bool periodic) {
  const int n = std::max(1, static_cast<int>(length / edge));
  return (periodic && n < 3) ? 1 : n;  // two periodic cells would see each pair twice
}

}  // namespace

void NeighbourList::build(const NeighbourBox& box, const View& p, double reach_extra, double skin, double min_cell) {
  const std::size_t n = p.x.size();
  double d_max = 0.0;
  for (double d : p.diameter) d_max = std::max(d_max, d);
  const double range = d_max + reach_extra + skin;
  // Dilute systems: cells of about one particle each (the stencil then visits few empty
  // cells); dense ones: the list range. A slab thinner than the range is one layer of cells.
  const bool flat = box.depth < range;
  const double per = static_cast<double>(std::max<std::size_t>(n, 1));
  const double spacing = flat ? std::sqrt(box.width * box.height / per)
                              : std::cbrt(box.width * box.height * box.depth / per);
  const double edge = std::max({range, min_cell, spacing});
  const double lengths[3] = {box.width, box.height, box.depth};
  const bool periodic[3] = {box.periodic_x, box.periodic_y, box.periodic_z};
  for (int a = 0; a < 3; ++a) {
    m_n[a] = cellsAlong(lengths[a], edge, periodic[a]);
    if (periodic[a] && lengths[a] < 2.0 * range)
      throw std::invalid_argument("DEM neighbour list: a periodic direction of " + std::to_string(lengths[a]) +
                                  " m is shorter than two list ranges (" + std::to_string(2.0 * range) + " m)");
  }
  if (box.shear && m_n[1] == 1) m_n[0] = 1;  // no row across the y faces to pair with: one x cell
  for (int a = 0; a < 3; ++a) m_cell[a] = lengths[a] / m_n[a];
  m_skin = skin;
  bin(box, p);
  m_pairs.clear();
  for (int cz = 0; cz < m_n[2]; ++cz)
    for (int cy = 0; cy < m_n[1]; ++cy)
      for (int cx = 0; cx < m_n[0]; ++cx) cellPairs(cx, cy, cz, box, p, reach_extra);
  m_valid = true;
  ++m_builds;
}

void NeighbourList::bin(const NeighbourBox& box, const View& p) {
  // Counting sort of particle indices by cell (x fastest).
  const std::size_t n = p.x.size();
  const std::size_t cells = static_cast<std::size_t>(m_n[0]) * m_n[1] * m_n[2];
  m_start.assign(cells + 1, 0);
  m_cell_of.resize(n);
  m_items.resize(n);
  (void)box;
  for (std::size_t k = 0; k < n; ++k) {
    const int cx = std::clamp(static_cast<int>(p.x[k] / m_cell[0]), 0, m_n[0] - 1);
    const int cy = std::clamp(static_cast<int>(p.y[k] / m_cell[1]), 0, m_n[1] - 1);
    const int cz = std::clamp(static_cast<int>(p.z[k] / m_cell[2]), 0, m_n[2] - 1);
    m_cell_of[k] = static_cast<std::uint32_t>(cx + m_n[0] * (cy + m_n[1] * cz));
    ++m_start[m_cell_of[k] + 1];
  }
  std::partial_sum(m_start.begin(), m_start.end(), m_start.begin());
  m_cursor.assign(m_start.begin(), m_start.end() - 1);
  for (std::size_t k = 0; k < n; ++k) m_items[m_cursor[m_cell_of[k]]++] = static_cast<std::uint32_t>(k);
}

void NeighbourList::cellPairs(int cx, int cy, int cz, const NeighbourBox& box, const View& p, double reach_extra) {
  // Half of the 27-cell stencil: the own cell (j after i) and the 13 neighbours with
  // (dz > 0) or (dz = 0, dy > 0) or (dz = dy = 0, dx > 0); none in a direction of one cell.
  const bool periodic[3] = {box.periodic_x, box.periodic_y, box.periodic_z};
  const int c = cx + m_n[0] * (cy + m_n[1] * cz);
  auto consider = [&](std::uint32_t i, std::uint32_t j) {
    const Separation s = separation(box, p.x[i], p.y[i], p.z[i], p.x[j], p.y[j], p.z[j]);
    const double reach = 0.5 * (p.diameter[i] + p.diameter[j]) + reach_extra + m_skin;
    if (s.dx * s.dx + s.dy * s.dy + s.dz * s.dz < reach * reach) m_pairs.push_back({i, j});
  };
  auto cellWith = [&](int cn) {
    for (std::uint32_t a = m_start[c]; a < m_start[c + 1]; ++a)
      for (std::uint32_t b = m_start[cn]; b < m_start[cn + 1]; ++b) consider(m_items[a], m_items[b]);
  };
  for (std::uint32_t a = m_start[c]; a < m_start[c + 1]; ++a)
    for (std::uint32_t b = a + 1; b < m_start[c + 1]; ++b) consider(m_items[a], m_items[b]);
  for (int oz = 0; oz <= 1; ++oz)
    for (int oy = -1; oy <= 1; ++oy)
      for (int ox = -1; ox <= 1; ++ox) {
        if (oz == 0 && (oy < 0 || (oy == 0 && ox <= 0))) continue;  // the other half, or the own cell
        const int o[3] = {ox, oy, oz}, at[3] = {cx, cy, cz};
        // Across the sheared y faces: the whole displaced row, once (for ox = 0).
        const bool slid = box.shear && oy != 0 && m_n[1] > 1 && (cy + oy < 0 || cy + oy >= m_n[1]);
        if (slid && ox != 0) continue;
        int nb[3];
        bool inside = true;
        for (int k = 0; k < 3 && inside; ++k) {
          if (o[k] != 0 && m_n[k] == 1) inside = false;
          nb[k] = at[k] + o[k];
          if (periodic[k]) nb[k] = (nb[k] + m_n[k]) % m_n[k];
          if (nb[k] < 0 || nb[k] >= m_n[k]) inside = false;
        }
        if (!inside) continue;
        if (slid) {
          for (int bx = 0; bx < m_n[0]; ++bx) cellWith(bx + m_n[0] * (nb[1] + m_n[1] * nb[2]));
        } else {
          cellWith(nb[0] + m_n[0] * (nb[1] + m_n[1] * nb[2]));
        }
      }
}

}  // namespace riser::dem
