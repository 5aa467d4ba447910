#pragma once
/// \file `jkr`: Johnson-Kendall-Roberts adhesion on the tensile branch, from zero overlap to
/// the separation where the neck breaks (seed 002 Eqs. 8-9, 11-13).

#include <memory>

#include "agglomeration/CohesionForceLaw.hpp"

namespace riser::core {
class Node;
}

namespace riser::agglomeration {

/// Parameters of the JKR law (identical materials).
struct JkrParams {
  double surface_energy = 0.0;  ///< gamma of seed 002 Eqs. (8)-(9), J/m^2 (work of adhesion = 2 gamma)
  double young_modulus = 0.0;   ///< E, Pa
  double poisson_ratio = 0.3;   ///< nu, -
  /// Reads surface_energy, young_modulus (required), poisson_ratio.
  static JkrParams fromYaml(const core::Node& section);
  /// E* with 1/E* = (1 - nu^2)/E + (1 - nu^2)/E (seed 002 Eq. 12, sign corrected), Pa.
  double effectiveModulus() const;
};

/// Along the JKR curve parametrised by the contact radius a (seed 002 Eqs. 8-9):
/// separation x(a) = -delta = sqrt(4 pi gamma a/E*) - a^2/R*, attraction
/// F(a) = 4 sqrt(pi gamma E* a^3) - 4 E* a^3/(3 R*). x = 0 at a0^3 = 4 pi gamma R*^2/E*
/// (F = 8/3 pi gamma R*); F peaks at the pull-off 3 pi gamma R* (a^3 = 9/4 pi gamma R*^2/E*);
/// the neck breaks at the fold dx/da = 0, a_c^3 = pi gamma R*^2/(4 E*), x_max = 3 a_c^2/R*,
/// where F = 5/3 pi gamma R* = 5/9 of the pull-off force (seed 002, text after Eq. 10).
class Jkr final : public CohesionForceLaw {
 public:
  explicit Jkr(const JkrParams& params);
  double force(double x, const PairGeometry& pair) const override;
  double minSeparation(const PairGeometry&) const override { return 0.0; }
  double maxSeparation(const PairGeometry& pair) const override;
  /// Pull-off force 3 pi gamma R* (the maximum of Eq. 8 along Eq. 9; see seed errata for Eq. 11).
  double maxForce(const PairGeometry& pair) const override;
  std::string_view name() const override { return "jkr"; }
  /// Contact radius on the stable tensile branch at separation x in [0, x_max], m.
  double contactRadius(double x, const PairGeometry& pair) const;
  /// Registry factory (the Hamaker constant is not used).
  static std::unique_ptr<CohesionForceLaw> make(const core::Node& section, double hamaker);

 private:
  JkrParams m_p;
  double m_modulus;  ///< E*, Pa
};

}  // namespace riser::agglomeration
