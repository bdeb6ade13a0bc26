// H5MD 1.1 writer on the HDF5 C API. Object timestamps are switched off so that equal runs
// give byte-identical files.
#include <hdf5.h>

#include <cstdio>
#include <stdexcept>

#include "io/output.hpp"

namespace shearcell {

namespace {

struct H {  // owns one HDF5 id
  hid_t id;
  herr_t (*close)(hid_t);
  H(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {
    if (id < 0) throw std::runtime_error("HDF5 call failed");
  }
  H(H&& o) noexcept : id(o.id), close(o.close) { o.id = -1; }
  ~H() {
    if (id >= 0) close(id);
  }
  H(const H&) = delete;
  operator hid_t() const { return id; }
};

hid_t gcpl() {
  static hid_t p = [] {
    hid_t q = H5Pcreate(H5P_GROUP_CREATE);
    H5Pset_obj_track_times(q, 0);
    return q;
  }();
  return p;
}

H group(hid_t parent, const char* name) { return H(H5Gcreate2(parent, name, H5P_DEFAULT, gcpl(), H5P_DEFAULT), H5Gclose); }

void attr_string(hid_t obj, const char* name, const std::string& value) {
  H type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  H space(H5Screate(H5S_SCALAR), H5Sclose);
  H a(H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  const char* p = value.c_str();
  H5Awrite(a, type, &p);
}

void attr_strings(hid_t obj, const char* name, const std::vector<std::string>& values) {
  H type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  hsize_t n = values.size();
  H space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  H a(H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  std::vector<const char*> p;
  for (const auto& v : values) p.push_back(v.c_str());
  H5Awrite(a, type, p.data());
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
  H a(H5Acreate2(obj, name, native<T>(), space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  H5Awrite(a, native<T>(), v.data());
}
void attr_num(hid_t obj, const char* name, double v) { attr_num<double>(obj, name, std::vector<double>{v}); }

template <class T>
H dataset(hid_t parent, const char* name, const T* data, std::vector<hsize_t> dims, const char* unit = nullptr) {
  H space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
  H dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  H5Pset_obj_track_times(dcpl, 0);
  H d(H5Dcreate2(parent, name, native<T>(), space, H5P_DEFAULT, dcpl, H5P_DEFAULT), H5Dclose);
  bool empty = false;
  for (hsize_t x : dims) empty = empty || x == 0;
  if (!empty && H5Dwrite(d, native<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    throw std::runtime_error(std::string("cannot write dataset ") + name);
  if (unit) attr_string(d, "unit", unit);
  return d;
}

// An H5MD time-dependent element: step, time, value.
template <class T>
void element(hid_t parent, const char* name, const std::vector<std::int64_t>& step,
             const std::vector<double>& time, const T* value, std::vector<hsize_t> vdims, const char* unit) {
  H g = group(parent, name);
  dataset(g, "step", step.data(), {step.size()});
  dataset(g, "time", time.data(), {time.size()}, "s");
  dataset(g, "value", value, vdims, unit);
}

}  // namespace

void write_h5md(const std::string& path, const World& w, const OutputBuffers& out, const RunInfo& info) {
  const std::string tmp = path + ".partial";
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  {
    H fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
    H5Pset_obj_track_times(fcpl, 0);
    H f(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, fcpl, H5P_DEFAULT), H5Fclose);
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
    {
      H particles = group(f, "particles");
      H disks = group(particles, "disks");
      {
        H box = group(disks, "box");
        attr_num<std::int32_t>(box, "dimension", {2});
        attr_strings(box, "boundary", {"none", "none"});
        const std::vector<double> edges = {2 * c.outer.radius, 2 * c.outer.radius};
        dataset(box, "edges", edges.data(), {2}, "m");
      }
      element(disks, "position", out.snap_step, out.snap_time, out.pos.data(), {T, N, 2}, "m");
      element(disks, "velocity", out.snap_step, out.snap_time, out.vel.data(), {T, N, 2}, "m s-1");
      element(disks, "angular_velocity", out.snap_step, out.snap_time, out.spin.data(), {T, N}, "s-1");
      dataset(disks, "radius", w.d.radius.data(), {N}, "m");
      dataset(disks, "species", w.d.species.data(), {N});
      dataset(disks, "mass", w.d.mass.data(), {N}, "kg");
    }
    {
      H obs = group(f, "observables");
      const hsize_t S = out.obs.size();
      for (std::size_t k = 0; k < kObservableNames.size(); ++k) {
        std::vector<double> col(S);
        for (hsize_t s = 0; s < S; ++s) col[s] = out.obs[s][k];
        element(obs, kObservableNames[k], out.obs_step, out.obs_time, col.data(), {S}, kObservableUnits[k]);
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
      dataset(g, "step", out.snap_step.data(), {T});
      dataset(g, "time", out.snap_time.data(), {T}, "s");
      dataset(g, "offset", out.contact_offset.data(), {out.contact_offset.size()});
      dataset(g, "i", i.data(), {M});
      attr_strings(g, "partner_kinds", {"disk", "inner ring", "outer ring", "inner bump", "outer bump"});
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
      H phases = group(scene, "phases");
      attr_num(phases, "compression_start", info.compression_start);
      attr_num(phases, "compression_end", info.compression_end);
      attr_num(phases, "relaxation_end", info.relaxation_end);
      attr_num(phases, "shear_start", info.relaxation_end);
    }
    {
      H params = group(f, "parameters");
      attr_string(params, "config", c.resolved.dump());
      attr_string(params, "derived", c.derived.dump());
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error("cannot rename " + tmp + " to " + path);
}

}  // namespace shearcell
