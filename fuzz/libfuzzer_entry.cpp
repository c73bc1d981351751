// The libFuzzer entry point of one target; FPX_FUZZ_RUN names its function.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fpx::fuzz::FPX_FUZZ_RUN(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
