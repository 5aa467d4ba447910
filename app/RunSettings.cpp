#include "app/RunSettings.hpp"

#include <fmt/format.h>

#include <cstdint>

namespace riser::app {

namespace {

/// An output interval longer than the run writes nothing at that interval after t = 0 and
/// says nothing, so it is an error; 0 keeps its meaning where the key allows it. Not for
/// run.checkpoint_interval: the final checkpoint is written whatever the interval, so nothing
/// is lost, and a run made in legs (`riser run --restart` with a later run.end_time) keeps
/// the interval of the whole run in every leg.
void checkIntervalsWithinRun(const core::Node& run, const RunSettings& s) {
  struct Interval {
    const char* key;
    double value;
    const char* lost;  // what the run would not write
  };
  const Interval intervals[] = {
      {"series_interval", s.series_interval, "no time-series sample after t = 0"},
      {"sample_interval", s.sample_interval, "no field frame after t = 0"},
      {"parcel_snapshot_interval", s.parcel_snapshot_interval, "no parcel snapshot after t = 0 (0: none)"}};
  for (const Interval& i : intervals) {
    if (i.value > s.end_time) {
      run.fail(i.key, fmt::format("{:g} s is longer than run.end_time ({:g} s): the run would write {}; "
                                  "allowed: <= run.end_time",
                                  i.value, s.end_time, i.lost));
    }
  }
}

}  // namespace

RunSettings RunSettings::fromYaml(const core::Node& run) {
  using core::Range;
  RunSettings s;
  s.end_time = run.quantity("end_time", "s", s.end_time, Range::positive(),
                            "simulated time at which the run stops; a whole number of gas steps");
  s.seed = static_cast<std::uint64_t>(run.integer("seed", 1L, Range::closed(0, 9.0e15), "seed of every random stream"));
  s.series_interval =
      run.quantity("series_interval", "s", s.series_interval, Range::positive(),
                   "interval of the time series (parcels, mass in/out, collisions, energy); whole gas "
                   "steps, <= end_time");
  s.sample_interval =
      run.quantity("sample_interval", "s", s.sample_interval, Range::positive(),
                   "interval of the field frames (concentration, velocities, pressure, ...); whole gas "
                   "steps, <= end_time");
  s.parcel_snapshot_interval =
      run.quantity("parcel_snapshot_interval", "s", 0.0, Range::nonNegative(),
                   "interval of parcel snapshots (0: none); whole gas steps, <= end_time");
  s.checkpoint_interval = run.quantity(
      "checkpoint_interval", "s", 0.0, Range::nonNegative(),
      "interval of checkpoints (0: none besides the final one, which is always written); whole gas steps");
  s.threads = static_cast<int>(run.integer("threads", 0L, Range::closed(0, 1024), "OpenMP threads (0: all cores)"));
  s.post = run.flag("post", true, "run the post-processing when the run ends");
  if (s.sample_interval < s.series_interval) {
    run.fail("sample_interval", "must not be shorter than run.series_interval");
  }
  checkIntervalsWithinRun(run, s);
  return s;
}

}  // namespace riser::app
