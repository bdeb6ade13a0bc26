// The paper's dashpot (Sec. II, Eq. 2): f_n = elastic + gamma_n v_n, except where that sum
// would attract: there the dissipative part is dropped (f_n = elastic).
#pragma once
#include "model/laws/params.hpp"
#include "base/simd4.hpp"

namespace shearcell {

struct PaperDashpot {
  static constexpr const char* name = "paper";
  static constexpr const char* doc =
      "f_n = elastic + gamma_n v_n; where that would attract, the dashpot is dropped (f_n = elastic)";
  template <class T, class P>
  static T total(const P& p, T elastic, T vn) {
    const T sum = elastic + T(p.gamma_n) * vn;
    return select(sum < T(0.0), elastic, sum);
  }
};

}  // namespace shearcell
