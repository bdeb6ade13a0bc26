// The key table's parser (read_keys: every key of a JSON config into Config, each error naming
// its key) and the resolved config it writes back (keys_to_json).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "io/config.hpp"
#include "io/json_reader.hpp"
#include "io/keys.hpp"
#include "base/number_text.hpp"
#include "io/key_rules.hpp"

namespace shearcell {

using nlohmann::json;
using ojson = nlohmann::ordered_json;
using namespace key_rules;

bool Key::allowed_in(const std::string& scene) const {
  return scenes.empty() || std::find(scenes.begin(), scenes.end(), scene) != scenes.end();
}

std::string Key::scenes_text() const {
  std::string out;
  for (std::size_t i = 0; i < scenes.size(); ++i) out += (i == 0 ? "" : i + 1 == scenes.size() ? " or " : ", ") + ("`" + scenes[i] + "`");
  return out;
}

std::string Key::section() const {
  const auto p = path.rfind('.');
  return p == std::string::npos ? "" : path.substr(0, p);
}
std::string Key::name() const {
  const auto p = path.rfind('.');
  return p == std::string::npos ? path : path.substr(p + 1);
}

const Key& config_key(const std::string& path) {
  for (const Key& k : config_keys())
    if (k.path == path) return k;
  throw std::logic_error("no config key " + path);
}

namespace {

std::string scene_name(const Config& c) { return config_key("scene").get(c, 0).get<std::string>(); }

// Unknown keys anywhere, before any value is read: a typo is reported as such, first.
void check_unknown(const json& obj, const std::string& table_prefix, const std::string& shown_prefix) {
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    const std::string tpath = table_prefix.empty() ? it.key() : table_prefix + "." + it.key();
    const std::string shown = shown_prefix.empty() ? it.key() : shown_prefix + "." + it.key();
    const Key* k = find_key(tpath);
    if (!k) throw ConfigError(shown + ": unknown key");
    if (k->type == KeyType::Object && it->is_object()) check_unknown(*it, tpath, shown);
    if (k->type == KeyType::List && it->is_array())
      for (std::size_t i = 0; i < it->size(); ++i)
        if ((*it)[i].is_object()) check_unknown((*it)[i], tpath + "[]", shown + "[" + std::to_string(i) + "]");
  }
}

// One value key of reader r (the key's section, or a list element) into element i of c.
void read_one(JsonReader& r, const Key& k, Config& c, std::size_t i, const std::string& scene) {
  const std::string n = k.name();
  const bool present = r.has(n);
  if (!k.allowed_in(scene)) {
    if (present) r.fail(n, "only allowed with scene " + k.scenes_text());
    return;
  }
  if (present && !k.exclusive.empty()) {
    const Key& other = config_key(k.exclusive);
    if (r.has(other.name())) r.fail(n, "give either " + other.name() + " or " + n + ", not both");
  }
  if (!present) {
    r.string(n, "");  // a null counts as absent; mark it as read
    switch (k.def) {
      case Key::Default::Value: k.set(c, i, k.value); return;
      case Key::Default::Derived: {
        const json v = k.derive(c, i);
        if (v.is_null()) r.fail(n, "missing value");
        k.set(c, i, v);
        return;
      }
      case Key::Default::Required: r.fail(n, "missing value");
      case Key::Default::Absent: return;
    }
  }
  switch (k.type) {
    case KeyType::Number: {
      const double x = r.number(n, 0);
      if (!in_range(k, x)) r.fail(n, "must be " + range_text(k) + ", got " + number_text(x));
      k.set(c, i, x);
      return;
    }
    case KeyType::Integer: {
      const auto x = static_cast<std::int64_t>(r.integer(n, 0));
      if (!in_range(k, static_cast<double>(x))) r.fail(n, "must be " + range_text(k) + ", got " + std::to_string(x));
      k.set(c, i, x);
      return;
    }
    case KeyType::Boolean: k.set(c, i, r.boolean(n, false)); return;
    case KeyType::String: k.set(c, i, r.string(n, "")); return;
    case KeyType::Choice: {
      const std::string s = r.string(n, "");
      std::string list;
      for (const KeyChoice& ch : k.choices) {
        if (ch.name == s) return k.set(c, i, s);
        list += (list.empty() ? "\"" : ", \"") + ch.name + "\"";
      }
      r.fail(n, "must be one of " + list + ", got \"" + s + "\"");
    }
    case KeyType::Pair: {
      const json& v = r.raw(n);
      if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number() ||
          !std::isfinite(v[0].get<double>()) || !std::isfinite(v[1].get<double>()))
        r.fail(n, "must be a list of two numbers, got " + v.dump());
      k.set(c, i, json::array({v[0].get<double>(), v[1].get<double>()}));
      return;
    }
    case KeyType::Object:
    case KeyType::List: break;
  }
  throw std::logic_error("read_one: " + k.path);
}

void read_list(JsonReader& r, const Key& k, Config& c, const std::string& scene) {
  const std::string n = k.name();
  const bool present = r.has(n);
  if (!k.allowed_in(scene)) {
    if (present) r.fail(n, "only allowed with scene " + k.scenes_text());
    return;
  }
  const auto elements = elements_of(k);
  if (!present) {
    r.string(n, "");  // mark a null as read
    if (k.def == Key::Default::Required) r.fail(n, "missing value");
    k.resize(c, k.default_length);
    for (std::size_t i = 0; i < k.default_length; ++i) {
      JsonReader e(json::object(), k.path + "[" + std::to_string(i) + "]");
      for (const Key* ek : elements) read_one(e, *ek, c, i, scene);
    }
    return;
  }
  const json& arr = r.raw(n);
  if (!arr.is_array() || arr.empty()) r.fail(n, "must be a non-empty list");
  k.resize(c, arr.size());
  for (std::size_t i = 0; i < arr.size(); ++i) {
    JsonReader e(arr[i], k.path + "[" + std::to_string(i) + "]");
    for (const Key* ek : elements) read_one(e, *ek, c, i, scene);
    e.finish();
  }
}

}  // namespace

void read_keys(const json& j, Config& c) {
  if (!j.is_object()) throw ConfigError("config: must be an object");
  check_unknown(j, "", "");
  std::map<std::string, JsonReader> sections;
  sections.emplace("", JsonReader(j, ""));
  std::vector<std::string> order{""};
  auto section = [&](const std::string& path) -> JsonReader& {
    auto it = sections.find(path);
    if (it == sections.end()) throw std::logic_error("key table: section " + path + " used before its entry");
    return it->second;
  };
  std::string scene;
  for (const Key& k : config_keys()) {
    if (is_element(k)) continue;  // read with its list
    JsonReader& r = section(k.section());
    if (k.type == KeyType::Object) {
      sections.emplace(k.path, r.object(k.name()));
      order.push_back(k.path);
    } else if (k.type == KeyType::List) {
      read_list(r, k, c, scene);
    } else {
      read_one(r, k, c, 0, scene);
    }
    if (k.path == "scene") scene = scene_name(c);
  }
  for (const auto& p : order) section(p).finish();
}

json keys_to_json(const Config& c) {
  json j = json::object();
  const std::string scene = scene_name(c);
  for (const Key& k : config_keys()) {
    if (is_element(k) || k.type == KeyType::Object) continue;
    if (!k.allowed_in(scene)) continue;
    if (k.type == KeyType::List) {
      json arr = json::array();
      const auto elements = elements_of(k);
      for (std::size_t i = 0; i < k.size(c); ++i) {
        json e = json::object();
        for (const Key* ek : elements) {
          if (ek->emit == Key::Emit::Omit) continue;
          e[ek->name()] = ek->emit == Key::Emit::Null ? json(nullptr) : ek->get(c, i);
        }
        arr.push_back(e);
      }
      set_path(j, k.path, arr);
      continue;
    }
    if (k.emit == Key::Emit::Omit) continue;
    set_path(j, k.path, k.emit == Key::Emit::Null ? json(nullptr) : k.get(c, 0));
  }
  return j;
}

}  // namespace shearcell
