// Bad input is refused before any step runs, with a message naming the key and the reason;
// the binary exits 2 for it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>

#include "helpers.hpp"
#include "io/config.hpp"

using namespace shearcell;
using nlohmann::json;
using shearcell::testing::error_of;

namespace {

void expect_error(const json& j, const std::string& key, const std::string& reason) {
  const std::string m = error_of(j);
  EXPECT_EQ(m.rfind(key + ":", 0), 0u) << "message should start with '" << key << ":', got '" << m << "'";
  EXPECT_NE(m.find(reason), std::string::npos) << "message should say '" << reason << "', got '" << m << "'";
}

}  // namespace

TEST(Config, DefaultsAreTableTwo) {
  const Config c = parse_config(json::object());
  EXPECT_EQ(c.species[0].count + c.species[1].count, 2911);
  EXPECT_DOUBLE_EQ(c.contact.k_n, 352.1);
  EXPECT_DOUBLE_EQ(c.contact.gamma_n, 0.19);
  EXPECT_NEAR(c.dt, 4.08e-5, 0.01e-5);  // t_c / 60 with t_c = 2.45 ms
  EXPECT_NEAR(c.derived["pairs"]["small-small"]["t_c"].get<double>(), 2.45e-3, 1e-5);
  EXPECT_NEAR(c.derived["phi_geometric"].get<double>(), 0.8038, 1e-4);
}

TEST(Config, ResolvedConfigIsItselfAValidConfig) {
  const Config c = parse_config({{"contact", {{"e_n", 0.6}}}, {"fill", {{"phi", 0.824}}}});
  const Config again = parse_config(c.resolved);
  EXPECT_EQ(again.resolved, c.resolved);
}

TEST(Config, PaperPhiScalesTheDiskCount) {
  const Config c = parse_config({{"fill", {{"phi", 0.811}}}});
  EXPECT_EQ(c.species[0].count, 2511);
  EXPECT_EQ(c.species[1].count, 400);
  const Config d = parse_config({{"fill", {{"phi", 0.834}}}});
  EXPECT_NEAR(d.species[0].count + d.species[1].count, 2911 * 0.834 / 0.811, 1.5);
}

TEST(Config, UnknownKey) { expect_error({{"contact", {{"k_m", 1}}}}, "contact.k_m", "unknown key"); }
TEST(Config, WrongType) { expect_error({{"contact", {{"k_n", "stiff"}}}}, "contact.k_n", "must be a number"); }
TEST(Config, MissingValue) {
  expect_error({{"scene", "particles"}, {"particles", {{{"position", {0, 0}}}}}}, "particles[0].radius", "missing value");
}
TEST(Config, OutOfRange) { expect_error({{"contact", {{"e_n", 1.5}}}}, "contact.e_n", "must be in (0, 1]"); }
TEST(Config, NotAChoice) { expect_error({{"numerics", {{"integrator", "rk4"}}}}, "numerics.integrator", "must be one of"); }
TEST(Config, NegativeRadius) {
  expect_error({{"scene", "particles"}, {"particles", {{{"position", {0, 0}}, {"radius", -0.001}}}}},
               "particles[0].radius", "must be > 0");
}
TEST(Config, MoreDisksThanFit) { expect_error({{"species", {{{"count", 5000}}, {{"count", 400}}}}}, "species", "more disks than fit"); }
TEST(Config, TimeStepTooCoarse) { expect_error({{"numerics", {{"tc_over_dt", 9}}}}, "numerics.tc_over_dt", "must be >= 10"); }
TEST(Config, DtTooCoarse) { expect_error({{"numerics", {{"dt", 1e-3}}}}, "numerics.dt", "is below 10"); }
TEST(Config, OverdampedContact) { expect_error({{"contact", {{"gamma_n", 5.0}}}}, "contact.gamma_n", "critical damping"); }
TEST(Config, SnapshotIntervalShorterThanDt) {
  expect_error({{"output", {{"snapshots", {{"interval", 1e-6}}}}}}, "output.snapshots.interval", "shorter than dt");
}
TEST(Config, SnapshotsAfterTheEnd) {
  expect_error({{"protocol", {{"shear_time", 10.0}}}}, "output.snapshots", "after the end of shear");
}
TEST(Config, LatticeTooTight) { expect_error({{"fill", {{"lattice_spacing", 0.005}}}}, "fill.lattice_spacing", "largest diameter"); }
TEST(Config, BothGammaAndRestitution) { expect_error({{"contact", {{"gamma_n", 0.1}, {"e_n", 0.5}}}}, "contact.e_n", "not both"); }
TEST(Config, NearSkinAboveSkin) {
  expect_error({{"numerics", {{"skin", 1e-4}, {"near_skin", 2e-4}}}}, "numerics.near_skin", "must be at most numerics.skin");
}

TEST(Cli, InvalidConfigExitsTwoWithTheKey) {
  const auto dir = std::filesystem::temp_directory_path();
  const auto cfg = dir / "shearcell_bad.json", err = dir / "shearcell_bad.err", out = dir / "shearcell_bad.h5";
  std::ofstream(cfg) << R"({"contact": {"k_n": -1}})";
  std::filesystem::remove(out);
  const std::string cmd = std::string(SHEARCELL_BIN) + " run " + cfg.string() + " -o " + out.string() + " 2> " + err.string();
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 2);
  std::ifstream in(err);
  const std::string msg((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(msg.find("contact.k_n: must be > 0"), std::string::npos) << msg;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(Cli, MalformedJsonExitsTwo) {
  const auto cfg = std::filesystem::temp_directory_path() / "shearcell_malformed.json";
  std::ofstream(cfg) << "{\"seed\": ";
  const int status = std::system((std::string(SHEARCELL_BIN) + " validate " + cfg.string() + " 2>/dev/null").c_str());
  EXPECT_EQ(WEXITSTATUS(status), 2);
}

// The t_c/dt bound and the damping check hold for every pair the scene can form:
// explicit masses, every species pair, disk-wall and disk-bump contacts.
namespace {
json two_particles(double m0, json contact = json::object(), json walls = nullptr) {
  json ps = json::array({{{"position", {-0.004, 0}}, {"radius", 0.00371}, {"mass", m0}, {"velocity", {0.01, 0}}},
                         {{"position", {0.004, 0}}, {"radius", 0.00371}}});
  json j = {{"scene", "particles"}, {"particles", ps}, {"contact", contact}, {"protocol", {{"shear_time", 0.1}}},
            {"output", {{"snapshots", {{"count", 0}}}}}};
  if (!walls.is_null()) j["walls"] = walls;
  return j;
}
}  // namespace

// dt resolves the shortest contact the scene can form; a given dt that does not is refused
// naming the pair and the key that makes it light.
TEST(Config, ExplicitMassSetsTheTimeStep) {
  // Undamped, so not overdamped: a 1e-9 kg disk's contact lasts a few microseconds.
  const Config c = parse_config(two_particles(1e-9, {{"gamma_n", 0.0}}));
  EXPECT_EQ(c.derived["tc_over_dt_pair"], "particles[0]-particles[1]");
  const double small = 0.0036 / 9.81;  // Table II: G / g
  const double m = 1e-9 * small / (1e-9 + small);
  EXPECT_NEAR(c.dt / (LinearSpring::oscillator(352.1, 0.0, m).t_c / 60), 1.0, 1e-12);
  const double table_ii_dt = parse_config(json::object()).dt;
  json j = two_particles(1e-9, {{"gamma_n", 0.0}});
  j["numerics"] = {{"dt", table_ii_dt}};
  expect_error(j, "numerics.dt", "particles[0]-particles[1]");
  expect_error(j, "numerics.dt", "set by particles[0].mass");
}
TEST(Config, ExplicitMassOverdamped) {
  // Table II's gamma_n overdamps a 1e-20 kg disk: no collision at all.
  expect_error(two_particles(1e-20), "particles[0].mass", "critical damping");
  expect_error(two_particles(1e-20), "particles[0].mass", "for particles[0]-particles[1]");
}
TEST(Config, ExplicitMassTooLightAgainstTheWall) {
  // One light disk inside the rings: only its wall contact can be short.
  json j = two_particles(1e-9, {{"gamma_n", 0.0}},
                         {{"enabled", true}, {"inner", {{"radius", 0.05}}}, {"outer", {{"radius", 0.1}}}});
  j["particles"] = json::array({{{"position", {0.07, 0}}, {"radius", 0.00371}, {"mass", 1e-9}}});
  EXPECT_EQ(parse_config(j).derived["tc_over_dt_pair"], "particles[0]-wall");
  j["numerics"] = {{"dt", parse_config(json::object()).dt}};
  expect_error(j, "numerics.dt", "particles[0]-wall");
  expect_error(j, "numerics.dt", "set by particles[0].mass");
}
TEST(Config, LightSpeciesTooLightForTheTimeStep) {
  // A species 1000 times lighter than Table II's small disks: its own pair is the shortest.
  json j = {{"species", {{{"count", 2511}}, {{"count", 40}, {"weight", 5e-6}}}}, {"contact", {{"gamma_n", 0.0}}}};
  EXPECT_EQ(parse_config(j).derived["tc_over_dt_pair"], "large-large");
  j["numerics"] = {{"dt", parse_config(json::object()).dt}};
  expect_error(j, "numerics.dt", "t_c of large-large");
  expect_error(j, "numerics.dt", "set by species[1].weight");
}
TEST(Config, HeavierPairsPassTheBound) {
  // Table II: every pair is at least as long as the species-0 pair dt comes from.
  EXPECT_EQ(error_of(json::object()), "");
  EXPECT_EQ(error_of(two_particles(0.01)), "");
}
TEST(Config, DerivedDiskCountZero) {
  expect_error({{"fill", {{"phi", 1e-4}}}}, "fill.phi", "leaves no disks");
}

TEST(Cli, TooLightParticleExitsTwoWithTheKey) {
  const auto dir = std::filesystem::temp_directory_path();
  const auto cfg = dir / "shearcell_light.json", err = dir / "shearcell_light.err", out = dir / "shearcell_light.h5";
  std::ofstream(cfg) << two_particles(1e-20).dump();
  std::filesystem::remove(out);
  const std::string cmd = std::string(SHEARCELL_BIN) + " run " + cfg.string() + " -o " + out.string() + " 2> " + err.string();
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 2);
  std::ifstream in(err);
  const std::string msg((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(msg.find("particles[0].mass: "), std::string::npos) << msg;
  EXPECT_FALSE(std::filesystem::exists(out));
}
