// The rules of the key table that its readers and writers share (key_reader.cpp,
// key_schema.cpp, key_markdown.cpp): finding a key, its exclusive partner, a list's element
// keys, whether a key may be null, its range as text and as a test, and setting a dotted path.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "io/keys.hpp"

namespace shearcell::key_rules {

const Key* find_key(const std::string& path);
// The other key of an exclusive pair (declared on either), or "".
std::string partner(const Key& k);
bool is_element(const Key& k);
std::vector<const Key*> elements_of(const Key& list);
bool nullable(const Key& k);
// "> 0", ">= 5", "in (0, 1]", "<= 3"; empty without bounds.
std::string range_text(const Key& k);
bool in_range(const Key& k, double x);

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

}  // namespace shearcell::key_rules
