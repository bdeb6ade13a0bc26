// Builders for the small verification scenes of the tests.
#pragma once
#include <cmath>

#include <nlohmann/json.hpp>

#include "io/config.hpp"
#include "run/simulation.hpp"

namespace shearcell::testing {

inline constexpr double kSmallRadius = 7.42e-3 / 2;
inline constexpr double kSmallMass = 0.0036 / 9.81;

struct Disk {
  double x, y, vx = 0, vy = 0, spin = 0, radius = kSmallRadius;
};

inline nlohmann::json particles_config(const std::vector<Disk>& disks, nlohmann::json contact, double time) {
  nlohmann::json ps = nlohmann::json::array();
  for (const Disk& d : disks)
    ps.push_back({{"position", {d.x, d.y}}, {"velocity", {d.vx, d.vy}}, {"spin", d.spin}, {"radius", d.radius}});
  return {{"scene", "particles"}, {"particles", ps}, {"contact", contact},
          {"protocol", {{"shear_time", time}}},
          {"output", {{"snapshots", {{"count", 0}}}, {"progress_interval", 1e6}}}};
}

// Relative tangential velocity at the contact of disks 0 and 1 (paper's v_t incl. spins).
inline double tangential_velocity(const World& w, double vx0, double vy0, double w0, double vx1, double vy1,
                                  double w1) {
  const double dx = w.d.x[1] - w.d.x[0], dy = w.d.y[1] - w.d.y[0], d = std::hypot(dx, dy);
  const double nx = dx / d, ny = dy / d;
  return -(vx0 - vx1) * ny + (vy0 - vy1) * nx + w0 * w.d.radius[0] + w1 * w.d.radius[1];
}

}  // namespace shearcell::testing
