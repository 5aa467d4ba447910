// DSMC collisions with rigid agglomerate bodies (issue #18 item 5; tracking.move_as_one_body):
//  - an outsider (or another body) exchanges momentum with the whole body: the rule sees the
//    body's mass, every member gets the same velocity change, momentum is conserved to
//    round-off and the energy lost is the two-mass value W (1 - e^2) mu g_n^2 / 2;
//  - a rebound leaves the body bonded, an agglomerating collision joins the outsider to it;
//  - members of one body never collide with each other;
//  - the member pairs of a body carry the body's fractal cross-section, and the NTC majorant
//    bounds every weighted pair;
//  - the body-outsider collision rate in a box is n_out sigma_body <g> (kinetic theory).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <vector>

#include "agglomeration/AgglomerateTracker.hpp"
#include "agglomeration/InelasticRebound.hpp"
#include "agglomeration/PairKinematics.hpp"
#include "core/Config.hpp"
#include "core/Constants.hpp"
#include "core/Random.hpp"
#include "dsmc/DsmcStep.hpp"
#include "gas/GasField.hpp"
#include "test_util.hpp"

namespace {

using namespace riser;

constexpr double D = 1e-6, RHO = 1600.0;
const double M1 = core::sphereMass(D, RHO);

/// A rule that records each pair as the framework hands it over, then rebounds with e.
class RecordingRebound final : public agglomeration::CollisionRule {
 public:
  explicit RecordingRebound(double e) : m_rebound(e) {}
  agglomeration::Outcome collide(agglomeration::CollisionPair& pair) const override {
    seen.push_back(pair);
    return m_rebound.collide(pair);
  }
  std::string_view name() const override { return "recording_rebound"; }
  mutable std::vector<agglomeration::CollisionPair> seen;

 private:
  agglomeration::InelasticRebound m_rebound;
};

/// A rule under which every pair sticks (seed 000 Eq. 16, momentum-conserving common velocity);
/// records the masses it was given.
class AlwaysStick final : public agglomeration::CollisionRule {
 public:
  agglomeration::Outcome collide(agglomeration::CollisionPair& pair) const override {
    masses.emplace_back(pair.m_i, pair.m_j);
    agglomeration::stickTogether(pair, agglomeration::Sticking::Full);
    return agglomeration::Outcome::Agglomerate;
  }
  std::string_view name() const override { return "always_stick"; }
  mutable std::vector<std::pair<double, double>> masses;
};

/// A periodic box of nx x nx cells (one sub-cell each) in quiescent gas without
/// drag or gravity, tracking bonds with move_as_one_body, so a step changes velocities only
/// by collisions.
struct BodyBox {
  BodyBox(const agglomeration::CollisionRule& rule, const std::string& scheme, int nx, double cell,
          std::uint64_t seed, std::unique_ptr<dsmc::CollisionScheme> custom = nullptr)
      : grid(core::Grid::uniform(nx, nx, nx * cell, nx * cell, 1e-6)),
        gas(grid, 1.2, 1.8e-5, true, true),
        phase(makePhase(rule, scheme, grid, seed, std::move(custom))) {
    params.move_as_one_body = true;
    phase.track(&tracker, params);
  }
  static dsmc::DsmcStep makePhase(const agglomeration::CollisionRule& rule, const std::string& scheme,
                                  const core::Grid& grid, std::uint64_t seed,
                                  std::unique_ptr<dsmc::CollisionScheme> custom) {
    auto cfg = core::Config::fromString(
        "particles: {time_step: 1e-6 s, drag: {model: none}}\n"
        "collision: {scheme: " +
        scheme + ", subcells: [1, 1], warn_probability: 0.5}\n");
    auto setup = dsmc::DsmcStepSetup::fromYaml(cfg.root(), grid, core::Boundaries::periodicBox(), rule, seed);
    setup.gravity = {0.0, 0.0};
    if (custom) setup.scheme = std::move(custom);
    return dsmc::DsmcStep(std::move(setup));
  }
  /// n co-located parcels with one velocity, bonded in a chain; returns the first id.
  std::uint64_t addBody(int n, Eigen::Vector2d x, Eigen::Vector3d v, double weight = 1.0) {
    const std::uint64_t first = phase.parcels().nextId();
    for (int k = 0; k < n; ++k) phase.parcels().add({x.x(), x.y(), v.x(), v.y(), v.z(), D, RHO, weight});
    for (int k = 1; k < n; ++k)
      tracker.bond(static_cast<agglomeration::ParcelId>(first + k - 1),
                   static_cast<agglomeration::ParcelId>(first + k));
    return first;
  }
  /// Velocity of the parcel with this id.
  Eigen::Vector3d velocity(std::uint64_t id) const {
    const auto& p = phase.parcels();
    for (std::size_t k = 0; k < p.size(); ++k)
      if (p.id()[k] == id) return {p.u()[k], p.v()[k], p.w()[k]};
    ADD_FAILURE() << "no parcel " << id;
    return Eigen::Vector3d::Zero();
  }
  std::uint64_t collisions() const { return phase.collisions().counters().total_collisions; }

  core::Grid grid;
  gas::QuiescentGas gas;
  dsmc::DsmcStep phase;
  agglomeration::AgglomerateTracker tracker;
  agglomeration::TrackingParams params;
};

double momentumScale(const dsmc::DsmcStep& phase) {  // sum W m |v|, for round-off tolerances
  const auto& p = phase.parcels();
  double s = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k)
    s += p.weight()[k] * core::sphereMass(p.diameter()[k], p.density()[k]) *
         std::hypot(p.u()[k], p.v()[k], p.w()[k]);
  return s;
}

/// Two entities of n_a and n_b parcels (n = 1: a single parcel) in one sub-cell collide once
/// with restitution e. Checks what a rigid-body impact must give: the rule sees the two body
/// masses (and the contact primaries' reduced mass), every member of a body changes velocity by the same -/+
/// J/M, momentum is conserved to round-off, the energy lost is W (1 - e^2) mu g_n^2 / 2 with mu = M_a
/// M_b/(M_a + M_b), and both bodies stay bonded.
void checkOneImpact(int n_a, int n_b) {
  const double e = 0.8, weight = 3.0;
  const Eigen::Vector3d va{0.01, -0.02, 0.005}, vb{-0.03, 0.01, 0.0};
  const double Ma = n_a * M1, Mb = n_b * M1, mu = Ma * Mb / (Ma + Mb);
  // One step with exactly one event: K sigma g ~ 0.3, a fresh box per seed until it happens.
  for (std::uint64_t seed = 1; seed < 200; ++seed) {
    RecordingRebound rule(e);
    BodyBox box(rule, "ntc", 3, 1e-5, seed);
    const std::uint64_t a = box.addBody(n_a, {5e-6, 5e-6}, va, weight);
    const std::uint64_t b = box.addBody(n_b, {6e-6, 6e-6}, vb, weight);
    const Eigen::Vector3d p0 = box.phase.momentum();
    const double e0 = box.phase.kineticEnergy(), scale = momentumScale(box.phase);
    box.phase.step(box.gas.view(), 2.5e-5);
    if (box.collisions() != 1) continue;
    ASSERT_EQ(rule.seen.size(), 1u);
    const agglomeration::CollisionPair& pair = rule.seen[0];
    const bool a_is_i = pair.v_i == va;
    const double m_a_seen = a_is_i ? pair.m_i : pair.m_j, m_b_seen = a_is_i ? pair.m_j : pair.m_i;
    EXPECT_NEAR(m_a_seen, Ma, 1e-15 * Ma) << "the rule must see the mass of body a";
    EXPECT_NEAR(m_b_seen, Mb, 1e-15 * Mb) << "the rule must see the mass of body b";
    EXPECT_NEAR(pair.contact_reduced_mass, 0.5 * M1, 1e-15 * M1) << "the primaries in contact";
    const double g_n = pair.normalApproachSpeed();
    const Eigen::Vector3d n_ab = a_is_i ? pair.normal : Eigen::Vector3d(-pair.normal);  // from a towards b
    const Eigen::Vector3d impulse = (1.0 + e) * mu * g_n * n_ab;                        // on b, per replica
    for (int k = 0; k < n_a; ++k)
      EXPECT_LT((box.velocity(a + k) - (va - impulse / Ma)).norm(), 1e-12 * va.norm())
          << "member " << k << " of a";
    for (int k = 0; k < n_b; ++k)
      EXPECT_LT((box.velocity(b + k) - (vb + impulse / Mb)).norm(), 1e-12 * vb.norm())
          << "member " << k << " of b";
    const double lost = e0 - box.phase.kineticEnergy(),
                 expected = weight * 0.5 * (1.0 - e * e) * mu * g_n * g_n;
    EXPECT_LT((box.phase.momentum() - p0).norm(), 1e-14 * scale);
    EXPECT_NEAR(lost, expected, 1e-10 * expected);
    EXPECT_EQ(box.tracker.bondCount(), static_cast<std::size_t>(n_a - 1 + n_b - 1))
        << "a rebound releases no member";
    for (int k = 0; k < n_a; ++k)
      EXPECT_EQ(box.tracker.agglomerateSize(static_cast<agglomeration::ParcelId>(a + k)),
                static_cast<std::size_t>(n_a));
    std::printf("n = %d + %d: momentum change %.2e of %.2e; energy lost %.6e J, two-mass formula %.6e J\n",
                n_a, n_b, (box.phase.momentum() - p0).norm(), scale, lost, expected);
    return;
  }
  FAIL() << "no step with exactly one collision";
}

TEST(BodyCollisions, BodyParcelImpactMovesTheWholeBodyAndConservesMomentum) { checkOneImpact(5, 1); }

TEST(BodyCollisions, BodyBodyImpactMovesBothBodiesAndConservesMomentum) { checkOneImpact(3, 4); }

// An agglomerating collision joins the outsider to the body (a bond), and all n + 1 then move
// with the momentum-conserving common velocity (M V + m v)/(M + m). The rule decides with the
// body's mass (what a mass-dependent critical velocity needs).
TEST(BodyCollisions, StickingJoinsTheOutsiderToTheWholeBody) {
  const int n = 5;
  const Eigen::Vector3d V{0.01, -0.02, 0.005}, v{-0.03, 0.01, 0.0};
  for (std::uint64_t seed = 1; seed < 200; ++seed) {
    AlwaysStick rule;
    BodyBox box(rule, "ntc", 3, 1e-5, seed);
    const std::uint64_t body = box.addBody(n, {5e-6, 5e-6}, V);
    const std::uint64_t out = box.addBody(1, {6e-6, 6e-6}, v);
    const Eigen::Vector3d p0 = box.phase.momentum();
    const double scale = momentumScale(box.phase);
    box.phase.step(box.gas.view(), 5e-5);
    if (box.collisions() != 1) continue;
    ASSERT_EQ(rule.masses.size(), 1u);
    EXPECT_NEAR(std::max(rule.masses[0].first, rule.masses[0].second), n * M1, 1e-15 * n * M1);
    EXPECT_NEAR(std::min(rule.masses[0].first, rule.masses[0].second), M1, 1e-15 * M1);
    const Eigen::Vector3d common = (n * V + v) / (n + 1.0);
    for (int k = 0; k <= n; ++k)
      EXPECT_LT((box.velocity(body + k) - common).norm(), 1e-12 * common.norm()) << "parcel " << k;
    EXPECT_LT((box.phase.momentum() - p0).norm(), 1e-14 * scale);
    EXPECT_EQ(box.tracker.agglomerateSize(static_cast<agglomeration::ParcelId>(out)),
              static_cast<std::size_t>(n + 1));
    EXPECT_EQ(box.tracker.agglomerateSize(static_cast<agglomeration::ParcelId>(body)),
              static_cast<std::size_t>(n + 1));
    return;
  }
  FAIL() << "no step with exactly one collision";
}

// Members of one body move as one, so they never form a colliding pair, even when their
// velocities differ (as on the step a body forms, or after a restart): 10 co-located members
// with different velocities and K sigma g ~ 0.1 per pair collide 0 times, while the same parcels
// unbonded collide many times (the control).
TEST(BodyCollisions, MembersOfOneBodyNeverCollideWithEachOther) {
  for (const std::string scheme : {"ntc", "probability"}) {
    std::uint64_t events[2] = {0, 0};
    for (const bool bonded : {true, false}) {
      agglomeration::InelasticRebound rule(0.9);
      BodyBox box(rule, scheme, 3, 1e-5, 7);
      core::RandomStream rng(11, core::Stream::Test, 0, 0);
      for (int k = 0; k < 10; ++k)
        box.phase.parcels().add(
            {5e-6, 5e-6, 0.05 * rng.normal(), 0.05 * rng.normal(), 0.05 * rng.normal(), D, RHO, 1.0});
      if (bonded) {
        for (int k = 1; k < 10; ++k) box.tracker.bond(k - 1, k);
      }
      for (int s = 0; s < 5; ++s) box.phase.step(box.gas.view(), 3e-5);
      events[bonded ? 0 : 1] = box.collisions();
      if (bonded) {
        EXPECT_EQ(box.tracker.bondCount(), 9u);
      }
    }
    EXPECT_EQ(events[0], 0u) << scheme << ": members of one body collided";
    EXPECT_GE(events[1], 5u) << scheme << ": the control (unbonded) should collide";
  }
}

/// A scheme that collides nothing and audits the pair cross-sections the framework offers:
/// entities are told apart by velocity (members of a body share one, every entity has its own).
class PairAudit final : public dsmc::CollisionScheme {
 public:
  explicit PairAudit(agglomeration::TrackingParams params) : m_params(params) {}
  void collideSubcell(dsmc::SubcellCollider& sub) const override {
    const std::size_t n = sub.size();
    std::vector<std::size_t> rep(n);  // smallest local index of the same entity
    for (std::size_t a = 0; a < n; ++a) {
      rep[a] = a;
      for (std::size_t b = 0; b < a; ++b)
        if (sub.relativeSpeed(a, b) == 0.0) {
          rep[a] = rep[b];
          break;
        }
    }
    std::map<std::size_t, double> size;
    for (std::size_t a = 0; a < n; ++a) size[rep[a]] += 1.0;
    std::map<std::pair<std::size_t, std::size_t>, double> sum;
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = a + 1; b < n; ++b) {
        const double s = sub.crossSection(a, b);
        max_ratio = std::max(max_ratio, s / sub.maxCrossSection());
        if (rep[a] == rep[b]) {
          max_intra = std::max(max_intra, s);
        } else {
          sum[{rep[a], rep[b]}] += s;
        }
      }
    for (const auto& [key, s] : sum) {
      const double da = diameter(size[key.first]), db = diameter(size[key.second]);
      const double expected = core::PI * 0.25 * (da + db) * (da + db);
      max_error = std::max(max_error, std::abs(s / expected - 1.0));
      ++entity_pairs;
    }
  }
  std::string_view name() const override { return "pair_audit"; }
  std::string_view loadName() const override { return "none"; }
  dsmc::LoadMeasure loadMeasure() const override { return dsmc::LoadMeasure::Probability; }
  double diameter(double n) const {  // the collision diameter of an entity of n primaries
    return agglomeration::fractalBody(m_params, D, M1, static_cast<std::size_t>(n)).diameter;
  }
  mutable double max_ratio = 0.0, max_intra = 0.0, max_error = 0.0;
  mutable int entity_pairs = 0;

 private:
  agglomeration::TrackingParams m_params;
};

// The weights: for every pair of entities A, B in a sub-cell (bodies of 2..300 primaries and
// single parcels), the member pairs' cross-sections add up to the fractal pi ((d_A + d_B)/2)^2
// (d = d (n/k_f)^{1/D_f}, agglomeration::fractalBody) to the round-off of a sum of up to
// 3e4 terms (N eps = 3e-12), members of one body offer none, and no weighted pair exceeds the
// NTC majorant maxCrossSection(), for D_f from 1.2 to 2.9.
TEST(BodyCollisions, MemberPairsCarryTheFractalCrossSectionWithinTheMajorant) {
  for (const auto& [d_f, k_f] :
       std::vector<std::pair<double, double>>{{1.2, 0.6}, {1.8, 1.3}, {2.5, 2.0}, {2.9, 1.0}}) {
    agglomeration::TrackingParams params;
    params.move_as_one_body = true;
    params.fractal_dimension = d_f;
    params.fractal_prefactor = k_f;
    auto audit = std::make_unique<PairAudit>(params);
    const PairAudit& seen = *audit;
    agglomeration::InelasticRebound rule(0.9);
    BodyBox box(rule, "ntc", 4, 1e-5, 3, std::move(audit));
    box.params = params;
    box.phase.track(&box.tracker, params);
    const int sizes[] = {2, 3, 5, 10, 30, 100, 300};
    core::RandomStream rng(5, core::Stream::Test, 0, 0);
    for (int c = 0; c < 16; ++c) {  // per cell: two bodies and three single parcels
      const Eigen::Vector2d centre{(c % 4 + 0.5) * 1e-5, (c / 4 + 0.5) * 1e-5};
      for (int k = 0; k < 2; ++k)
        box.addBody(sizes[(2 * c + k) % 7], centre + Eigen::Vector2d{1e-6 * k, 0.0},
                    {rng.normal(), rng.normal(), rng.normal()});
      for (int k = 0; k < 3; ++k)
        box.addBody(1, centre + Eigen::Vector2d{0.0, 1e-6 * (k + 1)},
                    {rng.normal(), rng.normal(), rng.normal()});
    }
    box.phase.step(box.gas.view(), 1e-6);
    std::printf(
        "D_f %.1f k_f %.1f: %d entity pairs, max |sum/sigma_fractal - 1| = %.2e, max sigma/majorant = %.4f\n",
        d_f, k_f, seen.entity_pairs, seen.max_error, seen.max_ratio);
    EXPECT_EQ(seen.entity_pairs, 16 * 10);
    EXPECT_LT(seen.max_error, 1e-11);
    EXPECT_EQ(seen.max_intra, 0.0);
    EXPECT_LE(seen.max_ratio, 1.0);
  }
}

// The body-outsider collision rate in a box of single parcels at granular temperature theta:
// 32 bodies of n = 4 (velocities Maxwellian at theta m/M, equipartition) among 2560 single
// parcels in 256 sub-cells, all placed uniformly; every trial is one step of fresh parcels.
// Per body the expected events per step are lambda K sigma_body <g>: lambda = 10 outsiders
// in its sub-cell on average, K = W dt / V_sub, sigma_body = pi ((d_body + d)/2)^2 and
// <g> = sqrt(8 (theta + theta m/M) / pi) (relative speed of two Maxwellians). Counting
// statistics: given the parcels the count is a sum of Bernoulli events (variance <= mean);
// the parcels' own randomness adds Var(K sigma sum_o g_o) <= (K sigma)^2 (lambda + lambda^2) <g^2>,
// i.e. a factor 1 + K sigma (1 + lambda) <g^2>/<g> on the variance (1.07 here). Tolerance 3 sd.
// Candidates over the NTC bound must lose less than a tenth of that error.
TEST(BodyCollisions, BodyOutsiderRateFollowsTheFractalCrossSection) {
  const int n = 4, bodies = 32, singles = 2560, cells = 16, trials = 4000;
  const double theta = 1e-4, cell = 1e-5, v_sub = cell * cell * 1e-6;
  agglomeration::TrackingParams params;
  const double d_body = agglomeration::fractalBody(params, D, M1, n).diameter;
  const double sigma = core::PI * 0.25 * (d_body + D) * (d_body + D);
  const double s2 = theta * (1.0 + 1.0 / n), g_mean = std::sqrt(8.0 * s2 / core::PI), g2_mean = 3.0 * s2;
  const double lambda = static_cast<double>(singles) / (cells * cells);
  const double dt = 0.05 / (lambda * sigma * g_mean / v_sub);  // 0.05 expected events per body and step
  const double k_sigma = dt / v_sub * sigma;
  for (const std::string scheme : {"ntc", "probability"}) {
    agglomeration::InelasticRebound rule(1.0);
    BodyBox box(rule, scheme, cells, cell, 9);
    std::uint64_t events = 0, intra = 0, released = 0;
    for (int t = 0; t < trials; ++t) {
      agglomeration::AgglomerateTracker tracker;  // fresh parcels and bonds per trial
      box.phase.parcels().clear();
      box.phase.parcels().setNextId(0);
      box.phase.track(&tracker, box.params);
      core::RandomStream rng(17, core::Stream::Test, static_cast<std::uint64_t>(t), 0);
      const double side = cells * cell, sb = std::sqrt(theta / n), ss = std::sqrt(theta);
      for (int b = 0; b < bodies; ++b) {
        const std::uint64_t first = box.phase.parcels().nextId();
        const Eigen::Vector2d x{rng.uniform(0.0, side), rng.uniform(0.0, side)};
        const Eigen::Vector3d v{sb * rng.normal(), sb * rng.normal(), sb * rng.normal()};
        for (int k = 0; k < n; ++k) box.phase.parcels().add({x.x(), x.y(), v.x(), v.y(), v.z(), D, RHO, 1.0});
        for (int k = 1; k < n; ++k)
          tracker.bond(static_cast<agglomeration::ParcelId>(first + k - 1),
                       static_cast<agglomeration::ParcelId>(first + k));
      }
      for (int k = 0; k < singles; ++k)
        box.phase.parcels().add({rng.uniform(0.0, side), rng.uniform(0.0, side), ss * rng.normal(),
                                 ss * rng.normal(), ss * rng.normal(), D, RHO, 1.0});
      box.phase.step(box.gas.view(), dt);
      const auto body_of = [&](std::uint64_t id) {
        return id < static_cast<std::uint64_t>(n * bodies) ? static_cast<long>(id / n) : -1L;
      };
      for (const auto& in_cell : box.phase.collisions().events())
        for (const auto& e : in_cell) {
          const long A = body_of(e.a), B = body_of(e.b);
          if (A >= 0 && A == B)
            ++intra;
          else if ((A >= 0) != (B >= 0))
            ++events;  // exactly one side is a body
        }
      if (tracker.bondCount() != static_cast<std::size_t>(bodies * (n - 1))) ++released;
    }
    const double expected = trials * bodies * lambda * k_sigma * g_mean;
    const double sd = std::sqrt(expected * (1.0 + k_sigma * (1.0 + lambda) * g2_mean / g_mean));
    const dsmc::BoundExcess excess = box.phase.collisions().boundExcess();
    std::printf(
        "%s: body-outsider events %llu, expected %.1f +- %.1f (ratio %.4f; n sigma_1 / sigma_body = %.3f); "
        "over-bound candidates %llu, %.3g events lost\n",
        scheme.c_str(), static_cast<unsigned long long>(events), expected, sd, events / expected,
        n * core::PI * D * D / sigma, static_cast<unsigned long long>(excess.candidates),
        excess.missed_events);
    EXPECT_NEAR(static_cast<double>(events), expected, 3.0 * sd) << scheme;
    EXPECT_EQ(intra, 0u) << scheme;
    EXPECT_EQ(released, 0u) << scheme << ": trials in which a rebound released a member";
    EXPECT_LT(excess.missed_events, 0.1 * sd) << scheme;
  }
}

}  // namespace
