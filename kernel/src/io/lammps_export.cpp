#include "io/lammps_export.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "io/os_file.hpp"
#include "world/scene.hpp"

namespace shearcell {

namespace {

// One HDF5 id, closed on scope exit.
struct Id {
  hid_t id;
  herr_t (*close)(hid_t);
  Id(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {}
  ~Id() {
    if (id >= 0) close(id);
  }
  Id(Id&& o) noexcept : id(o.id), close(o.close) { o.id = -1; }
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  operator hid_t() const { return id; }
};

class Reader {
 public:
  explicit Reader(const std::string& path) : path_(path), f_(-1, H5Fclose) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    if (const std::string why = regular_file_problem(path); !why.empty()) throw std::runtime_error(path + ": " + why);
    f_.id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f_.id < 0) throw std::runtime_error(path + ": not an HDF5 file (or cannot be opened)");
  }
  bool exists(const std::string& p) const {
    // Each link along the path must exist before the next is asked for.
    std::size_t pos = 0;
    while ((pos = p.find('/', pos + 1)) != std::string::npos)
      if (H5Lexists(f_, p.substr(0, pos).c_str(), H5P_DEFAULT) <= 0) return false;
    return H5Lexists(f_, p.c_str(), H5P_DEFAULT) > 0;
  }
  Id open(const std::string& p) const {
    if (!exists(p)) fail(p, "missing");
    Id d(H5Dopen2(f_, p.c_str(), H5P_DEFAULT), H5Dclose);
    if (d.id < 0) fail(p, "not a dataset");
    return d;
  }
  std::vector<hsize_t> dims(const std::string& p) const {
    Id d = open(p);
    Id s(H5Dget_space(d), H5Sclose);
    const int r = H5Sget_simple_extent_ndims(s);
    std::vector<hsize_t> out(static_cast<std::size_t>(std::max(r, 0)));
    H5Sget_simple_extent_dims(s, out.data(), nullptr);
    return out;
  }
  // Rows [row, row + 1) of the first dimension (all of it for row < 0), as `mem` type.
  template <class T>
  std::vector<T> read(const std::string& p, hid_t mem, long row = -1) const {
    Id d = open(p);
    Id s(H5Dget_space(d), H5Sclose);
    const int r = H5Sget_simple_extent_ndims(s);
    std::vector<hsize_t> dm(static_cast<std::size_t>(std::max(r, 0)));
    H5Sget_simple_extent_dims(s, dm.data(), nullptr);
    std::size_t count = 1;
    for (int k = (row >= 0 ? 1 : 0); k < r; ++k) count *= dm[k];
    std::vector<T> out(count);
    if (count == 0) return out;
    if (row < 0) {
      if (H5Dread(d, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0) fail(p, "cannot be read");
      return out;
    }
    if (r < 1 || static_cast<hsize_t>(row) >= dm[0]) fail(p, "has no row " + std::to_string(row));
    std::vector<hsize_t> start(dm.size(), 0), cnt = dm;
    start[0] = static_cast<hsize_t>(row);
    cnt[0] = 1;
    H5Sselect_hyperslab(s, H5S_SELECT_SET, start.data(), nullptr, cnt.data(), nullptr);
    Id ms(H5Screate_simple(r, cnt.data(), nullptr), H5Sclose);
    if (H5Dread(d, mem, ms, s, H5P_DEFAULT, out.data()) < 0) fail(p, "cannot be read");
    return out;
  }
  bool has_attr(const std::string& obj, const char* name) const {
    return exists(obj) && H5Aexists_by_name(f_, obj.c_str(), name, H5P_DEFAULT) > 0;
  }
  double attr_double(const std::string& obj, const char* name) const {
    if (!exists(obj)) fail(obj, "missing");
    if (H5Aexists_by_name(f_, obj.c_str(), name, H5P_DEFAULT) <= 0) fail(obj + "@" + name, "missing");
    Id a(H5Aopen_by_name(f_, obj.c_str(), name, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    double v = 0;
    if (H5Aread(a, H5T_NATIVE_DOUBLE, &v) < 0) fail(obj + "@" + name, "cannot be read");
    return v;
  }
  std::string attr_string(const std::string& obj, const char* name) const {
    if (!exists(obj)) fail(obj, "missing");
    if (H5Aexists_by_name(f_, obj.c_str(), name, H5P_DEFAULT) <= 0) fail(obj + "@" + name, "missing");
    Id a(H5Aopen_by_name(f_, obj.c_str(), name, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    Id ft(H5Aget_type(a), H5Tclose);
    if (H5Tget_class(ft) != H5T_STRING) fail(obj + "@" + name, "is not a string");
    if (H5Tis_variable_str(ft) > 0) {
      Id mt(H5Tcopy(H5T_C_S1), H5Tclose);
      H5Tset_size(mt, H5T_VARIABLE);
      H5Tset_cset(mt, H5Tget_cset(ft));
      char* p = nullptr;
      if (H5Aread(a, mt, &p) < 0) fail(obj + "@" + name, "cannot be read");
      std::string s = p ? p : "";
      Id sp(H5Aget_space(a), H5Sclose);
      H5Dvlen_reclaim(mt, sp, H5P_DEFAULT, &p);
      return s;
    }
    const std::size_t n = H5Tget_size(ft);
    std::string s(n, '\0');
    if (H5Aread(a, ft, s.data()) < 0) fail(obj + "@" + name, "cannot be read");
    s.resize(std::min(s.size(), s.find('\0')));
    return s;
  }
  [[noreturn]] void fail(const std::string& p, const std::string& why) const {
    throw std::runtime_error(path_ + ": " + p + " " + why + " (docs/data-format.md)");
  }

 private:
  std::string path_;
  Id f_;
};

constexpr const char* kDisks = "/particles/disks";

H5mdRing read_ring(const Reader& r, const std::string& g) {
  H5mdRing ring;
  ring.radius = r.attr_double(g, "radius");
  ring.omega = r.attr_double(g, "omega");
  ring.bump_radius = r.attr_double(g, "bump_radius");
  ring.bump_offset = r.attr_double(g, "bump_offset");
  ring.bump_angle0 = r.read<double>(g + "/bump_angle0", H5T_NATIVE_DOUBLE);
  return ring;
}

// The kernel's placement of the bumps (model/walls.cpp, Bumps::place), for a ring at its
// final radius turned by `angle`.
void place_bumps(H5mdRing& ring) {
  const double rc = ring.radius + ring.bump_offset, c = std::cos(ring.angle), s = std::sin(ring.angle);
  for (double a0 : ring.bump_angle0) {
    const double c0 = std::cos(a0), s0 = std::sin(a0);
    const double ux = c0 * c - s0 * s, uy = s0 * c + c0 * s;
    ring.bx.push_back(rc * ux);
    ring.by.push_back(rc * uy);
    ring.bvx.push_back(-ring.omega * rc * uy);
    ring.bvy.push_back(ring.omega * rc * ux);
  }
}

}  // namespace

std::size_t h5md_frame_count(const std::string& path) {
  Reader r(path);
  const auto d = r.dims(std::string(kDisks) + "/position/value");
  return d.empty() ? 0 : static_cast<std::size_t>(d[0]);
}

H5mdFrame read_h5md_frame(const std::string& path, long frame) {
  Reader r(path);
  H5mdFrame f;
  f.path = path;
  const std::string D = kDisks;
  const auto dims = r.dims(D + "/position/value");
  if (dims.size() != 3 || dims[2] != 2) r.fail(D + "/position/value", "is not [T, N, 2]");
  f.frames = static_cast<std::size_t>(dims[0]);
  const std::size_t n = static_cast<std::size_t>(dims[1]);
  if (f.frames == 0) throw std::runtime_error(path + ": the run has no snapshots (output.snapshots.count = 0)");
  const long idx = frame < 0 ? static_cast<long>(f.frames) + frame : frame;
  if (idx < 0 || idx >= static_cast<long>(f.frames))
    throw std::runtime_error(path + ": no frame " + std::to_string(frame) + " (it has " + std::to_string(f.frames) +
                             ", numbered 0.." + std::to_string(f.frames - 1) + " or -1 from the end)");
  f.index = static_cast<std::size_t>(idx);
  f.step = r.read<std::int64_t>(D + "/position/step", H5T_NATIVE_INT64, idx)[0];
  f.time = r.read<double>(D + "/position/time", H5T_NATIVE_DOUBLE, idx)[0];
  const auto pos = r.read<double>(D + "/position/value", H5T_NATIVE_DOUBLE, idx);
  const auto vel = r.read<double>(D + "/velocity/value", H5T_NATIVE_DOUBLE, idx);
  f.w = r.read<double>(D + "/angular_velocity/value", H5T_NATIVE_DOUBLE, idx);
  f.radius = r.read<double>(D + "/radius", H5T_NATIVE_DOUBLE);
  f.mass = r.read<double>(D + "/mass", H5T_NATIVE_DOUBLE);
  f.species = r.read<std::int32_t>(D + "/species", H5T_NATIVE_INT32);
  if (vel.size() != 2 * n || f.w.size() != n || f.radius.size() != n || f.mass.size() != n || f.species.size() != n)
    r.fail(D, "datasets disagree on the number of disks");
  f.x.resize(n), f.y.resize(n), f.vx.resize(n), f.vy.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    f.x[i] = pos[2 * i];
    f.y[i] = pos[2 * i + 1];
    f.vx[i] = vel[2 * i];
    f.vy[i] = vel[2 * i + 1];
  }
  f.box_edge = r.read<double>(D + "/box/edges", H5T_NATIVE_DOUBLE)[0];
  f.config = r.attr_string("/parameters", "config");
  // The start of the measured phase (/scene/phases@measured names it; files without the
  // attribute measure shear); a file whose /scene/phases holds attributes only has it as
  // /scene/phases@shear_start.
  const std::string measured = std::string("/scene/phases/") + (r.has_attr("/scene/phases", "measured")
                                                                   ? r.attr_string("/scene/phases", "measured")
                                                                   : std::string(kShear));
  f.measured_start = r.exists(measured) || !r.exists("/scene/phases") ? r.attr_double(measured, "start")
                                                                       : r.attr_double("/scene/phases", "shear_start");
  const auto cfg = nlohmann::json::parse(f.config);
  f.n_species = cfg.at("species").size();
  for (std::int32_t s : f.species)
    if (s < 0 || static_cast<std::size_t>(s) >= f.n_species) r.fail(D + "/species", "holds an unknown species");
  f.inner = read_ring(r, "/walls/inner");
  f.outer = read_ring(r, "/walls/outer");
  // Snapshots are taken during the measured phase, where each ring is at its final radius
  // and has turned by omega (t - its start).
  for (H5mdRing* ring : {&f.inner, &f.outer}) {
    ring->angle = f.time >= f.measured_start ? ring->omega * (f.time - f.measured_start) : 0.0;
    place_bumps(*ring);
  }
  return f;
}

namespace {

struct Atom {
  long id;
  int type;
  double x, y, vx, vy, radius, w, mass;
};

std::vector<Atom> atoms_of(const H5mdFrame& f) {
  std::vector<Atom> a;
  const std::size_t n = f.x.size();
  for (std::size_t i = 0; i < n; ++i)
    a.push_back({long(i) + 1, f.species[i] + 1, f.x[i], f.y[i], f.vx[i], f.vy[i], f.radius[i], f.w[i], f.mass[i]});
  // Bumps: prescribed motion; a nominal mass (the first species' density) for LAMMPS.
  const double area_density = f.mass.empty() ? 1.0 : f.mass[0] / (M_PI * f.radius[0] * f.radius[0]);
  int t = static_cast<int>(f.n_species) + 1;
  for (const H5mdRing* ring : {&f.inner, &f.outer}) {
    for (std::size_t k = 0; k < ring->bx.size(); ++k)
      a.push_back({long(a.size()) + 1, t, ring->bx[k], ring->by[k], ring->bvx[k], ring->bvy[k], ring->bump_radius,
                   ring->omega, area_density * M_PI * ring->bump_radius * ring->bump_radius});
    ++t;
  }
  return a;
}

struct File {
  std::FILE* f;
  explicit File(const std::string& p, const char* mode) : f(std::fopen(p.c_str(), mode)) {
    if (!f) throw std::runtime_error("cannot write " + p);
  }
  ~File() {
    if (f) std::fclose(f);
  }
  void close(const std::string& p) {
    const bool bad = std::ferror(f) != 0;
    if (std::fclose(f) != 0 || bad) {
      f = nullptr;
      throw std::runtime_error("cannot write " + p);
    }
    f = nullptr;
  }
};

}  // namespace

void write_lammps_data(const H5mdFrame& f, const std::string& out) {
  const std::vector<Atom> atoms = atoms_of(f);
  const double L = 0.5 * f.box_edge + 0.05 * f.box_edge;  // the outer ring and a margin
  File o(out, "w");
  std::fprintf(o.f,
               "LAMMPS data file (atom_style sphere, 2-D; density = mass / (4/3 pi r^3)) from shearcell export: %s frame %zu of %zu, step %lld, "
               "t = %.17g s; rings: inner R %.17g omega %.17g angle %.17g, outer R %.17g omega %.17g angle %.17g\n\n",
               f.path.c_str(), f.index, f.frames, static_cast<long long>(f.step), f.time, f.inner.radius,
               f.inner.omega, f.inner.angle, f.outer.radius, f.outer.omega, f.outer.angle);
  std::fprintf(o.f, "%zu atoms\n%zu atom types\n\n", atoms.size(), f.n_species + 2);
  std::fprintf(o.f, "%.17g %.17g xlo xhi\n%.17g %.17g ylo yhi\n-0.5 0.5 zlo zhi\n\n", -L, L, -L, L);
  // Columns of atom_style sphere: atom-ID atom-type diameter density x y z.
  std::fprintf(o.f, "Atoms # sphere\n\n");
  for (const Atom& a : atoms)
    std::fprintf(o.f, "%ld %d %.17g %.17g %.17g %.17g 0\n", a.id, a.type, 2 * a.radius,
                 a.mass / (4.0 / 3.0 * M_PI * a.radius * a.radius * a.radius), a.x, a.y);
  std::fprintf(o.f, "\nVelocities\n\n");
  for (const Atom& a : atoms) std::fprintf(o.f, "%ld %.17g %.17g 0 0 0 %.17g\n", a.id, a.vx, a.vy, a.w);
  o.close(out);
}

void append_lammps_dump(const H5mdFrame& f, const std::string& out, bool truncate) {
  const std::vector<Atom> atoms = atoms_of(f);
  const double L = 0.5 * f.box_edge + 0.05 * f.box_edge;
  File o(out, truncate ? "w" : "a");
  std::fprintf(o.f, "ITEM: TIMESTEP\n%lld\nITEM: TIME\n%.17g\nITEM: NUMBER OF ATOMS\n%zu\n",
               static_cast<long long>(f.step), f.time, atoms.size());
  std::fprintf(o.f, "ITEM: BOX BOUNDS ff ff pp\n%.17g %.17g\n%.17g %.17g\n-0.5 0.5\n", -L, L, -L, L);
  std::fprintf(o.f, "ITEM: ATOMS id type x y z vx vy vz radius omegaz mass\n");
  for (const Atom& a : atoms)
    std::fprintf(o.f, "%ld %d %.17g %.17g 0 %.17g %.17g 0 %.17g %.17g %.17g\n", a.id, a.type, a.x, a.y, a.vx, a.vy,
                 a.radius, a.w, a.mass);
  o.close(out);
}

}  // namespace shearcell
