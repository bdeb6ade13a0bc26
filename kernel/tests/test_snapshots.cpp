// Every snapshot the config schedules is in the file, at its time: the last one may fall on
// the end of shear (the schedule check allows it), a step the stepping loop never stands on;
// a file one snapshot short of its schedule would be silently wrong.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "io/config.hpp"
#include "io/lammps_export.hpp"
#include "run/simulation.hpp"
#include "run_options.hpp"

using namespace shearcell;
using namespace shearcell::testing;
namespace fs = std::filesystem;

namespace {

nlohmann::json cell(double start, double interval, int count) {
  return {{"species", {{{"count", 60}}, {{"count", 10}}}},
          {"walls", {{"inner", {{"radius", 0.03}, {"omega", 0.5}}}, {"outer", {{"radius", 0.06}}}}},
          {"protocol", {{"compression_rate", 0.02}, {"relax_time", 0.1}, {"shear_time", 0.5}}},
          {"output", {{"snapshots", {{"start", start}, {"interval", interval}, {"count", count}}},
                      {"progress_interval", 1e6}}}};
}

// (snapshots in the file, time after the start of shear of the last one)
std::pair<std::size_t, double> run_and_read(const nlohmann::json& cfg, const std::string& name) {
  const fs::path out = fs::temp_directory_path() / name;
  fs::remove(out);
  Simulation sim(parse_config(cfg));
  EXPECT_EQ(sim.run(straight_run(out.string())), kOk);
  const H5mdFrame f = read_h5md_frame(out.string(), -1);
  fs::remove(out);
  return {f.frames, f.time - f.measured_start};
}

}  // namespace

TEST(Snapshots, OneAtTheEndOfShearIsWritten) {
  const auto [frames, last] = run_and_read(cell(0.5, 0.2, 1), "shearcell_snap_end.h5");
  EXPECT_EQ(frames, 1u);
  EXPECT_NEAR(last, 0.5, 1e-4);
}

TEST(Snapshots, ASeriesEndingOnTheEndOfShearIsComplete) {
  const auto [frames, last] = run_and_read(cell(0.1, 0.2, 3), "shearcell_snap_series.h5");
  EXPECT_EQ(frames, 3u);
  EXPECT_NEAR(last, 0.5, 1e-4);
  const auto [frames2, last2] = run_and_read(cell(0.1, 0.1, 3), "shearcell_snap_inside.h5");
  EXPECT_EQ(frames2, 3u);
  EXPECT_NEAR(last2, 0.3, 1e-4);
}
