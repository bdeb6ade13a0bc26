// What every contact law reads, and what a head-on collision under it gives.
#pragma once
#include <cmath>
#include <string>

#include "base/number_text.hpp"
#include "model/table_ii.hpp"

namespace shearcell {

// The parameters of the contact laws (keys contact.*); each law reads the ones it needs.
struct ContactParams {
  double k_n = table_ii::kStiffness;           // elastic stiffness (unit set by the elastic law)
  double gamma_n = table_ii::kNormalDamping;    // normal dashpot, kg s-1
  double gamma_t = table_ii::kTangentialDamping;  // regularized tangential damping, kg s-1
  double k_t = 0.0;       // tangential spring, N m-1
};

// Contact time and restitution of a head-on collision (NaN: not defined).
struct Collision {
  double t_c;
  double e_n;
};

}  // namespace shearcell
