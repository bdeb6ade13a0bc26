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

// A small Couette cell, compressed and sheared with springs so that the contact history must
// survive a checkpoint and each chunk's entries: 160 disks, 8 snapshots with contacts,
// checkpoints every 0.3 s (the resume and threads tests).
inline nlohmann::json spring_cell(int threads = 1) {
  return {{"species", {{{"count", 140}}, {{"count", 20}}}},
          {"walls", {{"inner", {{"radius", 0.05}, {"omega", 0.5}}}, {"outer", {{"radius", 0.09}}}}},
          {"contact", {{"tangential_law", "spring"}, {"alpha", 0.5}}},
          {"bottom_friction", {{"mu", 2e-5}}},
          {"numerics", {{"threads", threads}}},
          {"protocol", {{"compression_rate", 0.02}, {"relax_time", 0.2}, {"shear_time", 1.0}}},
          {"output", {{"snapshots", {{"start", 0.1}, {"interval", 0.1}, {"count", 8}}},
                      {"contacts", true}, {"observables_interval", 0.05}, {"checkpoint_interval", 0.3},
                      {"progress_interval", 1e6}}}};
}

// The ConfigError parse_config throws for j ("" when it parses).
inline std::string error_of(const nlohmann::json& j) {
  try {
    parse_config(j);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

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

// Steps a two-disk collision (disks 0 and 1, radii ai and aj) until they separate; the
// first and last instants of overlap, each interpolated within its step. {-1, -1} parts mean
// the disks never touched or never separated within max_steps.
struct ContactInterval {
  double t_in = -1, t_out = -1;
  double duration() const { return t_out - t_in; }
};
inline ContactInterval contact_interval(Simulation& sim, double ai, double aj, long max_steps) {
  const World& w = sim.world();
  auto overlap = [&] { return ai + aj - std::hypot(w.d.x[1] - w.d.x[0], w.d.y[1] - w.d.y[0]); };
  ContactInterval c;
  double prev = overlap();
  for (long k = 0; k < max_steps && c.t_out < 0; ++k) {
    const double t0 = w.t;
    sim.advance(1);
    const double now = overlap();
    if (prev <= 0 && now > 0) c.t_in = t0 + w.dt * (-prev) / (now - prev);
    if (prev > 0 && now <= 0 && c.t_in >= 0) c.t_out = t0 + w.dt * prev / (prev - now);
    prev = now;
  }
  return c;
}

}  // namespace shearcell::testing
