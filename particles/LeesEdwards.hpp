#pragma once
/// \file Lees-Edwards boundaries (Lees & Edwards 1972, J. Phys. C 5:1921): the sliding-brick
/// images of a box periodic in x and y that is sheared at the rate gamma = du_x/dy. The image
/// box above (below) moves at +gamma L_y (-gamma L_y) in x and is displaced by +delta (-delta),
/// delta(t) = gamma L_y t mod L_x, so that the images carry the linear profile
///   u_x(y) = gamma (y - L_y/2)                                              (LE1)
/// continuously across the y faces. Only geometry lives here (what a crossing does to a
/// position and a velocity, the separation of two points across the shear boundary): the DSMC
/// step (dsmc/DsmcStep) and, later, DEM use it. SI throughout.

#include <cstddef>
#include <cstdint>
#include <span>

namespace riser::particles {

/// What crossing the y faces did in one wrap(): counts of parcels that left through the top
/// (y >= L_y) and through the bottom (y < 0).
struct LeesEdwardsCrossings {
  std::uint64_t up = 0, down = 0;
};

/// The image of a partner across the shear boundary: add these to its position and x-velocity.
struct LeesEdwardsImage {
  double dx = 0.0, dy = 0.0, du = 0.0;
};

class LeesEdwards {
 public:
  /// A box of width L_x and height L_y sheared at `shear_rate` (1/s), image offset 0 at t = 0.
  LeesEdwards(double shear_rate, double width, double height);

  double shearRate() const { return m_rate; }
  double width() const { return m_width; }
  double height() const { return m_height; }
  /// (LE1): the streaming velocity at height y, m/s.
  double meanVelocity(double y) const { return m_rate * (y - 0.5 * m_height); }
  /// gamma L_y: the x-velocity of the image above relative to the box, m/s.
  double imageVelocity() const { return m_rate * m_height; }
  /// delta in [0, L_x): the x displacement of the image above, m.
  double offset() const { return m_offset; }
  /// delta += gamma L_y dt (mod L_x): the images at the end of a step of dt.
  void advance(double dt);
  /// Continues a run with its offset (checkpoint); must be in [0, L_x).
  void setOffset(double offset);

  /// Maps every parcel that left through a y face back into the box as the image that
  /// entered through the other face: y -/+ L_y, x -/+ delta (then mod L_x), u -/+ gamma L_y
  /// (top/bottom). The peculiar velocity u - u_x(y) is unchanged by the map (LE2, docs/dsmc.md).
  /// Positions must be at most one period outside; x is wrapped into [0, L_x) for those moved.
  LeesEdwardsCrossings wrap(std::span<double> x, std::span<double> y, std::span<double> u) const;

  /// u -= u_x(y) for every parcel (lab to peculiar velocities) and back.
  void toPeculiar(std::span<const double> y, std::span<double> u) const;
  void toLab(std::span<const double> y, std::span<double> u) const;

  /// Image of a point b nearest to a point a across the y faces (minimum image in y, with
  /// the x shift and velocity of that image); in-box pairs get {0, 0, 0}. The x separation
  /// still needs the plain periodic minimum image in x afterwards.
  LeesEdwardsImage nearestImage(double y_a, double y_b) const;

 private:
  double m_rate, m_width, m_height;
  double m_offset = 0.0;
};

}  // namespace riser::particles
