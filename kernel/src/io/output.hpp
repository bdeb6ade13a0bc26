// What a run has produced so far, held in memory and written as one H5MD file at the end
// (docs/data-format.md). Keeping it in memory makes the file appear only when complete and
// makes a resumed run's file identical to an uninterrupted one's.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "world/scene.hpp"
#include "world/world.hpp"

namespace shearcell {

// Columns of /observables, in this order.
inline constexpr std::array<const char*, 9> kObservableNames = {
    "kinetic_energy_translational", "kinetic_energy_rotational", "elastic_energy", "torque_inner_ring",
    "torque_outer_ring", "n_contacts", "max_overlap", "inner_ring_angle", "outer_ring_radius"};
inline constexpr std::array<const char*, 9> kObservableUnits = {"J", "J", "J", "N m", "N m", "1", "m", "rad", "m"};
using ObservableRow = std::array<double, 9>;

// Contact partner kinds as the file stores them (/contacts/partner_kind, and their names in
// the attribute /contacts@partner_kinds, index = the int8 value). The one table of names.
struct PartnerKindName {
  PartnerKind kind;
  const char* name;
};
inline constexpr std::array<PartnerKindName, 5> kPartnerKinds = {{{kDisk, "disk"},
                                                                  {kInnerWall, "inner_wall"},
                                                                  {kOuterWall, "outer_wall"},
                                                                  {kInnerBump, "inner_bump"},
                                                                  {kOuterBump, "outer_bump"}}};
constexpr bool partner_kinds_in_order() {
  for (std::size_t k = 0; k < kPartnerKinds.size(); ++k)
    if (kPartnerKinds[k].kind != static_cast<int>(k)) return false;
  return true;
}
static_assert(partner_kinds_in_order(), "kPartnerKinds[k] must name the PartnerKind of value k");

struct OutputBuffers {
  std::size_t n = 0;  // disks
  std::vector<std::int64_t> snap_step;
  std::vector<double> snap_time, pos, vel, spin;  // [T][N][2], [T][N][2], [T][N]
  std::vector<std::int64_t> contact_offset{0};
  std::vector<ContactRow> contacts;
  std::vector<std::int64_t> obs_step;
  std::vector<double> obs_time;
  std::vector<ObservableRow> obs;
  std::vector<double> initial_pos, compressed_pos;
};

struct RunInfo {
  std::string git_revision;
  std::vector<Phase> phases;  // the scene's schedule, written as /scene/phases
  std::string measured;       // the phase snapshot times count from, /scene/phases@measured
};

// Builds the file in memory, seals it with its checksum and writes it atomically
// (result_file.hpp): path + ".partial", fsynced, checked, renamed to path. Throws IoError
// (os_file.hpp) naming the file and the reason; on failure nothing appears under path.
void write_h5md(const std::string& path, const World& w, const OutputBuffers& out, const RunInfo& info);

}  // namespace shearcell
