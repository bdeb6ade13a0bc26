// libFuzzer target: the checkpoint reader (kernel/fuzz/README.md). With the environment
// variable SHEARCELL_FUZZ_WRITE_SEED=FILE it writes a real checkpoint as the corpus seed and
// exits.
#include <cstdlib>
#include <fstream>

#include "harness.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (const char* f = std::getenv("SHEARCELL_FUZZ_WRITE_SEED")) {
    std::ofstream(f, std::ios::binary) << shearcell::fuzz::checkpoint_seed();
    std::exit(0);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  shearcell::fuzz::checkpoint_one(data, size);
  return 0;
}
