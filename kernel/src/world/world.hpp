// Everything a time step reads and writes: disks, rings and their bumps, the neighbour
// table, and the clock. Built by a scene (scene.hpp), advanced by the stepper (stepper.hpp).
#pragma once
#include <algorithm>
#include <cstdint>
#include <vector>

#include "world/config.hpp"
#include "numerics/neighbor.hpp"
#include "numerics/pair_pass.hpp"
#include "model/state.hpp"
#include "model/walls.hpp"

namespace shearcell {

// Contact partner kinds, as written to /contacts/partner_kind.
enum PartnerKind : std::int8_t { kDisk = 0, kInnerWall = 1, kOuterWall = 2, kInnerBump = 3, kOuterBump = 4 };

struct ContactRow {
  std::int32_t i, j;
  std::int8_t kind;
  float nx, ny, fn, ft;
};

// What a recording step gathers besides the forces: only the steps that write a snapshot
// or an observable pay for it.
struct Recorder {
  bool want_contacts = false;
  std::vector<ContactRow> rows;
  double torque_inner = 0, torque_outer = 0, elastic_energy = 0, max_overlap = 0;
  long n_contacts = 0;
  void reset() {
    rows.clear();
    torque_inner = torque_outer = elastic_energy = max_overlap = 0;
    n_contacts = 0;
  }
  // One touching contact: its elastic energy (the law's, at overlap delta), the overlap,
  // the count, and its row when contacts are written.
  void add(std::int32_t i, std::int32_t j, PartnerKind kind, double nx, double ny, double fn, double ft,
           double delta, double energy) {
    elastic_energy += energy;
    max_overlap = std::max(max_overlap, delta);
    ++n_contacts;
    if (want_contacts) rows.push_back({i, j, kind, float(nx), float(ny), float(fn), float(ft)});
  }
};

class Scene;

struct World {
  Config cfg;
  const Scene* scene = nullptr;  // what builds the disks and moves the rings (world/scene.hpp)
  Disks d;
  Bumps b;
  Ring inner, outer;
  NeighborTable table;
  NeighborSearch search;
  PairScratch pairs;  // packed copy of the disks and their force sums, for pair_pass.hpp
  // Bottom friction per disk, mu_bottom G_i and m_i / dt, in single precision: see
  // bottom_friction() in forces.hpp.
  std::vector<float> mu_g, m_over_dt;
  double t = 0, dt = 0;
  long step = 0;
  double max_delta = 0;  // largest overlap of the last force evaluation
  double min_radius = 0;
};

}  // namespace shearcell
