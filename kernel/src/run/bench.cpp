#include "run/bench.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <map>
#include <memory>
#include <stdexcept>

#include "io/config.hpp"
#include "io/keys.hpp"
#include "model/laws/laws.hpp"
#include "io/lammps_export.hpp"
#include "run/simulation.hpp"
#include "run/transplant.hpp"

namespace shearcell {

nlohmann::json bench_config() {
  return {{"bottom_friction", {{"mu", 2e-5}}},
          {"protocol", {{"relax_time", 1.0}, {"shear_time", 600.0}}},
          {"output", {{"snapshots", {{"count", 0}}}}}};
}

const std::vector<BenchCase>& bench_cases() {
  using nlohmann::json;
  static const std::vector<BenchCase> cases = [] {
    std::vector<BenchCase> c;
    auto add = [&](std::string name, std::string what, json patch) {
      BenchCase b;
      b.name = std::move(name);
      b.what = std::move(what);
      b.patch = std::move(patch);
      c.push_back(b);
      return &c.back();
    };
    add("sheared", "the reference: Table II, Eq. 4 friction, mu_bottom 2e-5, bumps, no output", json::object());
    {
      // What the kernel cannot do without on this state: the ring motion, the force pass
      // (disk-disk, disk-bump, bottom friction) and the integration. The other cases' time
      // over this one is the overhead of everything else (overheads_over_floor).
      BenchCase* b = add("floor", "the reference's essential step alone: ring motion, force pass, integration; no "
                                  "overlap or finiteness checks, the neighbour search's time left out",
                         json::object());
      b->floor = true;
    }
    {
      BenchCase* b = add("rest", "a packing at rest: the reference cell, rings still, 50 s after relaxation "
                                 "(velocities decayed to ~1e-305 m/s; subnormal without FTZ/DAZ)",
                         {{"walls", {{"inner", {{"omega", 0.0}}}}}});
      b->own_state = true;
      b->warm = 50.0;
    }
    // One case per law of the tangential and damping lists other than the reference's, from the
    // lists themselves, so that a new law has its case: "tangential-spring", "normal-clamp".
    // The elastic laws are not among them: another elastic law's k_n is another quantity (its
    // unit differs), so Table II's value would not make the same cell.
    auto law_cases = [&](auto list, const char* key, const char* prefix) {
      const std::string reference = config_key(std::string("contact.") + key).value.get<std::string>();
      for (const auto& [name, doc] : names_of(list))
        if (name != reference)
          add(std::string(prefix) + "-" + name, "contact." + std::string(key) + " " + name + ": " + doc,
              {{"contact", {{key, name}}}});
    };
    law_cases(TangentialLaws{}, "tangential_law", "tangential");
    law_cases(DampingLaws{}, "normal_law", "normal");
    {
      // Thread CPU time would add up both threads' time; what a second core buys is time.
      BenchCase* b = add("two-threads", "the reference on two threads in one run (numerics.threads = 2), timed by "
                                        "the wall clock: compare with the sheared case on a quiet machine",
                         {{"numerics", {{"threads", 2}}}});
      b->wall_time = true;
    }
    add("no-bottom-friction", "mu_bottom = 0 (Eq. 7 not evaluated)", {{"bottom_friction", {{"mu", 0.0}}}});
    {
      // The smooth rings stand where the bumps' tips stood, so that the packing keeps its
      // contacts (smooth_walls() below).
      BenchCase* b = add("smooth-walls", "rings without bumps, each smooth ring moved to where the bumps' tips stood",
                         json::object());
      b->smooth_walls = true;
    }
    {
      BenchCase* b = add("snapshots", "a snapshot (positions, velocities, spins) every 0.2 s, the paper's rate",
                         json::object());
      b->snapshot_every = -1;  // 0.2 s
    }
    {
      BenchCase* b = add("snapshots-500", "a snapshot every 500 steps", json::object());
      b->snapshot_every = 500;
    }
    {
      BenchCase* b = add("contacts", "snapshots every 0.2 s with contact output", {{"output", {{"contacts", true}}}});
      b->snapshot_every = -1;
    }
    {
      BenchCase* b = add("contacts-500", "snapshots every 500 steps with contact output",
                         {{"output", {{"contacts", true}}}});
      b->snapshot_every = 500;
    }
    {
      BenchCase* b = add("particles", "the same disks and rings as a 'particles' scene (walls.enabled)",
                         {{"walls", {{"enabled", true}}}});
      b->particles = true;
    }
    {
      BenchCase* b = add("particles-free", "the same disks as a 'particles' scene without rings: nothing holds "
                                           "the packing, it expands (fewer contacts)",
                         {{"walls", {{"enabled", false}}}});
      b->particles = true;
    }
    add("gear", "Gear 5-value predictor-corrector", {{"numerics", {{"integrator", "gear"}}}});
    add("euler", "symplectic Euler", {{"numerics", {{"integrator", "euler"}}}});
    add("lammps-model", "the model of the LAMMPS race: 'clamp', no bottom friction (bench/lammps_race.py)",
        {{"contact", {{"normal_law", "clamp"}}}, {"bottom_friction", {{"mu", 0.0}}}});
    return c;
  }();
  return cases;
}

namespace {

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// The disks of `s` as a `particles` scene. With rings (walls.enabled), the scene starts
// with the rings at angle 0, so the disks are turned back by the inner ring's angle (the
// outer ring of the cases does not turn) to sit where they sat against the bumps.
nlohmann::json particles_config(const nlohmann::json& base, const DiskState& s, const World& src) {
  nlohmann::json j = base;
  const bool rings = j.contains("walls") && j["walls"].value("enabled", false);
  if (rings && src.outer.angle != 0) throw std::runtime_error("bench: particles case needs the outer ring at rest");
  const double a = rings ? -src.inner.angle : 0.0, c = std::cos(a), sn = std::sin(a);
  nlohmann::json ps = nlohmann::json::array();
  for (std::size_t i = 0; i < s.x.size(); ++i)
    ps.push_back({{"position", {c * s.x[i] - sn * s.y[i], sn * s.x[i] + c * s.y[i]}},
                  {"velocity", {c * s.vx[i] - sn * s.vy[i], sn * s.vx[i] + c * s.vy[i]}}, {"spin", s.w[i]},
                  {"radius", src.d.radius[i]}, {"mass", src.d.mass[i]}, {"species", src.d.species[i]}});
  j["scene"] = "particles";
  j["particles"] = ps;
  if (!rings) j.erase("walls");
  j.erase("fill");
  j["protocol"] = {{"shear_time", 1e4}};
  return j;
}

double contacts_per_disk(const World& w) {
  long contacts = 0;
  for (std::size_t i = 0; i < w.d.n; ++i)
    for (std::int32_t k = w.table.start[i]; k < w.table.start[i + 1]; ++k) {
      const std::int32_t q = w.table.nbr[k];
      const double sum = w.d.radius[i] + w.d.radius[q];
      if (std::hypot(w.d.x[q] - w.d.x[i], w.d.y[q] - w.d.y[i]) < sum) ++contacts;
    }
  return 2.0 * double(contacts) / double(w.d.n);
}

// The rings of `cfg` without bumps, each smooth cylinder moved to the tips of its bumps
// (inner: centre radius + bump radius; outer: centre radius - bump radius).
void smooth_walls(nlohmann::json& cfg) {
  for (const char* k : {"inner", "outer"}) {
    nlohmann::json& r = cfg["walls"][k];
    const double tip = r["radius"].get<double>() + r["bump_offset"].get<double>() +
                       (std::string(k) == "inner" ? 1.0 : -1.0) * r["bump_radius"].get<double>();
    r["radius"] = tip;
    r["bump_radius"] = 0.0;
    r["bump_offset"] = 0.0;
  }
}

const BenchCase& find_case(const std::string& name) {
  for (const BenchCase& c : bench_cases())
    if (c.name == name) return c;
  throw ConfigError("bench: no case '" + name + "' (shearcell bench --list)");
}

struct Running {
  const BenchCase* c;
  std::unique_ptr<Simulation> sim;
  long snap_every = 0;
};

}  // namespace

std::vector<BenchRow> run_bench_cases(const std::vector<std::string>& names, const BenchOptions& o) {
  std::vector<const BenchCase*> cases;
  for (const auto& n : names) cases.push_back(&find_case(n));
  const bool need_ref = std::any_of(cases.begin(), cases.end(), [](const BenchCase* c) { return !c->own_state; });

  // The reference state: compression, relaxation and `warm` s of shear.
  std::unique_ptr<Simulation> ref;
  DiskState ref_state;
  auto prepare = [&](const nlohmann::json& cfg, double warm, const char* name) {
    auto sim = std::make_unique<Simulation>(parse_config(cfg));
    World& w = sim->world();
    sim->init();
    const long prep = std::lround((sim->schedule().measured_start() + warm) / w.dt);
    if (o.verbose)
      std::fprintf(stderr, "bench: %s: %zu disks, preparing %ld steps (compression, relaxation, %.1f s)\n", name,
                   w.d.n, prep, warm);
    const double c0 = thread_cpu_seconds();
    sim->advance(prep);
    if (o.verbose) std::fprintf(stderr, "bench: %s: prepared in %.1f s cpu\n", name, thread_cpu_seconds() - c0);
    return sim;
  };
  nlohmann::json base = o.base;
  if (!o.state_path.empty()) {
    const H5mdFrame f = read_h5md_frame(o.state_path, o.state_frame);
    base = nlohmann::json::parse(f.config);
    if (base.contains("fill")) base["fill"].erase("phi");  // the counts are resolved
    base["output"]["snapshots"]["count"] = 0;
    base["output"]["contacts"] = false;
    ref_state = DiskState{f.x, f.y, f.vx, f.vy, f.w, static_cast<long>(f.step)};
    if (need_ref) {
      ref = std::make_unique<Simulation>(parse_config(base));
      transplant(ref_state, *ref, true);
      if (o.verbose)
        std::fprintf(stderr, "bench: reference state: %s frame %zu of %zu (t = %.3f s), %zu disks\n",
                     o.state_path.c_str(), f.index, f.frames, f.time, f.x.size());
    }
  } else if (need_ref) {
    ref = prepare(base, o.warm, "reference state");
    ref_state = capture(*ref);
  }

  std::vector<Running> run;
  for (const BenchCase* c : cases) {
    Running r{c, nullptr, 0};
    // A case on the reference state starts from the reference run's resolved config (the
    // disk counts fixed, so a patch of the rings cannot change the disks), patched.
    nlohmann::json cfg = base;
    if (!c->own_state) {
      const World* src = ref ? &ref->world() : nullptr;
      for (const Running& q : run)
        if (!src && q.c->name == "sheared") src = &q.sim->world();
      cfg = src->cfg.resolved;
      cfg["fill"].erase("phi");
    }
    cfg.merge_patch(c->patch);
    if (c->smooth_walls) smooth_walls(cfg);
    if (c->own_state) {
      r.sim = prepare(cfg, c->warm, c->name.c_str());
    } else if (c->name == "sheared" && !c->particles) {
      r.sim = std::move(ref);  // the reference run itself goes on
      ref = nullptr;
    } else {
      const World* src = ref ? &ref->world() : nullptr;
      std::unique_ptr<Simulation> tmp;
      if (!src) {  // the reference run was handed to `sheared`: look for it
        for (const Running& q : run)
          if (q.c->name == "sheared") src = &q.sim->world();
      }
      if (c->particles) cfg = particles_config(cfg, ref_state, *src);
      r.sim = std::make_unique<Simulation>(parse_config(cfg));
      transplant(ref_state, *r.sim, !c->particles);
      r.sim->advance(2000);  // settle: near list, spring history
    }
    const World& w = r.sim->world();
    r.snap_every = c->snapshot_every < 0 ? std::max(1L, std::lround(0.2 / w.dt)) : c->snapshot_every;
    run.push_back(std::move(r));
  }

  std::vector<BenchRow> rows(run.size());
  for (int rep = 0; rep < o.repeat; ++rep) {
    for (std::size_t k = 0; k < run.size(); ++k) {
      Running& r = run[k];
      Simulation& sim = *r.sim;
      World& w = sim.world();
      const long steps = std::max(1L, std::lround(double(o.steps) * r.c->steps_factor));
      const long builds0 = w.search.builds(), compactions0 = w.search.compactions();
      const double c0 = thread_cpu_seconds();
      const auto t0 = std::chrono::steady_clock::now();
      double search_s = 0;
      if (r.c->floor) {
        search_s = sim.advance_floor(steps);
      } else if (r.snap_every > 0) {
        long done = 0;
        while (done < steps) {
          const long batch = std::min(r.snap_every - 1, steps - done);
          sim.advance(batch);
          done += batch;
          if (done < steps) {
            sim.snapshot();
            ++done;
          }
        }
      } else {
        sim.advance(steps);
      }
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double cpu = thread_cpu_seconds() - c0;
      const double per = 1e9 / (double(steps) * double(w.d.n));
      const double ns = ((r.c->wall_time ? wall : cpu) - search_s) * per;
      rows[k].name = r.c->name;
      rows[k].what = r.c->what;
      rows[k].ns.push_back(ns);
      rows[k].last = {ns, contacts_per_disk(w), w.search.builds() - builds0, steps, w.d.n, search_s * per};
      if (o.verbose)
        std::fprintf(stderr,
                     "bench: %-18s round %d: %.3f s cpu, %.3f s wall, %.2f ns; table %.2f disk and %.2f bump "
                     "entries per disk (%.2f in the force pass), %ld rebuilds, %ld near-list refreshes\n",
                     r.c->name.c_str(), rep + 1, cpu, wall, ns, double(w.table.nbr.size()) / w.d.n,
                     double(w.table.bnbr.size()) / w.d.n, double(w.table.pass_j.size()) / w.d.n,
                     w.search.builds() - builds0, w.search.compactions() - compactions0);
    }
  }
  return rows;
}

std::vector<std::pair<std::string, double>> overheads_over_floor(const std::vector<BenchRow>& rows) {
  auto least = [](const BenchRow& r) { return *std::min_element(r.ns.begin(), r.ns.end()); };
  const auto f = std::find_if(rows.begin(), rows.end(), [](const BenchRow& r) { return r.name == "floor"; });
  std::vector<std::pair<std::string, double>> out;
  if (f == rows.end()) return out;
  for (const BenchRow& r : rows)
    if (&r != &*f) out.emplace_back(r.name, least(r) / least(*f));
  return out;
}

}  // namespace shearcell
