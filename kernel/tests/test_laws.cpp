// The law lists and what is shared by their laws: every law has a name and a doc, the
// numerical head-on solver (model/laws/head_on.hpp, the exact t_c and e_n of laws without an
// analytic solution) reproduces the linear spring's analytic solution, and history is a
// property of the tangential law.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "model/derived.hpp"
#include "model/laws/laws.hpp"

using namespace shearcell;

TEST(Laws, NamesAreUniqueWithinEachList) {
  for (const auto& list : {names_of(ElasticLaws{}), names_of(DampingLaws{}), names_of(TangentialLaws{})}) {
    std::set<std::string> seen;
    for (const auto& [name, doc] : list) {
      EXPECT_TRUE(seen.insert(name).second) << name;
      EXPECT_FALSE(doc.empty()) << name;
    }
  }
}

// The solver against the analytic piecewise solution of the linear spring-dashpot, for both
// dashpot rules and restitutions from nearly plastic to nearly elastic.
TEST(Laws, NumericHeadOnReproducesTheLinearAnalyticSolution) {
  const double m = 0.0036 / 9.81 / 2;
  for (double e : {0.05, 0.3, 0.6, 0.95}) {
    ContactParams p;
    p.gamma_n = LinearSpring::gamma_for<PaperDashpot>(p, e, m, 0.02);
    const double tc = LinearSpring::oscillator(p.k_n, p.gamma_n, m).t_c;
    const Collision pa = LinearSpring::exact<PaperDashpot>(p, m, 0.02);
    const Collision pn = numeric_head_on<LinearSpring, PaperDashpot>(p, m, 0.02, tc);
    EXPECT_NEAR(pn.t_c / pa.t_c, 1.0, 1e-9) << "paper, e = " << e;
    EXPECT_NEAR(pn.e_n / pa.e_n, 1.0, 1e-9) << "paper, e = " << e;
    const Collision ca = LinearSpring::exact<ClampDashpot>(p, m, 0.02);
    const Collision cn = numeric_head_on<LinearSpring, ClampDashpot>(p, m, 0.02, tc);
    EXPECT_NEAR(cn.t_c / ca.t_c, 1.0, 1e-9) << "clamp, e = " << e;
    EXPECT_NEAR(cn.e_n / ca.e_n, 1.0, 1e-9) << "clamp, e = " << e;
    // And the two rules differ (the solver sees the rule): the paper's keeps the spring
    // pushing after the dashpot is dropped, the clamp lets go.
    EXPECT_GT(pa.e_n, ca.e_n) << e;
  }
}

TEST(Laws, OnlyTheSpringKeepsHistory) {
  for (std::size_t t = 0; t < TangentialLaws::size; ++t) {
    LawChoice l;
    l.tangential = t;
    const std::string name = names_of(TangentialLaws{})[t].first;
    EXPECT_EQ(has_history(l), name == "spring") << name;
  }
}
