// The runs a test asks for, by name: a straight run, one stopped as if interrupted at a
// simulated time, and the resumption of an interrupted one. None prints progress.
#pragma once

#include <string>

#include "run/simulation.hpp"

namespace shearcell::testing {

inline RunOptions straight_run(const std::string& out) {
  RunOptions o;
  o.out_path = out;
  o.progress = false;
  return o;
}

inline RunOptions stopped_at(const std::string& out, double t) {
  RunOptions o = straight_run(out);
  o.stop_at = t;
  return o;
}

inline RunOptions resumed(const std::string& out) {
  RunOptions o = straight_run(out);
  o.resume = true;
  return o;
}

}  // namespace shearcell::testing
