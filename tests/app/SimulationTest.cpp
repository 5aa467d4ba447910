// The coupled run on a tiny riser: output layout, exact particle balance, blow-up
// diagnostics that keep the data, interruption, and thread-count independence.
#include <gtest/gtest.h>

#include <map>
#include <omp.h>

#include <atomic>
#include <filesystem>
#include <vector>

#include "app/Case.hpp"
#include "app/Simulation.hpp"
#include "core/Hdf5.hpp"
#include "core/RunOutput.hpp"

using namespace riser;
namespace fs = std::filesystem;
namespace h5 = core::h5;

namespace {

const std::string TINY = std::string(RISER_TEST_DATA) + "/tiny_riser.yaml";

struct Finished {
  app::RunTotals totals;
  std::vector<double> x, v;
  std::size_t parcels = 0;
  std::uint64_t expected = 0;
};

Finished runTiny(const fs::path& dir, const std::vector<std::string>& set = {}, bool stop_now = false) {
  auto c = app::Case::load(TINY, set);
  core::RunOutput out(dir, c.grid, true);
  out.writeConfig(c.config.resolvedYaml(), c.config.sourceText(), c.source);
  app::Simulation sim(c);
  std::atomic<bool> stop{stop_now};
  Finished f;
  f.totals = sim.run(out, nullptr, stop);
  out.finish(core::RunStatus::Completed, "");
  const auto& p = sim.parcels();
  f.x.assign(p.x().begin(), p.x().end());
  f.v.assign(p.v().begin(), p.v().end());
  f.parcels = p.size();
  f.expected = sim.balance().expectedResident();
  return f;
}

}  // namespace

TEST(Simulation, TinyRiserWritesTheDocumentedLayoutAndBalancesParcels) {
  const fs::path dir = fs::temp_directory_path() / "riser_sim_tiny";
  const Finished f = runTiny(dir);
  EXPECT_GT(f.parcels, 100u);
  EXPECT_EQ(f.parcels, f.expected);  // injected + initial - exited = resident, exactly
  EXPECT_EQ(f.totals.gas_steps, 200u);
  EXPECT_EQ(f.totals.particle_steps, 400u);
  h5::File file((dir / "run.h5").string(), h5::Mode::Read);
  EXPECT_EQ(h5::stringAttribute(file.id(), ".", "status"), "completed");
  const auto t = h5::readArray(file.id(), "time_series/time");
  EXPECT_EQ(t.size(), 21u);  // t = 0, 1 ms, ..., 20 ms
  const auto parcels = h5::readArray(file.id(), "time_series/parcels");
  const auto injected = h5::readArray(file.id(), "time_series/injected");
  const auto exited = h5::readArray(file.id(), "time_series/exited");
  for (std::size_t k = 0; k < t.size(); ++k) EXPECT_EQ(parcels.data[k], injected.data[k] - exited.data[k]);
  const auto sf = h5::readArray(file.id(), "fields/solids_fraction");
  EXPECT_EQ(sf.dims, (std::vector<hsize_t>{11, 20, 10}));
  for (const char* name : {"gas_velocity_y", "pressure", "granular_temperature", "collisions", "parcel_steps"}) {
    EXPECT_TRUE(h5::exists(file.id(), std::string("fields/") + name)) << name;
  }
  // The gas rises at the interstitial inlet speed, within the wall boundary layers' effect.
  const auto gy = h5::readFrames(file.id(), "fields/gas_velocity_y", 10, 1);
  const double centre = gy.data[10 * 10 + 5];
  EXPECT_GT(centre, 0.46);
  EXPECT_LT(centre, 0.46 * 1.6);
  EXPECT_TRUE(h5::exists(file.id(), "parcels/frame_2/x"));
  // Agglomerate tracking: P(A) sums to one and eta is consistent with it.
  const auto pa = h5::readArray(file.id(), "parcels/frame_2/size_distribution").data;
  double sum = 0.0;
  for (double p : pa) sum += p;
  EXPECT_NEAR(sum, 1.0, 1e-12);
  const auto eta = h5::readArray(file.id(), "time_series/agglomerated_fraction").data;
  const auto ids = h5::readArray(file.id(), "parcels/frame_2/agglomerate").data;
  double bonded = 0;
  for (double a : ids) bonded += a >= 0 ? 1 : 0;
  EXPECT_NEAR(1.0 - pa[1], eta[20], 1e-12);  // frame 2 (t = 20 ms) is series sample 20
  EXPECT_GE(bonded, (1.0 - pa[1]) * ids.size() - 0.5);
  // P(A) recomputed from the frame's labels: A x (agglomerates of A members) / N_p.
  std::map<double, std::size_t> members;
  for (double a : ids) ++members[a];
  std::vector<double> expected(pa.size(), 0.0);
  for (const auto& [label, n] : members) {
    if (label < 0) expected[1] += static_cast<double>(n);
    else expected.at(n) += static_cast<double>(n);
  }
  for (std::size_t a = 1; a < pa.size(); ++a) EXPECT_NEAR(pa[a], expected[a] / ids.size(), 1e-12) << "A = " << a;
}

TEST(Simulation, ResultsDoNotDependOnThreadCount) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(1);
  const Finished one = runTiny(fs::temp_directory_path() / "riser_sim_t1");
  omp_set_num_threads(2);
  const Finished two = runTiny(fs::temp_directory_path() / "riser_sim_t2");
  omp_set_num_threads(before);
  ASSERT_EQ(one.parcels, two.parcels);
  EXPECT_EQ(one.x, two.x);  // bit-identical
  EXPECT_EQ(one.v, two.v);
  EXPECT_EQ(one.totals.collisions, two.totals.collisions);
}

TEST(Simulation, RunawayParcelStopsWithDiagnosticAndKeepsData) {
  const fs::path dir = fs::temp_directory_path() / "riser_sim_blowup";
  // 100 m/s is 0.5 cells per 1e-5 s particle step (allowed), and twice the runaway speed.
  auto c = app::Case::load(TINY, {"particles.inlet.velocity=100 m/s", "particles.time_step=1e-5 s"});
  std::string message;
  {
    core::RunOutput out(dir, c.grid, true);
    app::Simulation sim(c);
    std::atomic<bool> stop{false};
    try {
      sim.run(out, nullptr, stop);
    } catch (const app::BlowUp& e) {
      message = e.what();
      out.finish(core::RunStatus::Failed, message);
    }
  }
  EXPECT_NE(message.find("parcel"), std::string::npos) << message;
  EXPECT_NE(message.find("cell i ="), std::string::npos) << message;
  EXPECT_NE(message.find("gas step"), std::string::npos) << message;
  h5::File file((dir / "run.h5").string(), h5::Mode::Read);
  EXPECT_EQ(h5::stringAttribute(file.id(), ".", "status"), "failed");
  EXPECT_EQ(h5::stringAttribute(file.id(), ".", "status_message"), message);
  EXPECT_GE(h5::readArray(file.id(), "time_series/time").size(), 1u);  // the t = 0 sample survives
}

TEST(Simulation, StopFlagEndsTheRunAtOnce) {
  const Finished f = runTiny(fs::temp_directory_path() / "riser_sim_stop", {}, true);
  EXPECT_EQ(f.totals.gas_steps, 0u);
}
