#include "app/ParticlePhases.hpp"

#include <stdexcept>

#include "app/Case.hpp"
#include "dem/DemPhase.hpp"
#include "dsmc/CollisionSchemes.hpp"
#include "dsmc/DsmcPhase.hpp"
#include "dsmc/NoCollisions.hpp"
#include "particles/ParticleBoundaries.hpp"

namespace riser::app {
namespace {

/// Refuses layers of sub-cells through a slab of one layer (all its centres share one z), and
/// what the DSMC path does not yet do across a deeper slab: the cohesive force, bodies and
/// the bond length are measured in the x-y plane (issue #19).
void requirePlanarModelsInDeepSlabs(const core::Node& root, const Case& c) {
  if (particles::oneLayer(c.grid, c.particles.diameter)) {
    if (c.collision.subcells_z > 1)
      root.child("collision").fail("subcells", "a slab of one layer (geometry.depth <= particles.diameter) has one "
                                               "sub-cell through its depth: give [sx, sy] or sz = 1");
    return;
  }
  const std::string why = " works in the x-y plane only; a slab deeper than one particle diameter (geometry.depth) "
                          "would get it wrong";
  if (c.particles.cohesive_force)
    root.child("particles").fail("cohesive_force", "the cohesive force F_v" + why + ": set it to false");
  // Read here as Case reads it after the path (reading a key twice records it once).
  const auto params = agglomeration::TrackingParams::fromYaml(root.child("agglomeration"));
  const core::Node tracking = root.child("agglomeration").child("tracking");
  if (params.enabled && params.move_as_one_body)
    tracking.fail("move_as_one_body", "moving agglomerates as one body" + why + ": set it to false");
  if (params.enabled && params.break_separation > 0.0)
    tracking.fail("break_separation", "the bond length" + why + ": set it to 0 (bonds never break)");
}

/// DSMC parcels with the scheme read from `collision:` (`none`: parcels never collide).
class DsmcPath final : public ParticlePath {
 public:
  explicit DsmcPath(std::unique_ptr<dsmc::CollisionScheme> scheme) : m_scheme(std::move(scheme)) {}
  static std::unique_ptr<ParticlePath> collide(const core::Node& root, Case& c) {
    requirePlanarModelsInDeepSlabs(root, c);
    return std::make_unique<DsmcPath>(dsmc::makeCollisionScheme(root.child("collision")));
  }
  static std::unique_ptr<ParticlePath> passThrough(const core::Node& root, Case& c) {
    requirePlanarModelsInDeepSlabs(root, c);
    return std::make_unique<DsmcPath>(dsmc::NoCollisions::make(root.child("collision")));
  }

  std::unique_ptr<particles::ParticlePhase> build(Case& c) override {
    if (!m_scheme) throw std::logic_error("DsmcPath::build: called twice");
    dsmc::DsmcStepSetup s;
    s.grid = c.grid;
    s.sides = c.boundaries;
    s.particles = c.particles;
    s.collision = c.collision;
    s.drag = std::move(c.drag);
    s.scheme = std::move(m_scheme);
    s.rule = c.rule.get();
    s.cohesion = c.cohesion.force_law.get();
    s.gravity = Eigen::Vector2d(0.0, -c.gas.gravity);
    s.seed = c.run.seed;
    return std::make_unique<dsmc::DsmcPhase>(std::move(s), c.tracking);
  }
  /// DSMC multiplies the pair rate by Carnahan-Starling only with collision.enskog.
  std::string radialDistribution(const Case& c) const override {
    return c.collision.enskog ? "carnahan_starling" : "one";
  }

 private:
  std::unique_ptr<dsmc::CollisionScheme> m_scheme;
};

/// Resolved soft-sphere particles (weight 1): the contact law and DEM step from
/// `collision:`, cohesion between particles when particles.cohesive_force is set (as F_v on
/// the DSMC path).
class DemPath final : public ParticlePath {
 public:
  explicit DemPath(dem::DemStepSetup setup) : m_setup(std::move(setup)) {}
  static std::unique_ptr<ParticlePath> read(const core::Node& root, Case& c) {
    const agglomeration::CohesionForceLaw* cohesion =
        c.particles.cohesive_force ? c.cohesion.force_law.get() : nullptr;
    auto path = std::make_unique<DemPath>(dem::DemStepSetup::fromYaml(root, c.grid, c.boundaries, cohesion));
    if (c.particles.initial.solids_fraction > 0.0) {
      root.child("particles")
          .child("initial")
          .fail("solids_fraction",
                "collision.model dem starts empty and fills through the inlet (randomly placed "
                "resolved particles would overlap); set it to 0");
    }
    return path;
  }

  std::unique_ptr<particles::ParticlePhase> build(Case& c) override {
    if (!m_setup.contact) throw std::logic_error("DemPath::build: called twice");
    dem::DemPhaseSetup s{.step = std::move(m_setup)};
    s.step.gravity = Eigen::Vector2d(0.0, -c.gas.gravity);
    s.particles = c.particles;
    s.drag = std::move(c.drag);
    s.subcells_x = c.collision.subcells_x;
    s.subcells_y = c.collision.subcells_y;
    s.seed = c.run.seed;
    return std::make_unique<dem::DemPhase>(std::move(s));
  }
  /// Resolved contacts carry the packing's own g0, whose closed form for hard spheres is
  /// Carnahan-Starling.
  std::string radialDistribution(const Case&) const override { return "carnahan_starling"; }

 private:
  dem::DemStepSetup m_setup;
};

}  // namespace

const ParticlePathRegistry& particlePaths() {
  // The explicit list: one line per path.
  static const ParticlePathRegistry registry{
      {"dsmc", &DsmcPath::collide},
      {"none", &DsmcPath::passThrough},
      {"dem", &DemPath::read},
  };
  return registry;
}

std::unique_ptr<particles::ParticlePhase> makeParticlePhase(Case& c) {
  if (!c.path) throw std::invalid_argument("makeParticlePhase: the case selects no particle path");
  return c.path->build(c);
}

}  // namespace riser::app
