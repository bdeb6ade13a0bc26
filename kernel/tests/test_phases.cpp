// A scene's schedule lists its phases by name, in order and contiguous; the shared code finds
// the start of shear by the name kShear; the run file holds the list as /scene/phases.
#include <gtest/gtest.h>

#include <hdf5.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "helpers.hpp"
#include "io/config.hpp"
#include "io/lammps_export.hpp"
#include "run/simulation.hpp"
#include "run_options.hpp"
#include "world/scene_couette.hpp"
#include "world/scene_particles.hpp"

using namespace shearcell;
using namespace shearcell::testing;
namespace fs = std::filesystem;

namespace {

// A small couette cell whose fill needs compressing (about 330 disks), a short shear, three
// snapshots.
nlohmann::json cell(nlohmann::json protocol = nullptr) {
  nlohmann::json p = {{"compression_rate", 0.05}, {"relax_time", 0.1}, {"shear_time", 0.2}};
  if (!protocol.is_null()) p.update(protocol);
  return {{"species", {{{"count", 180}}, {{"count", 20}}}},
          {"walls", {{"inner", {{"radius", 0.05}, {"omega", 1.0}}}, {"outer", {{"radius", 0.09}}}}},
          {"fill", {{"phi", 0.83}}},
          {"protocol", p},
          {"output", {{"snapshots", {{"start", 0.0}, {"interval", 0.1}, {"count", 3}}}, {"progress_interval", 1e6}}}};
}

std::vector<std::string> names_of(const Schedule& s) {
  std::vector<std::string> n;
  for (const Phase& p : s.phases) n.push_back(p.name);
  return n;
}

// /scene/phases of a run file: @names, and each named group's @start, @end, @unit.
struct FilePhase {
  std::string name, unit;
  double start = NAN, end = NAN;
};
std::vector<FilePhase> read_file_phases(const std::string& path) {
  std::vector<FilePhase> out;
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw std::runtime_error("cannot open " + path);
  const hid_t a = H5Aopen_by_name(f, "/scene/phases", "names", H5P_DEFAULT, H5P_DEFAULT);
  if (a < 0) throw std::runtime_error("no /scene/phases@names");
  const hid_t space = H5Aget_space(a);
  std::vector<char*> raw(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
  const hid_t vstr = H5Tcopy(H5T_C_S1);
  H5Tset_size(vstr, H5T_VARIABLE);
  H5Tset_cset(vstr, H5T_CSET_UTF8);  // as the writer stores them
  if (H5Aread(a, vstr, raw.data()) < 0) throw std::runtime_error("cannot read /scene/phases@names");
  for (char* s : raw) out.push_back({s, "", NAN, NAN});
  H5Dvlen_reclaim(vstr, space, H5P_DEFAULT, raw.data());
  H5Sclose(space);
  H5Aclose(a);
  for (FilePhase& p : out) {
    const std::string g = "/scene/phases/" + p.name;
    for (auto [key, to] : {std::pair{"start", &p.start}, std::pair{"end", &p.end}}) {
      const hid_t x = H5Aopen_by_name(f, g.c_str(), key, H5P_DEFAULT, H5P_DEFAULT);
      if (x < 0) throw std::runtime_error("no " + g + "@" + key);
      H5Aread(x, H5T_NATIVE_DOUBLE, to);
      H5Aclose(x);
    }
    const hid_t u = H5Aopen_by_name(f, g.c_str(), "unit", H5P_DEFAULT, H5P_DEFAULT);
    if (u < 0) throw std::runtime_error("no " + g + "@unit");
    char* text = nullptr;
    H5Aread(u, vstr, &text);
    p.unit = text ? text : "";
    H5free_memory(text);
    H5Aclose(u);
  }
  H5Tclose(vstr);
  H5Fclose(f);
  return out;
}

}  // namespace

// Compression, relaxation, shear, contiguous from 0 to the end; shear starts where the fill's
// compression and protocol.relax_time put it.
TEST(Phases, CouetteListsCompressionRelaxationShearInOrder) {
  // derived.measured_start of this cell with one stroke and with three, pinned to the last bit
  const std::map<int, double> pinned = {{1, 0.4595999999999999}, {3, 0.5595999999999999}};
  for (int steps : {1, 3}) {
    const Config c = parse_config(cell({{"compression_steps", steps}, {"compression_pause", 0.05}}));
    const Schedule s = CouetteScene().schedule(c);
    ASSERT_EQ(names_of(s), (std::vector<std::string>{"compression", "relaxation", "shear"})) << steps;
    EXPECT_EQ(s.phases[0].start, 0.0);
    EXPECT_EQ(s.phases[0].end, s.phases[1].start);
    EXPECT_EQ(s.phases[1].end, s.phases[2].start);
    EXPECT_EQ(s.phases[2].end, s.end);
    // the compression's length: the fill radius to walls.outer.radius at the rate, with its pauses
    const double fill = CouetteScene().fill_radius(c);
    EXPECT_GT(fill, 0.09);
    EXPECT_EQ(s.phases[0].end, (fill - 0.09) / 0.05 + (steps - 1) * 0.05);
    EXPECT_EQ(s.start_of(kShear), s.phases[0].end + 0.1);
    EXPECT_EQ(s.end, s.start_of(kShear) + 0.2);
    EXPECT_EQ(c.derived.at("measured_start").get<double>(), s.start_of(kShear));
    EXPECT_EQ(s.start_of(kShear), pinned.at(steps));
    EXPECT_NO_THROW(s.check());
  }
}

// The schedule the run builds is the one validate sees, and the outer ring starts at the fill radius.
TEST(Phases, CouetteBuildKeepsTheSchedule) {
  Simulation sim(parse_config(cell()));
  const Schedule planned = CouetteScene().schedule(sim.world().cfg);
  ASSERT_EQ(names_of(sim.schedule()), names_of(planned));
  for (std::size_t k = 0; k < planned.phases.size(); ++k) {
    EXPECT_EQ(sim.schedule().phases[k].start, planned.phases[k].start);
    EXPECT_EQ(sim.schedule().phases[k].end, planned.phases[k].end);
  }
  EXPECT_EQ(sim.world().outer.start_radius, CouetteScene().fill_radius(sim.world().cfg));
  EXPECT_EQ(sim.world().outer.radius, sim.world().outer.start_radius);
}

// The particles scene has one phase, shear, from t = 0 to protocol.shear_time.
TEST(Phases, ParticlesIsOneShearPhaseFromZero) {
  const Config c = parse_config(particles_config({{0.0, 0.0}}, {{"e_n", 0.5}}, 0.25));
  const Schedule s = ParticlesScene().schedule(c);
  ASSERT_EQ(names_of(s), std::vector<std::string>{"shear"});
  EXPECT_EQ(s.phases[0].start, 0.0);
  EXPECT_EQ(s.phases[0].end, 0.25);
  EXPECT_EQ(s.end, 0.25);
  EXPECT_EQ(s.start_of(kShear), 0.0);
}

TEST(Phases, LookupByNameAndTime) {
  Schedule s;
  s.phases = {{"compression", 0.0, 0.0}, {"relaxation", 0.0, 1.0}, {"shear", 1.0, 3.0}};
  s.end = 3.0;
  EXPECT_NO_THROW(s.check());
  EXPECT_EQ(s.start_of("shear"), 1.0);
  // an empty compression is never the phase of any time
  EXPECT_EQ(s.phase_at(0.0).name, "relaxation");
  EXPECT_EQ(s.phase_at(0.999).name, "relaxation");
  EXPECT_EQ(s.phase_at(1.0).name, "shear");
  EXPECT_EQ(s.phase_at(3.0).name, "shear");
  try {
    (void)s.start_of("stirring");
    FAIL() << "no phase stirring";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("no phase \"stirring\" (its phases: compression, relaxation, shear)"),
              std::string::npos)
        << e.what();
  }
}

TEST(Phases, CheckRefusesGapsOverlapsAndRepeats) {
  auto refused = [](std::vector<Phase> phases, double end) {
    Schedule s;
    s.phases = std::move(phases);
    s.end = end;
    try {
      s.check();
    } catch (const std::logic_error&) {
      return true;
    }
    return false;
  };
  EXPECT_TRUE(refused({}, 0.0));
  EXPECT_TRUE(refused({{"a", 0.0, 1.0}, {"shear", 1.5, 2.0}}, 2.0));  // a gap
  EXPECT_TRUE(refused({{"a", 0.0, 1.0}, {"shear", 0.5, 2.0}}, 2.0));  // an overlap
  EXPECT_TRUE(refused({{"a", 0.5, 1.0}, {"shear", 1.0, 2.0}}, 2.0));  // not from 0
  EXPECT_TRUE(refused({{"shear", 0.0, 1.0}, {"shear", 1.0, 2.0}}, 2.0));
  EXPECT_TRUE(refused({{"shear", 0.0, 1.0}}, 2.0));  // short of the end
  EXPECT_FALSE(refused({{"a", 0.0, 1.0}, {"shear", 1.0, 2.0}}, 2.0));
  EXPECT_TRUE(refused({{"a", 0.0, 1.0}, {"b", 1.0, 2.0}}, 2.0));  // the measured phase (shear) is not one of them
}

// The run file lists the schedule's phases in order, each with its start and end in s; the
// LAMMPS export reads the start of shear from the phase shear.
TEST(Phases, RunFileHoldsThePhases) {
  const fs::path out = fs::temp_directory_path() / "shearcell_phases.h5";
  fs::remove(out);
  Simulation sim(parse_config(cell()));
  const Schedule s = sim.schedule();
  ASSERT_EQ(sim.run(straight_run(out.string())), kOk);
  const std::vector<FilePhase> file = read_file_phases(out.string());
  ASSERT_EQ(file.size(), s.phases.size());
  for (std::size_t k = 0; k < file.size(); ++k) {
    EXPECT_EQ(file[k].name, s.phases[k].name);
    EXPECT_EQ(file[k].start, s.phases[k].start);
    EXPECT_EQ(file[k].end, s.phases[k].end);
    EXPECT_EQ(file[k].unit, "s");
  }
  const H5mdFrame f = read_h5md_frame(out.string(), 0);
  EXPECT_EQ(f.measured_start, s.start_of(kShear));
  fs::remove(out);

  const fs::path two = fs::temp_directory_path() / "shearcell_phases_particles.h5";
  fs::remove(two);
  nlohmann::json p = particles_config({{-0.004, 0.0, 0.01}, {0.004, 0.0, -0.01}}, {{"e_n", 0.5}}, 0.02);
  p["output"]["snapshots"] = {{"start", 0.0}, {"interval", 0.01}, {"count", 2}};
  Simulation ps(parse_config(p));
  ASSERT_EQ(ps.run(straight_run(two.string())), kOk);
  const std::vector<FilePhase> one = read_file_phases(two.string());
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].name, "shear");
  EXPECT_EQ(one[0].start, 0.0);
  EXPECT_EQ(one[0].end, 0.02);
  fs::remove(two);
}

// The progress line names the phase of its time, from the schedule's list, in order.
TEST(Phases, ProgressLineNamesThePhase) {
  const fs::path out = fs::temp_directory_path() / "shearcell_phases_progress.h5";
  fs::remove(out);
  nlohmann::json cfg = cell({{"relax_time", 0.2}});
  cfg["output"]["progress_interval"] = 1e-9;  // a line after every batch of steps
  Simulation sim(parse_config(cfg));
  RunOptions o = straight_run(out.string());
  o.progress = true;
  ::testing::internal::CaptureStderr();
  const int rc = sim.run(o);
  const std::string err = ::testing::internal::GetCapturedStderr();
  fs::remove(out);
  ASSERT_EQ(rc, kOk);
  const std::size_t c = err.find("s (compression)"), r = err.find("s (relaxation)"), s = err.find("s (shear)");
  ASSERT_NE(c, std::string::npos) << err.substr(0, 2000);
  ASSERT_NE(r, std::string::npos) << err.substr(0, 2000);
  ASSERT_NE(s, std::string::npos) << err.substr(0, 2000);
  EXPECT_LT(c, r);
  EXPECT_LT(r, s);
  EXPECT_EQ(err.find("s (compression)", r), std::string::npos) << "compression after relaxation";
}

// `shearcell export` reads the start of shear of a file whose /scene/phases has attributes
// only (@shear_start), and names what is missing when it has neither.
TEST(Phases, ExportReadsAttributeOnlyPhases) {
  const fs::path out = fs::temp_directory_path() / "shearcell_phases_attrs.h5";
  fs::remove(out);
  Simulation sim(parse_config(cell()));
  ASSERT_EQ(sim.run(straight_run(out.string())), kOk);
  const double shear_start = sim.schedule().start_of(kShear);
  {
    const hid_t f = H5Fopen(out.string().c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    ASSERT_GE(H5Ldelete(f, "/scene/phases", H5P_DEFAULT), 0);
    const hid_t g = H5Gcreate2(f, "/scene/phases", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate2(g, "shear_start", H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, H5T_NATIVE_DOUBLE, &shear_start);
    H5Aclose(a);
    H5Sclose(space);
    H5Gclose(g);
    H5Fclose(f);
  }
  EXPECT_EQ(read_h5md_frame(out.string(), 0).measured_start, shear_start);
  {
    const hid_t f = H5Fopen(out.string().c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    H5Adelete_by_name(f, "/scene/phases", "shear_start", H5P_DEFAULT);
    H5Fclose(f);
  }
  try {
    (void)read_h5md_frame(out.string(), 0);
    ADD_FAILURE() << "a file without the start of shear is read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/scene/phases@shear_start missing"), std::string::npos) << e.what();
  }
  fs::remove(out);
}
