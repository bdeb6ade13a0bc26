// What is made from the key table (keys.cpp): the parser, the resolved config, the JSON
// Schema (as JSON and as the YAML the workflow reads) and the Markdown reference.
#include <cctype>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "io/config.hpp"
#include "io/json_reader.hpp"
#include "io/keys.hpp"
#include "base/number_text.hpp"

namespace shearcell {

using nlohmann::json;
using ojson = nlohmann::ordered_json;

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

const Key* find_key(const std::string& path) {
  for (const Key& k : config_keys())
    if (k.path == path) return &k;
  return nullptr;
}

// The other key of an exclusive pair (declared on either), or "".
std::string partner(const Key& k) {
  if (!k.exclusive.empty()) return k.exclusive;
  for (const Key& o : config_keys())
    if (o.exclusive == k.path) return o.path;
  return "";
}

bool is_element(const Key& k) { return k.path.find("[].") != std::string::npos; }

std::vector<const Key*> elements_of(const Key& list) {
  std::vector<const Key*> out;
  const std::string prefix = list.path + "[].";
  for (const Key& k : config_keys())
    if (k.path.rfind(prefix, 0) == 0) out.push_back(&k);
  return out;
}

bool nullable(const Key& k) { return k.def == Key::Default::Derived || k.def == Key::Default::Absent; }

// "> 0", ">= 5", "in (0, 1]", "<= 3"; empty without bounds.
std::string range_text(const Key& k) {
  auto f = [&](double x) {
    return k.type == KeyType::Integer ? std::to_string(static_cast<std::int64_t>(x)) : number_text(x);
  };
  if (k.has_lo && k.has_hi)
    return "in " + std::string(k.lo_open ? "(" : "[") + f(k.lo) + ", " + f(k.hi) + (k.hi_open ? ")" : "]");
  if (k.has_lo) return std::string(k.lo_open ? "> " : ">= ") + f(k.lo);
  if (k.has_hi) return std::string(k.hi_open ? "< " : "<= ") + f(k.hi);
  return "";
}

bool in_range(const Key& k, double x) {
  if (k.has_lo && (k.lo_open ? !(x > k.lo) : !(x >= k.lo))) return false;
  if (k.has_hi && (k.hi_open ? !(x < k.hi) : !(x <= k.hi))) return false;
  return true;
}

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
  if (!k.scene.empty() && k.scene != scene) {
    if (present) r.fail(n, "only allowed with scene \"" + k.scene + "\"");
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
  if (!k.scene.empty() && k.scene != scene) {
    if (present) r.fail(n, "only allowed with scene \"" + k.scene + "\"");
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

// Sets j[a][b][c] for the dotted path "a.b.c".
template <class J>
void set_path(J& j, const std::string& path, J v) {
  J* node = &j;
  std::size_t from = 0;
  for (auto dot = path.find('.'); dot != std::string::npos; dot = path.find('.', from)) {
    node = &(*node)[path.substr(from, dot - from)];
    from = dot + 1;
  }
  (*node)[path.substr(from)] = std::move(v);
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
    if (!k.scene.empty() && k.scene != scene) continue;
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

// ---- JSON Schema ---------------------------------------------------------------------

namespace {

ojson to_ojson(const json& v) { return ojson::parse(v.dump()); }

ojson property_schema(const Key& k) {
  ojson s = ojson::object();
  auto type = [&](const char* t) {
    if (nullable(k)) s["type"] = ojson::array({t, "null"});
    else s["type"] = t;
  };
  switch (k.type) {
    case KeyType::Number: type("number"); break;
    case KeyType::Integer: type("integer"); break;
    case KeyType::Boolean: type("boolean"); break;
    case KeyType::String: type("string"); break;
    case KeyType::Choice: {
      ojson e = ojson::array();
      for (const KeyChoice& ch : k.choices) e.push_back(ch.name);
      if (nullable(k)) e.push_back(nullptr);  // a null counts as absent
      s["enum"] = e;
      break;
    }
    case KeyType::Pair:
      s["type"] = "array";
      s["items"] = {{"type", "number"}};
      s["minItems"] = 2;
      s["maxItems"] = 2;
      break;
    case KeyType::Object:
    case KeyType::List: break;
  }
  if (k.has_lo) s[k.lo_open ? "exclusiveMinimum" : "minimum"] = k.lo;
  if (k.has_hi) s[k.hi_open ? "exclusiveMaximum" : "maximum"] = k.hi;
  if (k.type == KeyType::Integer) {  // integral bounds as integers
    if (k.has_lo) s[k.lo_open ? "exclusiveMinimum" : "minimum"] = static_cast<std::int64_t>(k.lo);
    if (k.has_hi) s[k.hi_open ? "exclusiveMaximum" : "maximum"] = static_cast<std::int64_t>(k.hi);
  }
  s["description"] = k.doc;
  if (!k.unit.empty()) s["x-unit"] = k.unit;
  switch (k.def) {
    case Key::Default::Value: s["default"] = to_ojson(k.value); break;
    case Key::Default::Derived:
      s["default"] = nullptr;
      s["x-default"] = k.derive_doc;
      break;
    case Key::Default::Absent:
      s["default"] = nullptr;
      s["x-absent"] = k.derive_doc;
      break;
    case Key::Default::Required: s["x-required"] = true; break;
  }
  if (!partner(k).empty()) s["x-exclusive-with"] = partner(k);
  if (!k.scene.empty()) s["x-scene"] = k.scene;
  if (k.emit == Key::Emit::Omit) s["x-resolved"] = "omitted: " + partner(k) + " carries the resolved value";
  for (const auto& [name, v] : k.annotations.items()) s[name] = to_ojson(v);
  return s;
}

}  // namespace

namespace {

ojson schema_ordered() {
  // Lists' defaults: the elements' defaults, as the parser fills them in.
  Config defaults;
  read_keys(json::object(), defaults);
  const json resolved = keys_to_json(defaults);
  ojson root = ojson::object();
  // No "$schema": the workflow's config schema includes this one by $ref, and a "$schema"
  // here would make the validator read it as another document (without Snakemake's defaults).
  root["title"] = "shearcell kernel config";
  root["description"] =
      "Generated by `shearcell schema` from the kernel's key table (kernel/src/io/keys.cpp): do not edit; "
      "regenerate with kernel/keys_regen.sh. Every key with its type, range and default (x-default: a "
      "default derived from other keys; x-absent: what applies when the key is absent; x-unit: SI unit). "
      "The kernel fills in every default itself; a null value means absent.";
  root["type"] = "object";
  root["additionalProperties"] = false;
  root["properties"] = ojson::object();
  std::map<std::string, std::vector<std::string>> path_of;  // section -> json pointer tokens
  path_of[""] = {"properties"};
  auto at = [&](const std::vector<std::string>& tokens) -> ojson& {
    ojson* node = &root;
    for (const auto& t : tokens) node = &(*node)[t];
    return *node;
  };
  for (const Key& k : config_keys()) {
    auto tokens = path_of.at(k.section());
    ojson& parent = at(tokens);
    const std::string n = k.name();
    tokens.push_back(n);
    if (k.type == KeyType::Object) {
      parent[n] = {{"type", "object"}, {"additionalProperties", false}, {"description", k.doc},
                   {"default", ojson::object()}, {"properties", ojson::object()}};
      tokens.push_back("properties");
      path_of[k.path] = tokens;
    } else if (k.type == KeyType::List) {
      ojson item = {{"type", "object"}, {"additionalProperties", false}, {"properties", ojson::object()}};
      ojson required = ojson::array();
      for (const Key* ek : elements_of(k))
        if (ek->def == Key::Default::Required) required.push_back(ek->name());
      if (!required.empty()) item["required"] = required;
      ojson l = {{"type", "array"}, {"minItems", 1}, {"description", k.doc}};
      if (k.default_length > 0) l["default"] = to_ojson(resolved.at(k.path));
      if (k.def == Key::Default::Required) l["x-required"] = true;
      if (!k.scene.empty()) l["x-scene"] = k.scene;
      l["items"] = item;
      parent[n] = l;
      tokens.push_back("items");
      tokens.push_back("properties");
      path_of[k.path + "[]"] = tokens;
    } else {
      parent[n] = property_schema(k);
    }
  }
  return root;
}

}  // namespace

json keys_schema() { return json::parse(schema_ordered().dump()); }

// ---- YAML ------------------------------------------------------------------------------
// A small emitter for the schema: block mappings, flow style for leaves. Every string is
// double-quoted with JSON escapes (valid YAML), and every float carries a '.' and a signed
// exponent, which YAML 1.1 readers (PyYAML) need to read it as a float.

namespace {

std::string yaml_scalar(const ojson& v) {
  if (v.is_number_float()) {
    std::string s = v.dump();
    const auto e = s.find_first_of("eE");
    if (s.find('.') == std::string::npos) s.insert(e == std::string::npos ? s.size() : e, ".0");
    return s;
  }
  return v.dump();  // integers, booleans, null, strings (quoted, escaped)
}

std::string yaml_key(const std::string& k) {
  bool plain = !k.empty() && (std::isalpha(static_cast<unsigned char>(k[0])) || k[0] == '_');
  for (char ch : k) plain = plain && (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-');
  return plain ? k : ojson(k).dump();
}

bool flat(const ojson& v) {
  if (v.is_object() || v.is_array()) {
    for (const auto& x : v)
      if (x.is_object() && !x.empty()) {
        if (!flat(x)) return false;
        if (v.is_object()) return false;  // a mapping holding a mapping is written in block style
      } else if (x.is_array() && !flat(x)) {
        return false;
      }
  }
  return true;
}

std::string flow(const ojson& v) {
  if (v.is_object()) {
    std::string s = "{";
    for (auto it = v.begin(); it != v.end(); ++it)
      s += (it == v.begin() ? "" : ", ") + yaml_key(it.key()) + ": " + flow(it.value());
    return s + "}";
  }
  if (v.is_array()) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + flow(v[i]);
    return s + "]";
  }
  return yaml_scalar(v);
}

void block(std::ostringstream& o, const ojson& obj, int indent) {
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    const ojson& v = it.value();
    o << pad << yaml_key(it.key()) << ":";
    if (v.is_object() && !v.empty() && !flat(v)) {
      o << "\n";
      block(o, v, indent + 2);
    } else if (v.is_array() && !v.empty() && v[0].is_object()) {
      o << "\n";
      for (const auto& x : v) o << pad << "  - " << flow(x) << "\n";
    } else {
      o << " " << flow(v) << "\n";
    }
  }
}

}  // namespace

std::string keys_schema_yaml() {
  std::ostringstream o;
  o << "# Generated by `shearcell schema --yaml` from kernel/src/io/keys.cpp: do not edit.\n"
       "# Regenerate with kernel/keys_regen.sh; a kernel test fails when this file differs.\n";
  block(o, schema_ordered(), 0);
  return o.str();
}

// ---- Markdown ----------------------------------------------------------------------------

namespace {

std::string md_type(const Key& k) {
  switch (k.type) {
    case KeyType::Number: return "number";
    case KeyType::Integer: return "integer";
    case KeyType::Boolean: return "boolean";
    case KeyType::String: return "string";
    case KeyType::Choice: return "choice";
    case KeyType::Pair: return "[x, y]";
    case KeyType::Object: return "object";
    case KeyType::List: return "list of objects";
  }
  return "";
}

std::string md_default(const Key& k) {
  if (k.type == KeyType::Object) return "";
  switch (k.def) {
    case Key::Default::Value: return "`" + k.value.dump() + "`";
    case Key::Default::Derived: return k.derive_doc;
    case Key::Default::Required: return "*required*";
    case Key::Default::Absent: return "absent: " + k.derive_doc;
  }
  return "";
}

std::string md_escape(std::string s) {
  std::string out;
  for (char ch : s) out += ch == '|' ? std::string("\\|") : std::string(1, ch);
  return out;
}

std::string md_allowed(const Key& k) {
  if (k.type == KeyType::Choice) {
    std::string s;
    for (const KeyChoice& ch : k.choices) s += (s.empty() ? "" : ", ") + ("`" + ch.name + "`");
    return s;
  }
  if (k.type == KeyType::List) return "non-empty";
  return md_escape(range_text(k));
}

std::string md_meaning(const Key& k) {
  std::string s = k.doc;
  if (k.type == KeyType::Choice)
    for (const KeyChoice& ch : k.choices) s += "; `" + ch.name + "`: " + ch.doc;
  if (!partner(k).empty()) s += "; exclusive with `" + partner(k) + "`";
  if (!k.scene.empty()) s += "; only with scene `" + k.scene + "`";
  if (k.emit == Key::Emit::Omit) s += "; not in the resolved config (`" + partner(k) + "` carries it)";
  if (k.emit == Key::Emit::Null) s += "; null in the resolved config";
  return md_escape(s);
}

}  // namespace

std::string keys_markdown() {
  std::ostringstream o;
  // One table per section (the top level, each object, each list's elements), in table order.
  std::vector<std::pair<std::string, std::string>> sections{{"", "top level"}};
  for (const Key& k : config_keys()) {
    if (k.type == KeyType::Object) sections.emplace_back(k.path, k.doc);
    if (k.type == KeyType::List) sections.emplace_back(k.path + "[]", "each element of `" + k.path + "`: " + k.doc);
  }
  for (const auto& [sec, doc] : sections) {
    o << "### " << (sec.empty() ? "Top level" : "`" + sec + "`") << "\n\n"
      << (sec.empty() ? "" : md_escape(doc) + ".\n\n")
      << "| key | type | unit | default | allowed | meaning |\n|---|---|---|---|---|---|\n";
    for (const Key& k : config_keys()) {
      if (k.section() != sec) continue;
      o << "| `" << k.path << "` | " << md_type(k) << " | " << (k.unit.empty() ? "" : k.unit) << " | "
        << md_escape(md_default(k)) << " | " << md_allowed(k) << " | " << md_meaning(k) << " |\n";
    }
    o << "\n";
  }
  return o.str();
}

}  // namespace shearcell
