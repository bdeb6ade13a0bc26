// The smooth Coulomb law (model/laws/tangential_smooth.hpp) against its closed forms: the
// force curve, and a disk sliding to rest under a constant normal load, whose speed obeys
//   m dv/dt = -mu F v / sqrt(v^2 + s^2)  =>  t(v) = (m / mu F) (G(v0) - G(v)),
//   G(v) = sqrt(v^2 + s^2) - s ln((s + sqrt(v^2 + s^2)) / v)   (dG/dv = sqrt(v^2 + s^2) / v).
// Its parameter is its own: the key contact.v_smooth comes from the law's file.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "io/config.hpp"
#include "model/contact_law.hpp"

using namespace shearcell;
using nlohmann::json;

namespace {

double smooth(const ContactParams& p, double mu, double fn, double vt) {
  double xi = 0;
  return SmoothCoulombFriction::force(p, mu, fn, vt, xi, 1e-5);
}

ContactParams with_speed(double vs) {
  ContactParams p;
  p.of<SmoothCoulombFriction>().v_smooth = vs;
  return p;
}

}  // namespace

TEST(SmoothFriction, ForceCurveIsViscousBelowAndCoulombAboveItsSpeed) {
  const double mu = 0.44, fn = 0.02, vs = 2e-3;
  const ContactParams p = with_speed(vs);
  EXPECT_EQ(smooth(p, mu, fn, 0.0), 0.0);
  EXPECT_NEAR(smooth(p, mu, fn, vs), -mu * fn / std::sqrt(2.0), 1e-15);
  EXPECT_DOUBLE_EQ(smooth(p, mu, fn, -0.7 * vs), -smooth(p, mu, fn, 0.7 * vs));
  // slope mu fn / vs at rest, Coulomb's limit far above vs, and never beyond it
  EXPECT_NEAR(smooth(p, mu, fn, 1e-9 * vs) / (1e-9 * vs), -mu * fn / vs, 1e-9 * mu * fn / vs);
  EXPECT_NEAR(smooth(p, mu, fn, 1e4 * vs), -mu * fn, 1e-8 * mu * fn);
  for (double v : {1e-3, 0.1, 1.0, 10.0, 1e3}) EXPECT_LT(std::abs(smooth(p, mu, fn, v * vs)), mu * fn);
}

TEST(SmoothFriction, SlidingDiskStopsAsTheClosedFormSays) {
  const double m = 0.0036 / 9.81, mu = 0.44, load = 0.0036, s = 1e-3, v0 = 10 * s, v1 = 0.5 * s;
  const ContactParams p = with_speed(s);
  auto G = [s](double v) { return std::sqrt(v * v + s * s) - s * std::log((s + std::sqrt(v * v + s * s)) / v); };
  const double t1 = m / (mu * load) * (G(v0) - G(v1));
  // RK4 of m dv/dt = f_t(v) through the law itself, to the instant the closed form gives.
  auto a = [&](double v) { return smooth(p, mu, load, v) / m; };
  const int n = 20000;
  const double h = t1 / n;
  double v = v0;
  for (int k = 0; k < n; ++k) {
    const double k1 = a(v), k2 = a(v + 0.5 * h * k1), k3 = a(v + 0.5 * h * k2), k4 = a(v + h * k3);
    v += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  EXPECT_NEAR(v, v1, 1e-9 * v1) << "t1 = " << t1 << " s";
}

TEST(SmoothFriction, ItsSpeedIsAKeyOfItsOwn) {
  const Config c = parse_config({{"contact", {{"tangential_law", "smooth"}, {"v_smooth", 0.004}}}});
  EXPECT_EQ(c.contact.of<SmoothCoulombFriction>().v_smooth, 0.004);
  EXPECT_EQ(c.resolved["contact"]["v_smooth"], 0.004);
  EXPECT_EQ(parse_config(json::object()).resolved["contact"]["v_smooth"], SmoothCoulombFriction::Params{}.v_smooth);
  try {
    parse_config({{"contact", {{"tangential_law", "smooth"}, {"v_smooth", 0.0}}}});
    FAIL() << "accepted v_smooth = 0";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("contact.v_smooth:", 0), 0u) << e.what();
  }
}
