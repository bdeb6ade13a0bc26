// The kernel's config keys as one table (keys.cpp): each key's dotted path, type, unit,
// default (a value, or a rule deriving it from keys read before it), allowed range or
// choices, and a one-line meaning, with the Config field it fills. Everything else is made
// from the table: the parser (read_keys) and the resolved config (keys_to_json), in
// key_reader.cpp; the JSON Schema the workflow validates against (`shearcell schema`,
// workflow/schemas/kernel.schema.yaml), in key_schema.cpp; and the reference part of
// docs/config.md, in key_markdown.cpp (the rules they share: key_rules.hpp). A test
// regenerates both files and fails on any difference.
//
// Adding a key: one entry in keys.cpp (and the Config field it fills); then regenerate
// with kernel/keys_regen.sh. Checks that need several keys at once live in config.cpp.
#pragma once
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace shearcell {

struct Config;

enum class KeyType {
  Object,   // a section ("contact"); its keys follow it in the table
  List,     // a non-empty list of objects ("species"); its element keys are "species[].name"
  Number,   // finite double
  Integer,  // read as int64, range-checked, then narrowed
  Boolean,
  String,
  Choice,   // one of a list of strings
  Pair,     // [x, y], two finite numbers
};

struct KeyChoice {
  std::string name, doc;
};

struct Key {
  std::string path;  // "contact.k_n"; element keys of a list: "species[].diameter"
  KeyType type = KeyType::Number;
  std::string unit;  // SI, ASCII: "N m-1"; empty: dimensionless
  std::string doc;   // one line

  // Default when the key is absent (or null).
  enum class Default {
    Value,     // `value`
    Derived,   // `derive(config so far, element index)`, described by `derive_doc`
    Required,  // absent is an error
    Absent,    // stays unset (a sentinel in Config); `derive_doc` says what then applies
  } def = Default::Value;
  nlohmann::json value;
  std::string derive_doc;
  std::function<nlohmann::json(const Config&, std::size_t)> derive;

  // Allowed values (numbers and integers): lo < x or lo <= x, x < hi or x <= hi.
  bool has_lo = false, lo_open = false, has_hi = false, hi_open = false;
  double lo = 0, hi = 0;
  std::vector<KeyChoice> choices;  // Choice keys

  std::string exclusive;  // full path of a key that must not be given together with this one
  std::vector<std::string> scenes;  // non-empty: allowed only with these scenes (and required there if Required)
  // Data the workflow reads from the generated schema, as "x-..." members of the key's
  // property (numerics.preset: what each preset sets).
  nlohmann::json annotations = nlohmann::json::object();

  // How the resolved config (keys_to_json) carries it.
  enum class Emit {
    Value,  // the resolved value
    Omit,   // not written: the key it is exclusive with carries the resolved value
    Null,   // written as null: it was applied to other keys (fill.phi -> species counts)
  } emit = Emit::Value;

  // The Config field: element index i for element keys (0 otherwise).
  std::function<void(Config&, std::size_t, const nlohmann::json&)> set;
  std::function<nlohmann::json(const Config&, std::size_t)> get;
  // Lists: resize the Config's vector, and its length.
  std::function<void(Config&, std::size_t)> resize;
  std::function<std::size_t(const Config&)> size;
  std::size_t default_length = 0;  // a list's length when absent (0: absent)

  bool allowed_in(const std::string& scene) const;  // scenes empty, or scene one of them
  std::string scenes_text() const;                  // "`couette`", "`couette` or `particles`"
  std::string section() const;  // "contact" for "contact.k_n", "" at the top level
  std::string name() const;     // "k_n"
};

// The table, in parse order (a derived default reads only keys before it).
const std::vector<Key>& config_keys();
const Key& config_key(const std::string& path);  // throws std::logic_error if unknown

// Reads every key of j into c: unknown keys, types, ranges, choices, exclusive pairs and
// required keys, each error a ConfigError starting with the full key.
void read_keys(const nlohmann::json& j, Config& c);
// The config as JSON with every default filled in (a valid config that reads back to it).
nlohmann::json keys_to_json(const Config& c);

// Generated descriptions of the table.
nlohmann::json keys_schema();     // JSON Schema (draft 7)
std::string keys_schema_yaml();   // the same, as workflow/schemas/kernel.schema.yaml
std::string keys_markdown();      // the reference tables of docs/config.md

}  // namespace shearcell
