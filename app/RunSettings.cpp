#include "app/RunSettings.hpp"

#include <cstdint>

namespace riser::app {

RunSettings RunSettings::fromYaml(const core::Node& run) {
  using core::Range;
  RunSettings s;
  s.end_time = run.quantity("end_time", "s", s.end_time, Range::positive(), "simulated time at which the run stops");
  s.seed = static_cast<std::uint64_t>(run.integer("seed", 1L, Range::closed(0, 9.0e15), "seed of every random stream"));
  s.series_interval = run.quantity("series_interval", "s", s.series_interval, Range::positive(),
                                   "interval of the time series (parcels, mass in/out, collisions, energy)");
  s.sample_interval = run.quantity("sample_interval", "s", s.sample_interval, Range::positive(),
                                   "interval of the field frames (concentration, velocities, pressure, ...)");
  s.parcel_snapshot_interval = run.quantity("parcel_snapshot_interval", "s", 0.0, Range::nonNegative(),
                                            "interval of parcel snapshots (0: none)");
  s.checkpoint_interval = run.quantity("checkpoint_interval", "s", 0.0, Range::nonNegative(),
                                       "interval of checkpoints (0: none besides the final one)");
  s.threads = static_cast<int>(run.integer("threads", 0L, Range::closed(0, 1024), "OpenMP threads (0: all cores)"));
  s.post = run.flag("post", true, "run the post-processing when the run ends");
  if (s.sample_interval < s.series_interval) {
    run.fail("sample_interval", "must not be shorter than run.series_interval");
  }
  return s;
}

}  // namespace riser::app
