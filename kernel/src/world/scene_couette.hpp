// The paper's Couette cell: species in random order on a triangular lattice in an annulus
// enlarged until every disk has a site (the fill radius), random velocities; then the phases
// of its schedule: "compression" (the outer ring moves in from the fill radius to
// walls.outer.radius at protocol.compression_rate; of zero length when the disks fit at
// walls.outer.radius), "relaxation" (the rings rest for protocol.relax_time) and "shear"
// (protocol.shear_time).
#pragma once
#include "world/scene.hpp"

namespace shearcell {

class CouetteScene final : public Scene {
 public:
  static constexpr const char* name = "couette";
  static constexpr const char* doc = "the paper's Couette cell: lattice fill, compression, shear";
  static constexpr const char* minimal_config = "{}";  // Table II's defaults are a couette cell
  static constexpr const char* kCompression = "compression";
  static constexpr const char* kRelaxation = "relaxation";
  bool walls_by_default() const override { return true; }
  double snapshot_start_default() const override { return 62.8; }  // after one revolution
  void check(const Config& c) const override;
  void derive(Config& c) const override;
  std::vector<ContactPair> pairs(const Config& c) const override;
  double impact_speed(const Config& c) const override;
  Schedule schedule(const Config& c) const override;
  Schedule build(World& w) const override;
  void set_boundaries(World& w, const Schedule& s, double t) const override;
  // The outer ring's radius at t = 0: the enlarged annulus of the lattice fill.
  double fill_radius(const Config& c) const;
};

}  // namespace shearcell
