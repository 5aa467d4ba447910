// What the checksums of a checkpoint cost (issue #24): writing and reading the arrays of a
// base-case-size checkpoint (5.8e5 parcels, 1.86e6 bonds, the 40 x 150 grid; the sweep's
// checkpoints at 10 s) as riser writes them, chunked with a Fletcher32 checksum in the 1.10
// format (h5::writeArray, h5::Mode::Create), against the same arrays contiguous and
// unchecked, as they were written before.
//   bench_checkpoint --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/Hdf5.hpp"

namespace {
namespace h5 = riser::core::h5;

constexpr hsize_t PARCELS = 580000, BONDS = 1860000, CELLS = 40 * 150;
const char* const PARCEL_COLUMNS[] = {"x", "y", "u", "v", "w", "diameter", "density", "weight"};

struct Arrays {
  std::vector<double> parcel_column = std::vector<double>(PARCELS, 1.25e-3);
  std::vector<std::int64_t> ids = std::vector<std::int64_t>(PARCELS, 7);
  std::vector<std::int64_t> bond_ends = std::vector<std::int64_t>(BONDS, 11);
  std::vector<double> cell_values = std::vector<double>(CELLS, 0.5);
};

/// Before issue #24: HDF5's default format and contiguous arrays, nothing checked.
void writeUnchecked(hid_t file, const std::string& name, const void* data, hid_t type, hsize_t n) {
  const h5::Handle space(H5Screate_simple(1, &n, nullptr));
  const h5::Handle set(H5Dcreate2(file, name.c_str(), type, space.id(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  H5Dwrite(set.id(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
}

void writeCheckpoint(const std::string& path, const Arrays& a, bool checked) {
  if (checked) {
    h5::File f(path, h5::Mode::Create);
    for (const char* c : PARCEL_COLUMNS) h5::writeArray(f.id(), c, a.parcel_column, {PARCELS}, "1");
    h5::writeArray(f.id(), "id", a.ids, {PARCELS}, "1");
    for (const char* b : {"a", "b"}) h5::writeArray(f.id(), b, a.bond_ends, {BONDS}, "1");
    for (const char* g : {"u", "v", "p", "collisions", "agglomerating", "parcel_steps"})
      h5::writeArray(f.id(), std::string("cell_") + g, a.cell_values, {CELLS}, "1");
    f.close();
    return;
  }
  const h5::Handle f(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
  for (const char* c : PARCEL_COLUMNS) writeUnchecked(f.id(), c, a.parcel_column.data(), H5T_NATIVE_DOUBLE, PARCELS);
  writeUnchecked(f.id(), "id", a.ids.data(), H5T_NATIVE_INT64, PARCELS);
  for (const char* b : {"a", "b"}) writeUnchecked(f.id(), b, a.bond_ends.data(), H5T_NATIVE_INT64, BONDS);
  for (const char* g : {"u", "v", "p", "collisions", "agglomerating", "parcel_steps"})
    writeUnchecked(f.id(), std::string("cell_") + g, a.cell_values.data(), H5T_NATIVE_DOUBLE, CELLS);
}

/// Every array read back (a restart reads them all), verifying the checksums where there are.
double readCheckpoint(const std::string& path) {
  h5::File f(path, h5::Mode::Read);
  double sum = 0.0;
  for (const auto& name : h5::members(f.id(), "/")) sum += h5::readArray(f.id(), name).data.back();
  return sum;
}

std::string scratch() { return (std::filesystem::temp_directory_path() / "riser_bench_checkpoint.h5").string(); }

void BM_WriteCheckpoint(benchmark::State& state) {
  const Arrays arrays;
  const bool checked = state.range(0) == 1;
  for (auto _ : state) writeCheckpoint(scratch(), arrays, checked);
  state.counters["MB"] = static_cast<double>(std::filesystem::file_size(scratch())) / 1e6;
  state.SetLabel(checked ? "Fletcher32, 1.10 format" : "contiguous, unchecked");
}

void BM_ReadCheckpoint(benchmark::State& state) {
  const bool checked = state.range(0) == 1;
  writeCheckpoint(scratch(), Arrays{}, checked);
  for (auto _ : state) benchmark::DoNotOptimize(readCheckpoint(scratch()));
  state.SetLabel(checked ? "Fletcher32, 1.10 format" : "contiguous, unchecked");
}

}  // namespace

BENCHMARK(BM_WriteCheckpoint)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ReadCheckpoint)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
