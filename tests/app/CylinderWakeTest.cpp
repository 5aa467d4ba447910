// Seed 002's channel (inputs/cylinder_wake.yaml) reduced for CI (issue #22): a coarse grid,
// 1.2 ms, a tenth of the particle feed. Particles enter at the inlet, 20 um ones (St = 14) hit
// the cylinder 2.5 D downstream; checked: the exact particle balance in every series frame,
// contacts with the cylinder recorded, the agglomeration rate eta in the series, no particle
// inside the cylinder, both collision paths, and a bit-identical restart with contacts on the
// cylinder in progress at the stop.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "app/Case.hpp"
#include "app/Simulation.hpp"
#include "core/Hdf5.hpp"
#include "core/Obstacle.hpp"
#include "core/RunOutput.hpp"
#include "dem/DemStep.hpp"
#include "dem/HertzMindlin.hpp"
#include "run_riser.hpp"
#include "same_datasets.hpp"

using namespace riser;
namespace fs = std::filesystem;
namespace h5 = core::h5;

namespace {

const std::string CYLINDER = std::string(RISER_SOURCE_DIR) + "/inputs/cylinder_wake.yaml";

// Coarse (D/dx = 3.3), short, and a tenth of the feed (7.2e5/s: ~500 particles by 1.2 ms).
const std::vector<std::string> REDUCED = {
    "geometry.nx=25", "geometry.ny=42", "gas.time_step=3e-5", "particles.time_step=3e-5",
    "run.end_time=1.2ms", "run.series_interval=0.06ms", "run.sample_interval=0.3ms",
    "run.parcel_snapshot_interval=0.6ms", "run.checkpoint_interval=0", "run.post=false",
    "particles.inlet.number_flux=7.2e5"};

// The same channel on the DSMC path (parcel rebound off the cylinder): the DEM-only keys removed.
std::vector<std::string> dsmcOverrides() {
  std::vector<std::string> o = REDUCED;
  for (const char* s : {"collision.model=dsmc", "collision.time_step_rule=", "collision.rayleigh_fraction=",
                        "collision.impact_speed=", "collision.contact=", "particles.real_per_parcel=10",
                        "particles.time_step=1e-6"})
    o.emplace_back(s);
  return o;
}

struct RunResult {
  std::vector<double> parcels, injected, exited, obstacle_contacts, eta;
  std::size_t centre_inside = 0, resident = 0;
  double max_overlap = 0.0;  ///< largest r - (distance of a centre to the cylinder's surface), m
};

RunResult runReduced(const std::vector<std::string>& overrides, const std::string& name) {
  auto c = app::Case::load(CYLINDER, overrides);
  const fs::path dir = fs::temp_directory_path() / name;
  core::RunOutput out(dir, c.grid, true);
  out.writeConfig(c.config.resolvedYaml(), c.config.sourceText(), c.source);
  app::Simulation sim(c);
  std::atomic<bool> stop{false};
  sim.run(out, nullptr, stop);
  out.finish(core::RunStatus::Completed, "");
  RunResult r;
  const particles::Parcels& p = sim.parcels();
  r.resident = p.size();
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double s = core::obstacleDistance(c.grid.obstacles, p.x()[k], p.y()[k]);
    r.centre_inside += s <= 0.0;
    r.max_overlap = std::max(r.max_overlap, 0.5 * p.diameter()[k] - s);
  }
  h5::File file((dir / "run.h5").string(), h5::Mode::Read);
  const auto series = [&](const char* n) { return h5::readArray(file.id(), std::string("time_series/") + n).data; };
  r.parcels = series("parcels");
  r.injected = series("injected");
  r.exited = series("exited");
  r.obstacle_contacts = series("obstacle_contacts");
  r.eta = series("agglomerated_fraction");
  return r;
}

/// `max_overlap`: the deepest a sphere may press into the body (0 for the hard-sphere parcels).
/// `parcel_rate`: parcels entering per second. The inlet adds rate dt + U(0, 1) rounded down
/// per gas step, mean exact, variance <= 1/4 per step: over the 40 gas steps sigma <= 3.2.
void expectBalancedWithContacts(const RunResult& r, double parcel_rate, double min_contacts, double max_overlap) {
  ASSERT_EQ(r.parcels.size(), r.injected.size());
  ASSERT_EQ(r.parcels.size(), 21u);  // t = 0 and every 0.06 ms to 1.2 ms
  for (std::size_t k = 0; k < r.parcels.size(); ++k)
    EXPECT_EQ(r.parcels[k], r.injected[k] - r.exited[k]) << "frame " << k;  // injected = in domain + left
  EXPECT_NEAR(r.injected.back(), parcel_rate * 1.2e-3, 4.0 * 0.5 * std::sqrt(40.0) + 1.0);
  EXPECT_EQ(r.parcels.back(), static_cast<double>(r.resident));
  EXPECT_EQ(r.centre_inside, 0u);
  EXPECT_LE(r.max_overlap, max_overlap);
  EXPECT_GE(r.obstacle_contacts.back(), min_contacts);
  EXPECT_EQ(r.obstacle_contacts.front(), 0.0);
  for (std::size_t k = 1; k < r.obstacle_contacts.size(); ++k) EXPECT_GE(r.obstacle_contacts[k], r.obstacle_contacts[k - 1]);
  ASSERT_EQ(r.eta.size(), r.parcels.size());
  for (double e : r.eta) {
    EXPECT_GE(e, 0.0);
    EXPECT_LE(e, 1.0);
  }
}

}  // namespace

TEST(CylinderWake, DemChannelConservesParticlesAndRecordsCylinderContacts) {
  // Expected contacts: the particles on the cylinder's path (D/W = 2/15 of the feed, nearly
  // all of them at St = 14) that entered before t - 0.5 ms (5 mm at 9 m/s): 7.2e5/s x 0.7 ms
  // x 2/15 = 67. At least 20 leaves room for the coarse wake, and none would be zero.
  // A soft sphere touching the body overlaps it; the deepest is a head-on impact at about U:
  // Hertz (8/15) E* sqrt(R) delta^{5/2} = m U^2 / 2 gives delta_max = 1.24 um = 0.12 r for the
  // 20 um particle at 9 m/s. Allowed: 1.25 delta_max, i.e. impacts up to 1.25^{5/4} U = 1.32 U
  // (the gas speeds up around the body; JKR's zero-load overlap is 0.05 um).
  const auto c = app::Case::load(CYLINDER, REDUCED);
  const auto law = dem::makeContactLaw(c.config.root().child("collision").child("contact"));
  const double e_star = dynamic_cast<const dem::HertzMindlin&>(*law).effectiveModulus();
  const double radius = 0.5 * c.particles.diameter, u = c.boundaries.bottom.gas_velocity;
  const double delta_max = std::pow(15.0 * c.particles.mass() * u * u / (16.0 * e_star * std::sqrt(radius)), 0.4);
  const RunResult r = runReduced(REDUCED, "riser_cylinder_wake_dem");
  expectBalancedWithContacts(r, 7.2e5, 20.0, 1.25 * delta_max);
  RecordProperty("max_overlap_over_delta_max", std::to_string(r.max_overlap / delta_max));
  RecordProperty("obstacle_contacts", std::to_string(r.obstacle_contacts.back()));
  RecordProperty("injected", std::to_string(r.injected.back()));
  RecordProperty("eta_end", std::to_string(r.eta.back()));
}

TEST(CylinderWake, DsmcChannelConservesParcelsAndRecordsCylinderRebounds) {
  // The parcels' rebounds (10 real particles each: 7.2e4 parcels/s): as above, 7 expected
  // parcels on the path x (several rebounds each in the stagnation region); at least 3.
  const RunResult r = runReduced(dsmcOverrides(), "riser_cylinder_wake_dsmc");
  expectBalancedWithContacts(r, 7.2e4, 3.0, 0.0);  // hard spheres: never pressed into the body
  RecordProperty("obstacle_contacts", std::to_string(r.obstacle_contacts.back()));
}

namespace {

std::string setArgs(const std::vector<std::string>& overrides) {
  std::string s;
  for (const auto& o : overrides) s += " --set " + o;
  return s;
}

}  // namespace

TEST(CylinderWake, DemRestartWithObstacleContactsIsBitIdentical) {
  // Stopped at 0.87 ms, between series frames, while particles touch the cylinder (its
  // contacts, keyed DemStep::OBSTACLE_KEY, carry their tangential springs in the checkpoint),
  // then continued to 1.2 ms: the same series, fields, particles, contacts and counters as a
  // run without the stop. A material 100 x softer (E = 2.6e6 Pa), so that JKR holds particles
  // on the cylinder (the 9 m/s impacts of the stiff input bounce off, and its 0.4 us contacts
  // are rarely in progress at any instant), and the test runs 5 x faster.
  const fs::path full = fs::temp_directory_path() / "riser_cylinder_restart_full";
  const fs::path part = fs::temp_directory_path() / "riser_cylinder_restart_part";
  const std::string sets = setArgs(REDUCED) + " --set collision.contact.young_modulus=2.6e6 --no-post --overwrite";
  ASSERT_EQ(test::runRiser("run " + CYLINDER + " --out " + full.string() + sets), 0);
  ASSERT_EQ(test::runRiser("run " + CYLINDER + " --out " + part.string() + sets + " --set run.end_time=0.87ms"), 0);
  {
    h5::File f((part / "checkpoint.h5").string(), h5::Mode::Read);
    const auto b = h5::readCounts(f.id(), "particles/contacts/b");
    std::size_t on_body = 0;
    for (auto key : b) on_body += key >= dem::DemStep::OBSTACLE_KEY && key < dem::DemStep::WALL_KEY;
    EXPECT_GT(on_body, 0u) << "no contact with the cylinder in progress at the stop";
    RecordProperty("cylinder_contacts_at_stop", std::to_string(on_body));
  }
  ASSERT_EQ(test::runRiser("run --restart " + part.string() + " --no-post --set run.end_time=1.2ms"), 0);
  for (const char* group : {"time_series", "fields"}) test::expectSameDatasets(full / "run.h5", part / "run.h5", group);
  for (const char* group : {"particles/parcels", "particles/particle_state", "particles/contacts", "particles/counters"})
    test::expectSameDatasets(full / "checkpoint.h5", part / "checkpoint.h5", group);
}
