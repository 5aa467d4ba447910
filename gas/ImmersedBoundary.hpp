#pragma once
/// \file The obstacles of the grid (core::Obstacle) as the staggered gas solver sees them:
/// which velocity faces lie inside a body, and where the surface cuts the grid lines next to
/// them. The solver (GasObstacles.cpp) sets the solid faces to zero, takes them out of the
/// pressure correction, and gives each fluid face next to the surface the no-slip condition
/// at the true surface position (sharp interface: Gibou, Fedkiw, Cheng & Kang 2002, J. Comput.
/// Phys. 176, 205; the Shortley–Weller stencil). docs/gas.md sec. 4a.

#include <array>
#include <cstddef>
#include <vector>

#include "core/Grid.hpp"

namespace riser::gas {

/// A fluid face with at least one solid neighbour face along a grid line.
struct CutFace {
  std::size_t face = 0;  ///< index in the component's array
  int obstacle = 0;      ///< the body whose surface is nearest
  /// Along east, west, north, south: the distance from this face to the surface as a fraction
  /// of the face spacing, in [THETA_MIN, 1); exactly 1 where the neighbour is fluid.
  std::array<double, 4> theta{1.0, 1.0, 1.0, 1.0};
};

/// The faces of one velocity component that the obstacles touch.
struct ImmersedFaces {
  std::vector<std::size_t> solid;       ///< faces whose point lies inside a body (φ ≤ 0)
  std::vector<int> solid_obstacle;      ///< the body of each solid face
  std::vector<CutFace> cut;             ///< fluid faces next to the surface
};

/// Face classification of the obstacles, made once per grid.
class ImmersedBoundary {
 public:
  /// Smallest θ kept: a surface closer than 1 % of a cell to a face is put at 1 % (a shift of
  /// 1e-2 Δ in the wall position, well below the discretisation error), so aP stays finite.
  static constexpr double THETA_MIN = 0.01;

  ImmersedBoundary() = default;
  /// Classifies the unknown faces: u at (i Δx, (j+½) Δy), i in [iu_lo, iu_hi); v at
  /// ((i+½) Δx, j Δy), j in [jv_lo, jv_hi). The obstacles of an input keep two cells from
  /// every side (core::readObstacles), so every neighbour of a solid or cut face is an
  /// interior face. (The tests also cut a body in half by a free-slip side through its centre,
  /// a symmetry plane: the side's fixed normal faces and mirror ghosts are then the body's own
  /// symmetric values, and the rows at the side have no neighbour across it.)
  ImmersedBoundary(const core::Grid& grid, int iu_lo, int iu_hi, int jv_lo, int jv_hi);

  bool empty() const { return m_obstacles == 0; }
  std::size_t obstacles() const { return m_obstacles; }
  const ImmersedFaces& u() const { return m_u; }
  const ImmersedFaces& v() const { return m_v; }

 private:
  std::size_t m_obstacles = 0;
  ImmersedFaces m_u, m_v;
};

}  // namespace riser::gas
