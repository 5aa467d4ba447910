#pragma once
/// \file Checks across the sections of a case. Each key is checked against its own range when
/// it is read; these checks compare keys of different sections, after all are read: output
/// intervals against the gas step, every configured gas velocity against the Mach number and
/// the Courant number the gas model takes (gas/FlowLimits.hpp), parcel velocities against the
/// particle step, parcel counts against memory, and profile heights against the domain.
/// Each failure is a ConfigError naming the key, its line and what is allowed.

namespace riser::app {

struct Case;

/// Throws core::ConfigError for the first check `c` fails.
void checkAcrossSections(const Case& c);

}  // namespace riser::app
