#pragma once
/// \file Solid bodies inside the domain (`geometry.obstacles`), described by signed distances.
///
/// YAML (a list under `geometry:`):
///   obstacles:
///     - {shape: circle, centre: [25 mm, 10 mm], diameter: 2 mm}
///     - {shape: rectangle, centre: [10 mm, 40 mm], size: [4 mm, 1 mm]}
/// The gas solver imposes no-slip on their surfaces (gas/ImmersedBoundary.hpp) and reports
/// the force on each; the output marks the cells whose centre lies inside one. The parcels
/// (particles/ObstacleContacts.hpp) and the DEM spheres (dem/ObstacleContact.hpp) rebound off
/// the same surfaces through surface() below, so gas and particles share one geometry. The
/// bodies extend through the whole depth of the slab (z plays no part).

#include <vector>

#include "core/Config.hpp"

namespace riser::core {

enum class ObstacleShape { Circle, Rectangle };

/// The nearest surface point seen from a point: signed distance and outward unit normal.
struct SurfaceQuery {
  double distance = 0.0;        ///< signed distance, m: negative inside, positive outside
  double nx = 1.0, ny = 0.0;    ///< outward unit normal of the surface there (grad of the distance)
};

/// One solid body: a circle (width = height = diameter) or an axis-aligned rectangle.
struct Obstacle {
  ObstacleShape shape = ObstacleShape::Circle;
  double x = 0.0;       ///< centre, m
  double y = 0.0;       ///< centre, m
  double width = 0.0;   ///< extent along x (the diameter of a circle), m
  double height = 0.0;  ///< extent along y, m

  /// Signed distance of (px, py) to the surface, m: negative inside, positive outside.
  double signedDistance(double px, double py) const { return surface(px, py).distance; }
  /// Signed distance and outward normal at (px, py): the gradient of the signed distance,
  /// i.e. the direction from the nearest surface point to (px, py) outside, and the normal of
  /// the nearest face inside. At the very centre of a circle the normal is +x (any is right).
  SurfaceQuery surface(double px, double py) const;
  static Obstacle circle(double x, double y, double diameter) { return {ObstacleShape::Circle, x, y, diameter, diameter}; }
  static Obstacle rectangle(double x, double y, double w, double h) { return {ObstacleShape::Rectangle, x, y, w, h}; }
};

/// Signed distance to the union of `obstacles` (+inf when there are none); `nearest`, if
/// given, receives the index of the obstacle that attains it (-1 when none).
double obstacleDistance(const std::vector<Obstacle>& obstacles, double px, double py, int* nearest = nullptr);

/// True when a sphere of radius r centred at (px, py) reaches into any obstacle (its centre
/// closer than r to a surface, or inside): where parcels must not be placed or injected.
bool overlapsObstacle(const std::vector<Obstacle>& obstacles, double px, double py, double r);

/// Reads `geometry.obstacles` for a domain [0, width] x [0, height] with cells dx x dy.
/// ConfigErrors with the item's line: unknown shape (lists the valid ones), an obstacle
/// closer than two cells to a side of the domain (the surface stencils reach one face past
/// the surface, and the sides keep their own conditions), two obstacles that overlap (their
/// forces could not be told apart).
std::vector<Obstacle> readObstacles(const Node& geometry, double width, double height, double dx, double dy);

}  // namespace riser::core
