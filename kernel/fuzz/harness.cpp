#include "harness.hpp"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "io/checkpoint.hpp"
#include "io/config.hpp"
#include "io/json_reader.hpp"
#include "io/os_file.hpp"
#include "run/simulation.hpp"

namespace shearcell::fuzz {

namespace {

// A small couette cell with spring history and contacts, so every checkpoint field is used.
nlohmann::json cell() {
  return {{"species", {{{"count", 12}}, {{"count", 3}}}},
          {"walls", {{"inner", {{"radius", 0.02}, {"omega", 1.0}}}, {"outer", {{"radius", 0.045}}}}},
          {"contact", {{"tangential_law", "spring"}, {"alpha", 0.5}}},
          {"protocol", {{"compression_rate", 0.02}, {"relax_time", 0.05}, {"shear_time", 0.2}}},
          {"output", {{"snapshots", {{"start", 0.02}, {"interval", 0.02}, {"count", 5}}},
                      {"contacts", true}, {"observables_interval", 0.01}, {"checkpoint_interval", 0.05},
                      {"progress_interval", 1e6}}}};
}

}  // namespace

void config_one(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  Config c;
  try {
    c = parse_config(parse_json_text(text, "fuzz.json"));
  } catch (const ConfigError&) {
    return;
  }
  Config again;
  try {
    again = parse_config(c.resolved);
  } catch (const ConfigError& e) {
    throw std::logic_error(std::string("a validated config's resolved form is refused: ") + e.what());
  }
  if (again.resolved != c.resolved) throw std::logic_error("the resolved config does not resolve to itself");
  // validate's output (the resolved keys and `derived`) is a config too
  nlohmann::json printed = c.resolved;
  printed["derived"] = c.derived;
  try {
    parse_config(printed);
  } catch (const ConfigError& e) {
    throw std::logic_error(std::string("validate's output is refused: ") + e.what());
  }
  // every derived integer in range: a run of these sizes can be stored and stepped
  const double steps = c.derived.at("steps").get<double>(), disks = c.derived.at("n_disks").get<double>();
  if (!(steps >= 1 && steps <= 9007199254740992.0)) throw std::logic_error("derived.steps out of range: " + std::to_string(steps));
  if (!(disks >= 1 && disks < 1e9)) throw std::logic_error("derived.n_disks out of range: " + std::to_string(disks));
  // and the scene builds in bounded time (libFuzzer's -timeout is the bound) for cells small
  // enough to hold in the fuzzer's memory
  if (disks <= 20000 && c.snap_count <= 1000) {
    try {
      Simulation sim(c);
      (void)sim;
    } catch (const ConfigError&) {
    }
  }
}

void checkpoint_one(const std::uint8_t* data, std::size_t size) {
  std::uint32_t len = 0;
  if (size >= 4) std::memcpy(&len, data, 4);
  const std::size_t rest = size >= 4 ? size - 4 : 0;
  len = static_cast<std::uint32_t>(std::min<std::size_t>(len, rest));
  const char* p = reinterpret_cast<const char*>(data) + (size >= 4 ? 4 : size);
  const std::string state(p, len), bytes(p + len, rest - len);

  static const nlohmann::json cfg = cell();
  Simulation sim(parse_config(cfg));
  World& w = sim.world();
  const std::size_t max_obs = static_cast<std::size_t>(sim.total_steps() / std::lround(w.cfg.observables_interval / w.dt) + 1);
  const CheckpointShape shape =
      checkpoint_shape(w, 0, sim.total_steps(), static_cast<std::size_t>(w.cfg.snap_count), max_obs, git_revision());
  try {
    CheckpointImage im = parse_checkpoint("state", state, "data", bytes, shape, /*check_digests=*/false);
    OutputBuffers out;
    out.n = w.d.n;
    CheckpointCursor cur;
    apply_checkpoint(std::move(im), w, out, cur);
    sim.advance(3);
  } catch (const DamagedFile&) {
  } catch (const ConfigError&) {
  } catch (const UnstableError&) {
  }
}

std::string checkpoint_seed() {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "shearcell_fuzz_seed";
  std::filesystem::create_directories(dir);
  const std::string out = (dir / "seed.h5").string();
  Simulation sim(parse_config(cell()));
  if (sim.run({out, false, sim.schedule().start_of(kShear) + 0.07, false}) != kInterrupted)
    throw std::logic_error("the seed run was not interrupted");
  auto slurp = [](const std::string& f) {
    std::ifstream in(f, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string state = slurp(out + ".ckpt"), bytes = slurp(out + ".ckpt.data");
  std::filesystem::remove_all(dir);
  const std::uint32_t len = static_cast<std::uint32_t>(state.size());
  return std::string(reinterpret_cast<const char*>(&len), 4) + state + bytes;
}

}  // namespace shearcell::fuzz
