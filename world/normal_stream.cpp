#include "world/normal_stream.h"

#include <immintrin.h>

#include <cmath>
#include <cstring>

namespace plume::world {
namespace {

using Lanes = std::array<std::array<std::uint64_t, 4>, 4>;

std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

// xoshiro256** (Blackman & Vigna 2018) on each lane: result = rotl(s1 * 5, 7) * 9.
void lanes_portable(Lanes& s, std::uint64_t* words, std::size_t blocks) {
  for (std::size_t j = 0; j < blocks; ++j) {
    for (std::size_t l = 0; l < 4; ++l) {
      const std::uint64_t s0 = s[0][l], s1 = s[1][l], s2 = s[2][l] ^ s0, s3 = s[3][l] ^ s1;
      words[4 * j + l] = rotl(s1 * 5, 7) * 9;
      s[1][l] = s1 ^ s2;
      s[0][l] = s0 ^ s3;
      s[2][l] = s2 ^ (s1 << 17);
      s[3][l] = rotl(s3, 45);
    }
  }
}

__attribute__((target("avx2"))) inline __m256i rotl4(__m256i x, int k) {
  return _mm256_or_si256(_mm256_slli_epi64(x, k), _mm256_srli_epi64(x, 64 - k));
}

// The same on four lanes at once; x * 5 and x * 9 as shifts and adds (AVX2
// has no 64-bit multiply), equal modulo 2^64.
__attribute__((target("avx2"))) void lanes_avx2(Lanes& s, std::uint64_t* words, std::size_t blocks) {
  __m256i s0 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(s[0].data()));
  __m256i s1 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(s[1].data()));
  __m256i s2 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(s[2].data()));
  __m256i s3 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(s[3].data()));
  for (std::size_t j = 0; j < blocks; ++j) {
    const __m256i times5 = _mm256_add_epi64(_mm256_slli_epi64(s1, 2), s1);
    const __m256i r = rotl4(times5, 7);
    const __m256i result = _mm256_add_epi64(_mm256_slli_epi64(r, 3), r);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(words + 4 * j), result);
    const __m256i t = _mm256_slli_epi64(s1, 17);
    s2 = _mm256_xor_si256(s2, s0);
    s3 = _mm256_xor_si256(s3, s1);
    s1 = _mm256_xor_si256(s1, s2);
    s0 = _mm256_xor_si256(s0, s3);
    s2 = _mm256_xor_si256(s2, t);
    s3 = rotl4(s3, 45);
  }
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(s[0].data()), s0);
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(s[1].data()), s1);
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(s[2].data()), s2);
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(s[3].data()), s3);
}

// Lanes of single precision, as the compiler's vector extension: eight
// (one AVX2 register, two SSE registers in the portable build) or sixteen
// (one AVX-512 register: two groups at once). Every operation below is one
// IEEE operation per lane (no contraction: the core builds with
// -ffp-contract=off), so every width and build gives the same bits. Casts
// between the types reinterpret the bits; the unaligned, aliasing variants
// load the words and store the draws in place.
// (GCC drops a vector_size that depends on a template parameter, so the two
// widths are spelled out and the functions take them as type parameters.)
typedef std::uint32_t U8InMemory __attribute__((vector_size(32), aligned(8), may_alias));
typedef float F8InMemory __attribute__((vector_size(32), aligned(4), may_alias));
typedef float F16InMemory __attribute__((vector_size(64), aligned(4), may_alias));
struct Vec8 {
  static constexpr int kLanes = 8;
  using F = float __attribute__((vector_size(32)));
  using I = std::int32_t __attribute__((vector_size(32)));
  using U = std::uint32_t __attribute__((vector_size(32)));
};
struct Vec16 {
  static constexpr int kLanes = 16;
  using F = float __attribute__((vector_size(64)));
  using I = std::int32_t __attribute__((vector_size(64)));
  using U = std::uint32_t __attribute__((vector_size(64)));
};

constexpr float kLn2Hi = 0.693145751953125f;          // ln 2 to 16 bits: e * kLn2Hi is exact for |e| < 2^8
constexpr float kLn2Lo = 1.42860682030941723212e-6f;  // ln 2 - kLn2Hi
constexpr float kSqrt2 = 1.41421356237309504880f;
constexpr float kQuarterTurnPer2p30 = 1.46291807926715968105e-9f;  // (pi / 2) / 2^30

// -2 ln u for u = (a + 1) / 2^32, a the 32-bit word (u in [2^-32, 1]).
// u = m 2^e with m in [1/sqrt 2, sqrt 2); ln m = 2 atanh(s), s = (m - 1) / (m + 1),
// |s| <= 0.1716, by its series to s^9 (the next term is below 2e-9 of the sum).
template <class F, class I, class U>
__attribute__((always_inline)) inline void minus_two_log(const U& a, F& out) {
  const F hi = __builtin_convertvector((I)(a >> 8U), F);
  const F lo = __builtin_convertvector((I)((a & 255U) + 1U), F);
  const F u = hi * 0x1.0p-24f + lo * 0x1.0p-32f;
  const I bits = (I)u;
  I e = (bits >> 23) - 127;
  F m = (F)((bits & 0x7fffff) | 0x3f800000);
  const I halve = m > kSqrt2;  // -1 where m > sqrt 2
  m = halve ? m * 0.5f : m;
  e -= halve;
  const F s = (m - 1.0f) / (m + 1.0f);
  const F s2 = s * s;
  const F series = 1.0f + s2 * (1.0f / 3 + s2 * (1.0f / 5 + s2 * (1.0f / 7 + s2 * (1.0f / 9))));
  const F ef = __builtin_convertvector(e, F);
  const F ln_u = ef * kLn2Hi + (ef * kLn2Lo + 2.0f * s * series);
  out = -2.0f * ln_u;
}

// cos and sin of 2 pi b / 2^32: the nearest quarter turn q from the top bits,
// the rest phi in [-pi/4, pi/4) by Taylor series to phi^9 (sin) and phi^10
// (cos), whose next terms are below 3e-9 and 2e-10.
template <class F, class I, class U>
__attribute__((always_inline)) inline void cos_sin_turn(const U& b, F& c, F& s) {
  const U shifted = b + (1U << 29);
  const I q = (I)(shifted >> 30);
  const I t = (I)(shifted & 0x3fffffffU) - (1 << 29);
  const F phi = __builtin_convertvector(t, F) * kQuarterTurnPer2p30;
  const F p2 = phi * phi;
  const F sin_phi =
      phi * (1.0f + p2 * (-1.0f / 6 + p2 * (1.0f / 120 + p2 * (-1.0f / 5040 + p2 * (1.0f / 362880)))));
  const F cos_phi =
      1.0f + p2 * (-0.5f + p2 * (1.0f / 24 + p2 * (-1.0f / 720 + p2 * (1.0f / 40320 + p2 * (-1.0f / 3628800)))));
  // theta = q pi/2 + phi: q odd swaps cos and sin; cos is negative for q = 1, 2
  // and sin for q = 2, 3.
  const I odd = -(q & 1);
  const F c0 = odd ? sin_phi : cos_phi;
  const F s0 = odd ? cos_phi : sin_phi;
  c = (F)((I)c0 ^ (((q + 1) & 2) << 30));
  s = (F)((I)s0 ^ ((q & 2) << 30));
}

// Box-Muller (1958) on the lanes' pairs: radius from a's, angle from b's;
// r cos theta and r sin theta.
template <class V, class F, class I, class U>
__attribute__((always_inline)) inline void box_muller_lanes(const U& a, const U& b, F& x, F& y) {
  F r2;
  minus_two_log<F, I, U>(a, r2);
  F r;
  for (int k = 0; k < V::kLanes; ++k) r[k] = __builtin_sqrtf(r2[k]);  // one vector square root (-fno-math-errno)
  F c, s;
  cos_sin_turn<F, I, U>(b, c, s);
  x = r * c;
  y = r * s;
}

// One group: 8 pairs, radii from the 32-bit halves of words[0..4) (low half
// first: x86-64 is little-endian), angles from those of words[4..8);
// out[k] = r_k cos theta_k, out[8 + k] = r_k sin theta_k.
__attribute__((always_inline)) inline void box_muller(const std::uint64_t* words, float* out) {
  using V = Vec8;
  // Loaded as values: a reference of the register type would keep its
  // alignment and load with vmovdqa.
  const V::U a = *reinterpret_cast<const U8InMemory*>(words);
  const V::U b = *reinterpret_cast<const U8InMemory*>(words + 4);
  V::F x, y;
  box_muller_lanes<V, V::F, V::I, V::U>(a, b, x, y);
  *reinterpret_cast<F8InMemory*>(out) = x;
  *reinterpret_cast<F8InMemory*>(out + 8) = y;
}

// 16 draws per 8 words, for whole groups.
__attribute__((always_inline)) inline void transform_inline(const std::uint64_t* words, std::size_t groups,
                                                            float* out) {
  for (std::size_t g = 0; g < groups; ++g) box_muller(words + 8 * g, out + 16 * g);
}

__attribute__((target("avx2"))) void transform_avx2(const std::uint64_t* words, std::size_t groups, float* out) {
  transform_inline(words, groups, out);
}
void transform_portable(const std::uint64_t* words, std::size_t groups, float* out) {
  transform_inline(words, groups, out);
}

// Two groups in one 16-lane register: lanes 0-7 are group g's pairs, 8-15
// group g + 1's, each lane the same operations as above.
__attribute__((target("avx512f,avx512dq,avx512vl"))) void transform_avx512(const std::uint64_t* words,
                                                                           std::size_t groups, float* out) {
  using V8 = Vec8;
  using V16 = Vec16;
  std::size_t g = 0;
  for (; g + 2 <= groups; g += 2) {
    const std::uint64_t* w = words + 8 * g;
    const V8::U a0 = *reinterpret_cast<const U8InMemory*>(w);
    const V8::U b0 = *reinterpret_cast<const U8InMemory*>(w + 4);
    const V8::U a1 = *reinterpret_cast<const U8InMemory*>(w + 8);
    const V8::U b1 = *reinterpret_cast<const U8InMemory*>(w + 12);
    const V16::U a = __builtin_shufflevector(a0, a1, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
    const V16::U b = __builtin_shufflevector(b0, b1, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
    V16::F x, y;
    box_muller_lanes<V16, V16::F, V16::I, V16::U>(a, b, x, y);
    float* o = out + 16 * g;
    *reinterpret_cast<F16InMemory*>(o) = __builtin_shufflevector(x, y, 0, 1, 2, 3, 4, 5, 6, 7, 16, 17, 18, 19, 20, 21, 22, 23);
    *reinterpret_cast<F16InMemory*>(o + 16) =
        __builtin_shufflevector(x, y, 8, 9, 10, 11, 12, 13, 14, 15, 24, 25, 26, 27, 28, 29, 30, 31);
  }
  for (; g < groups; ++g) box_muller(words + 8 * g, out + 16 * g);
}

// Words per chunk: 64 (128 draws; 512 B of words on the stack).
constexpr std::size_t kChunkBlocks = 16;
constexpr std::size_t kPerGroup = 16;

}  // namespace

detail::Isa detail::best_isa() {
  static const Isa best = [] {
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl"))
      return Isa::kAvx512;
    if (__builtin_cpu_supports("avx2")) return Isa::kAvx2;
    return Isa::kPortable;
  }();
  return best;
}

bool detail::supported(Isa isa) { return static_cast<int>(isa) <= static_cast<int>(best_isa()); }

void detail::xoshiro_lanes(Lanes& lanes, std::uint64_t* words, std::size_t blocks, Isa isa) {
  if (isa == Isa::kPortable) {
    lanes_portable(lanes, words, blocks);
  } else {
    lanes_avx2(lanes, words, blocks);
  }
}

void detail::box_muller_groups(const std::uint64_t* words, std::size_t groups, float* out, Isa isa) {
  switch (isa) {
    case Isa::kAvx512:
      transform_avx512(words, groups, out);
      break;
    case Isa::kAvx2:
      transform_avx2(words, groups, out);
      break;
    default:
      transform_portable(words, groups, out);
  }
}

NormalStream::NormalStream(std::uint64_t seed) {
  for (std::size_t l = 0; l < kLanes; ++l) {
    const Rng lane(derive_seed(seed, std::uint64_t{l}));
    for (std::size_t w = 0; w < 4; ++w) lanes_[w][l] = lane.state()[w];
  }
}

void NormalStream::fill(float* out, std::size_t n) {
  const detail::Isa isa = detail::best_isa();
  alignas(32) std::uint64_t words[4 * kChunkBlocks];
  constexpr std::size_t kChunk = kPerGroup * kChunkBlocks / 2;  // draws per chunk
  for (std::size_t done = 0; done < n;) {
    const std::size_t want = n - done < kChunk ? n - done : kChunk;
    const std::size_t whole = want / kPerGroup;
    const std::size_t groups = (want + kPerGroup - 1) / kPerGroup;
    detail::xoshiro_lanes(lanes_, words, 2 * groups, isa);
    detail::box_muller_groups(words, whole, out + done, isa);
    if (groups > whole) {  // the call's last draws: a part of a group
      float last[kPerGroup];
      detail::box_muller_groups(words + 8 * whole, 1, last, isa);
      std::memcpy(out + done + kPerGroup * whole, last, (want - kPerGroup * whole) * sizeof(float));
    }
    done += want;
  }
}

}  // namespace plume::world
