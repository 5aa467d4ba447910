// libFuzzer target: one input is the text of a quantity or a unit (FuzzInputs.hpp).
#include <cstddef>
#include <cstdint>

#include "FuzzInputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  riser::fuzz::parseUnits({reinterpret_cast<const char*>(data), size});
  return 0;
}
