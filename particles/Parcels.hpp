#pragma once
/// \file Parcels in structure-of-arrays storage, sorted by cell (CONVENTIONS.md, pattern 6).
///
/// One std::vector per field. After sortByBin() the parcels of DSMC bin b (a sub-cell of a
/// gas cell, see Binning) are the contiguous range [binStart(b), binStart(b + 1)), and
/// since the bins of one gas cell are numbered consecutively, the parcels of gas cell c are
/// [cellStart(c), cellStart(c) + cellCount(c)). Sorting is a stable counting sort that
/// allocates nothing once the scratch buffers have grown to the largest population.
///
/// Positions have three components: x (lateral), y (vertical) and z (across the slab depth,
/// 0 .. grid.depth), and so do velocities: u, v and w. The gas is 2D and depth-averaged: w
/// feels no gas velocity and no body force, only the drag that relaxes it to 0. In a slab
/// of one layer (depth <= d, seed 000's pseudo-3D monolayer) every z is the mid-plane and
/// never moves, but w still takes part in collisions, so that they are true 3D hard-sphere
/// events as kinetic theory (seed 000 Eq. 19) assumes (docs/dsmc.md, "Slab depth").

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <span>
#include <utility>
#include <vector>

#include <hdf5.h>

#include "core/Grid.hpp"
#include "core/Simd.hpp"

namespace riser::particles {

/// How gas cells are split into DSMC sub-cells:
/// bin = cell * (sx * sy * sz) + si + sx * sj + sx * sy * sk, sk the layer across the depth.
struct Binning {
  const core::Grid* grid = nullptr;
  int sx = 1;  ///< sub-cells across a gas cell
  int sy = 1;  ///< sub-cells along a gas cell
  int sz = 1;  ///< sub-cells across the slab depth (1: z plays no part in the bin)

  int subcellsPerCell() const { return sx * sy * sz; }
  std::size_t bins() const { return grid->cells() * static_cast<std::size_t>(subcellsPerCell()); }
  /// Bin of a position inside the domain (clamped to the last cell/sub-cell at the far edges).
  std::uint32_t binOf(double x, double y, double z) const {
    // Sub-cells per metre, then one product per coordinate (no division in per-parcel loops).
    const double fx = x * (sx / grid->dx), fy = y * (sy / grid->dy), fz = z * (sz / grid->depth);
    int gi = static_cast<int>(fx), gj = static_cast<int>(fy), sk = static_cast<int>(fz);
    gi = gi < 0 ? 0 : (gi >= grid->nx * sx ? grid->nx * sx - 1 : gi);
    gj = gj < 0 ? 0 : (gj >= grid->ny * sy ? grid->ny * sy - 1 : gj);
    sk = sk < 0 ? 0 : (sk >= sz ? sz - 1 : sk);
    const int i = gi / sx, j = gj / sy;
    const int si = gi - i * sx, sj = gj - j * sy;
    return static_cast<std::uint32_t>(grid->index(i, j) * static_cast<std::size_t>(subcellsPerCell()) +
                                      static_cast<std::size_t>(si + sx * sj + sx * sy * sk));
  }
  /// Volume of one sub-cell, m^3.
  double subcellVolume() const { return grid->cellVolume() / subcellsPerCell(); }
};

/// Binning::binOf without its integer divisions, for per-parcel loops: with gi, gj the
/// global sub-cell column and row and sk the layer (same floating-point expression and
/// clamps as binOf, so the same bin), bin = tx[gi] + ty[gj] + tz[sk] with tx = i S + si,
/// ty = nx j S + sx sj and tz = sx sy sk (S sub-cells per cell), tabulated by bind().
/// With one layer z is not read. Allocates only when the grid grows.
class BinLocator {
 public:
  void bind(const Binning& binning);
  std::uint32_t operator()(double x, double y, double z) const {
    const std::uint32_t b = lookup(x, y, m_per_x, m_per_y, m_cols - 1, m_rows - 1, m_tx.data(), m_ty.data());
    return m_layers == 1 ? b : b + layer(z, m_per_z, m_layers - 1, m_tz.data());
  }
  /// bins[k] = (*this)(x[k], y[k], z[k]) for k < n, in loops that vectorise (table gathers).
  void locate(const double* x, const double* y, const double* z, std::size_t n, std::uint32_t* bins) const;

 private:
  /// The one formula: column and row as Binning::binOf forms them, clamped, then the tables.
  static std::uint32_t lookup(double x, double y, double per_x, double per_y, int last_col, int last_row,
                              const std::uint32_t* tx, const std::uint32_t* ty) {
    const int gi = static_cast<int>(x * per_x), gj = static_cast<int>(y * per_y);
    return tx[std::min(std::max(gi, 0), last_col)] + ty[std::min(std::max(gj, 0), last_row)];
  }
  /// The layer's offset, as Binning::binOf forms sk.
  static std::uint32_t layer(double z, double per_z, int last_layer, const std::uint32_t* tz) {
    return tz[std::min(std::max(static_cast<int>(z * per_z), 0), last_layer)];
  }

  std::vector<std::uint32_t> m_tx, m_ty, m_tz;  ///< bin offsets per sub-cell column / row / layer
  double m_per_x = 1.0, m_per_y = 1.0, m_per_z = 1.0;  ///< sx / dx, sy / dy, sz / depth, as binOf forms them
  int m_cols = 1, m_rows = 1, m_layers = 1;
};

/// Stable compaction of one per-parcel array: keeps field[k] for every k >= first with
/// flags[k] == 0, in order, and shrinks it (entries before `first` are all kept). The one
/// removal order, which Parcels::removeFlagged applies to each of its fields.
template <class T>
void keepUnflagged(std::vector<T>& field, std::span<const std::uint8_t> flags, std::size_t first = 0) {
  std::size_t out = first;
  for (std::size_t k = first; k < field.size(); ++k)
    if (!flags[k]) field[out++] = field[k];
  field.resize(out);
}

/// Initial values of one parcel (named fields, no positional argument lists). z comes last
/// so that the aggregate initialisers written before the slab had a depth keep their meaning.
struct ParcelState {
  double x = 0.0, y = 0.0;           ///< m
  double u = 0.0, v = 0.0, w = 0.0;  ///< m/s
  double diameter = 0.0;             ///< m
  double density = 0.0;              ///< kg/m^3
  double weight = 1.0;               ///< real particles per parcel
  double z = 0.0;                    ///< m, across the slab depth (one layer: its mid-plane)
};

/// Structure-of-arrays parcel storage.
class Parcels {
 public:
  /// Number of parcels.
  std::size_t size() const { return m_x.size(); }
  bool empty() const { return m_x.empty(); }
  /// Reserves storage for n parcels in every field and scratch buffer.
  void reserve(std::size_t n);
  /// Appends a parcel, gives it the next id and returns its index. Invalidates the sort.
  std::size_t add(const ParcelState& p);
  /// Appends a parcel with a given id (restoring a checkpoint); ids stay unique only if
  /// the caller restores them all and then setNextId().
  std::size_t addWithId(const ParcelState& p, std::uint64_t id);
  /// Sets the id the next add() gives (restoring a checkpoint).
  void setNextId(std::uint64_t id) { m_next_id = id; }
  /// Checkpoint: every field in storage order and the next id, into `group`.
  void save(hid_t group) const;
  /// Replaces the parcels with those save() wrote (same storage order and ids). A checkpoint
  /// written before parcels had a z (always a single layer) puts every parcel at `plane_z`.
  void restore(hid_t group, double plane_z);
  /// Removes every parcel whose flag is non-zero, keeping the order of the rest (stable
  /// compaction, so results do not depend on how removal was scheduled). `side_fields` are
  /// a client's own per-parcel arrays (one value per parcel, in storage order: the DEM's
  /// angular velocities and held forces), compacted with the parcels so they stay aligned.
  std::size_t removeFlagged(std::span<const std::uint8_t> flags,
                            std::initializer_list<std::vector<double>*> side_fields = {});
  void clear();

  // Field access (CONVENTIONS.md: accessors named after fields).
  std::span<double> x() { return m_x; }
  std::span<double> y() { return m_y; }
  std::span<double> z() { return m_z; }
  std::span<double> u() { return m_u; }
  std::span<double> v() { return m_v; }
  std::span<double> w() { return m_w; }
  std::span<std::uint64_t> id() { return m_id; }
  std::span<const double> x() const { return m_x; }
  std::span<const double> y() const { return m_y; }
  std::span<const double> z() const { return m_z; }
  std::span<const double> u() const { return m_u; }
  std::span<const double> v() const { return m_v; }
  std::span<const double> w() const { return m_w; }
  std::span<const double> diameter() const { return m_diameter; }
  std::span<const double> density() const { return m_density; }
  std::span<const double> weight() const { return m_weight; }
  std::span<const std::uint64_t> id() const { return m_id; }
  /// Per-parcel tags: a 32-bit value that moves with its parcel through sorts and removals,
  /// for a client's cache (the bond tracker's slot of the parcel). Off (empty) until
  /// keepTags(); a parcel added after that starts with NO_TAG.
  static constexpr std::uint32_t NO_TAG = ~std::uint32_t{0};
  void keepTags();
  std::span<std::uint32_t> tags() { return m_tag; }
  /// True only if every parcel has the same diameter, density and weight (a monodisperse
  /// phase; removing the odd parcels out does not set it again until the phase is empty).
  /// These three fields are set only by add(), so the flag cannot go stale; the sort does
  /// not move them while it holds.
  bool uniformProperties() const { return m_uniform; }
  /// True only if every parcel stands for the same number of real particles (as above, the
  /// flag is set again only when the phase is empty). DSMC collisions need it (CollisionOperator).
  bool uniformWeight() const { return m_uniform_weight; }

  /// Stable counting sort by bin (positions must lie inside the domain). Threads share the
  /// histogram and the gather; the result is the serial stable order for any thread count.
  void sortByBin(const Binning& binning);
  /// True after sortByBin() until the next add/remove.
  bool sorted() const { return m_sorted; }
  /// First parcel of bin b; binStart(bins()) == size().
  std::size_t binStart(std::size_t b) const { return m_bin_start[b]; }
  /// Range [cellStart(c), cellStart(c) + cellCount(c)) of gas cell c.
  std::size_t cellStart(std::size_t c) const { return m_bin_start[c * m_subcells]; }
  std::size_t cellCount(std::size_t c) const { return m_bin_start[(c + 1) * m_subcells] - cellStart(c); }
  /// Gas cell of parcel k (valid while sorted).
  std::size_t cellOf(std::size_t k) const { return m_bin[k] / m_subcells; }
  /// Bin (DSMC sub-cell) of parcel k (valid while sorted).
  std::size_t binOf(std::size_t k) const { return m_bin[k]; }
  /// Cells [first, last) of part `part` of `parts` contiguous ranges holding nearly equal
  /// numbers of parcels (sorted parcels; part = thread). Per-cell loops use this split
  /// rather than a dynamic schedule, so that a thread works on the same parcels in every
  /// stage, and on those the per-parcel static loops give it: the two cores here have
  /// separate caches, and a cache line written by one and read by the other costs a transfer.
  std::pair<std::size_t, std::size_t> cellRange(int part, int parts) const {
    return {firstCellOf(part, parts), firstCellOf(part + 1, parts)};
  }
  /// The next id add() will give (ids are never reused).
  std::uint64_t nextId() const { return m_next_id; }

 private:
  template <class T>
  void gather(std::vector<T>& field, std::vector<T>& scratch);
  /// First cell whose parcels start at or after parcel size() * part / parts.
  std::size_t firstCellOf(int part, int parts) const;

  std::vector<double> m_x, m_y, m_z, m_u, m_v, m_w, m_diameter, m_density, m_weight;
  std::vector<std::uint64_t> m_id;
  std::vector<std::uint32_t> m_bin;
  // Sort scratch: permutation, per-thread histograms, one buffer per field type.
  std::vector<std::uint32_t> m_perm, m_bin_scratch;
  std::vector<std::size_t> m_bin_start, m_thread_offsets;
  std::vector<double> m_scratch, m_scratch_y;
  BinLocator m_locate;
  std::vector<std::uint8_t> m_chunk_sorted;  ///< per thread: its chunk was already in bin order
  std::vector<std::uint64_t> m_id_scratch;
  std::vector<std::uint32_t> m_tag, m_tag_scratch;
  bool m_tagged = false;
  std::size_t m_subcells = 1;
  std::uint64_t m_next_id = 0;
  bool m_sorted = false;
  bool m_uniform = true;
  bool m_uniform_weight = true;
};

}  // namespace riser::particles
