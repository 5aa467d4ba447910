/// \file The one explicit list of analyses (CONVENTIONS.md, pattern 2): one line per analysis.

#include <functional>
#include <stdexcept>
#include <utility>

#include "postproc/Agglomerates.hpp"
#include "postproc/Analysis.hpp"
#include "postproc/Clusters.hpp"
#include "postproc/CollisionFrequency.hpp"
#include "postproc/Profiles.hpp"
#include "postproc/Spectra.hpp"
#include "postproc/VelocityStatistics.hpp"

namespace riser::postproc {
namespace {

using Factory = std::function<std::unique_ptr<Analysis>(const PostOptions&)>;

template <class A>
Factory make() {
  return [](const PostOptions& o) { return std::make_unique<A>(o); };
}

const std::vector<std::pair<std::string, Factory>>& registry() {
  static const std::vector<std::pair<std::string, Factory>> list{
      {"profiles", make<ProfileAnalysis>()},
      {"agglomerates", make<AgglomerateAnalysis>()},
      {"velocity", make<VelocityStatistics>()},
      {"collisions", make<CollisionFrequency>()},
      {"clusters", make<ClusterAnalysis>()},
      {"spectra", make<SpectrumAnalysis>()},
  };
  return list;
}

}  // namespace

std::vector<std::string> analysisNames() {
  std::vector<std::string> names;
  for (const auto& [name, factory] : registry()) names.push_back(name);
  return names;
}

std::unique_ptr<Analysis> makeAnalysis(const std::string& name, const PostOptions& options) {
  for (const auto& [n, factory] : registry()) {
    if (n == name) return factory(options);
  }
  std::string valid;
  for (const auto& [n, factory] : registry()) valid += (valid.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown analysis '" + name + "' (valid: " + valid + ")");
}

}  // namespace riser::postproc
