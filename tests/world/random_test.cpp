#include "world/random.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "world/normal_stream.h"

namespace plume::world {
namespace {

TEST(Rng, SameSeedGivesSameStreamOtherSeedDiffers) {
  Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 1000; ++i) {
    const std::uint64_t x = a.next_u64();
    EXPECT_EQ(x, b.next_u64());
    differs |= x != c.next_u64();
  }
  EXPECT_TRUE(differs);
}

TEST(Rng, IntegerStreamIsPortable) {
  // xoshiro256** seeded by splitmix64 is pure integer arithmetic: these values
  // must come out on every platform and standard library.
  Rng rng(0);
  EXPECT_EQ(rng.next_u64(), 0x99EC5F36CB75F2B4ULL);
  EXPECT_EQ(rng.next_u64(), 0xBF6E1F784956452AULL);
}

TEST(Rng, UniformIsInUnitIntervalWithMeanOneHalf) {
  Rng rng(1);
  double sum = 0.0;
  const int n = 1000000;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / n, 0.5, 0.002);  // std of the mean 0.29/1000
}

TEST(Rng, NormalHasStandardMomentsAndTails) {
  Rng rng(7);
  const int n = 2000000;
  double s1 = 0.0, s2 = 0.0, s4 = 0.0;
  int beyond_3 = 0, beyond_r = 0;
  for (int i = 0; i < n; ++i) {
    const double z = rng.normal();
    s1 += z;
    s2 += z * z;
    s4 += z * z * z * z;
    beyond_3 += std::fabs(z) > 3.0;
    beyond_r += std::fabs(z) > 3.6541528853610088;  // the ziggurat's tail
  }
  EXPECT_NEAR(s1 / n, 0.0, 0.003);        // std of the mean 7e-4
  EXPECT_NEAR(s2 / n, 1.0, 0.004);        // std 1e-3
  EXPECT_NEAR(s4 / n, 3.0, 0.04);         // kurtosis of a normal, std ~7e-3
  EXPECT_NEAR(beyond_3 / double(n), 2.6998e-3, 2.0e-4);  // 2(1 - Phi(3)), std 3.7e-5
  EXPECT_NEAR(beyond_r / double(n), 2.581e-4, 5.0e-5);   // 2(1 - Phi(R)), std 1.1e-5
}

TEST(Rng, ExponentialHasMeanOneOverRate) {
  Rng rng(9);
  const int n = 1000000;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = rng.exponential(4.0);
    ASSERT_GE(x, 0.0);
    sum += x;
  }
  EXPECT_NEAR(sum / n, 0.25, 0.002);  // std of the mean 2.5e-4
}

TEST(DeriveSeed, ChildrenDifferByIndexLabelAndParent) {
  EXPECT_NE(derive_seed(1, std::uint64_t{0}), derive_seed(1, std::uint64_t{1}));
  EXPECT_NE(derive_seed(1, std::uint64_t{0}), derive_seed(2, std::uint64_t{0}));
  EXPECT_NE(derive_seed(1, "auv1"), derive_seed(1, "auv2"));
  EXPECT_EQ(derive_seed(5, "auv1"), derive_seed(5, "auv1"));
  // Streams from neighbouring children are unrelated.
  Rng a(derive_seed(1, std::uint64_t{0})), b(derive_seed(1, std::uint64_t{1}));
  int equal_bits = 0;
  for (int i = 0; i < 1000; ++i) equal_bits += 64 - __builtin_popcountll(a.next_u64() ^ b.next_u64());
  EXPECT_NEAR(equal_bits / 64000.0, 0.5, 0.01);
}

}  // namespace
}  // namespace plume::world

namespace plume::world {
namespace {

// Moments and the tail share of a long stream of draws, with bounds of about
// 4 standard errors for 2e6 draws.
void expect_standard_normal(const std::vector<double>& z) {
  const double n = static_cast<double>(z.size());
  double s1 = 0.0, s2 = 0.0, s4 = 0.0, lag = 0.0;
  int beyond_3 = 0, beyond_4 = 0;
  for (std::size_t i = 0; i < z.size(); ++i) {
    s1 += z[i];
    s2 += z[i] * z[i];
    s4 += z[i] * z[i] * z[i] * z[i];
    beyond_3 += std::fabs(z[i]) > 3.0;
    beyond_4 += std::fabs(z[i]) > 4.0;
    if (i > 0) lag += z[i] * z[i - 1];
  }
  EXPECT_NEAR(s1 / n, 0.0, 0.003);
  EXPECT_NEAR(s2 / n, 1.0, 0.004);
  EXPECT_NEAR(s4 / n, 3.0, 0.04);
  EXPECT_NEAR(beyond_3 / n, 2.6998e-3, 2.0e-4);
  EXPECT_NEAR(beyond_4 / n, 6.334e-5, 2.5e-5);
  // Neighbouring draws (the two halves of a word, neighbouring lanes) are independent.
  EXPECT_NEAR(lag / n, 0.0, 0.003);
}

TEST(NormalStream, HasStandardMomentsAndTails) {
  NormalStream normals(77);
  std::vector<float> z(2000001);  // not a multiple of a block
  normals.fill(z.data(), z.size());
  expect_standard_normal(std::vector<double>(z.begin(), z.end()));
}

TEST(NormalStream, HistogramFollowsTheDensity) {
  // Bins of 0.1 over [-4, 4]: each within 5 standard errors of the exact
  // probability, so a wrong quarter turn or series term shows.
  NormalStream normals(5);
  std::vector<float> z(4000000);
  normals.fill(z.data(), z.size());
  constexpr int kBins = 80;
  std::vector<int> count(kBins, 0);
  for (const double v : z)
    if (v >= -4.0 && v < 4.0) ++count[static_cast<int>((v + 4.0) / 0.1)];
  const double n = static_cast<double>(z.size());
  for (int b = 0; b < kBins; ++b) {
    const double lo = -4.0 + 0.1 * b;
    const double p = 0.5 * (std::erfc(-(lo + 0.1) / std::sqrt(2.0)) - std::erfc(-lo / std::sqrt(2.0)));
    const double se = std::sqrt(n * p * (1.0 - p));
    EXPECT_NEAR(count[b], n * p, 5.0 * se + 1.0) << "bin starting at " << lo;
  }
}

// Words of every kind: random ones, and the ends of both 32-bit halves'
// ranges and the quarter-turn boundaries of the angle.
std::vector<std::uint64_t> test_words(std::size_t groups) {
  Rng rng(21);
  std::vector<std::uint64_t> words(8 * groups);
  for (auto& w : words) w = rng.next_u64();
  const std::uint32_t edges[] = {0u, 1u, 255u, 256u, 0x1fffffffu, 0x20000000u, 0x3fffffffu, 0x40000000u,
                                 0x7fffffffu, 0x80000000u, 0xbfffffffu, 0xc0000000u, 0xdfffffffu, 0xe0000000u,
                                 0xfffffffeu, 0xffffffffu};
  for (std::size_t i = 0; i < 16; ++i) {
    // Groups 0 and 1: edge i as radius half k (of words 0-3) and angle half k (of words 4-7).
    const std::size_t g = i / 8, k = i % 8, shift = 32 * (k % 2);
    const std::uint64_t keep = 0xffffffffULL << (32 - shift), edge = std::uint64_t{edges[i]} << shift;
    words[8 * g + k / 2] = (words[8 * g + k / 2] & keep) | edge;
    words[8 * g + 4 + k / 2] = (words[8 * g + 4 + k / 2] & keep) | edge;
  }
  return words;
}

TEST(NormalStream, DrawsAreTheBoxMullerTransformToSinglePrecision) {
  // Against the transform in double precision with the C library's log, cos
  // and sin, from the same words and uniforms: within a few single-precision
  // roundings, so a wrong series coefficient or quarter turn fails.
  constexpr std::size_t kGroups = 20000;
  const std::vector<std::uint64_t> words = test_words(kGroups);
  std::vector<float> z(16 * kGroups);
  detail::box_muller_groups(words.data(), kGroups, z.data(), detail::best_isa());
  double worst = 0.0;
  for (std::size_t g = 0; g < kGroups; ++g) {
    for (std::size_t k = 0; k < 8; ++k) {
      const std::uint32_t a = static_cast<std::uint32_t>(words[8 * g + k / 2] >> (32 * (k % 2)));
      const std::uint32_t b = static_cast<std::uint32_t>(words[8 * g + 4 + k / 2] >> (32 * (k % 2)));
      // u = (a + 1) / 2^32 rounded to single precision, as the stream rounds it.
      const float u = static_cast<float>(a >> 8) * 0x1.0p-24f + static_cast<float>((a & 255u) + 1u) * 0x1.0p-32f;
      const double r = std::sqrt(-2.0 * std::log(static_cast<double>(u)));
      const double theta = 2.0 * M_PI * static_cast<double>(b) * 0x1.0p-32;
      worst = std::max(worst, std::fabs(z[16 * g + k] - r * std::cos(theta)) / std::max(1.0, r));
      worst = std::max(worst, std::fabs(z[16 * g + 8 + k] - r * std::sin(theta)) / std::max(1.0, r));
    }
  }
  EXPECT_LT(worst, 6e-7);  // 10 roundings of 2^-24
  // The ends: the smallest uniform gives the largest radius, sqrt(2 ln 2^32);
  // the largest gives 0. Pair 0 of group 0 has a = b = 0, pair 7 of group 1
  // a = b = 0xffffffff.
  EXPECT_NEAR(z[0], std::sqrt(64.0 * std::log(2.0)), 1e-5);
  EXPECT_EQ(z[8], 0.0);
  EXPECT_EQ(z[16 + 7], 0.0);
  EXPECT_EQ(z[16 + 15], 0.0);
}

TEST(NormalStream, EveryVectorWidthGivesThePortableTransformsBits) {
  if (!detail::supported(detail::Isa::kAvx2)) GTEST_SKIP() << "no AVX2 on this processor";
  // An odd count of groups: the AVX-512 variant's last group runs alone.
  constexpr std::size_t kGroups = 5001;
  const std::vector<std::uint64_t> words = test_words(kGroups);
  std::vector<float> portable(16 * kGroups);
  detail::box_muller_groups(words.data(), kGroups, portable.data(), detail::Isa::kPortable);
  for (const detail::Isa isa : {detail::Isa::kAvx2, detail::Isa::kAvx512}) {
    if (!detail::supported(isa)) continue;
    std::vector<float> wide(16 * kGroups);
    detail::box_muller_groups(words.data(), kGroups, wide.data(), isa);
    for (std::size_t i = 0; i < wide.size(); ++i)
      ASSERT_EQ(wide[i], portable[i]) << "isa " << static_cast<int>(isa) << " draw " << i;
  }
}

TEST(NormalStream, LanesAreTheScalarGeneratorsOfTheirSeeds) {
  std::array<std::array<std::uint64_t, 4>, 4> lanes{};
  std::array<Rng, 4> scalar{Rng(derive_seed(9, std::uint64_t{0})), Rng(derive_seed(9, std::uint64_t{1})),
                            Rng(derive_seed(9, std::uint64_t{2})), Rng(derive_seed(9, std::uint64_t{3}))};
  for (std::size_t l = 0; l < 4; ++l)
    for (std::size_t w = 0; w < 4; ++w) lanes[w][l] = scalar[l].state()[w];
  for (const detail::Isa isa : {detail::Isa::kPortable, detail::Isa::kAvx2}) {
    if (!detail::supported(isa)) continue;
    auto a = lanes;
    std::array<Rng, 4> s = scalar;
    std::vector<std::uint64_t> words(4 * 37);
    detail::xoshiro_lanes(a, words.data(), 37, isa);
    for (std::size_t j = 0; j < 37; ++j)
      for (std::size_t l = 0; l < 4; ++l)
        ASSERT_EQ(words[4 * j + l], s[l].next_u64()) << "isa " << static_cast<int>(isa) << " block " << j << " lane " << l;
  }
}

TEST(NormalStream, SameSeedSameDrawsOtherSeedOthers) {
  NormalStream a(11), b(11), c(12);
  std::vector<float> za(1213), zb(1213), zc(1213);
  a.fill(za.data(), za.size());
  b.fill(zb.data(), zb.size());
  c.fill(zc.data(), zc.size());
  EXPECT_EQ(za, zb);
  EXPECT_NE(za, zc);
  EXPECT_TRUE(a == b);
}

TEST(NormalStream, PartialGroupsAreTheFirstDrawsOfAWholeGroup) {
  NormalStream a(4), b(4);
  std::vector<float> whole(32), part(21);
  a.fill(whole.data(), whole.size());
  b.fill(part.data(), part.size());
  for (std::size_t i = 0; i < part.size(); ++i) EXPECT_EQ(part[i], whole[i]) << i;
  EXPECT_TRUE(a == b);  // both used 16 words
}

TEST(Ziggurat, TheTopLayerClosesAtZero) {
  // The layers' recursion with Marsaglia & Tsang's R and V must end at the
  // mode: the top layer's area V / x_255 + f(x_255) reaches f(0) = 1.
  const auto& t = detail::ziggurat();
  const int top = detail::Ziggurat::kLayers - 1;
  const double area = t.x[1] * t.f[1] + std::sqrt(M_PI / 2.0) * std::erfc(t.x[1] / std::sqrt(2.0));
  EXPECT_NEAR(area / t.x[top] + t.f[top], 1.0, 1e-9);
  EXPECT_DOUBLE_EQ(t.f[detail::Ziggurat::kLayers], 1.0);
}

}  // namespace
}  // namespace plume::world
