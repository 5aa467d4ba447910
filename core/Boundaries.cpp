#include "core/Boundaries.hpp"

#include <string>

namespace riser::core {
namespace {

Boundary readSide(const Node& side, const std::string& default_type, bool lateral) {
  const std::vector<std::string> allowed = lateral ? std::vector<std::string>{"wall", "periodic"}
                                                   : std::vector<std::string>{"wall", "periodic", "inlet", "outlet"};
  const std::string type = side.choice("type", allowed, default_type, "kind of boundary");
  Boundary b;
  if (type == "wall") {
    b.kind = BoundaryKind::Wall;
    b.slip = side.flag("slip", false, "free-slip gas wall instead of no-slip");
    b.wall_velocity = side.quantity(
        "velocity", "m/s", 0.0, {},
        "tangential wall velocity (moving lid); Mach <= 0.3 and gas CFL <= 0.7 (docs/gas.md, Limits)");
  } else if (type == "periodic") {
    b.kind = BoundaryKind::Periodic;
  } else if (type == "inlet") {
    b.kind = BoundaryKind::Inlet;
    b.gas_velocity =
        side.quantity("gas_velocity", "m/s", Range::nonNegative(),
                      "superficial gas velocity entering (interstitial = this / porosity); Mach <= 0.3 and "
                      "gas CFL <= 0.7 (docs/gas.md, Limits)");
    b.profile =
        side.choice("profile", {"uniform", "parabolic"}, "uniform",
                    "inlet velocity across the side: uniform, or parabolic between the left and right "
                    "walls (developed channel flow, peak 1.5 gas_velocity; Schaefer & Turek 1996)") ==
                "parabolic"
            ? InletProfile::Parabolic
            : InletProfile::Uniform;
  } else {
    b.kind = BoundaryKind::Outlet;
    b.pressure = side.quantity("pressure", "Pa", 0.0, {}, "static outlet pressure (gauge)");
  }
  return b;
}

}  // namespace

Boundaries Boundaries::fromYaml(const Node& node) {
  Boundaries b;
  b.left = readSide(node.child("left"), "wall", true);
  b.right = readSide(node.child("right"), "wall", true);
  b.bottom = readSide(node.child("bottom"), "inlet", false);
  b.top = readSide(node.child("top"), "outlet", false);
  // The gas is depth-averaged: only the particles meet the front and back faces.
  b.front_back.kind = node.child("front_back").choice("type", {"wall", "periodic"}, "wall",
                                                      "the faces z = 0 and z = depth, for particles only (the gas "
                                                      "is depth-averaged): walls (wall restitution) or periodic") ==
                              "periodic"
                          ? BoundaryKind::Periodic
                          : BoundaryKind::Wall;
  if ((b.left.kind == BoundaryKind::Periodic) != (b.right.kind == BoundaryKind::Periodic)) {
    node.child(b.left.kind == BoundaryKind::Periodic ? "left" : "right")
        .fail("type", "periodic sides come in pairs: set both left and right to periodic");
  }
  if ((b.bottom.kind == BoundaryKind::Periodic) != (b.top.kind == BoundaryKind::Periodic)) {
    node.child(b.bottom.kind == BoundaryKind::Periodic ? "bottom" : "top")
        .fail("type", "periodic sides come in pairs: set both bottom and top to periodic");
  }
  // The parabola is the developed flow between two walls: it vanishes at both sides.
  if (b.bottom.kind == BoundaryKind::Inlet && b.bottom.profile == InletProfile::Parabolic &&
      (b.left.kind != BoundaryKind::Wall || b.left.slip || b.right.slip)) {
    node.child("bottom").fail("profile",
                              "a parabolic inlet is the developed flow between two no-slip walls: set "
                              "left and right to {type: wall} without slip");
  }
  if (b.top.kind == BoundaryKind::Inlet) node.child("top").fail("type", "the inlet is at the bottom (gas flows up, +y)");
  if (b.bottom.kind == BoundaryKind::Outlet) node.child("bottom").fail("type", "the outlet is at the top (gas flows up, +y)");
  return b;
}

double Boundary::inletVelocity(double x0, double x1, double width) const {
  if (profile == InletProfile::Uniform) return gas_velocity;
  // Schaefer & Turek (1996), inflow U(0, y) = 4 U_m y (H - y) / H^2 with the mean 2 U_m / 3:
  // v(x) = 6 U x (W - x) / W^2, averaged over the face: the antiderivative is
  // 6 U (W x^2 / 2 - x^3 / 3) / W^2.
  const auto antiderivative = [&](double x) {
    return 6.0 * gas_velocity * (0.5 * width * x * x - x * x * x / 3.0) / (width * width);
  };
  return (antiderivative(x1) - antiderivative(x0)) / (x1 - x0);
}

double Boundary::peakInletVelocity() const {
  return profile == InletProfile::Parabolic ? 1.5 * gas_velocity : gas_velocity;
}

Boundaries Boundaries::periodicBox() {
  Boundaries b;
  b.left.kind = b.right.kind = b.bottom.kind = b.top.kind = b.front_back.kind = BoundaryKind::Periodic;
  return b;
}

}  // namespace riser::core
