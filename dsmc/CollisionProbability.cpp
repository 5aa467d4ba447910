#include "dsmc/CollisionProbability.hpp"

namespace riser::dsmc {

void CollisionProbability::collideSubcell(SubcellCollider& sub) const {
  const std::size_t n = sub.size();
  if (n < 2) return;
  const double others = static_cast<double>(n - 1);
  auto& accept = sub.acceptanceStream();
  for (std::size_t a = 0; a < n; ++a) {
    const std::size_t b = sub.otherThan(a);
    // p_ij: probability that a meets one real particle of b in dt (hard spheres).
    const double p = sub.kernel(a, b) * sub.crossSection(a, b) * sub.relativeSpeed(a, b);
    sub.noteLoad(others * p);
    if (accept.uniform() < 0.5 * others * p) sub.collide(a, b);
  }
}

std::unique_ptr<CollisionScheme> CollisionProbability::make(const core::Node&) {
  return std::make_unique<CollisionProbability>();
}

}  // namespace riser::dsmc
