// An interrupted run resumed from its checkpoint writes the same file, byte for byte, as a
// run that was never interrupted; and a run writes no file until it is complete.
#include <gtest/gtest.h>

#include <filesystem>

#include "files.hpp"
#include "helpers.hpp"
#include "io/config.hpp"
#include "run/simulation.hpp"
#include "run_options.hpp"

using namespace shearcell;
using namespace shearcell::testing;
namespace fs = std::filesystem;

TEST(Resume, InterruptedRunGivesTheSameFileBitForBit) {
  const fs::path dir = fs::temp_directory_path() / "shearcell_resume_test";
  fs::create_directories(dir);
  const std::string a = (dir / "straight.h5").string(), b = (dir / "resumed.h5").string();
  fs::remove(a);
  fs::remove(b);
  {
    Simulation sim(parse_config(spring_cell()));
    ASSERT_EQ(sim.run(straight_run(a)), kOk);
  }
  double stop_at = 0;
  {
    Simulation sim(parse_config(spring_cell()));
    stop_at = sim.schedule().start_of(kShear) + 0.45;  // after a checkpoint and some snapshots
    ASSERT_EQ(sim.run(stopped_at(b, stop_at)), kInterrupted);
  }
  EXPECT_FALSE(fs::exists(b)) << "an interrupted run must not leave a result file";
  EXPECT_TRUE(fs::exists(b + ".ckpt"));
  {
    Simulation sim(parse_config(spring_cell()));
    ASSERT_EQ(sim.run(resumed(b)), kOk);
  }
  const std::string fa = slurp(a), fb = slurp(b);
  ASSERT_GT(fa.size(), 10000u);
  EXPECT_TRUE(fa == fb) << "resumed file differs from the uninterrupted one";
  EXPECT_FALSE(fs::exists(b + ".ckpt"));
  fs::remove_all(dir);
}

TEST(Resume, RefusesACheckpointOfAnotherConfig) {
  const fs::path dir = fs::temp_directory_path() / "shearcell_resume_test2";
  fs::create_directories(dir);
  const std::string out = (dir / "x.h5").string();
  {
    Simulation sim(parse_config(spring_cell()));
    ASSERT_EQ(sim.run(stopped_at(out, 0.5)), kInterrupted);
  }
  nlohmann::json other = spring_cell();
  other["seed"] = 2;
  Simulation sim(parse_config(other));
  EXPECT_THROW(sim.run(resumed(out)), ConfigError);
  fs::remove_all(dir);
}
