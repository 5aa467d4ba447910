#pragma once
/// \file `capillary`: condensed capillary bridge between asperities at relative humidity RH
/// (seed 004 Table 2, Eqs. 6-9: toroidal meniscus in Kelvin equilibrium with the vapour).

#include <memory>

#include "agglomeration/CohesionForceLaw.hpp"

namespace riser::core {
class Node;
}

namespace riser::agglomeration {

/// Parameters of the condensed-capillary law.
struct CapillaryBridgeParams {
  double relative_humidity = 0.5;  ///< RH in (0, 1), -
  double surface_tension = 0.072;  ///< sigma, N/m (water, 25 C)
  /// eta_RH = R T c_l (gas constant x temperature x liquid molar density), Pa; default water
  /// at 298.15 K: 8.314462618 * 298.15 * 55.34e3 = 1.3719e8 Pa.
  double eta = 8.314462618 * 298.15 * 55.34e3;
  double asperity_radius = 0.0;    ///< r_s, m; 0 means smooth spheres (r_s = 2 R*)
  double min_separation = 3.0e-10;  ///< x_min, m (seed 004: 0.3 nm)
  /// Reads relative_humidity (required), surface_tension, eta, asperity_radius, min_separation.
  static CapillaryBridgeParams fromYaml(const core::Node& section);
};

/// Kelvin radius r_K = sigma / (-eta ln RH), m (seed 004 Eq. 7: 1/a1 - 1/a2 = 1/r_K).
double kelvinRadius(const CapillaryBridgeParams& params);

/// F_RH = 2 pi a2 sigma - pi a2^2 eta ln(RH) (seed 004 Eq. 6) with the half-filling angle beta
/// solved from Eqs. (7)-(9) by GSL Brent root finding on the stable (large-beta) branch. The
/// bridge exists up to the fold separation x_max, where the two roots of Eq. (7) merge; it
/// ruptures there (x_max < 2 r_K, the seed's estimate, which is an upper bound).
class CapillaryBridge final : public CohesionForceLaw {
 public:
  explicit CapillaryBridge(const CapillaryBridgeParams& params);
  double force(double x, const PairGeometry& pair) const override;
  double minSeparation(const PairGeometry&) const override { return m_p.min_separation; }
  double maxSeparation(const PairGeometry& pair) const override;
  std::string_view name() const override { return "capillary"; }
  /// Half-filling angle beta at separation x (rad), or a negative value when no bridge exists.
  double halfFillingAngle(double x, const PairGeometry& pair) const;
  /// Registry factory.
  static std::unique_ptr<CohesionForceLaw> make(const core::Node& section, double hamaker);

 private:
  double asperityRadius(const PairGeometry& pair) const;
  CapillaryBridgeParams m_p;
  double m_inverse_kelvin;  ///< 1/r_K, 1/m
};

}  // namespace riser::agglomeration
