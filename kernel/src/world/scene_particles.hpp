// Disks listed explicitly (key particles), for verification cases such as a two-disk
// collision; the rings only with walls.enabled, rotating from t = 0, without compression. Its
// schedule is one phase, "shear", from t = 0 to protocol.shear_time.
#pragma once
#include "world/scene.hpp"

namespace shearcell {

class ParticlesScene final : public Scene {
 public:
  static constexpr const char* name = "particles";
  static constexpr const char* doc = "disks listed in `particles`; rings only with walls.enabled";
  static constexpr const char* minimal_config = R"({"particles": [{"position": [0, 0], "radius": 0.00371}]})";
  bool walls_by_default() const override { return false; }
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
