// AgglomerateTracker on hand-built bond graphs, and against a brute-force breadth-first
// search over random bond/break/remove sequences; the fractal body model.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <queue>
#include <random>
#include <set>

#include "agglomeration/AgglomerateTracker.hpp"
#include "core/Config.hpp"

using namespace riser;
using namespace riser::agglomeration;

namespace {
// Chain 1-2-3, pair 10-11, singles 20, 21, 22: N_p = 8, sizes {3, 2, 1, 1, 1}.
AgglomerateTracker handBuilt() {
  AgglomerateTracker t;
  for (ParcelId id : {20, 21, 22}) t.addParcel(id);
  t.recordCollision(1, 2, Outcome::Agglomerate);
  t.recordCollision(3, 2, Outcome::Agglomerate);
  t.recordCollision(11, 10, Outcome::Agglomerate);
  t.recordCollision(11, 10, Outcome::Agglomerate);  // duplicate bond: ignored
  return t;
}
}  // namespace

TEST(AgglomerateTracker, HandBuiltGraphMembershipAndDistribution) {
  const AgglomerateTracker t = handBuilt();
  EXPECT_EQ(t.parcelCount(), 8u);
  EXPECT_EQ(t.bondCount(), 3u);
  EXPECT_EQ(t.agglomerateId(3), 1);
  EXPECT_EQ(t.agglomerateId(2), 1);
  EXPECT_EQ(t.agglomerateId(11), 10);
  EXPECT_EQ(t.agglomerateId(20), -1);
  EXPECT_EQ(t.agglomerateId(999), -1);
  EXPECT_EQ(t.agglomerateSize(1), 3u);
  const AgglomerateStatistics s = t.statistics();
  const std::vector<double>& p = s.size_distribution;  // seed 002 Eq. (22) per size: A N_a(A)/N_p
  ASSERT_EQ(p.size(), 4u);
  EXPECT_DOUBLE_EQ(p[1], 3.0 / 8.0);
  EXPECT_DOUBLE_EQ(p[2], 2.0 / 8.0);
  EXPECT_DOUBLE_EQ(p[3], 3.0 / 8.0);
  EXPECT_DOUBLE_EQ(s.fraction, 5.0 / 8.0);
  EXPECT_EQ(s.largest, 3.0);
  EXPECT_EQ(s.count, 2.0);
  EXPECT_DOUBLE_EQ(s.mean_size, 2.5);
}

TEST(AgglomerateTracker, ReboundBreaksTheBondsOfBothColliders) {
  AgglomerateTracker t = handBuilt();
  t.recordCollision(2, 20, Outcome::Rebound);  // the chain's middle parcel separates
  EXPECT_EQ(t.agglomerateId(1), -1);
  EXPECT_EQ(t.agglomerateId(3), -1);
  EXPECT_EQ(t.agglomerateId(10), 10);
  EXPECT_DOUBLE_EQ(t.statistics().fraction, 2.0 / 8.0);
  EXPECT_EQ(t.bondCount(), 1u);
}

// Issue #18 item 6: what a collision did to the bond graph. A sticking collision of a pair
// that holds a direct bond changes nothing; one of a pair without (two agglomerates, or two
// members of one not bonded to each other) makes the bond; after a rebound broke it, the
// pair's next sticking collision makes it again.
TEST(AgglomerateTracker, RecordCollisionTellsNewBondsFromReCollisions) {
  AgglomerateTracker t = handBuilt();  // chain 1-2-3, pair 10-11
  EXPECT_EQ(t.recordCollision(2, 1, Outcome::Agglomerate), BondChange::BondedRecollision);
  EXPECT_EQ(t.recordCollision(10, 11, Outcome::Agglomerate), BondChange::BondedRecollision);
  EXPECT_EQ(t.bondCount(), 3u);
  EXPECT_EQ(t.recordCollision(3, 10, Outcome::Agglomerate), BondChange::NewBond);  // joins two
  EXPECT_EQ(t.recordCollision(1, 3, Outcome::Agglomerate), BondChange::NewBond);   // closes a loop
  EXPECT_EQ(t.recordCollision(3, 1, Outcome::Agglomerate), BondChange::BondedRecollision);
  EXPECT_EQ(t.bondCount(), 5u);
  EXPECT_EQ(t.agglomerateSize(11), 5u);
  EXPECT_EQ(t.recordCollision(20, 21, Outcome::Rebound), BondChange::Released);
  EXPECT_EQ(t.recordCollision(1, 20, Outcome::Rebound), BondChange::Released);  // 1 loses 1-2, 1-3
  EXPECT_EQ(t.recordCollision(1, 2, Outcome::Agglomerate), BondChange::NewBond);
  EXPECT_FALSE(t.bond(1, 2));
  EXPECT_FALSE(t.bond(4, 4));
  EXPECT_TRUE(t.bond(4, 5));
}

TEST(AgglomerateTracker, CycleSurvivesLosingOneMember) {
  AgglomerateTracker t;
  t.bond(1, 2);
  t.bond(2, 3);
  t.bond(3, 1);
  t.release(2);
  EXPECT_EQ(t.agglomerateId(3), 1);
  EXPECT_EQ(t.agglomerateSize(3), 2u);
  EXPECT_EQ(t.agglomerateId(2), -1);
}

TEST(AgglomerateTracker, RemovedParcelTakesItsBondsAndIdIsOrderIndependent) {
  AgglomerateTracker t = handBuilt();
  t.removeParcel(10);
  EXPECT_EQ(t.parcelCount(), 7u);
  EXPECT_EQ(t.agglomerateId(11), -1);
  t.bond(5, 4);
  t.bond(4, 3);  // joins the chain 1-2-3
  EXPECT_EQ(t.agglomerateId(5), 1);
  EXPECT_EQ(t.statistics().largest, 5.0);
  t.bond(10, 11);  // re-entering id (recycled slot)
  EXPECT_EQ(t.agglomerateId(11), 10);
}

TEST(AgglomerateTracker, MatchesBreadthFirstSearchOnRandomSequences) {
  // Independent reference: an edge set and a BFS labelling by smallest member id.
  std::mt19937_64 gen(7);
  const int n = 300;
  std::uniform_int_distribution<int> pick(0, n - 1);
  std::uniform_real_distribution<double> u(0, 1);
  AgglomerateTracker t;
  std::set<ParcelId> alive;
  std::map<ParcelId, std::set<ParcelId>> edges;
  for (int i = 0; i < n; ++i) t.addParcel(i), alive.insert(i);
  auto cut = [&](ParcelId a) {
    for (ParcelId b : edges[a]) edges[b].erase(a);
    edges[a].clear();
  };
  for (int round = 0; round < 40; ++round) {
    for (int k = 0; k < 200; ++k) {
      const ParcelId a = pick(gen), b = pick(gen);
      const double r = u(gen);
      if (r < 0.02) {
        t.removeParcel(a), cut(a), alive.erase(a);
      } else if (r < 0.04) {
        t.addParcel(a), alive.insert(a);
      } else if (a != b) {
        const bool stick = r < 0.75;
        t.recordCollision(a, b, stick ? Outcome::Agglomerate : Outcome::Rebound);
        alive.insert(a), alive.insert(b);
        if (stick)
          edges[a].insert(b), edges[b].insert(a);
        else
          cut(a), cut(b);
      }
    }
    std::map<ParcelId, ParcelId> label;
    std::map<ParcelId, std::size_t> size;
    for (ParcelId s : alive) {
      if (label.count(s)) continue;
      std::vector<ParcelId> comp{s};
      std::queue<ParcelId> q;
      q.push(s);
      label[s] = s;
      while (!q.empty()) {
        const ParcelId v = q.front();
        q.pop();
        for (ParcelId w : edges[v])
          if (!label.count(w)) label[w] = s, comp.push_back(w), q.push(w);
      }
      for (ParcelId v : comp) size[v] = comp.size();
    }
    ASSERT_EQ(t.parcelCount(), alive.size());
    std::size_t in_agg = 0;
    for (ParcelId s : alive) {
      ASSERT_EQ(t.agglomerateId(s), size[s] > 1 ? label[s] : -1) << "round " << round << " parcel " << s;
      in_agg += size[s] > 1;
    }
    ASSERT_DOUBLE_EQ(t.statistics().fraction, double(in_agg) / double(alive.size()));
  }
}

TEST(FractalBody, GyrationDiameterScaling) {
  TrackingParams p;  // D_f = 1.8, k_f = 1.3
  const double d = 1e-6, m = 1e-15;
  EXPECT_EQ(fractalBody(p, d, m, 1).diameter, d);
  EXPECT_NEAR(fractalBody(p, d, m, 100).diameter, d * std::pow(100 / 1.3, 1 / 1.8), 1e-20);
  // Doubling the diameter needs 2^{D_f} times the primaries.
  const auto b1 = fractalBody(p, d, m, 10);
  const double n2 = 10 * std::pow(2.0, 1.8);
  const double d2 = d * std::pow(n2 / 1.3, 1 / 1.8);
  EXPECT_NEAR(d2 / b1.diameter, 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(b1.mass, 10 * m);
  auto cfg = core::Config::fromString(
      "agglomeration: {tracking: {move_as_one_body: true, fractal_dimension: 2.5}}\n");
  const TrackingParams q = TrackingParams::fromYaml(cfg.root().child("agglomeration"));
  EXPECT_TRUE(q.move_as_one_body);
  EXPECT_DOUBLE_EQ(q.fractal_dimension, 2.5);
}

namespace {

TEST(AgglomerateTracker, AgglomeratesListsMembersInCanonicalOrder) {
  AgglomerateTracker t;
  // Components {9, 4, 7} and {2, 5}; 3 is single. Bonds made in a scrambled order.
  t.bond(7, 9);
  t.bond(5, 2);
  t.addParcel(3);
  t.bond(4, 9);
  std::vector<ParcelId> ids;
  std::vector<std::size_t> offsets;
  t.agglomerates(ids, offsets);
  EXPECT_EQ(ids, (std::vector<ParcelId>{2, 5, 4, 7, 9}));  // by smallest member: {2,5} then {4,7,9}
  EXPECT_EQ(offsets, (std::vector<std::size_t>{0, 2, 5}));
  AgglomerateTracker empty;
  empty.addParcel(1);
  empty.agglomerates(ids, offsets);
  EXPECT_TRUE(ids.empty());
  EXPECT_EQ(offsets, (std::vector<std::size_t>{0}));
}

TEST(AgglomerateTracker, BreakStretchedBondsBreaksOnlySelectedBonds) {
  AgglomerateTracker t;
  // Chain 1-2-3-4: breaking the middle bond leaves {1,2} and {3,4}.
  t.bond(1, 2);
  t.bond(2, 3);
  t.bond(3, 4);
  // Place parcel id at x = id, so the predicate sees the ids.
  const std::vector<ParcelId> ids{4, 3, 2, 1};
  const auto at_id = [&](std::size_t k) {
    return AgglomerateTracker::Point{static_cast<double>(ids[k]), 0.0};
  };
  using Point = AgglomerateTracker::Point;
  const std::size_t broken = t.breakStretchedBonds(ids, at_id, [](const Point& p, const Point& q) {
    return std::min(p[0], q[0]) == 2.0 && std::max(p[0], q[0]) == 3.0;
  });
  EXPECT_EQ(broken, 1u);
  EXPECT_EQ(t.bondCount(), 2u);
  EXPECT_EQ(t.agglomerateId(1), t.agglomerateId(2));
  EXPECT_EQ(t.agglomerateId(3), t.agglomerateId(4));
  EXPECT_NE(t.agglomerateId(2), t.agglomerateId(3));
  EXPECT_EQ(t.agglomerateSize(4), 2u);
  // Every remaining bond is offered (from each end; the removal pass re-checks only flagged parcels).
  std::vector<std::pair<ParcelId, ParcelId>> seen;
  t.breakStretchedBonds(ids, at_id, [&](const Point& p, const Point& q) {
    const auto a = static_cast<ParcelId>(std::min(p[0], q[0])),
               b = static_cast<ParcelId>(std::max(p[0], q[0]));
#pragma omp critical
    seen.emplace_back(a, b);
    return false;
  });
  std::sort(seen.begin(), seen.end());
  seen.erase(std::unique(seen.begin(), seen.end()), seen.end());  // offered from both ends
  // Every tracked parcel needs a position: a missing one would compare against garbage.
  const std::vector<ParcelId> partial{1, 2, 3};
  EXPECT_THROW(t.breakStretchedBonds(partial, at_id, [](const Point&, const Point&) { return false; }),
               std::logic_error);
  EXPECT_EQ(seen, (std::vector<std::pair<ParcelId, ParcelId>>{{1, 2}, {3, 4}}));
}

}  // namespace

namespace {

/// Everything observable of a tracker over ids 0..n-1.
struct Observed {
  std::vector<std::pair<ParcelId, ParcelId>> bonds;
  std::vector<ParcelId> members;
  std::vector<std::size_t> offsets;
  std::vector<std::int64_t> ids;
  bool operator==(const Observed&) const = default;
};

Observed observe(const AgglomerateTracker& t, int n) {
  Observed o{t.bonds(), {}, {}, {}};
  t.agglomerates(o.members, o.offsets);
  for (int id = 0; id < n; ++id) o.ids.push_back(t.agglomerateId(id));
  return o;
}

/// Gives a and b the same `count` random bonds among the ids 0..n-1.
void bondBoth(AgglomerateTracker& a, AgglomerateTracker& b, int n, int count, std::mt19937_64& rng) {
  std::uniform_int_distribution<int> pick(0, n - 1);
  for (int k = 0; k < count; ++k) {
    const ParcelId i = pick(rng), j = pick(rng);
    a.bond(i, j);
    b.bond(i, j);
  }
}

/// The ids among 0..n-1 that t tracks.
std::vector<ParcelId> trackedIds(const AgglomerateTracker& t, int n) {
  std::vector<ParcelId> tracked;
  for (int id = 0; id < n; ++id)
    if (t.agglomerateSize(id) > 0) tracked.push_back(id);
  return tracked;
}

}  // namespace

// reorder() only moves memory: a reordered tracker and an untouched copy stay equal
// through every later operation.
TEST(AgglomerateTracker, ReorderChangesNothingObservable) {
  constexpr int N = 400;
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> pick(0, N - 1);
  AgglomerateTracker a, b;
  bondBoth(a, b, N, 1200, rng);
  a.removeParcel(5);
  b.removeParcel(5);  // a free slot before the reorder
  std::vector<ParcelId> order;
  for (int id = N - 1; id >= 0; id -= 2) order.push_back(id);  // half the ids, reversed
  order.push_back(N + 50);                                     // an unknown id is ignored
  a.reorder(order);
  EXPECT_EQ(observe(a, N), observe(b, N));
  EXPECT_EQ(a.parcelCount(), b.parcelCount());
  for (int k = 0; k < 300; ++k) {
    const ParcelId i = pick(rng), j = pick(rng);
    switch (k % 4) {
      case 0:
        a.recordCollision(i, j, Outcome::Rebound), b.recordCollision(i, j, Outcome::Rebound);
        break;
      case 1:
        a.removeParcel(i), b.removeParcel(i);
        break;
      default:
        a.bond(i, j), b.bond(i, j);
    }
  }
  const std::vector<ParcelId> tracked = trackedIds(b, N);
  const auto x = [&](std::size_t k) {
    return AgglomerateTracker::Point{static_cast<double>(tracked[k] % 37), 0.0};
  };
  const auto far = [](const AgglomerateTracker::Point& p, const AgglomerateTracker::Point& q) {
    return std::abs(p[0] - q[0]) > 20.0;
  };
  EXPECT_EQ(a.breakStretchedBonds(tracked, x, far), b.breakStretchedBonds(tracked, x, far));
  EXPECT_EQ(observe(a, N), observe(b, N));
  EXPECT_EQ(a.statistics().largest, b.statistics().largest);
  EXPECT_EQ(a.bondCount(), b.bondCount());
}

// Slot hints only change speed: garbage hints, hints corrected by an earlier call and hints
// gone stale after a reorder all give what no hints give.
TEST(AgglomerateTracker, SlotHintsChangeNothingObservable) {
  constexpr int N = 300;
  std::mt19937_64 rng(11);
  AgglomerateTracker a, b;
  bondBoth(a, b, N, 900, rng);
  const std::vector<ParcelId> tracked = trackedIds(b, N);
  std::vector<std::uint32_t> hints(tracked.size());
  for (auto& h : hints) h = static_cast<std::uint32_t>(rng());  // garbage, and some in range
  for (std::size_t k = 0; k < hints.size(); k += 2) hints[k] = static_cast<std::uint32_t>(k);
  double cut = 30.0;
  const auto x = [&](std::size_t k) {
    return AgglomerateTracker::Point{static_cast<double>(tracked[k] % 53), 0.0};
  };
  const auto far = [&](const AgglomerateTracker::Point& p, const AgglomerateTracker::Point& q) {
    return std::abs(p[0] - q[0]) > cut;
  };
  for (int round = 0; round < 3; ++round) {
    EXPECT_EQ(a.breakStretchedBonds(tracked, x, far, hints), b.breakStretchedBonds(tracked, x, far)) << "round " << round;
    EXPECT_EQ(observe(a, N), observe(b, N));
    cut -= 10.0;
    if (round == 1) a.reorder(std::vector<ParcelId>(tracked.rbegin(), tracked.rend()));  // hints go stale
  }
  std::vector<std::uint32_t> wrong_size(tracked.size() + 1);
  EXPECT_THROW(a.breakStretchedBonds(tracked, x, far, wrong_size), std::invalid_argument);
}

// breakBondsLongerThan skips bonds it can prove short: it must break exactly what the full
// check breaks, step after step, as parcels random-walk on a periodic square (minimum image),
// bond, leave and come back, and as slots are renumbered.
TEST(AgglomerateTracker, SkinCheckBreaksExactlyWhatTheFullCheckBreaks) {
  constexpr int N = 400;
  constexpr double L = 1.0, LIMIT = 0.08;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> pick(0, N - 1);
  // Every parcel moves ballistically at one speed in its own direction: all displacements
  // are as large as the largest, and bonded pairs separate at up to twice the speed, so the
  // skin's bound is tight (a skin check with too small a margin fails here).
  constexpr double SPEED = 0.001;  // per step: skin / 2 = 0.01 is crossed every 10 steps
  std::vector<AgglomerateTracker::Point> pos(N), dir(N);
  const auto place = [&](int i) {
    const double a = 2.0 * std::acos(-1.0) * unit(rng);
    pos[i] = {unit(rng) * L, unit(rng) * L};
    dir[i] = {SPEED * std::cos(a), SPEED * std::sin(a)};
  };
  for (int i = 0; i < N; ++i) place(i);
  const auto d2 = [](const AgglomerateTracker::Point& p, const AgglomerateTracker::Point& q) {
    double dx = std::abs(p[0] - q[0]), dy = std::abs(p[1] - q[1]);
    dx = std::min(dx, L - dx);
    dy = std::min(dy, L - dy);
    return dx * dx + dy * dy;
  };
  AgglomerateTracker skin, full;
  std::vector<ParcelId> ids(N);
  for (int k = 0; k < N; ++k) ids[k] = k;
  std::vector<std::uint32_t> hints(N, ~0u);
  const auto at = [&](std::size_t k) { return pos[static_cast<std::size_t>(ids[k])]; };
  std::size_t broken = 0;
  for (int s = 0; s < 400; ++s) {
    for (int i = 0; i < N; ++i) {  // move, wrapping
      pos[i][0] = std::fmod(pos[i][0] + dir[i][0] + L, L);
      pos[i][1] = std::fmod(pos[i][1] + dir[i][1] + L, L);
    }
    for (int b = 0; b < 500; ++b) {  // bonds between near parcels, as collisions make them
      const int i = pick(rng), j = pick(rng);
      if (d2(pos[i], pos[j]) < LIMIT * LIMIT) skin.bond(i, j), full.bond(i, j);
    }
    if (s % 7 == 3) {  // a parcel leaves and a new one of the same id enters elsewhere
      const int i = pick(rng);
      skin.removeParcel(i), full.removeParcel(i);
      place(i);
      skin.addParcel(i), full.addParcel(i);
    }
    if (s % 50 == 25) std::shuffle(ids.begin(), ids.end(), rng), skin.reorder(ids);
    const std::size_t a = skin.breakBondsLongerThan(ids, at, d2, LIMIT, hints);
    const std::size_t b =
        full.breakStretchedBonds(ids, at, [&](const auto& p, const auto& q) { return d2(p, q) > LIMIT * LIMIT; });
    ASSERT_EQ(a, b) << "step " << s;
    ASSERT_EQ(skin.bonds(), full.bonds()) << "step " << s;
    broken += a;
  }
  EXPECT_GT(broken, 300u) << "the test must break bonds to test anything";
  EXPECT_GT(skin.bondCount(), 500u);
  EXPECT_LT(skin.fullBondChecks(), 200u) << "the skin saved no full check";
  EXPECT_GT(skin.fullBondChecks(), 10u) << "displacements beyond the skin must force full checks";
  RecordProperty("full_checks", std::to_string(skin.fullBondChecks()));
}
