// What a run has produced so far, held in memory and written as one H5MD file at the end
// (docs/data-format.md). Keeping it in memory makes the file appear only when complete and
// makes a resumed run's file identical to an uninterrupted one's.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "run/world.hpp"

namespace shearcell {

// Columns of /observables, in this order.
inline constexpr std::array<const char*, 9> kObservableNames = {
    "kinetic_energy_translational", "kinetic_energy_rotational", "elastic_energy", "torque_inner_ring",
    "torque_outer_ring", "n_contacts", "max_overlap", "inner_ring_angle", "outer_ring_radius"};
inline constexpr std::array<const char*, 9> kObservableUnits = {"J", "J", "J", "N m", "N m", "1", "m", "rad", "m"};
using ObservableRow = std::array<double, 9>;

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
  double compression_start = 0, compression_end = 0, relaxation_end = 0;
};

// Writes path + ".partial" and renames it to path; throws std::runtime_error on failure.
void write_h5md(const std::string& path, const World& w, const OutputBuffers& out, const RunInfo& info);

}  // namespace shearcell
