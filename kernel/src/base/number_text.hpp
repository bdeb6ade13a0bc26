// A number as it appears in a message, a generated schema or a default: six significant digits,
// the stream's shortest form (0.44, 1e-05, 352.1). One formatter, so that a key's default reads
// the same in an error, in docs/config.md and in the schema.
#pragma once

#include <sstream>
#include <string>

namespace shearcell {

inline std::string number_text(double x) {
  std::ostringstream o;
  o.precision(6);
  o << x;
  return o.str();
}

}  // namespace shearcell
