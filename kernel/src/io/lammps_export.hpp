// Reading one snapshot of a run.h5 (H5MD, docs/data-format.md) with the HDF5 C API, and
// writing it for LAMMPS: a data file (atom_style sphere, 2-D; `read_data`) and a text dump
// (`ITEM: ATOMS ...`, also read by OVITO). `shearcell export` (docs/speed.md, docs/viewing.md).
//
// Atoms: the disks first (id = disk index + 1, type = species + 1), then the bumps of the
// inner ring (type S + 1) and of the outer ring (type S + 2), S the number of species, at
// their place at the snapshot's time, with the ring's velocity (omega x r) and spin (omega).
// The smooth cylinders of the rings are not atoms; their radii and speeds are in the
// header comment and in the returned frame (a LAMMPS script models them as regions).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace shearcell {

struct H5mdRing {
  double radius = 0, omega = 0, bump_radius = 0, bump_offset = 0;
  std::vector<double> bump_angle0;
  // At the frame's time:
  double angle = 0;
  std::vector<double> bx, by, bvx, bvy;  // bump centres and velocities
};

struct H5mdFrame {
  std::string path;
  std::size_t frames = 0;  // snapshots in the file
  std::size_t index = 0;   // the one read
  std::int64_t step = 0;
  double time = 0, measured_start = 0, box_edge = 0;  // measured_start: /scene/phases@measured's start
  std::vector<double> x, y, vx, vy, w, radius, mass;
  std::vector<std::int32_t> species;
  std::size_t n_species = 0;
  H5mdRing inner, outer;
  std::string config;  // /parameters@config, the resolved kernel config (JSON text)
};

// Number of position snapshots in `path`.
std::size_t h5md_frame_count(const std::string& path);

// Reads snapshot `frame` (0-based; negative counts from the end, -1 = the last).
// Throws std::runtime_error naming the file and what is missing.
H5mdFrame read_h5md_frame(const std::string& path, long frame);

// LAMMPS data file for `atom_style sphere` in 2-D, with a Velocities section. Mass is
// given through the density column as mass / (4/3 pi r^3): read_data of Debian 12's LAMMPS
// (20220106) turns density into mass with the sphere's volume even with `dimension 2`
// (later LAMMPS versions use pi r^2 in 2-D: there, re-set the masses with `set ... mass`,
// or read the dump, which carries them). Bumps get the first species' area density (their
// motion is prescribed by the script, so their mass does not matter).
void write_lammps_data(const H5mdFrame& f, const std::string& out);

// Appends one frame to a LAMMPS text dump (id type x y z vx vy vz radius omegaz mass).
void append_lammps_dump(const H5mdFrame& f, const std::string& out, bool truncate);

}  // namespace shearcell
