#pragma once
/// \file Progress of a long run: simulated time, steps per second, parcels and ETA.
/// On a terminal the line is updated in place; otherwise (logs, CI, batch jobs) a plain
/// line is printed every `log_interval` wall seconds.

#include <chrono>
#include <cstdio>
#include <string>

namespace riser::core {

class Progress {
 public:
  /// `stream` receives the line; `end_time` is the simulated time at which the run ends.
  Progress(std::FILE* stream, double start_time, double end_time, double log_interval_s = 30.0);

  /// Reports the state after `steps` steps; cheap to call every step (prints rarely).
  void update(double time, long steps, long parcels);
  /// Ends the in-place line (prints a newline on a terminal).
  void done();

  /// The line that would be printed now (for tests and logs).
  std::string line(double time, long steps, long parcels) const;

 private:
  using Clock = std::chrono::steady_clock;
  std::FILE* m_stream;
  bool m_terminal;
  double m_start_time, m_end_time, m_log_interval;
  Clock::time_point m_wall_start, m_last_print;
  long m_start_steps = -1;
  bool m_printed = false;
};

}  // namespace riser::core
