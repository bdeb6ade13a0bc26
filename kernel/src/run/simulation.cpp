#include "run/simulation.hpp"

#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "io/binary_io.hpp"

namespace shearcell {

namespace {

volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void on_signal(int) { g_interrupted = 1; }

long to_step(double t, double dt) { return std::lround(t / dt); }

std::string hms(double s) {
  char buf[32];
  const long x = std::lround(std::max(0.0, s));
  std::snprintf(buf, sizeof buf, "%02ld:%02ld:%02ld", x / 3600, (x / 60) % 60, x % 60);
  return buf;
}

constexpr const char* kMagic = "shearcell-checkpoint-2";

}  // namespace

Simulation::Simulation(Config c) {
  w_.cfg = std::move(c);
  s_ = build_scene(w_);
  double extent = s_.fill_radius + 4 * w_.cfg.lattice_spacing;
  double rmax = 0;
  for (double r : w_.d.radius) rmax = std::max(rmax, r);
  for (double r : w_.b.radius) rmax = std::max(rmax, r);
  if (w_.cfg.scene == Scene::Particles && !w_.cfg.walls_enabled) {
    for (std::size_t i = 0; i < w_.d.n; ++i)
      extent = std::max(extent, std::max(std::abs(w_.d.x[i]), std::abs(w_.d.y[i])) + 1.0);
  }
  w_.search.setup(w_.d.n, w_.b.n, extent, rmax, w_.cfg.skin, w_.cfg.near_skin,
                  w_.cfg.tangential_law == TangentialLaw::Spring, w_.cfg.walls_enabled);
  w_.search.reserve(w_.table);
  stepper_ = make_stepper(w_.cfg);
  out_.n = w_.d.n;
  rec_.want_contacts = w_.cfg.write_contacts;
  rec_.rows.reserve(8 * w_.d.n);
}

long Simulation::total_steps() const { return to_step(s_.end, w_.dt); }

void Simulation::init() { stepper_->init(w_, s_); }
void Simulation::advance(long steps) { stepper_->steps(w_, s_, steps); }

ObservableRow Simulation::observe() {
  const bool keep = rec_.want_contacts;
  rec_.want_contacts = true;
  record(false, true);
  rec_.want_contacts = keep;
  ObservableRow row = out_.obs.back();
  out_.obs.pop_back();
  out_.obs_step.pop_back();
  out_.obs_time.pop_back();
  return row;
}

void Simulation::record(bool snapshot, bool observable) {
  rec_.reset();
  stepper_->recorded_step(w_, s_, rec_, [&] {
    const Disks& d = w_.d;
    if (snapshot) {
      out_.snap_step.push_back(w_.step);
      out_.snap_time.push_back(w_.t);
      for (std::size_t i = 0; i < d.n; ++i) {
        out_.pos.push_back(d.x[i]);
        out_.pos.push_back(d.y[i]);
        out_.vel.push_back(stepper_->out_vx(w_, i));
        out_.vel.push_back(stepper_->out_vy(w_, i));
        out_.spin.push_back(stepper_->out_w(w_, i));
      }
      if (w_.cfg.write_contacts) {
        out_.contacts.insert(out_.contacts.end(), rec_.rows.begin(), rec_.rows.end());
        out_.contact_offset.push_back(static_cast<std::int64_t>(out_.contacts.size()));
      }
    }
    if (observable) {
      double et = 0, er = 0;
      for (std::size_t i = 0; i < d.n; ++i) {
        const double vx = stepper_->out_vx(w_, i), vy = stepper_->out_vy(w_, i), om = stepper_->out_w(w_, i);
        et += 0.5 * d.mass[i] * (vx * vx + vy * vy);
        er += 0.5 * (d.mass[i] * d.radius[i] * d.radius[i] / 2) * om * om;
      }
      out_.obs_step.push_back(w_.step);
      out_.obs_time.push_back(w_.t);
      out_.obs.push_back({et, er, rec_.elastic_energy, rec_.torque_inner, rec_.torque_outer, static_cast<double>(rec_.n_contacts),
                          rec_.max_overlap, w_.inner.angle, w_.outer.radius});
    }
  });
}

int Simulation::run(const RunOptions& o) {
  const Config& c = w_.cfg;
  const long n_end = total_steps();
  const long shear_step = to_step(s_.shear_start, w_.dt);
  const long obs_every = std::max(1L, to_step(c.observables_interval, w_.dt));
  const long ckpt_every = std::max(1L, to_step(c.checkpoint_interval, w_.dt));
  const long stop_step = o.stop_at >= 0 ? to_step(o.stop_at, w_.dt) : -1;
  std::vector<long> snaps;
  for (int k = 0; k < c.snap_count; ++k)
    snaps.push_back(to_step(s_.shear_start + c.snap_start + k * c.snap_interval, w_.dt));

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  if (o.resume) {
    read_checkpoint(o.out_path);
  } else {
    std::filesystem::remove(o.out_path + ".ckpt");
    std::filesystem::remove(o.out_path + ".ckpt.data");
    out_.snap_step.reserve(snaps.size());
    out_.pos.reserve(snaps.size() * 2 * w_.d.n);
    out_.vel.reserve(snaps.size() * 2 * w_.d.n);
    out_.spin.reserve(snaps.size() * w_.d.n);
    out_.initial_pos.reserve(2 * w_.d.n);
    for (std::size_t i = 0; i < w_.d.n; ++i) {
      out_.initial_pos.push_back(w_.d.x[i]);
      out_.initial_pos.push_back(w_.d.y[i]);
    }
    init();
  }
  std::size_t next_snap = 0;
  while (next_snap < snaps.size() && snaps[next_snap] < w_.step) ++next_snap;

  const auto wall0 = std::chrono::steady_clock::now();
  auto last_progress = wall0;
  const long step0 = w_.step;
  constexpr long kBatch = 2048;  // how often the clock and the interrupt flag are looked at
  while (w_.step < n_end) {
    const long s = w_.step;
    if (s > step0 && s % ckpt_every == 0 && s != n_end) write_checkpoint(o.out_path);
    if (g_interrupted || s == stop_step) {
      write_checkpoint(o.out_path);
      std::cerr << "shearcell: interrupted at t = " << w_.t << " s; continue with --resume\n";
      return kInterrupted;
    }
    if (s == shear_step && out_.compressed_pos.empty()) {
      for (std::size_t i = 0; i < w_.d.n; ++i) {
        out_.compressed_pos.push_back(w_.d.x[i]);
        out_.compressed_pos.push_back(w_.d.y[i]);
      }
    }
    const bool snap = next_snap < snaps.size() && snaps[next_snap] == s;
    const bool obs = s % obs_every == 0;
    if (snap || obs) {
      record(snap, obs);
      if (snap) ++next_snap;
      continue;
    }
    long next = std::min(n_end, (s / kBatch + 1) * kBatch);
    next = std::min(next, (s / obs_every + 1) * obs_every);
    next = std::min(next, (s / ckpt_every + 1) * ckpt_every);
    if (next_snap < snaps.size()) next = std::min(next, snaps[next_snap]);
    if (s < shear_step) next = std::min(next, shear_step);
    if (stop_step > s) next = std::min(next, stop_step);
    stepper_->steps(w_, s_, next - s);

    const auto now = std::chrono::steady_clock::now();
    if (o.progress && std::chrono::duration<double>(now - last_progress).count() >= c.progress_interval) {
      last_progress = now;
      const double el = std::chrono::duration<double>(now - wall0).count();
      const double rate = (w_.step - step0) / el;
      const char* phase = w_.t < s_.compression_end ? "compression" : w_.t < s_.shear_start ? "relaxation" : "shear";
      std::fprintf(stderr, "shearcell: t = %.2f s (%s) %5.1f%% %.0f steps/s ETA %s\n", w_.t, phase,
                   100.0 * w_.step / n_end, rate, hms((n_end - w_.step) / rate).c_str());
    }
  }
  if (out_.compressed_pos.empty())
    for (std::size_t i = 0; i < w_.d.n; ++i) {
      out_.compressed_pos.push_back(w_.d.x[i]);
      out_.compressed_pos.push_back(w_.d.y[i]);
    }
  RunInfo info{git_revision(), 0.0, s_.compression_end, s_.shear_start};
  write_h5md(o.out_path, w_, out_, info);
  std::filesystem::remove(o.out_path + ".ckpt");
  std::filesystem::remove(o.out_path + ".ckpt.data");
  if (o.progress) {
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    std::fprintf(stderr, "shearcell: done, %ld steps in %.1f s (%.2f ns per particle-step), wrote %s\n",
                 w_.step - step0, el, el * 1e9 / std::max(1.0, double(w_.step - step0) * w_.d.n), o.out_path.c_str());
  }
  return kOk;
}

// Checkpoint = a state file (rewritten atomically) plus an append-only data file holding
// the snapshots and observables recorded so far; the state file names the data length.
void Simulation::write_checkpoint(const std::string& out) {
  const std::string data = out + ".ckpt.data", state = out + ".ckpt", tmp = out + ".ckpt.tmp";
  {
    std::ofstream f(data, std::ios::binary | std::ios::app);
    BinWriter b(f);
    const std::size_t N = w_.d.n, S = out_.snap_step.size(), O = out_.obs.size();
    b.vec(out_.snap_step, flushed_snaps_, S);
    b.vec(out_.snap_time, flushed_snaps_, S);
    b.vec(out_.pos, 2 * N * flushed_snaps_, 2 * N * S);
    b.vec(out_.vel, 2 * N * flushed_snaps_, 2 * N * S);
    b.vec(out_.spin, N * flushed_snaps_, N * S);
    const std::size_t c0 = static_cast<std::size_t>(out_.contact_offset[std::min(flushed_snaps_, out_.contact_offset.size() - 1)]);
    b.vec(out_.contact_offset, std::min(flushed_snaps_ + 1, out_.contact_offset.size()), out_.contact_offset.size());
    b.vec(out_.contacts, c0, out_.contacts.size());
    b.vec(out_.obs_step, flushed_obs_, O);
    b.vec(out_.obs_time, flushed_obs_, O);
    b.vec(out_.obs, flushed_obs_, O);
    f.flush();
    if (!f) throw std::runtime_error("cannot write checkpoint " + data);
    data_len_ = static_cast<std::uint64_t>(f.tellp());
    flushed_snaps_ = S;
    flushed_obs_ = O;
  }
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    BinWriter b(f);
    b.str(kMagic);
    b.str(w_.cfg.resolved.dump());
    b.pod(data_len_);
    b.pod(w_.step);
    const Disks& d = w_.d;
    for (const auto* v : {&d.x, &d.y, &d.vx, &d.vy, &d.w, &d.ux, &d.uy, &d.uw, &d.fx, &d.fy, &d.tq}) b.vec(*v);
    for (const Ring* r : {&w_.inner, &w_.outer}) {
      b.pod(r->radius);
      b.pod(r->radial_speed);
      b.pod(r->angle);
      b.pod(r->omega);
    }
    for (const auto* v : {&w_.b.x, &w_.b.y, &w_.b.vx, &w_.b.vy, &w_.b.w}) b.vec(*v);
    const NeighborTable& t = w_.table;
    for (const auto* v : {&t.start, &t.nbr, &t.bstart, &t.bnbr, &t.win, &t.wout, &t.pass_i, &t.pass_j, &t.pass_k}) b.vec(*v);
    for (const auto* v : {&t.hist, &t.bhist, &t.win_hist, &t.wout_hist, &t.pass_hist}) b.vec(*v);
    b.pod(w_.search.bookkeeping());
    b.vec(stepper_->integrator_state());
    b.vec(out_.initial_pos);
    b.vec(out_.compressed_pos);
    f.flush();
    if (!f) throw std::runtime_error("cannot write checkpoint " + tmp);
  }
  std::filesystem::rename(tmp, state);
}

void Simulation::read_checkpoint(const std::string& out) {
  const std::string data = out + ".ckpt.data", state = out + ".ckpt";
  std::ifstream f(state, std::ios::binary);
  if (!f) throw ConfigError("--resume: no checkpoint " + state + " (was the run started with -o " + out + "?)");
  BinReader b(f);
  if (b.str() != kMagic) throw ConfigError("--resume: " + state + " is not a shearcell checkpoint");
  if (b.str() != w_.cfg.resolved.dump())
    throw ConfigError("--resume: the config differs from the one the checkpoint was written with");
  data_len_ = b.pod<std::uint64_t>();
  w_.step = b.pod<long>();
  w_.t = static_cast<double>(w_.step) * w_.dt;
  Disks& d = w_.d;
  for (auto* v : {&d.x, &d.y, &d.vx, &d.vy, &d.w, &d.ux, &d.uy, &d.uw, &d.fx, &d.fy, &d.tq}) b.vec(*v);
  for (Ring* r : {&w_.inner, &w_.outer}) {
    r->radius = b.pod<double>();
    r->radial_speed = b.pod<double>();
    r->angle = b.pod<double>();
    r->omega = b.pod<double>();
  }
  for (auto* v : {&w_.b.x, &w_.b.y, &w_.b.vx, &w_.b.vy, &w_.b.w}) b.vec(*v);
  NeighborTable& t = w_.table;
  for (auto* v : {&t.start, &t.nbr, &t.bstart, &t.bnbr, &t.win, &t.wout, &t.pass_i, &t.pass_j, &t.pass_k}) b.vec(*v);
  for (auto* v : {&t.hist, &t.bhist, &t.win_hist, &t.wout_hist, &t.pass_hist}) b.vec(*v);
  t.derive_rows();
  w_.search.restore(b.pod<NeighborSearch::Bookkeeping>());
  std::vector<double> is;
  b.vec(is);
  stepper_->restore_integrator(is);
  b.vec(out_.initial_pos);
  b.vec(out_.compressed_pos);

  std::filesystem::resize_file(data, data_len_);  // drop anything written after the checkpoint
  std::ifstream g(data, std::ios::binary);
  BinReader r(g);
  while (static_cast<std::uint64_t>(g.tellg()) < data_len_) {
    r.vec(out_.snap_step, true);
    r.vec(out_.snap_time, true);
    r.vec(out_.pos, true);
    r.vec(out_.vel, true);
    r.vec(out_.spin, true);
    r.vec(out_.contact_offset, true);
    r.vec(out_.contacts, true);
    r.vec(out_.obs_step, true);
    r.vec(out_.obs_time, true);
    r.vec(out_.obs, true);
  }
  flushed_snaps_ = out_.snap_step.size();
  flushed_obs_ = out_.obs.size();
}

}  // namespace shearcell
