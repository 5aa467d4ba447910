#pragma once
/// \file Interface of a cohesive force law F_c(x) between two particle surfaces at
/// separation x (seed 004 Sec. 3.1). Laws are material laws: the pair geometry is an
/// argument, so one law object serves every pair (and the DEM path, which needs F_c(x)).

#include <string_view>

namespace riser::agglomeration {

/// Radii of the two spheres of a pair.
struct PairGeometry {
  double r_i = 0.0;  ///< radius of sphere i, m
  double r_j = 0.0;  ///< radius of sphere j, m
  /// Effective (Derjaguin) radius R* = r_i r_j / (r_i + r_j), m (seed 002 Eq. 13).
  double effectiveRadius() const { return r_i * r_j / (r_i + r_j); }
  /// Two equal spheres of diameter d.
  static PairGeometry equalSpheres(double diameter) { return {0.5 * diameter, 0.5 * diameter}; }
};

/// Attractive force between two surfaces as a function of their separation.
/// Sign convention: force() > 0 is attraction, along the line of centres.
class CohesionForceLaw {
 public:
  virtual ~CohesionForceLaw() = default;
  /// Attractive force at surface separation x >= 0, N. For x < minSeparation() the law is
  /// held at its value at minSeparation() (seed 004: F_c(x <= x_min) = F_max).
  virtual double force(double x, const PairGeometry& pair) const = 0;
  /// x_min: the cut-off below which the force is held constant, m.
  virtual double minSeparation(const PairGeometry& pair) const = 0;
  /// x_max: beyond it the force is zero (or negligible), m; upper limit of seed 004 Eq. (1).
  virtual double maxSeparation(const PairGeometry& pair) const = 0;
  /// F_max, the largest attraction over [x_min, x_max] (numerator of Bo_G, seed 004 Eq. 3).
  /// Default: the force at x_min, right for every monotone law.
  virtual double maxForce(const PairGeometry& pair) const { return force(minSeparation(pair), pair); }
  /// Registered name (as in YAML).
  virtual std::string_view name() const = 0;
};

/// W = integral of F_c dx from x_min to x_max (seed 004 Eq. 1), by GSL adaptive quadrature
/// (QAGS, relative tolerance 1e-10), J. The force is zero below x_min's contact in seed 004's
/// hard-sphere picture, so the lower limit is x_min (the surfaces touch at x_min).
double cohesiveEnergy(const CohesionForceLaw& law, const PairGeometry& pair);

}  // namespace riser::agglomeration
