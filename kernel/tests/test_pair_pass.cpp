// The four-wide disk-disk pass must give the same bits as evaluating each entry alone
// with the scalar form of the law, for every law: then results do not depend on how the
// entries fall into blocks of four (which changes with every table rebuild) nor on
// whether the machine has AVX2.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "numerics/pair_pass.hpp"

using namespace shearcell;

namespace {

struct Case {
  std::vector<PackedDisk> disk;
  std::vector<std::int32_t> row, nbr;
  std::vector<double> hist;
};

// 200 disks of two sizes scattered so that about half the entries touch, each disk with
// its 0-6 nearest higher-numbered partners: rows of every length, ne % 4 == 3.
Case make_case() {
  std::mt19937_64 g(5);
  std::uniform_real_distribution<double> u(0, 1);
  Case c;
  const int n = 200;
  for (int i = 0; i < n; ++i) {
    const double a = u(g) < 0.8 ? 3.71e-3 : 4.5e-3;
    c.disk.push_back({0.12 * u(g), 0.12 * u(g), 0.02 * (u(g) - 0.5), 0.02 * (u(g) - 0.5), (u(g) - 0.5) * a, a, 0, 0});
  }
  for (int i = 0; i < n; ++i) {
    std::vector<std::pair<double, int>> near;
    for (int j = i + 1; j < n; ++j)
      near.push_back({std::hypot(c.disk[j].x - c.disk[i].x, c.disk[j].y - c.disk[i].y), j});
    std::sort(near.begin(), near.end());
    const int m = std::min<int>(near.size(), static_cast<int>(u(g) * 7));
    std::vector<int> js;
    for (int q = 0; q < m; ++q) js.push_back(near[q].second);
    std::sort(js.begin(), js.end());
    for (int j : js) {
      c.row.push_back(i);
      c.nbr.push_back(j);
      c.hist.push_back(1e-5 * (u(g) - 0.5));
    }
  }
  while (c.row.size() % 4 != 3) {
    c.row.pop_back();
    c.nbr.pop_back();
    c.hist.pop_back();
  }
  return c;
}

template <class E, class D, class T>
void expect_same_bits() {
  using L = Law<E, D, T>;
  Case c = make_case();
  ContactParams p;
  p.of<TangentialSpring>().k_t = 0.5 * p.k_n;
  const double mu = 0.44, dt = 1e-4;
  std::vector<PackedForce> fa(c.disk.size(), PackedForce{}), fb = fa;
  std::vector<double> ha = c.hist, hb = c.hist;
  std::vector<PairRecord> ra, rb;
  const double ma = pair_pass<L>(p, mu, dt, c.disk.data(), fa.data(), c.row.data(), c.nbr.data(), ha.data(),
                                      c.row.size(), [&](const PairRecord& r) { ra.push_back(r); });
  double mb = -1e300;
  for (std::size_t k = 0; k < c.row.size(); ++k)
    mb = vmax(mb, pair_detail::one_pair<L>(p, mu, dt, c.disk.data(), fb.data(), c.row[k], c.nbr[k], &hb[k],
                                                [&](const PairRecord& r) { rb.push_back(r); }));
  EXPECT_EQ(ma, mb);
  ASSERT_EQ(ra.size(), rb.size());
  EXPECT_GT(ra.size(), c.row.size() / 4) << "the case should have many touching entries";
  EXPECT_LT(ra.size(), c.row.size()) << "and some that do not touch";
  EXPECT_EQ(std::memcmp(ra.data(), rb.data(), ra.size() * sizeof(PairRecord)), 0);
  EXPECT_EQ(std::memcmp(fa.data(), fb.data(), fa.size() * sizeof(PackedForce)), 0);
  if (L::has_history) {
    EXPECT_EQ(std::memcmp(ha.data(), hb.data(), ha.size() * sizeof(double)), 0);
  }
  double sum = 0;
  for (const PackedForce& f : fa) sum += std::abs(f.fx) + std::abs(f.tq);
  EXPECT_GT(sum, 0.0);
}

}  // namespace

TEST(PairPass, FourWideEqualsOneAtATimeBitForBit) {
#if !defined(SHEARCELL_SIMD4)
  GTEST_SKIP() << "built without AVX2: only the scalar form exists";
#endif
  // Every law of the three lists (model/laws/laws.hpp), in every combination.
  for_each_type(ElasticLaws{}, [](auto e) {
    for_each_type(DampingLaws{}, [](auto d) {
      for_each_type(TangentialLaws{}, [](auto t) {
        SCOPED_TRACE(std::string(decltype(e)::type::name) + "/" + decltype(d)::type::name + "/" +
                     decltype(t)::type::name);
        expect_same_bits<typename decltype(e)::type, typename decltype(d)::type, typename decltype(t)::type>();
      });
    });
  });
}
