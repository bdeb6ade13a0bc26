// Every input the fuzzers of kernel/fuzz ever crashed on (kernel/tests/fuzz_regressions/<target>/),
// replayed through the same harness in the ordinary build: each must now be accepted or refused
// cleanly. The harness's own seed inputs must be accepted.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "files.hpp"
#include "../fuzz/harness.hpp"
#include "io/config.hpp"
#include "io/json_reader.hpp"
#include "run/simulation.hpp"

using namespace shearcell::testing;
namespace fs = std::filesystem;

namespace {

template <class F>
int replay(const char* target, F&& one) {
  const fs::path dir = fs::path(SHEARCELL_SOURCE_DIR) / "kernel/tests/fuzz_regressions" / target;
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (!e.is_regular_file() || e.path().filename() == "README.md") continue;
    const std::string bytes = slurp(e.path());
    EXPECT_NO_THROW(one(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size())) << e.path();
    ++n;
  }
  return n;
}

}  // namespace

TEST(FuzzRegressions, ConfigInputs) {
  const int n = replay("config", shearcell::fuzz::config_one);
  std::cout << n << " config regression inputs\n";
  for (const char* f : {"examples/couette.json", "examples/two_disks.json"}) {
    const std::string text = slurp(fs::path(SHEARCELL_SOURCE_DIR) / f);
    EXPECT_NO_THROW(shearcell::parse_config(shearcell::parse_json_text(text, f))) << f;
    EXPECT_NO_THROW(shearcell::fuzz::config_one(reinterpret_cast<const std::uint8_t*>(text.data()), text.size())) << f;
  }
}

TEST(FuzzRegressions, CheckpointInputs) {
  const int n = replay("checkpoint", shearcell::fuzz::checkpoint_one);
  std::cout << n << " checkpoint regression inputs\n";
  const std::string seed = shearcell::fuzz::checkpoint_seed();
  ASSERT_GT(seed.size(), 1000u);
  EXPECT_NO_THROW(shearcell::fuzz::checkpoint_one(reinterpret_cast<const std::uint8_t*>(seed.data()), seed.size()));
}
