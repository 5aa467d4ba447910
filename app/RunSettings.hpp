#pragma once
/// \file The `run:` section: how long, how often to write, seeds and threads.

#include "core/Config.hpp"

namespace riser::app {

struct RunSettings {
  double end_time = 1.0;                  ///< s, simulated time at which the run stops
  std::uint64_t seed = 1;                 ///< key of every random stream
  double series_interval = 1e-3;          ///< s, time-series sampling
  double sample_interval = 1e-2;          ///< s, field frames
  double parcel_snapshot_interval = 0.0;  ///< s, parcel snapshots (0: none)
  double checkpoint_interval = 0.0;       ///< s, checkpoints (0: only at the end and on a signal)
  int threads = 0;                        ///< OpenMP threads (0: all cores)
  bool post = true;                       ///< run the post-processing at the end

  static RunSettings fromYaml(const core::Node& run);
};

}  // namespace riser::app
