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

// Eight lanes of single precision, as the compiler's vector extension: one
// register with AVX2, two SSE registers in the portable build. Every
// operation below is one IEEE operation per lane (no contraction: the core
// builds with -ffp-contract=off), so both builds give the same bits.
// Casts between them reinterpret the bits; the unaligned, aliasing variants
// load the words and store the draws in place.
using F8 = float __attribute__((vector_size(32)));
using I8 = std::int32_t __attribute__((vector_size(32)));
using U8 = std::uint32_t __attribute__((vector_size(32)));
using U8InMemory = std::uint32_t __attribute__((vector_size(32), aligned(8), may_alias));
using F8InMemory = float __attribute__((vector_size(32), aligned(4), may_alias));

constexpr float kLn2Hi = 0.693145751953125f;          // ln 2 to 16 bits: e * kLn2Hi is exact for |e| < 2^8
constexpr float kLn2Lo = 1.42860682030941723212e-6f;  // ln 2 - kLn2Hi
constexpr float kSqrt2 = 1.41421356237309504880f;
constexpr float kQuarterTurnPer2p30 = 1.46291807926715968105e-9f;  // (pi / 2) / 2^30

// -2 ln u for u = (a + 1) / 2^32, a the 32-bit word (u in [2^-32, 1]).
// u = m 2^e with m in [1/sqrt 2, sqrt 2); ln m = 2 atanh(s), s = (m - 1) / (m + 1),
// |s| <= 0.1716, by its series to s^9 (the next term is below 2e-9 of the sum).
__attribute__((always_inline)) inline void minus_two_log(const U8& a, F8& out) {
  const F8 hi = __builtin_convertvector((I8)(a >> 8U), F8);
  const F8 lo = __builtin_convertvector((I8)((a & 255U) + 1U), F8);
  const F8 u = hi * 0x1.0p-24f + lo * 0x1.0p-32f;
  const I8 bits = (I8)u;
  I8 e = (bits >> 23) - 127;
  F8 m = (F8)((bits & 0x7fffff) | 0x3f800000);
  const I8 halve = m > kSqrt2;  // -1 where m > sqrt 2
  m = halve ? m * 0.5f : m;
  e -= halve;
  const F8 s = (m - 1.0f) / (m + 1.0f);
  const F8 s2 = s * s;
  const F8 series = 1.0f + s2 * (1.0f / 3 + s2 * (1.0f / 5 + s2 * (1.0f / 7 + s2 * (1.0f / 9))));
  const F8 ef = __builtin_convertvector(e, F8);
  const F8 ln_u = ef * kLn2Hi + (ef * kLn2Lo + 2.0f * s * series);
  out = -2.0f * ln_u;
}

// cos and sin of 2 pi b / 2^32: the nearest quarter turn q from the top bits,
// the rest phi in [-pi/4, pi/4) by Taylor series to phi^9 (sin) and phi^10
// (cos), whose next terms are below 3e-9 and 2e-10.
__attribute__((always_inline)) inline void cos_sin_turn(const U8& b, F8& c, F8& s) {
  const U8 shifted = b + (1U << 29);
  const I8 q = (I8)(shifted >> 30);
  const I8 t = (I8)(shifted & 0x3fffffffU) - (1 << 29);
  const F8 phi = __builtin_convertvector(t, F8) * kQuarterTurnPer2p30;
  const F8 p2 = phi * phi;
  const F8 sin_phi =
      phi * (1.0f + p2 * (-1.0f / 6 + p2 * (1.0f / 120 + p2 * (-1.0f / 5040 + p2 * (1.0f / 362880)))));
  const F8 cos_phi =
      1.0f + p2 * (-0.5f + p2 * (1.0f / 24 + p2 * (-1.0f / 720 + p2 * (1.0f / 40320 + p2 * (-1.0f / 3628800)))));
  // theta = q pi/2 + phi: q odd swaps cos and sin; cos is negative for q = 1, 2
  // and sin for q = 2, 3.
  const I8 odd = -(q & 1);
  const F8 c0 = odd ? sin_phi : cos_phi;
  const F8 s0 = odd ? cos_phi : sin_phi;
  c = (F8)((I8)c0 ^ (((q + 1) & 2) << 30));
  s = (F8)((I8)s0 ^ ((q & 2) << 30));
}

// Box-Muller (1958) on 8 pairs: radius from the 32-bit halves of words[0..4)
// (low half first: x86-64 is little-endian), angle from those of
// words[4..8); out[k] = r_k cos theta_k, out[8 + k] = r_k sin theta_k.
__attribute__((always_inline)) inline void box_muller(const std::uint64_t* words, float* out) {
  const U8 a = *reinterpret_cast<const U8InMemory*>(words);
  const U8 b = *reinterpret_cast<const U8InMemory*>(words + 4);
  F8 r2;
  minus_two_log(a, r2);
  F8 r;
  for (int k = 0; k < 8; ++k) r[k] = __builtin_sqrtf(r2[k]);  // one vector square root (-fno-math-errno)
  F8 c, s;
  cos_sin_turn(b, c, s);
  *reinterpret_cast<F8InMemory*>(out) = r * c;
  *reinterpret_cast<F8InMemory*>(out + 8) = r * s;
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

// Words per chunk: 64 (128 draws; 512 B of words on the stack).
constexpr std::size_t kChunkBlocks = 16;
constexpr std::size_t kPerGroup = 16;

}  // namespace

bool detail::has_avx2() {
  static const bool yes = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") != 0;
  }();
  return yes;
}

void detail::xoshiro_lanes(Lanes& lanes, std::uint64_t* words, std::size_t blocks, bool avx2) {
  if (avx2) {
    lanes_avx2(lanes, words, blocks);
  } else {
    lanes_portable(lanes, words, blocks);
  }
}

void detail::box_muller_groups(const std::uint64_t* words, std::size_t groups, float* out, bool avx2) {
  if (avx2) {
    transform_avx2(words, groups, out);
  } else {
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
  const bool avx2 = detail::has_avx2();
  alignas(32) std::uint64_t words[4 * kChunkBlocks];
  constexpr std::size_t kChunk = kPerGroup * kChunkBlocks / 2;  // draws per chunk
  for (std::size_t done = 0; done < n;) {
    const std::size_t want = n - done < kChunk ? n - done : kChunk;
    const std::size_t whole = want / kPerGroup;
    const std::size_t groups = (want + kPerGroup - 1) / kPerGroup;
    detail::xoshiro_lanes(lanes_, words, 2 * groups, avx2);
    detail::box_muller_groups(words, whole, out + done, avx2);
    if (groups > whole) {  // the call's last draws: a part of a group
      float last[kPerGroup];
      detail::box_muller_groups(words + 8 * whole, 1, last, avx2);
      std::memcpy(out + done + kPerGroup * whole, last, (want - kPerGroup * whole) * sizeof(float));
    }
    done += want;
  }
}

}  // namespace plume::world
