#pragma once
/// \file What lies at each side of the domain, shared by the gas and the particle phase.
///
/// YAML:
///   boundaries:
///     left:   {type: wall}                         # wall | periodic; slip: false
///     right:  {type: wall}
///     bottom: {type: inlet, gas_velocity: 0.46 m/s} # superficial velocity (the mean over the inlet)
///             # profile: uniform | parabolic (between the left and right walls)
///     top:    {type: outlet, pressure: 0 Pa}
///     front_back: {type: wall}                     # wall | periodic: the faces z = 0, depth
/// A wall may move tangentially (`velocity`, the lid of a cavity). Periodic sides come in
/// pairs (left with right, bottom with top). The front and back faces of the slab are one
/// pair and act on particles only: the gas is depth-averaged and has no z.

#include "core/Config.hpp"

namespace riser::core {

enum class BoundaryKind { Wall, Periodic, Inlet, Outlet };

/// How the inlet's velocity varies across it (x). `gas_velocity` is always the mean.
enum class InletProfile {
  Uniform,    ///< v = U everywhere
  Parabolic,  ///< developed channel flow between the side walls: v = 6 U x (W - x) / W^2, peak 1.5 U
};

struct Boundary {
  BoundaryKind kind = BoundaryKind::Wall;
  bool slip = false;             ///< wall: free-slip instead of no-slip for the gas
  double wall_velocity = 0.0;    ///< wall: tangential velocity, m/s (moving lid)
  double gas_velocity = 0.0;     ///< inlet: mean superficial gas velocity normal to the side, m/s
  InletProfile profile = InletProfile::Uniform;  ///< inlet: variation across the side
  double pressure = 0.0;         ///< outlet: static pressure, Pa

  /// Inlet: the mean superficial velocity over the face [x0, x1] of a side of width `width`
  /// (the profile integrated over the face, so the faces carry exactly gas_velocity x width).
  double inletVelocity(double x0, double x1, double width) const;
  /// Inlet: the largest superficial velocity on the side (1.5 gas_velocity when parabolic).
  double peakInletVelocity() const;
};

struct Boundaries {
  Boundary left, right, bottom, top;
  Boundary front_back;  ///< the faces z = 0 and z = depth (particles only): wall or periodic

  bool periodicX() const { return left.kind == BoundaryKind::Periodic; }
  bool periodicY() const { return bottom.kind == BoundaryKind::Periodic; }
  bool periodicZ() const { return front_back.kind == BoundaryKind::Periodic; }

  /// Reads `boundaries:`; defaults are the riser of seed 000 (walls, bottom inlet, top outlet).
  static Boundaries fromYaml(const Node& node);
  /// All six sides periodic: the verification boxes.
  static Boundaries periodicBox();
};

}  // namespace riser::core
