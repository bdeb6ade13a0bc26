// libFuzzer target: the config reader (kernel/fuzz/README.md).
#include "harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  shearcell::fuzz::config_one(data, size);
  return 0;
}
