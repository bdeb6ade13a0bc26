// The paper's Couette cell sheared back and forth: prepared as the couette scene (lattice fill,
// compression, relaxation), then in the phase "shear" each ring turns at walls.*.omega times
// cos(2 pi tau / T), tau the time since the start of shear and T = oscillating.period, so that
// its angle is omega T / (2 pi) sin(2 pi tau / T): a sinusoidal strain of amplitude omega T /
// (2 pi) about the prepared state, oscillating.cycles periods long. The paper's reversed
// rotation reverses once; this reverses every half period (oscillatory shear of a granular
// packing: the shear zone's memory of the direction of shear).
#pragma once
#include <array>

#include "world/scene.hpp"
#include "world/scene_couette.hpp"

namespace shearcell {

class OscillatingScene final : public Scene {
 public:
  static constexpr const char* name = "oscillating";
  static constexpr const char* doc = "the paper's Couette cell sheared back and forth (oscillating rings)";
  static constexpr const char* minimal_config = "{}";  // Table II's cell, its inner ring oscillating
  static constexpr std::array<SceneKey, 2> keys = {{
      {"period", "s", 62.83185307179586, 0.0, true,
       "period T of the rings' oscillation (the default: one revolution's time at Table II's omega, so that the "
       "inner ring turns by +-1 rad)"},
      {"cycles", "1", 2.0, 0.0, true, "length of the phase shear in periods"},
  }};
  // Its preparation is couette's, and the rings' omega is each one's amplitude.
  static constexpr std::array<const char*, 10> shared_keys = {
      "fill.initial_speed",         "fill.phi",
      "fill.phi_definition",        "protocol.compression_rate",
      "protocol.relax_time",        "protocol.compression_steps",
      "protocol.compression_pause", "protocol.preparation_tangential_law",
      "walls.inner.omega",          "walls.outer.omega"};
  bool walls_by_default() const override { return true; }
  double snapshot_start_default() const override { return 0.0; }
  void check(const Config& c) const override;
  void derive(Config& c) const override;
  std::vector<ContactPair> pairs(const Config& c) const override { return couette_.pairs(c); }
  double impact_speed(const Config& c) const override { return couette_.impact_speed(c); }
  Schedule schedule(const Config& c) const override { return couette_.schedule(c); }
  Schedule build(World& w) const override { return couette_.build(w); }
  void set_boundaries(World& w, const Schedule& s, double t) const override;
  // Each ring's angle and angular velocity at tau = t - (start of shear) >= 0.
  static double angle(double omega, double period, double tau);
  static double angular_velocity(double omega, double period, double tau);

 private:
  CouetteScene couette_;
};

}  // namespace shearcell
