// The key table as the reference tables of docs/config.md (`shearcell schema --markdown`).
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
  if (!k.scenes.empty()) s += "; only with scene " + k.scenes_text();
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
