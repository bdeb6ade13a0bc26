#include "io/key_rules.hpp"

#include <cstdint>

#include "base/number_text.hpp"

namespace shearcell::key_rules {

const Key* find_key(const std::string& path) {
  for (const Key& k : config_keys())
    if (k.path == path) return &k;
  return nullptr;
}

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

}  // namespace shearcell::key_rules
