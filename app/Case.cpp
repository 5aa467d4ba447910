#include "app/Case.hpp"

#include <fmt/format.h>

#include <cmath>

#include "agglomeration/CollisionRules.hpp"
#include "gas/GasPhases.hpp"
#include "particles/drag/DragLaws.hpp"

namespace riser::app {
namespace {

/// `gas.coupling`: `explicit` only, the gas receiving exactly minus the drag impulse the
/// parcels received (seed 000 Eq. 3). `implicit` (beta = sum W D / V, s = sum W D v0 / V) was
/// removed (issue #18, item 12): linearised about each sub-step's start velocity while the
/// parcels relax exactly, it lost 46 % of the parcel momentum in 1000 gas steps of the closed
/// box of tests/dsmc/test_coupling.cpp (docs/dsmc.md, "Two-way coupling").
void readCoupling(const core::Node& gas) {
  const std::string coupling =
      gas.text("coupling", "explicit",
               "drag source on the gas: explicit (minus the drag impulse the parcels received, an exact "
               "momentum exchange), the only one");
  if (coupling == "implicit") {
    gas.fail("coupling",
             "implicit was removed: it did not conserve momentum (the gas got the drag linearised about each "
             "particle sub-step's start while the parcels relax exactly; docs/dsmc.md); use explicit");
  }
  if (coupling != "explicit") gas.fail("coupling", "unknown coupling '" + coupling + "'; valid: explicit");
}

}  // namespace

Case Case::load(const std::string& path, const std::vector<std::string>& overrides) {
  core::Config config = core::Config::fromFile(path);
  for (const auto& o : overrides) config.set(o);
  return fromConfig(std::move(config), path);
}

Case Case::fromConfig(core::Config config, const std::string& source) {
  Case c(std::move(config));
  c.source = source;
  const core::Node root = c.config.root();
  c.run = RunSettings::fromYaml(root.child("run"));
  c.particles = particles::ParticleParams::fromYaml(root.child("particles"));
  c.drag = particles::makeDragLaw(root.child("particles").child("drag"));
  c.grid = core::Grid::fromYaml(root.child("geometry"), c.particles.diameter);
  c.boundaries = core::Boundaries::fromYaml(root.child("boundaries"));
  const core::Node gas = root.child("gas");
  c.gas_model = gas::gasPhases().select(
      gas, "model", "kfix",
      "kfix: the porosity-weighted SIMPLEC solver; none: quiescent gas (verification boxes)");
  c.gas = gas::GasParams::fromYaml(gas);
  readCoupling(gas);
  c.cohesion = agglomeration::CohesionParams::fromYaml(root.child("cohesion"));
  const core::Node collision = root.child("collision");
  c.collision = dsmc::CollisionParams::fromYaml(collision);
  c.collision_model = particlePaths().select(collision, "model", "dsmc",
                                             "particle-particle collisions: dsmc (sampled in sub-cells), "
                                             "none, or dem (resolved soft-sphere contacts, "
                                             "weight 1; docs/dem.md)");
  c.path = particlePaths().create(c.collision_model, root, c);
  c.rule = agglomeration::makeCollisionRule(root.child("agglomeration"), c.cohesion, c.particles.material());
  c.tracking = agglomeration::TrackingParams::fromYaml(root.child("agglomeration"));
  if (c.tracking.move_as_one_body && !c.tracking.enabled) {
    root.child("agglomeration").child("tracking").fail("move_as_one_body", "needs tracking.enabled: true (the bonds)");
  }
  c.post = postproc::PostOptions::fromYaml(root.child("postproc"));

  // Checks across sections.
  c.substeps();
  // Particles rebound off geometry.obstacles on both paths (particles/ObstacleContacts.hpp,
  // dem/ObstacleContact.hpp; issue #22), so obstacles and particles may be combined.
  // Every gas model steps in gas.time_step, and the run samples at whole gas steps.
  if (c.gas.time_step > c.run.sample_interval) {
    root.child("run").fail("sample_interval", "must not be shorter than gas.time_step");
  }
  c.config.checkAllKeysUsed();
  return c;
}

int Case::substeps() const {
  const double ratio = gas.time_step / particles.time_step;
  const long n = std::lround(ratio);
  if (n < 1 || std::abs(ratio - n) > 1e-6 * ratio) {
    config.root().child("particles").fail(
        "time_step", fmt::format("gas.time_step ({:g} s) must be a whole multiple of particles.time_step ({:g} s)",
                                 gas.time_step, particles.time_step));
  }
  return static_cast<int>(n);
}

}  // namespace riser::app
