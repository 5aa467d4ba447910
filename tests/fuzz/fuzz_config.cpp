// libFuzzer target: one input is a configuration with optional --set lines, loaded as
// `riser config` loads it (FuzzInputs.hpp).
#include <spdlog/spdlog.h>

#include <cstddef>
#include <cstdint>

#include "FuzzInputs.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  spdlog::set_level(spdlog::level::off);  // the modules' notices would flood the fuzzer's output
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  riser::fuzz::loadConfig({reinterpret_cast<const char*>(data), size});
  return 0;
}
