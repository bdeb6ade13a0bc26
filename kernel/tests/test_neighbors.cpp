// The neighbour table must find every contact: forces from the table equal an O(N^2)
// evaluation of the same law (written here independently, with Eigen vectors) on a dense
// random packing with walls and bumps.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "helpers.hpp"
#include "io/config.hpp"

using namespace shearcell;
using namespace shearcell::testing;
using Eigen::Vector2d;

namespace {

struct Body {
  Vector2d x, v;
  double w, a;
};

// Force and torque on body i from one contact, by the equations of the paper.
void contact(const ContactParams& p, double mu, const Body& i, const Body& j, Vector2d& f, double& tq) {
  const Vector2d d = j.x - i.x;
  const double delta = i.a + j.a - d.norm();
  if (delta <= 0) return;
  const Vector2d n = d.normalized(), t(-n.y(), n.x());
  const Vector2d vrel = i.v - j.v;
  const double vn = vrel.dot(n), vt = vrel.dot(t) + i.w * i.a + j.w * j.a;
  double fn = p.k_n * delta + p.gamma_n * vn;
  if (fn < 0) fn = p.k_n * delta;
  const double ft = -std::copysign(std::min(p.of<RegularizedFriction>().gamma_t * std::abs(vt), mu * fn), vt);
  f += -fn * n + ft * t;
  tq += i.a * ft;
}

}  // namespace

TEST(NeighborTable, ForcesEqualBruteForceOnADensePacking) {
  std::mt19937_64 g(11);
  std::uniform_real_distribution<double> u(0, 1);
  const double rin = 0.03, rout = 0.09;
  std::vector<Disk> disks;
  for (int k = 0; k < 3000 && disks.size() < 250; ++k) {
    const double r = rin + (rout - rin) * u(g), phi = 2 * M_PI * u(g);
    const Disk d{r * std::cos(phi), r * std::sin(phi), 0.01 * (u(g) - 0.5), 0.01 * (u(g) - 0.5), u(g) - 0.5,
                 (u(g) < 0.8 ? 7.42e-3 : 8.99e-3) / 2};
    bool ok = true;  // overlaps up to 10% of a radius, like a compressed packing
    for (const Disk& e : disks) ok = ok && std::hypot(d.x - e.x, d.y - e.y) > 0.9 * (d.radius + e.radius);
    if (ok) disks.push_back(d);
  }
  nlohmann::json cfg = particles_config(disks, nlohmann::json::object(), 1);
  cfg["walls"] = {{"enabled", true},
                  {"inner", {{"radius", rin}, {"omega", 0.0}}},
                  {"outer", {{"radius", rout + 0.002}, {"omega", 0.0}}}};
  Simulation sim(parse_config(cfg));
  World& w = sim.world();
  const std::vector<double> vx0 = w.d.vx, vy0 = w.d.vy, w0 = w.d.w;
  sim.init();  // computes the forces at t = 0 (Verlet then shifts v by -dt/2; we kept v(0))
  const ContactParams p = w.cfg.contact;
  long contacts = 0;
  for (std::size_t i = 0; i < w.d.n; ++i) {
    const Body bi{{w.d.x[i], w.d.y[i]}, {vx0[i], vy0[i]}, w0[i], w.d.radius[i]};
    Vector2d f(0, 0);
    double tq = 0;
    for (std::size_t j = 0; j < w.d.n; ++j) {
      if (j == i) continue;
      const Body bj{{w.d.x[j], w.d.y[j]}, {vx0[j], vy0[j]}, w0[j], w.d.radius[j]};
      contacts += (bj.x - bi.x).norm() < bi.a + bj.a;
      contact(p, w.cfg.mu_disk, bi, bj, f, tq);
    }
    for (std::size_t b = 0; b < w.b.n; ++b)
      contact(p, w.cfg.mu_bump, bi, {{w.b.x[b], w.b.y[b]}, {0, 0}, 0, w.b.radius[b]}, f, tq);
    const double r = bi.x.norm();
    const Vector2d u = bi.x / r;
    // A smooth ring seen from a disk: a disk of radius 10 m touching the ring's surface.
    if (r - bi.a < rin) contact(p, w.cfg.mu_wall, bi, {u * (rin - 10), {0, 0}, 0, 10}, f, tq);
    const double rw = rout + 0.002;
    if (r + bi.a > rw) contact(p, w.cfg.mu_wall, bi, {u * (rw + 10), {0, 0}, 0, 10}, f, tq);
    EXPECT_NEAR(w.d.fx[i], f.x(), 1e-9 * (1 + std::abs(f.x()))) << "disk " << i;
    EXPECT_NEAR(w.d.fy[i], f.y(), 1e-9 * (1 + std::abs(f.y()))) << "disk " << i;
    EXPECT_NEAR(w.d.tq[i], tq, 1e-11 * (1 + std::abs(tq))) << "disk " << i;
  }
  EXPECT_GT(contacts, 100) << "the packing should be dense";
}
