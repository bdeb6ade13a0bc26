// H5MD 1.1 writer on the HDF5 C API. The file is built in memory (HDF5's core driver, no
// backing store), so HDF5 itself never writes to the disk: the image is then sealed with its
// checksum and written, flushed, checked and renamed by write_sealed_result() (result_file.hpp),
// whose every call is checked. (An HDF5 file that fails to flush on a full disk cannot be closed
// cleanly: the library retries at exit and crashed there, SIGSEGV in H5F__close_cb.) Object
// timestamps are off, so equal runs give byte-identical files.
#include <hdf5.h>

#include <stdexcept>

#include "io/output.hpp"
#include "io/os_file.hpp"
#include "io/result_file.hpp"

namespace shearcell {

namespace {

// The innermost message of HDF5's error stack, for an error message.
std::string h5_reason() {
  std::string out;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD,
           [](unsigned, const H5E_error2_t* e, void* data) -> herr_t {
             auto* s = static_cast<std::string*>(data);
             if (s->empty() && e->desc) *s = e->desc;
             return 0;
           },
           &out);
  return out.empty() ? "HDF5 error" : out;
}

[[noreturn]] void h5_fail(const std::string& what) {
  throw IoError("cannot build the HDF5 image (" + what + "): " + h5_reason());
}

void check(herr_t rc, const std::string& what) {
  if (rc < 0) h5_fail(what);
}

struct H {  // owns one HDF5 id
  hid_t id;
  herr_t (*close)(hid_t);
  H(hid_t i, herr_t (*c)(hid_t), const std::string& what = "create") : id(i), close(c) {
    if (id < 0) h5_fail(what);
  }
  H(H&& o) noexcept : id(o.id), close(o.close) { o.id = -1; }
  ~H() {
    if (id >= 0) close(id);
  }
  H(const H&) = delete;
  operator hid_t() const { return id; }
};

// Group and dataset creation properties: no object timestamps (byte-identical files).
H no_times(hid_t cls) {
  H p(H5Pcreate(cls), H5Pclose, "property list");
  check(H5Pset_obj_track_times(p, 0), "property list");
  return p;
}

H group(hid_t parent, const char* name) {
  H gcpl = no_times(H5P_GROUP_CREATE);
  return H(H5Gcreate2(parent, name, H5P_DEFAULT, gcpl, H5P_DEFAULT), H5Gclose, std::string("group ") + name);
}

void attr_string(hid_t obj, const char* name, const std::string& value) {
  H type(H5Tcopy(H5T_C_S1), H5Tclose);
  check(H5Tset_size(type, H5T_VARIABLE), name);
  check(H5Tset_cset(type, H5T_CSET_UTF8), name);
  H space(H5Screate(H5S_SCALAR), H5Sclose);
  H a(H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, std::string("attribute ") + name);
  const char* p = value.c_str();
  check(H5Awrite(a, type, &p), std::string("attribute ") + name);
}

void attr_strings(hid_t obj, const char* name, const std::vector<std::string>& values) {
  H type(H5Tcopy(H5T_C_S1), H5Tclose);
  check(H5Tset_size(type, H5T_VARIABLE), name);
  check(H5Tset_cset(type, H5T_CSET_UTF8), name);
  hsize_t n = values.size();
  H space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  H a(H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, std::string("attribute ") + name);
  std::vector<const char*> p;
  for (const auto& v : values) p.push_back(v.c_str());
  check(H5Awrite(a, type, p.data()), std::string("attribute ") + name);
}

template <class T>
hid_t native();
template <> hid_t native<double>() { return H5T_NATIVE_DOUBLE; }
template <> hid_t native<float>() { return H5T_NATIVE_FLOAT; }
template <> hid_t native<std::int64_t>() { return H5T_NATIVE_INT64; }
template <> hid_t native<std::int32_t>() { return H5T_NATIVE_INT32; }
template <> hid_t native<std::int8_t>() { return H5T_NATIVE_INT8; }

template <class T>
void attr_num(hid_t obj, const char* name, const std::vector<T>& v) {
  hsize_t n = v.size();
  H space(n == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr), H5Sclose);
  H a(H5Acreate2(obj, name, native<T>(), space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, std::string("attribute ") + name);
  check(H5Awrite(a, native<T>(), v.data()), std::string("attribute ") + name);
}
void attr_num(hid_t obj, const char* name, double v) { attr_num<double>(obj, name, std::vector<double>{v}); }

template <class T>
void dataset(hid_t parent, const char* name, const T* data, std::vector<hsize_t> dims, const char* unit = nullptr) {
  H space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
  H dcpl = no_times(H5P_DATASET_CREATE);
  H d(H5Dcreate2(parent, name, native<T>(), space, H5P_DEFAULT, dcpl, H5P_DEFAULT), H5Dclose,
      std::string("dataset ") + name);
  bool empty = false;
  for (hsize_t x : dims) empty = empty || x == 0;
  if (!empty) check(H5Dwrite(d, native<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data), std::string("dataset ") + name);
  if (unit) attr_string(d, "unit", unit);
}

// The step and time of one time series, written once (in `owner`) and hard-linked into every
// other element that shares them, as H5MD 1.1 recommends.
struct TimeSeries {
  const std::vector<std::int64_t>& step;
  const std::vector<double>& time;
  hid_t owner = -1;  // the group holding the datasets, once written
};

void step_time(hid_t g, TimeSeries& ts) {
  if (ts.owner < 0) {
    dataset(g, "step", ts.step.data(), {ts.step.size()});
    dataset(g, "time", ts.time.data(), {ts.time.size()}, "s");
    ts.owner = g;
    return;
  }
  H lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
  check(H5Lcreate_hard(ts.owner, "step", g, "step", lcpl, H5P_DEFAULT), "link step");
  check(H5Lcreate_hard(ts.owner, "time", g, "time", lcpl, H5P_DEFAULT), "link time");
}

// An H5MD time-dependent element: step, time, value. The group stays open while others link
// to its step and time, so it is returned.
template <class T>
H element(hid_t parent, const char* name, TimeSeries& ts, const T* value, std::vector<hsize_t> vdims, const char* unit) {
  H g = group(parent, name);
  step_time(g, ts);
  dataset(g, "value", value, vdims, unit);
  return g;
}

std::string build_image(const World& w, const OutputBuffers& out, const RunInfo& info) {
  H fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
  check(H5Pset_obj_track_times(fcpl, 0), "file properties");
  check(H5Pset_userblock(fcpl, kUserblockSize), "file properties");
  H fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  check(H5Pset_fapl_core(fapl, 4 << 20, 0), "file properties");  // in memory, no backing store
  H f(H5Fcreate("shearcell-result-image", H5F_ACC_TRUNC, fcpl, fapl), H5Fclose, "file");
  const Config& c = w.cfg;
  const hsize_t T = out.snap_step.size(), N = out.n;
  {
    H h5md = group(f, "h5md");
    attr_num<std::int32_t>(h5md, "version", {1, 1});
    H author = group(h5md, "author");
    attr_string(author, "name", c.author);
    H creator = group(h5md, "creator");
    attr_string(creator, "name", "shearcell");
    attr_string(creator, "version", info.git_revision);
  }
  TimeSeries snaps{out.snap_step, out.snap_time};
  H particles = group(f, "particles");
  H disks = group(particles, "disks");
  {
    H box = group(disks, "box");
    attr_num<std::int32_t>(box, "dimension", {2});
    attr_strings(box, "boundary", {"none", "none"});
    const std::vector<double> edges = {2 * c.outer.radius, 2 * c.outer.radius};
    dataset(box, "edges", edges.data(), {2}, "m");
  }
  H position = element(disks, "position", snaps, out.pos.data(), {T, N, 2}, "m");
  element(disks, "velocity", snaps, out.vel.data(), {T, N, 2}, "m s-1");
  element(disks, "angular_velocity", snaps, out.spin.data(), {T, N}, "s-1");
  dataset(disks, "radius", w.d.radius.data(), {N}, "m");
  dataset(disks, "species", w.d.species.data(), {N});
  dataset(disks, "mass", w.d.mass.data(), {N}, "kg");
  {
    H obs = group(f, "observables");
    const hsize_t S = out.obs.size();
    TimeSeries series{out.obs_step, out.obs_time};
    std::vector<H> keep;
    for (std::size_t k = 0; k < kObservableNames.size(); ++k) {
      std::vector<double> col(S);
      for (hsize_t s = 0; s < S; ++s) col[s] = out.obs[s][k];
      keep.push_back(element(obs, kObservableNames[k], series, col.data(), {S}, kObservableUnits[k]));
    }
  }
  if (c.write_contacts) {
    H g = group(f, "contacts");
    const hsize_t M = out.contacts.size();
    std::vector<std::int32_t> i(M), j(M);
    std::vector<std::int8_t> kind(M);
    std::vector<float> normal(2 * M), fn(M), ft(M);
    for (hsize_t m = 0; m < M; ++m) {
      const ContactRow& r = out.contacts[m];
      i[m] = r.i;
      j[m] = r.j;
      kind[m] = r.kind;
      normal[2 * m] = r.nx;
      normal[2 * m + 1] = r.ny;
      fn[m] = r.fn;
      ft[m] = r.ft;
    }
    step_time(g, snaps);
    dataset(g, "offset", out.contact_offset.data(), {out.contact_offset.size()});
    dataset(g, "i", i.data(), {M});
    std::vector<std::string> kinds;
    for (const auto& k : kPartnerKinds) kinds.push_back(k.name);
    attr_strings(g, "partner_kinds", kinds);
    dataset(g, "partner_kind", kind.data(), {M});
    dataset(g, "j", j.data(), {M});
    dataset(g, "normal", normal.data(), {M, 2});
    dataset(g, "fn", fn.data(), {M}, "N");
    dataset(g, "ft", ft.data(), {M}, "N");
  }
  {
    H walls = group(f, "walls");
    const Ring* rings[] = {&w.inner, &w.outer};
    const RingConfig* rcs[] = {&c.inner, &c.outer};
    const char* names[] = {"inner", "outer"};
    for (int k = 0; k < 2; ++k) {
      H g = group(walls, names[k]);
      attr_num(g, "radius", rcs[k]->radius);
      attr_num(g, "omega", rcs[k]->omega);
      attr_num(g, "bump_radius", rcs[k]->bump_radius);
      attr_num(g, "bump_offset", rcs[k]->bump_offset);
      attr_num<std::int64_t>(g, "bump_count", {static_cast<std::int64_t>(rings[k]->bump_angle0.size())});
      dataset(g, "bump_angle0", rings[k]->bump_angle0.data(), {rings[k]->bump_angle0.size()}, "rad");
    }
  }
  {
    H scene = group(f, "scene");
    dataset(scene, "initial_position", out.initial_pos.data(), {out.initial_pos.size() / 2, 2}, "m");
    dataset(scene, "compressed_position", out.compressed_pos.data(), {out.compressed_pos.size() / 2, 2}, "m");
    // The scene's phases in time order: their names as an attribute, and one group each.
    H phases = group(scene, "phases");
    std::vector<std::string> names;
    for (const Phase& p : info.phases) names.push_back(p.name);
    attr_strings(phases, "names", names);
    attr_string(phases, "measured", info.measured);
    for (const Phase& p : info.phases) {
      H g = group(phases, p.name.c_str());
      attr_num(g, "start", p.start);
      attr_num(g, "end", p.end);
      attr_string(g, "unit", "s");
    }
  }
  {
    H params = group(f, "parameters");
    attr_string(params, "config", c.resolved.dump());
    attr_string(params, "derived", c.derived.dump());
  }
  check(H5Fflush(f, H5F_SCOPE_GLOBAL), "flush");
  const ssize_t n = H5Fget_file_image(f, nullptr, 0);
  if (n <= 0) h5_fail("file image size");
  std::string image(static_cast<std::size_t>(n), '\0');
  if (H5Fget_file_image(f, image.data(), image.size()) != n) h5_fail("file image");
  return image;
}

}  // namespace

void write_h5md(const std::string& path, const World& w, const OutputBuffers& out, const RunInfo& info) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  std::string image = build_image(w, out, info);
  write_sealed_result(path, image);
}

}  // namespace shearcell
