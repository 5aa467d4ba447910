#pragma once
/// \file Hamaker constant from Lifshitz theory (seed 000 Eq. 22, after Israelachvili,
/// "Intermolecular and Surface Forces", 3rd ed., Eq. 13.16).

namespace riser::core {
class Node;
}

namespace riser::agglomeration {

/// Inputs of the Lifshitz estimate for two bodies of material a across medium b.
struct LifshitzParams {
  double dielectric = 1.0;               ///< static dielectric constant of the particles alpha_a, -
  double refractive_index = 1.0;         ///< refractive index of the particles N_a, -
  double absorption_frequency = 3.0e15;  ///< main UV absorption frequency nu_e, Hz (1/s)
  double temperature = 300.0;            ///< T, K
  double medium_dielectric = 1.0;        ///< alpha_b (vacuum / air), -
  double medium_refractive_index = 1.0;  ///< N_b (vacuum / air), -
  /// Reads dielectric, refractive_index, absorption_frequency, temperature,
  /// medium_dielectric, medium_refractive_index.
  static LifshitzParams fromYaml(const core::Node& lifshitz_section);
};

/// A = 3/4 k T ((a_a - a_b)/(a_a + a_b))^2 + 3 h nu_e/(16 sqrt 2) (N_a^2 - N_b^2)^2/(N_a^2 + N_b^2)^{3/2},
/// J, with Planck's h (not hbar; see docs/agglomeration.md, seed errata).
double lifshitzHamaker(const LifshitzParams& params);

/// The zero-frequency (Keesom + Debye) term alone, J.
double lifshitzZeroFrequencyTerm(const LifshitzParams& params);

/// The dispersion (London) term alone, J.
double lifshitzDispersionTerm(const LifshitzParams& params);

}  // namespace riser::agglomeration
