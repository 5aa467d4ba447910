#pragma once
/// \file The 2D Cartesian grid shared by the gas solver, the parcels and the output.
///
/// x is lateral (0 .. width), y is vertical (0 .. height, gravity along -y). Cells are
/// numbered c = i + nx * j. The gas solver staggers its velocities on this grid (u on
/// x-faces, v on y-faces); the parcels use it for sorting, porosity and sub-cells. The
/// out-of-plane depth turns areas into volumes (pseudo-3D, seed 000 Eq. 13).

#include <cstddef>
#include <vector>

#include "core/Config.hpp"
#include "core/Obstacle.hpp"

namespace riser::core {

struct Grid {
  int nx = 0;            ///< cells across (x)
  int ny = 0;            ///< cells along the height (y)
  double width = 0.0;    ///< m
  double height = 0.0;   ///< m
  double depth = 0.0;    ///< m, out-of-plane thickness of the slab
  double dx = 0.0;       ///< m
  double dy = 0.0;       ///< m
  /// Solid bodies inside the domain (`geometry.obstacles`), none by default.
  std::vector<Obstacle> obstacles;

  /// Builds a uniform grid; throws std::invalid_argument on fewer than 3 cells or non-positive sizes.
  static Grid uniform(int nx, int ny, double width, double height, double depth);
  /// From `geometry: {width, height, nx, ny, depth, obstacles}`; depth defaults to `default_depth`.
  static Grid fromYaml(const Node& geometry, double default_depth);

  std::size_t cells() const { return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny); }
  std::size_t index(int i, int j) const { return static_cast<std::size_t>(i) + static_cast<std::size_t>(nx) * static_cast<std::size_t>(j); }
  double xCentre(int i) const { return (i + 0.5) * dx; }
  double yCentre(int j) const { return (j + 0.5) * dy; }
  double cellArea() const { return dx * dy; }
  double cellVolume() const { return dx * dy * depth; }
  /// Horizontal cross-section width x depth (the inlet and the outlet), m^2.
  double crossSection() const { return width * depth; }
  /// Volume of the domain, width x height x depth, m^3.
  double volume() const { return width * height * depth; }
  /// Cell column of a position, clamped to [0, nx - 1].
  int column(double x) const;
  /// Cell row of a position, clamped to [0, ny - 1].
  int row(double y) const;
};

}  // namespace riser::core
