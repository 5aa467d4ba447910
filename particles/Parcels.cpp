#include "particles/Parcels.hpp"

#include <omp.h>

#include <algorithm>
#include <ranges>
#include <stdexcept>
#include <tuple>

#include "core/Hdf5.hpp"

namespace riser::particles {

void BinLocator::bind(const Binning& binning) {
  const core::Grid& grid = *binning.grid;
  const int sx = binning.sx, sy = binning.sy, sz = binning.sz;
  const auto per_cell = static_cast<std::uint32_t>(binning.subcellsPerCell());
  m_cols = grid.nx * sx;
  m_rows = grid.ny * sy;
  m_layers = sz;
  m_per_x = sx / grid.dx;
  m_per_y = sy / grid.dy;
  m_per_z = sz / grid.depth;
  m_tx.resize(static_cast<std::size_t>(m_cols));
  m_ty.resize(static_cast<std::size_t>(m_rows));
  m_tz.resize(static_cast<std::size_t>(m_layers));
  for (int sk = 0; sk < m_layers; ++sk)
    m_tz[static_cast<std::size_t>(sk)] = static_cast<std::uint32_t>(sx * sy * sk);
  for (int gi = 0; gi < m_cols; ++gi)
    m_tx[static_cast<std::size_t>(gi)] =
        static_cast<std::uint32_t>(gi / sx) * per_cell + static_cast<std::uint32_t>(gi % sx);
  for (int gj = 0; gj < m_rows; ++gj)
    m_ty[static_cast<std::size_t>(gj)] =
        static_cast<std::uint32_t>(grid.nx) * static_cast<std::uint32_t>(gj / sy) * per_cell +
        static_cast<std::uint32_t>(sx) * static_cast<std::uint32_t>(gj % sy);
}

RISER_SIMD_CLONES_WIDE void BinLocator::locate(const double* __restrict x, const double* __restrict y,
                                               const double* __restrict z, std::size_t n,
                                               std::uint32_t* __restrict bins) const {
  const double per_x = m_per_x, per_y = m_per_y, per_z = m_per_z;
  const int last_col = m_cols - 1, last_row = m_rows - 1, last_layer = m_layers - 1;
  const std::uint32_t* __restrict tx = m_tx.data();
  const std::uint32_t* __restrict ty = m_ty.data();
  const std::uint32_t* __restrict tz = m_tz.data();
  if (m_layers == 1) {  // one layer: z is not read (the planar loop, unchanged)
#pragma omp simd
    for (std::size_t k = 0; k < n; ++k) bins[k] = lookup(x[k], y[k], per_x, per_y, last_col, last_row, tx, ty);
    return;
  }
#pragma omp simd
  for (std::size_t k = 0; k < n; ++k)
    bins[k] = lookup(x[k], y[k], per_x, per_y, last_col, last_row, tx, ty) + layer(z[k], per_z, last_layer, tz);
}

void Parcels::reserve(std::size_t n) {
  for (auto* f : {&m_x, &m_y, &m_z, &m_u, &m_v, &m_w, &m_diameter, &m_density, &m_weight}) f->reserve(n);
  m_id.reserve(n);
  m_bin.reserve(n);
  m_perm.reserve(n);
  m_bin_scratch.reserve(n);
  m_scratch.reserve(n);
  m_scratch_y.reserve(n);
  m_id_scratch.reserve(n);
  if (m_tagged) {
    m_tag.reserve(n);
    m_tag_scratch.reserve(n);
  }
}

void Parcels::keepTags() {
  if (m_tagged) return;
  m_tagged = true;
  m_tag.assign(size(), NO_TAG);
}

std::size_t Parcels::add(const ParcelState& p) {
  m_uniform_weight = m_x.empty() || (m_uniform_weight && p.weight == m_weight[0]);
  m_uniform = m_uniform_weight && (m_x.empty() || (m_uniform && p.diameter == m_diameter[0] && p.density == m_density[0]));
  m_x.push_back(p.x);
  m_y.push_back(p.y);
  m_z.push_back(p.z);
  m_u.push_back(p.u);
  m_v.push_back(p.v);
  m_w.push_back(p.w);
  m_diameter.push_back(p.diameter);
  m_density.push_back(p.density);
  m_weight.push_back(p.weight);
  m_id.push_back(m_next_id++);
  m_bin.push_back(0);
  if (m_tagged) m_tag.push_back(NO_TAG);
  m_sorted = false;
  return m_x.size() - 1;
}

std::size_t Parcels::addWithId(const ParcelState& p, std::uint64_t id) {
  const std::uint64_t next = m_next_id;
  const std::size_t k = add(p);
  m_id[k] = id;
  m_next_id = next;
  return k;
}

std::size_t Parcels::removeFlagged(std::span<const std::uint8_t> flags,
                                   std::initializer_list<std::vector<double>*> side_fields) {
  if (flags.size() != size()) throw std::invalid_argument("Parcels::removeFlagged: one flag per parcel");
  for (const std::vector<double>* f : side_fields)
    if (f->size() != size()) throw std::invalid_argument("Parcels::removeFlagged: one side value per parcel");
  // Parcels before the first flagged one stay where they are: nothing to move (most steps).
  const std::size_t first = static_cast<std::size_t>(
      std::ranges::find_if(flags, [](std::uint8_t f) { return f != 0; }) - flags.begin());
  if (first == size()) return 0;
  const std::size_t before = size();
  for (auto* f : {&m_x, &m_y, &m_z, &m_u, &m_v, &m_w, &m_diameter, &m_density, &m_weight})
    keepUnflagged(*f, flags, first);
  for (std::vector<double>* f : side_fields) keepUnflagged(*f, flags, first);
  keepUnflagged(m_id, flags, first);
  keepUnflagged(m_bin, flags, first);
  if (m_tagged) keepUnflagged(m_tag, flags, first);
  if (empty()) m_uniform = m_uniform_weight = true;
  m_sorted = false;
  return before - size();
}

void Parcels::clear() {
  for (auto* f : {&m_x, &m_y, &m_z, &m_u, &m_v, &m_w, &m_diameter, &m_density, &m_weight}) f->clear();
  m_id.clear();
  m_bin.clear();
  m_tag.clear();
  m_sorted = false;
  m_uniform = m_uniform_weight = true;
}

std::size_t Parcels::firstCellOf(int part, int parts) const {
  const std::size_t n_cells = (m_bin_start.size() - 1) / m_subcells;
  if (part >= parts) return n_cells;
  const std::size_t target = size() * static_cast<std::size_t>(part) / static_cast<std::size_t>(parts);
  // cellStart is non-decreasing in c: binary search for the first c with cellStart(c) >= target
  // (written out: clang 14, of the sanitizer build, rejects libstdc++ 12's ranges::iota_view).
  std::size_t lo = 0, hi = n_cells;
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (cellStart(mid) < target)
      lo = mid + 1;
    else
      hi = mid;
  }
  return lo;
}

template <class T>
void Parcels::gather(std::vector<T>& field, std::vector<T>& scratch) {
  // Called inside the parallel region of sortByBin: each thread copies its static share.
  const std::size_t n = field.size();
  const std::uint32_t* perm = m_perm.data();
  const T* src = field.data();
  T* dst = scratch.data();
#pragma omp for schedule(static) nowait
  for (std::size_t k = 0; k < n; ++k) dst[k] = src[perm[k]];
}

void Parcels::sortByBin(const Binning& binning) {
  const std::size_t n = size();
  const std::size_t n_bins = binning.bins();
  m_subcells = static_cast<std::size_t>(binning.subcellsPerCell());
  const int n_threads = omp_get_max_threads();
  m_bin_start.resize(n_bins + 1);
  m_thread_offsets.resize(static_cast<std::size_t>(n_threads) * n_bins);
  m_chunk_sorted.assign(static_cast<std::size_t>(n_threads), 1);
  m_perm.resize(n);

  m_locate.bind(binning);
  const BinLocator& binOf = m_locate;

  // Pass 1 (reads x, y and, with layers, z; writes bin and per-thread histograms over contiguous chunks, and
  // whether the chunk's bins are already non-decreasing).
#pragma omp parallel num_threads(n_threads)
  {
    const int t = omp_get_thread_num();
    const std::size_t lo = n * t / n_threads, hi = n * (t + 1) / n_threads;
    std::size_t* count = m_thread_offsets.data() + static_cast<std::size_t>(t) * n_bins;
    std::fill(count, count + n_bins, std::size_t{0});
    binOf.locate(m_x.data() + lo, m_y.data() + lo, m_z.data() + lo, hi - lo, m_bin.data() + lo);
    // Counts each run of equal bins in a register (parcels are mostly still in the order of
    // the last sort): incrementing count[b] per parcel would chain through memory.
    std::uint32_t previous = 0;
    std::size_t run = 0;
    bool in_order = true;
    for (std::size_t k = lo; k < hi; ++k) {
      const std::uint32_t b = m_bin[k];
      if (b != previous) {
        count[previous] += run;
        run = 0;
        in_order = in_order && b > previous;
        previous = b;
      }
      ++run;
    }
    count[previous] += run;
    m_chunk_sorted[static_cast<std::size_t>(t)] = in_order ? 1 : 0;
  }
  // Exclusive prefix over (bin, thread): chunk t's parcels of bin b follow chunk t-1's,
  // which is exactly the serial stable order whatever the thread count.
  std::size_t running = 0;
  for (std::size_t b = 0; b < n_bins; ++b) {
    m_bin_start[b] = running;
    for (int t = 0; t < n_threads; ++t) {
      std::size_t& slot = m_thread_offsets[static_cast<std::size_t>(t) * n_bins + b];
      const std::size_t c = slot;
      slot = running;
      running += c;
    }
  }
  m_bin_start[n_bins] = running;
  m_sorted = true;
  // Already in bin order (every chunk, and across chunk joins): the stable sort is the
  // identity, so nothing moves. Common when parcels cross sub-cells rarely within a step.
  bool identity =
      std::all_of(m_chunk_sorted.begin(), m_chunk_sorted.end(), [](std::uint8_t f) { return f != 0; });
  for (int t = 1; t < n_threads && identity; ++t) {
    const std::size_t lo = n * t / n_threads;
    if (lo > 0 && lo < n && m_bin[lo - 1] > m_bin[lo]) identity = false;
  }
  if (identity) return;
  m_scratch.resize(n);  // within capacity after warm-up: no allocation
  m_scratch_y.resize(n);
  m_id_scratch.resize(n);
  m_bin_scratch.resize(n);
  if (m_tagged) m_tag_scratch.resize(n);
    // Pass 2: scatter indices (reads bin; writes perm), then every field gathered in the same
    // parallel region (one fork instead of twelve), two double buffers so that two fields
    // are in flight between barriers.
#pragma omp parallel num_threads(n_threads)
  {
    const int t = omp_get_thread_num();
    const std::size_t lo = n * t / n_threads, hi = n * (t + 1) / n_threads;
    std::size_t* offset = m_thread_offsets.data() + static_cast<std::size_t>(t) * n_bins;
    for (std::size_t k = lo; k < hi; ++k) m_perm[offset[m_bin[k]]++] = static_cast<std::uint32_t>(k);
#pragma omp barrier
    gather(m_id, m_id_scratch);
    gather(m_bin, m_bin_scratch);
    if (m_tagged) gather(m_tag, m_tag_scratch);
    // A monodisperse phase's diameter, density and weight are the same in every slot.
    std::vector<double>* fields[] = {&m_x, &m_y, &m_z, &m_u, &m_v, &m_w, &m_diameter, &m_density, &m_weight};
    const std::size_t n_fields = m_uniform ? 6 : 9;
    for (std::size_t f = 0; f < n_fields; f += 2) {
      const bool pair = f + 1 < n_fields;
      gather(*fields[f], m_scratch);
      if (pair) gather(*fields[f + 1], m_scratch_y);
#pragma omp barrier
#pragma omp single
      {
        fields[f]->swap(m_scratch);
        if (pair) fields[f + 1]->swap(m_scratch_y);
      }  // implied barrier: the swapped buffers are reused by the next pair
    }
  }
  m_id.swap(m_id_scratch);
  m_bin.swap(m_bin_scratch);
  if (m_tagged) m_tag.swap(m_tag_scratch);
}

void Parcels::save(hid_t group) const {
  for (const auto& [name, values, units] : {std::tuple{"x", x(), "m"}, {"y", y(), "m"}, {"z", z(), "m"}, {"u", u(), "m/s"},
                                            {"v", v(), "m/s"}, {"w", w(), "m/s"}, {"diameter", diameter(), "m"},
                                            {"density", density(), "kg/m^3"}, {"weight", weight(), "1"}}) {
    core::h5::writeArray(group, name, values, {values.size()}, units);
  }
  core::h5::writeCounts(group, "id", id());
  core::h5::setCount(group, "next_id", m_next_id);
}

void Parcels::restore(hid_t group, double plane_z) {
  clear();
  const auto read = [&](const char* name) { return core::h5::readArray(group, name).data; };
  const auto x = read("x"), y = read("y"), u = read("u"), v = read("v"), w = read("w");
  const auto d = read("diameter"), rho = read("density"), weight = read("weight");
  // Checkpoints of the planar code have no z: every parcel sat on the mid-plane.
  const auto z = core::h5::exists(group, "z") ? read("z") : std::vector<double>(x.size(), plane_z);
  const auto ids = core::h5::readCounts(group, "id");
  reserve(x.size());
  for (std::size_t k = 0; k < x.size(); ++k)
    addWithId({x[k], y[k], u[k], v[k], w[k], d[k], rho[k], weight[k], z[k]}, ids[k]);
  setNextId(core::h5::countAttribute(group, "next_id"));
}
}  // namespace riser::particles
