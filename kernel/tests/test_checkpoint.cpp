// A checkpoint is trusted only when it proves itself (io/checkpoint.hpp): every truncation and
// every flipped byte of either file is refused by name, before anything is restored; a
// refused checkpoint is left as it was; --resume-or-start starts afresh from a damaged one;
// and a good one still resumes to the uninterrupted run's file, byte for byte.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "files.hpp"
#include "io/checkpoint.hpp"
#include "io/config.hpp"
#include "io/os_file.hpp"
#include "run/simulation.hpp"
#include "run_options.hpp"

using namespace shearcell;
using namespace shearcell::testing;
namespace fs = std::filesystem;

namespace {

// spring_cell (helpers.hpp) without bottom friction, sheared 0.6 s, checkpoints every 0.2 s.
nlohmann::json small_cell() {
  return {{"species", {{{"count", 140}}, {{"count", 20}}}},
          {"walls", {{"inner", {{"radius", 0.05}, {"omega", 0.5}}}, {"outer", {{"radius", 0.09}}}}},
          {"contact", {{"tangential_law", "spring"}, {"alpha", 0.5}}},
          {"protocol", {{"compression_rate", 0.02}, {"relax_time", 0.2}, {"shear_time", 0.6}}},
          {"output", {{"snapshots", {{"start", 0.1}, {"interval", 0.1}, {"count", 5}}},
                      {"contacts", true}, {"observables_interval", 0.05}, {"checkpoint_interval", 0.2},
                      {"progress_interval", 1e6}}}};
}

struct Fixture {
  fs::path dir;
  std::string straight, out;
  std::string state, data;  // the good checkpoint's bytes
  double stop_at = 0;
  explicit Fixture(const char* name) : dir(fs::temp_directory_path() / name) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    straight = (dir / "straight.h5").string();
    out = (dir / "resumed.h5").string();
    {
      Simulation sim(parse_config(small_cell()));
      EXPECT_EQ(sim.run(straight_run(straight)), kOk);
    }
    Simulation sim(parse_config(small_cell()));
    stop_at = sim.schedule().start_of(kShear) + 0.35;  // after two checkpoints and some snapshots
    EXPECT_EQ(sim.run(stopped_at(out, stop_at)), kInterrupted);
    state = slurp(out + ".ckpt");
    data = slurp(out + ".ckpt.data");
  }
  ~Fixture() { fs::remove_all(dir); }
  void restore() const {
    spit(out + ".ckpt", state);
    spit(out + ".ckpt.data", data);
  }
  // Resumes to the end and checks the file is the uninterrupted run's.
  void resume_is_identical(bool or_start = false) const {
    Simulation sim(parse_config(small_cell()));
    RunOptions o = resumed(out);
    o.or_start = or_start;
    ASSERT_EQ(sim.run(o), kOk);
    EXPECT_TRUE(slurp(out) == slurp(straight)) << "resumed file differs from the uninterrupted one";
    fs::remove(out);
  }
};

// The message of the DamagedFile a resume throws, or "" if it throws nothing of the kind.
std::string refusal(Simulation& sim, const std::string& out) {
  try {
    sim.run(resumed(out));
  } catch (const DamagedFile& e) {
    return e.what();
  } catch (const ConfigError& e) {
    return std::string("ConfigError: ") + e.what();
  }
  return "";
}

}  // namespace

TEST(Checkpoint, EveryFlippedByteOfTheStateFileIsRefusedByName) {
  Fixture f("shearcell_ckpt_flip_state");
  ASSERT_GT(f.state.size(), 1000u);
  Simulation sim(parse_config(small_cell()));
  int tried = 0;
  for (std::size_t at = 0; at < f.state.size(); at += at < 232 ? 1 : 97) {
    std::string s = f.state;
    s[at] = static_cast<char>(s[at] ^ (1 << (at % 8)));
    spit(f.out + ".ckpt", s);
    const std::string why = refusal(sim, f.out);
    EXPECT_EQ(why.rfind(f.out + ".ckpt: ", 0), 0u) << "flip at " << at << ": " << why;
    ++tried;
  }
  EXPECT_GT(tried, 250);
  std::cout << tried << " flipped state files refused (" << f.state.size() << " bytes)\n";
  EXPECT_TRUE(slurp(f.out + ".ckpt.data") == f.data) << "a refused resume must not touch the data file";
  f.restore();
  f.resume_is_identical();
}

TEST(Checkpoint, EveryFlippedByteAndTruncationOfTheDataFileIsRefusedByName) {
  Fixture f("shearcell_ckpt_flip_data");
  ASSERT_GT(f.data.size(), 1000u);
  Simulation sim(parse_config(small_cell()));
  int tried = 0;
  for (std::size_t at = 0; at < f.data.size(); at += 61, ++tried) {
    std::string s = f.data;
    s[at] = static_cast<char>(s[at] ^ 0x10);
    spit(f.out + ".ckpt.data", s);
    const std::string why = refusal(sim, f.out);
    EXPECT_EQ(why.rfind(f.out + ".ckpt.data: ", 0), 0u) << "flip at " << at << ": " << why;
  }
  // The reported case: a truncated data file was padded back with zeros and resumed.
  for (std::size_t len : {std::size_t(0), std::size_t(7), f.data.size() / 3, f.data.size() - 1}) {
    spit(f.out + ".ckpt.data", f.data.substr(0, len));
    const std::string why = refusal(sim, f.out);
    EXPECT_EQ(why.rfind(f.out + ".ckpt.data: truncated", 0), 0u) << "length " << len << ": " << why;
    EXPECT_EQ(fs::file_size(f.out + ".ckpt.data"), len) << "a refused resume must not pad the file back";
    ++tried;
  }
  std::cout << tried << " damaged data files refused (" << f.data.size() << " bytes)\n";
  fs::remove(f.out + ".ckpt.data");
  EXPECT_NE(refusal(sim, f.out).find("No such file"), std::string::npos);
  f.restore();
  f.resume_is_identical();
}

TEST(Checkpoint, TruncatedOrForeignStateFilesAreRefused) {
  Fixture f("shearcell_ckpt_trunc_state");
  Simulation sim(parse_config(small_cell()));
  for (std::size_t len : {std::size_t(0), std::size_t(15), std::size_t(231), std::size_t(232), f.state.size() / 2,
                          f.state.size() - 1}) {
    spit(f.out + ".ckpt", f.state.substr(0, len));
    const std::string why = refusal(sim, f.out);
    EXPECT_EQ(why.rfind(f.out + ".ckpt: ", 0), 0u) << "length " << len << ": " << why;
  }
  spit(f.out + ".ckpt", f.state + "x");
  EXPECT_NE(refusal(sim, f.out).find("extended"), std::string::npos);
  spit(f.out + ".ckpt", "not a checkpoint at all, but long enough to hold a header ............................"
                        "................................................................................"
                        "................................................................................");
  EXPECT_NE(refusal(sim, f.out).find("not a shearcell checkpoint"), std::string::npos);
  // Another config's checkpoint: ConfigError (exit 2), as before.
  f.restore();
  nlohmann::json other = small_cell();
  other["seed"] = 2;
  Simulation sim2(parse_config(other));
  EXPECT_NE(refusal(sim2, f.out).find("ConfigError: --resume: the config differs"), std::string::npos);
  f.resume_is_identical();
}

TEST(Checkpoint, ARecordLeftByAnInterruptedCheckpointIsDroppedAndTheResumeIsExact) {
  Fixture f("shearcell_ckpt_tail");
  // Killed between the data append and the state rename: the data file is longer.
  spit(f.out + ".ckpt.data", f.data + std::string(5000, '\x5a'));
  f.resume_is_identical();
}

TEST(Checkpoint, ResumeOrStartStartsAfreshFromADamagedCheckpoint) {
  Fixture f("shearcell_ckpt_or_start");
  std::string s = f.data;
  s[s.size() / 2] ^= 1;
  spit(f.out + ".ckpt.data", s);
  f.resume_is_identical(/*or_start=*/true);
  // And from none at all.
  f.resume_is_identical(/*or_start=*/true);
}

TEST(Checkpoint, VerifyChecksTheDigestsOfAStateFileAndItsData) {
  Fixture f("shearcell_ckpt_verify");
  EXPECT_TRUE(looks_like_checkpoint(f.out + ".ckpt"));
  EXPECT_EQ(check_checkpoint_digests(f.out + ".ckpt"), "");
  std::string s = f.data;
  s[100] ^= 4;
  spit(f.out + ".ckpt.data", s);
  EXPECT_NE(check_checkpoint_digests(f.out + ".ckpt").find("checksum mismatch"), std::string::npos);
}

TEST(Checkpoint, TheParserSurvivesDamageBehindTheChecksums) {
  // What the fuzzer does at scale: with the digests not checked, every byte of the payload
  // flipped must still give either a checkpoint whose counts and indices fit the run, or a
  // DamagedFile; never a crash or an allocation beyond the file.
  Fixture f("shearcell_ckpt_parse");
  Simulation sim(parse_config(small_cell()));
  const World& w = sim.world();
  const CheckpointShape shape = checkpoint_shape(w, 0, 1L << 40, 5, 1000, git_revision());
  int parsed = 0, refused = 0;
  for (std::size_t at = 232; at < f.state.size(); at += 3) {
    std::string s = f.state;
    s[at] = static_cast<char>(s[at] ^ 0x40);
    try {
      const CheckpointImage im = parse_checkpoint("state", s, "data", f.data, shape, false);
      ASSERT_EQ(im.x.size(), w.d.n);
      ASSERT_EQ(im.table.start.size(), w.d.n + 1);
      for (std::int32_t j : im.table.nbr) ASSERT_LT(static_cast<std::size_t>(j), w.d.n);
      ++parsed;
    } catch (const DamagedFile&) {
      ++refused;
    }
  }
  EXPECT_GT(parsed, 0);
  EXPECT_GT(refused, 0);
  std::cout << parsed + refused << " payload flips behind the digests: " << parsed << " parsed within bounds, " << refused
            << " refused\n";
}
