// Table II of the paper: the one home of its numbers. The key table (io/keys.cpp) takes them as
// its defaults, Config and ContactParams as their initial values, and the couette scene the
// geometric packing fraction of the cell they describe (the one the paper calls phi = 0.811).
#pragma once

namespace shearcell::table_ii {

struct SpeciesRow {
  const char* name;
  double diameter;  // m
  double weight;    // N
  int count;
};

inline constexpr SpeciesRow kSpecies[2] = {{"small", 7.42e-3, 0.0036, 2511}, {"large", 8.99e-3, 0.005, 400}};
inline constexpr double kInnerRadius = 0.1032;  // m
inline constexpr double kOuterRadius = 0.2524;  // m, after compression
inline constexpr double kInnerOmega = 0.1;      // s-1
inline constexpr double kStiffness = 352.1;     // k_n, N m-1
inline constexpr double kNormalDamping = 0.19;  // gamma_n, kg s-1
inline constexpr double kTangentialDamping = 0.15;  // gamma_t, kg s-1
inline constexpr double kFriction = 0.44;       // mu, disk-disk and disk-wall
inline constexpr double kPaperPhi = 0.811;
inline constexpr double kTcOverDt = 60.0;          // t_c / dt of the paper's runs
inline constexpr const char* kIntegrator = "verlet";  // its integrator, after comparing several      // what the paper calls this cell's packing fraction

}  // namespace shearcell::table_ii
