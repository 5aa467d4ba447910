#include "dsmc/NoTimeCounter.hpp"

#include <cmath>

namespace riser::dsmc {

void NoTimeCounter::collideSubcell(SubcellCollider& sub) const {
  const std::size_t n = sub.size();
  if (n < 2) return;
  const double g_max = sub.maxRelativeSpeed();
  if (g_max <= 0.0) return;
  const double bound = sub.maxKernel() * sub.maxCrossSection() * g_max;  // (K sigma g)_max
  // Bird's candidate count, with the fraction rounded at random so its mean is exact and
  // nothing has to be carried from step to step.
  const double expected = 0.5 * static_cast<double>(n) * static_cast<double>(n - 1) * bound;
  sub.noteLoad(2.0 * expected / static_cast<double>(n));
  auto& rng = sub.pairStream();
  const auto candidates = static_cast<std::size_t>(expected + rng.uniform());
  auto& accept = sub.acceptanceStream();
  for (std::size_t k = 0; k < candidates; ++k) {
    const std::size_t a = rng.below(n);
    const std::size_t b = sub.otherThan(a);
    const double kgs = sub.kernel(a, b) * sub.crossSection(a, b) * sub.relativeSpeed(a, b);
    if (accept.uniform() * bound < kgs) sub.collide(a, b);
  }
}

std::unique_ptr<CollisionScheme> NoTimeCounter::make(const core::Node&) { return std::make_unique<NoTimeCounter>(); }

}  // namespace riser::dsmc
