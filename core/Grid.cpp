#include "core/Grid.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace riser::core {

Grid Grid::uniform(int nx, int ny, double width, double height, double depth) {
  if (nx < 3 || ny < 3) throw std::invalid_argument("grid needs at least 3 cells in each direction");
  if (!(width > 0.0 && height > 0.0 && depth > 0.0)) {
    throw std::invalid_argument("grid width, height and depth must be positive");
  }
  Grid g;
  g.nx = nx;
  g.ny = ny;
  g.width = width;
  g.height = height;
  g.depth = depth;
  g.dx = width / nx;
  g.dy = height / ny;
  return g;
}

Grid Grid::fromYaml(const Node& geometry, double default_depth) {
  const double width = geometry.quantity("width", "m", Range::positive(), "domain width (lateral, x)");
  const double height = geometry.quantity("height", "m", Range::positive(), "domain height (vertical, y)");
  const long nx = geometry.integer("nx", Range::closed(3, 100000), "cells across the width");
  const long ny = geometry.integer("ny", Range::closed(3, 100000), "cells along the height");
  // Each bound alone allows 1e10 cells: far beyond any memory (the gas keeps ~40 doubles per
  // cell) and beyond the int cell indices of the modules.
  constexpr long MAX_CELLS = 100000000;
  if (nx * ny > MAX_CELLS) {
    geometry.fail("ny", fmt::format("nx x ny = {} cells; allowed: <= {} (about 32 GB of gas arrays)", nx * ny,
                                    MAX_CELLS));
  }
  const double depth = geometry.quantity("depth", "m", default_depth, Range::positive(),
                                         "slab depth across z (default: one particle diameter, seed 000's pseudo-3D monolayer, sec. 2.2; "
                                         "deeper slabs hold particles in 3D)");
  Grid g = uniform(static_cast<int>(nx), static_cast<int>(ny), width, height, depth);
  g.obstacles = readObstacles(geometry, width, height, g.dx, g.dy);
  return g;
}

int Grid::column(double x) const { return std::clamp(static_cast<int>(x / dx), 0, nx - 1); }
int Grid::row(double y) const { return std::clamp(static_cast<int>(y / dy), 0, ny - 1); }

}  // namespace riser::core
