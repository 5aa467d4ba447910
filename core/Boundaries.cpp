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
  if (b.top.kind == BoundaryKind::Inlet) node.child("top").fail("type", "the inlet is at the bottom (gas flows up, +y)");
  if (b.bottom.kind == BoundaryKind::Outlet) node.child("bottom").fail("type", "the outlet is at the top (gas flows up, +y)");
  return b;
}

Boundaries Boundaries::periodicBox() {
  Boundaries b;
  b.left.kind = b.right.kind = b.bottom.kind = b.top.kind = b.front_back.kind = BoundaryKind::Periodic;
  return b;
}

}  // namespace riser::core
