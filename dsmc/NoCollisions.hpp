#pragma once
/// \file `collision: {model: none}`: parcels pass through each other (no DSMC).

#include <memory>

#include "dsmc/CollisionScheme.hpp"

namespace riser::core {
class Node;
}

namespace riser::dsmc {

class NoCollisions final : public CollisionScheme {
 public:
  void collideSubcell(SubcellCollider&) const override {}
  std::string_view name() const override { return "none"; }
  std::string_view loadName() const override { return "none"; }
  static std::unique_ptr<CollisionScheme> make(const core::Node& node);
};

}  // namespace riser::dsmc
