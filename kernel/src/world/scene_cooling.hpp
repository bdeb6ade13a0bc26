// A granular gas cooling freely between the two rings at rest: the species' disks placed at
// random without overlap in the annulus (clear of the bumps), each at cooling.speed in a random
// direction less the centre-of-mass motion. Its schedule is one phase, "cooling", the measured
// one, cooling.time long. With a constant restitution and no friction its mean kinetic energy
// follows Haff's law, T(t) = T0 / (1 + t / tau)^2 (kernel/tests/test_cooling.cpp).
#pragma once
#include <array>

#include "world/scene.hpp"

namespace shearcell {

class CoolingScene final : public Scene {
 public:
  static constexpr const char* name = "cooling";
  static constexpr const char* doc = "a granular gas cooling freely between the rings at rest (Haff's law)";
  static constexpr const char* kCooling = "cooling";
  // Table II's 2911 disks would cover more than kMaxPhi: a gas of 50
  static constexpr const char* minimal_config = R"({"species": [{"count": 50}, {"count": 0}]})";
  static constexpr std::array<SceneKey, 2> keys = {{
      {"speed", "m s-1", 0.1, 0.0, true,
       "each disk starts at this speed in a random direction; the centre-of-mass velocity is then removed"},
      {"time", "s", 60.0, 0.0, true, "length of the phase cooling, the run's one phase"},
  }};
  // A gas: random sequential placement jams near 0.55 in two dimensions; up to 0.4 of the
  // annulus clear of the bumps it needs a few attempts per disk.
  static constexpr double kMaxPhi = 0.4;
  bool walls_by_default() const override { return true; }
  double snapshot_start_default() const override { return 0.0; }
  void check(const Config& c) const override;
  void derive(Config& c) const override;
  std::vector<ContactPair> pairs(const Config& c) const override;
  double impact_speed(const Config& c) const override;
  Schedule schedule(const Config& c) const override;
  Schedule build(World& w) const override;
  void set_boundaries(World& w, const Schedule& s, double t) const override;
};

}  // namespace shearcell
