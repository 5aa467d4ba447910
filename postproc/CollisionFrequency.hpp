#pragma once
/// \file DSMC collision frequency against kinetic theory (seed 000 Fig. 10, Eq. 19).
///
/// DSMC: per particle and second, ν = 2 Σ collisions / (Σ parcel_steps · Δt_p)
/// (docs/output-format.md; each event involves two parcels, each parcel standing for the
/// same number of real particles). Kinetic theory, seed 000 Eq. (19):
///   f_c = (12/√π) (ε_s/d) g0 √θ,  with 12/√π = 6.770,
/// which counts each pair once; a particle takes part in 2 f_c collisions per second
/// (docs/postproc.md, "Seed errata"). g0 is Carnahan–Starling.
///
/// Per cell, the kinetic-theory rate is evaluated frame by frame with the instantaneous
/// ε_s and within-cell θ and averaged with parcel-count weights, i.e. over the same
/// particle population that the DSMC count averages over; binning is by the cell's ⟨ε_s⟩.
/// The seed's own way, Eq. (19) at the bin's mean ε_s and θ, is written alongside.

#include <vector>

#include "postproc/Analysis.hpp"
#include "postproc/Statistics.hpp"

namespace riser::postproc {

/// Carnahan–Starling radial distribution function at contact, g0 = (1 − ε/2)/(1 − ε)³.
double radialDistributionCS(double solids_fraction);

/// seed 000 Eq. (19): collisions per unit time counted once per pair, per particle (1/s).
double collisionFrequencyPerPair(double solids_fraction, double diameter, double theta);

/// Collisions a particle takes part in per second, 2 f_c.
inline double collisionRatePerParticle(double solids_fraction, double diameter, double theta) {
  return 2.0 * collisionFrequencyPerPair(solids_fraction, diameter, theta);
}

class CollisionFrequency : public Analysis {
 public:
  explicit CollisionFrequency(const PostOptions& options) : m_bins(options.velocity.concentration_bins) {}
  std::string name() const override { return "collisions"; }
  std::vector<Field> fields() const override {
    return {Field::SolidsFraction, Field::ParcelCount, Field::SolidsVelocityVarX, Field::SolidsVelocityVarY,
            Field::Collisions, Field::ParcelSteps};
  }
  /// The sub-cell θ (what DSMC samples) gives a second kinetic-theory curve when present.
  std::vector<Field> optionalFields() const override { return {Field::GranularTemperatureSubcell}; }
  void begin(int pass, const RunInfo& info) override;
  void frame(int pass, const FieldFrame& frame) override;
  void finish(const RunInfo& info, PostOutput& out) override;

 private:
  int m_bins;
  double m_diameter = 0.0;
  std::vector<double> m_eps, m_collisions, m_steps;  ///< Σ ε_s, Σ collisions, Σ parcel_steps per cell
  std::vector<double> m_kt, m_weight, m_theta;        ///< Σ n ν_KT, Σ n, Σ n θ per cell (n >= 2)
  std::vector<double> m_kt_sub;                       ///< Σ n ν_KT(θ_subcell) per cell
  bool m_have_sub = false;
  long m_frames = 0;
  bool m_first = true;  ///< the first window frame's counts belong to the interval before the window
};

}  // namespace riser::postproc
