// The key table (io/keys.cpp) is the one home of the kernel's config keys: the files made
// from it are up to date, every key reads into the config and back out of the resolved
// config, and integer ranges are checked before any narrowing.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <functional>
#include <map>
#include <iterator>

#include "helpers.hpp"
#include "io/config.hpp"
#include "io/keys.hpp"
#include "numerics/integrators.hpp"
#include "numerics/presets.hpp"
#include "world/scenes.hpp"

using namespace shearcell;
using nlohmann::json;
using shearcell::testing::error_of;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in) << "cannot read " << path;
  return {std::istreambuf_iterator<char>(in), {}};
}

// Empty when equal, else the first line that differs.
std::string first_difference(const std::string& a, const std::string& b) {
  if (a == b) return "";
  std::size_t line = 1, i = 0;
  while (i < a.size() && i < b.size() && a[i] == b[i]) line += a[i++] == '\n';
  auto line_at = [&](const std::string& s) {
    const auto from = s.rfind('\n', i == 0 ? 0 : i - 1);
    const auto start = from == std::string::npos ? 0 : from + 1;
    return s.substr(start, s.find('\n', start) - start);
  };
  return "line " + std::to_string(line) + ": file has\n  " + line_at(a) + "\nthe table gives\n  " + line_at(b);
}

const json* at_path(const json& j, const std::string& path) {
  const json* node = &j;
  std::size_t from = 0;
  for (;;) {
    const auto dot = path.find('.', from);
    const std::string part = path.substr(from, dot == std::string::npos ? std::string::npos : dot - from);
    if (!node->is_object() || !node->contains(part)) return nullptr;
    node = &(*node)[part];
    if (dot == std::string::npos) return node;
    from = dot + 1;
  }
}

json with(const std::string& path, json v, json base = json::object()) {
  json* node = &base;
  std::size_t from = 0;
  for (auto dot = path.find('.'); dot != std::string::npos; dot = path.find('.', from)) {
    node = &(*node)[path.substr(from, dot - from)];
    from = dot + 1;
  }
  (*node)[path.substr(from)] = std::move(v);
  return base;
}

// Leaves of a resolved config by table path ("species[].count" for every element).
void flatten(const json& j, const std::string& prefix, std::map<std::string, std::string>& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string p = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it->is_object()) {
      flatten(*it, p, out);
    } else if (it->is_array() && !it->empty() && (*it)[0].is_object()) {
      for (std::size_t i = 0; i < it->size(); ++i) {
        std::map<std::string, std::string> e;
        flatten((*it)[i], p + "[]", e);
        for (auto& [q, v] : e) out[q] += v + ";";
      }
    } else {
      out[p] = it->dump();
    }
  }
}

}  // namespace

TEST(Keys, GeneratedFilesAreUpToDate) {
  const std::string root = SHEARCELL_SOURCE_DIR;
  EXPECT_EQ(first_difference(slurp(root + "/workflow/schemas/kernel.schema.yaml"), keys_schema_yaml()), "")
      << "workflow/schemas/kernel.schema.yaml differs from the key table: run kernel/keys_regen.sh";
  const std::string doc = slurp(root + "/docs/config.md");
  const auto begin = doc.find("<!-- BEGIN KEYS"), end = doc.find("<!-- END KEYS");
  ASSERT_NE(begin, std::string::npos);
  ASSERT_NE(end, std::string::npos);
  const auto body = doc.find('\n', begin) + 1;
  EXPECT_EQ(first_difference(doc.substr(body, end - body), keys_markdown()), "")
      << "docs/config.md's key tables differ from the key table: run kernel/keys_regen.sh";
}

// The resolved config holds exactly the table's keys (less those it omits by design), each
// with its default when the config is empty.
TEST(Keys, ResolvedConfigHasEveryKeyAndOnlyThose) {
  const Config c = parse_config(json::object());
  std::size_t found = 0;
  for (const Key& k : config_keys()) {
    // the empty config's scene is couette: keys of the other scenes are not in it
    if (k.path.find("[]") != std::string::npos || k.type == KeyType::Object || !k.allowed_in("couette")) continue;
    const json* v = at_path(c.resolved, k.path);
    if (k.emit == Key::Emit::Omit) {
      EXPECT_EQ(v, nullptr) << k.path << " should not be in the resolved config";
      continue;
    }
    ASSERT_NE(v, nullptr) << k.path << " missing from the resolved config";
    ++found;
    if (k.def == Key::Default::Value) {
      EXPECT_EQ(*v, k.value) << k.path << ": resolved default differs from the table's";
    }
    if (k.emit == Key::Emit::Null) {
      EXPECT_TRUE(v->is_null()) << k.path;
    }
  }
  EXPECT_GT(found, 40u);
  // Nothing else: every leaf of the resolved config is a table key.
  std::function<void(const json&, const std::string&)> walk = [&](const json& j, const std::string& prefix) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      const std::string p = prefix.empty() ? it.key() : prefix + "." + it.key();
      EXPECT_NO_THROW(config_key(p)) << p << " is in the resolved config but not in the key table";
      if (it->is_object()) walk(*it, p);
    }
  };
  walk(c.resolved, "");
}

// Every key with a literal default is read into its own field: a different valid value
// reaches the resolved config (or, for keys it omits, the derived values), and changes no
// other key there except those resolved from others (derived or absent defaults).
TEST(Keys, EveryKeyIsRead) {
  const Config base = parse_config(json::object());
  for (const Key& k : config_keys()) {
    if (k.path.find("[]") != std::string::npos || !k.allowed_in("couette") || k.def != Key::Default::Value) continue;
    json v;
    if (k.type == KeyType::Number) {
      const double d = k.value.get<double>();
      v = d == 0 ? (k.has_hi && k.hi < 1e-3 ? k.hi / 2 : 1e-4) : d * 1.01;
      if (k.has_hi && v.get<double>() > k.hi) v = d * 0.99;
    } else if (k.type == KeyType::Integer) {
      v = k.value.get<std::int64_t>() + 1;
    } else if (k.type == KeyType::Boolean) {
      v = !k.value.get<bool>();
    } else if (k.type == KeyType::Choice) {
      v = k.choices.back().name == k.value.get<std::string>() ? k.choices.front().name : k.choices.back().name;
    } else if (k.type == KeyType::String) {
      v = k.value.get<std::string>() + "x";
    } else {
      continue;
    }
    json cfg = with(k.path, v);
    if (k.path == "scene")  // a particles scene needs its particles and a duration
      cfg = {{"scene", "particles"}, {"particles", {{{"position", {0, 0}}, {"radius", 0.004}}}},
             {"protocol", {{"shear_time", 100.0}}}};
    Config c;
    try {
      c = parse_config(cfg);
    } catch (const ConfigError& e) {
      ADD_FAILURE() << k.path << " = " << v.dump() << " refused: " << e.what();
      continue;
    }
    std::map<std::string, std::string> before, after;
    flatten(base.resolved, "", before);
    flatten(c.resolved, "", after);
    for (const auto& [p, val] : after) {
      if (p == k.path || before[p] == val || k.path == "scene") continue;
      const Key& other = config_key(p);
      EXPECT_TRUE(other.def == Key::Default::Derived || other.def == Key::Default::Absent)
          << "setting " << k.path << " changed " << p << " (" << before[p] << " -> " << val << ")";
    }
    const json* r = at_path(c.resolved, k.path);
    if (k.emit == Key::Emit::Value) {
      ASSERT_NE(r, nullptr) << k.path;
      EXPECT_EQ(*r, *at_path(cfg, k.path)) << k.path << " was not read";
    } else {
      EXPECT_NE(c.resolved.dump() + c.derived.dump(), base.resolved.dump() + base.derived.dump())
          << k.path << " = " << v.dump() << " changed nothing";
    }
  }
}

// The table is the home of every literal default: a Config's initial values (what a test or
// the bench that builds one without parsing starts from) are the table's, so the two cannot
// drift apart.
TEST(Keys, ADefaultConstructedConfigHoldsTheTablesDefaults) {
  const Config fresh;
  int compared = 0;
  for (const Key& k : config_keys()) {
    // a fresh Config is of the couette scene; another scene's own keys are read only with it
    if (k.path.find("[]") != std::string::npos || k.def != Key::Default::Value || !k.get || !k.allowed_in("couette")) continue;
    const json v = k.get(fresh, 0);
    if (k.value.is_number() && v.is_number())
      EXPECT_EQ(v.get<double>(), k.value.get<double>()) << k.path;
    else
      EXPECT_EQ(v, k.value) << k.path;
    ++compared;
  }
  EXPECT_GT(compared, 40);
}

TEST(Keys, DerivedDefaultsFollowTheKeysTheyDeriveFrom) {
  const Config c = parse_config({{"species", {{{"diameter", 0.01}}, {{"diameter", 0.012}}}}, {"fill", {{"phi", 0.5}}}});
  EXPECT_DOUBLE_EQ(c.skin, 0.1 * 0.01);
  EXPECT_DOUBLE_EQ(c.near_skin, c.skin / 40);
  EXPECT_DOUBLE_EQ(c.lattice_spacing, 0.012);
  const Config d = parse_config({{"numerics", {{"skin", 4e-4}}}});
  EXPECT_DOUBLE_EQ(d.near_skin, 1e-5);
  const Config p = parse_config({{"scene", "particles"}, {"particles", {{{"position", {0, 0}}, {"radius", 0.004}}}},
                                 {"protocol", {{"shear_time", 100.0}}}});
  EXPECT_FALSE(p.walls_enabled);
  EXPECT_EQ(p.snap_start, 0.0);
  EXPECT_DOUBLE_EQ(p.particles[0].mass, 0.0036 / 9.81);
}

// numerics.preset fills the integrator and t_c/dt where the config does not give them: an
// explicit key wins, numerics.dt suppresses the t_c/dt, and no preset resolves as Table II.
TEST(Keys, PresetsFillTheirNumericsUnlessGiven) {
  for (const Preset& p : kPresets) {
    const Config c = parse_config({{"numerics", {{"preset", p.name}}}});
    EXPECT_EQ(integrator_name(c.integrator), p.integrator) << p.name;
    EXPECT_DOUBLE_EQ(c.tc_over_dt, p.tc_over_dt) << p.name;
    const Config spelled = parse_config({{"numerics", {{"integrator", p.integrator}, {"tc_over_dt", p.tc_over_dt}}}});
    EXPECT_DOUBLE_EQ(c.dt, spelled.dt) << p.name;
    EXPECT_EQ(c.resolved["numerics"]["preset"], p.name);
    EXPECT_EQ(parse_config(c.resolved).resolved, c.resolved) << p.name;  // reads back to itself
  }
  const Config none = parse_config(json::object());
  EXPECT_EQ(none.preset, "");
  EXPECT_DOUBLE_EQ(none.tc_over_dt, 60.0);
  EXPECT_EQ(integrator_name(none.integrator), "verlet");
  EXPECT_TRUE(none.resolved["numerics"]["preset"].is_null());
  const Config given = parse_config({{"numerics", {{"preset", "converged"}, {"tc_over_dt", 30}, {"integrator", "gear"}}}});
  EXPECT_DOUBLE_EQ(given.tc_over_dt, 30.0);
  EXPECT_EQ(integrator_name(given.integrator), "gear");
  EXPECT_DOUBLE_EQ(parse_config({{"numerics", {{"preset", "fast"}, {"dt", 2e-5}}}}).dt, 2e-5);
  const std::string m = error_of({{"numerics", {{"preset", "fastest"}}}});
  EXPECT_EQ(m.rfind("numerics.preset: must be one of \"fast\", \"paper\", \"converged\", got \"fastest\"", 0), 0u)
      << m;
}

// Counts are read as int64 and checked against their range before they become an int: a
// count of 2^32 + 1 must not wrap to 1, nor 2^31 to -2^31.
TEST(Keys, IntegersAreRangeCheckedBeforeNarrowing) {
  const std::string m1 = error_of({{"species", {{{"count", 4294967297LL}}, {{"count", 400}}}}});
  EXPECT_EQ(m1.rfind("species[0].count: must be in [0, 2147483647], got 4294967297", 0), 0u) << m1;
  const std::string m2 = error_of({{"output", {{"snapshots", {{"count", 2147483648LL}}}}}});
  EXPECT_EQ(m2.rfind("output.snapshots.count: must be in [0, 2147483647], got 2147483648", 0), 0u) << m2;
  const std::string m3 = error_of({{"seed", -1}});
  EXPECT_EQ(m3.rfind("seed: must be in [0, 9007199254740991], got -1", 0), 0u) << m3;
}

TEST(Keys, ExclusivePairsAreRefusedByName) {
  for (const Key& k : config_keys()) {
    if (k.exclusive.empty()) continue;
    const Key& other = config_key(k.exclusive);
    json cfg = with(k.path, k.has_hi ? k.hi : 1.0);
    cfg = with(other.path, other.value.is_null() ? json(1.0) : other.value, cfg);
    const std::string m = error_of(cfg);
    EXPECT_EQ(m.rfind(k.path + ": give either " + other.name() + " or " + k.name() + ", not both", 0), 0u) << m;
  }
}

TEST(Keys, SceneKeysAreRefusedElsewhere) {
  const std::string m = error_of({{"particles", {{{"position", {0, 0}}, {"radius", 0.004}}}}});
  EXPECT_EQ(m.rfind("particles: only allowed with scene `particles`", 0), 0u) << m;
  const std::string n = error_of({{"scene", "particles"}, {"protocol", {{"shear_time", 1.0}}}});
  EXPECT_EQ(n.rfind("particles: missing value", 0), 0u) << n;
}

// The keys only the couette scene reads (its fill and its phases before shear) are refused in a
// particles config, and absent from its resolved config.
TEST(Keys, CouetteKeysAreRefusedInAParticlesScene) {
  const json particles = {{"scene", "particles"},
                          {"particles", {{{"position", {0, 0}}, {"radius", 0.004}}}},
                          {"protocol", {{"shear_time", 1.0}}},
                          {"output", {{"snapshots", {{"count", 0}}}}}};
  const json resolved = parse_config(particles).resolved;
  for (const char* key : {"fill.initial_speed", "fill.phi", "fill.phi_definition", "protocol.compression_rate",
                          "protocol.relax_time", "protocol.compression_steps", "protocol.compression_pause",
                          "protocol.rotate_in_preparation", "protocol.preparation_tangential_law"}) {
    const Key& k = config_key(key);
    EXPECT_EQ(k.scenes.at(0), "couette") << key;  // and any scene that names it in its shared_keys
    EXPECT_FALSE(k.allowed_in("particles")) << key;
    const json value = k.value.is_null() ? (k.type == KeyType::Choice ? json(k.choices[0].name) : json(0.5)) : k.value;
    const std::string m = error_of(with(key, value, particles));
    EXPECT_EQ(m.rfind(std::string(key) + ": only allowed with scene `couette`", 0), 0u) << m;
    std::string pointer = "/" + k.path;
    std::replace(pointer.begin(), pointer.end(), '.', '/');
    EXPECT_FALSE(resolved.contains(json::json_pointer(pointer))) << key;
  }
}

TEST(Keys, UnknownKeysAreNamedFirst) {
  // An unknown key is reported even when a later key is also wrong.
  const std::string m = error_of({{"walls", {{"inner", {{"raduis", 0.1}}}}}, {"numerics", {{"dt", -1.0}}}});
  EXPECT_EQ(m, "walls.inner.raduis: unknown key");
  const std::string e = error_of({{"species", {{{"diameter", 0.01}, {"colour", "red"}}}}});
  EXPECT_EQ(e, "species[0].colour: unknown key");
}

// The keys that pick a law, an integrator or a scene offer exactly the types of their lists,
// in order, with each type's name and doc (the list is the one place to add one).
TEST(Keys, ChoicesOfLawsIntegratorsAndScenesAreTheirLists) {
  std::map<std::string, json> minimal;  // each scene's own smallest valid config
  for_each_type(Scenes{}, [&](auto tag) {
    using S = typename decltype(tag)::type;
    minimal[S::name] = json::parse(S::minimal_config);
  });
  auto expect_list = [&](const std::string& key, const std::vector<std::pair<std::string, std::string>>& list) {
    const Key& k = config_key(key);
    ASSERT_EQ(k.choices.size(), list.size()) << key;
    for (std::size_t i = 0; i < list.size(); ++i) {
      EXPECT_EQ(k.choices[i].name, list[i].first) << key;
      EXPECT_EQ(k.choices[i].doc, list[i].second) << key;
      // and choosing it selects that index
      json j = with(key, list[i].first, key == "scene" ? minimal.at(list[i].first) : json::object());
      const Config c = parse_config(j);
      const std::size_t chosen = key == "numerics.integrator"  ? c.integrator
                                 : key == "contact.elastic_law" ? c.laws.elastic
                                 : key == "contact.normal_law"  ? c.laws.damping
                                 : key == "contact.tangential_law" ? c.laws.tangential
                                                                   : c.scene;
      EXPECT_EQ(chosen, i) << key << " = " << list[i].first;
    }
  };
  expect_list("numerics.integrator", names_of(Integrators{}));
  expect_list("contact.elastic_law", names_of(ElasticLaws{}));
  expect_list("contact.normal_law", names_of(DampingLaws{}));
  expect_list("contact.tangential_law", names_of(TangentialLaws{}));
  expect_list("scene", names_of(Scenes{}));
}
