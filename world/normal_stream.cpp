#include "world/normal_stream.h"

#include <immintrin.h>

#include <cmath>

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

// Words per chunk: 64 (128 candidates, 512 B on the stack).
constexpr std::size_t kChunkBlocks = 16;

// Candidate c of a chunk is half c % 2 (low first) of word c / 2.
std::uint32_t candidate(const std::uint64_t* words, std::size_t c) {
  return static_cast<std::uint32_t>(words[c >> 1] >> (32 * (c & 1)));
}
// Its bits 8-31 as u on [-1, 1), in steps of 2^-23 (bits 0-7 are its layer).
double candidate_u(std::uint32_t h) {
  return static_cast<double>(static_cast<std::int32_t>(h >> 8) - (std::int32_t{1} << 23)) * 0x1.0p-23;
}

using Table = detail::Ziggurat;
constexpr std::uint32_t kMask = Table::kLayers - 1;

// The ziggurat's fast path on candidates [0, want): out[c] = u x[layer];
// returns how many missed |u| < ratio[layer], their indices ascending in
// misses[]. (An AVX2 variant of this loop, 8 candidates at a time, measured
// no faster on the development machine, for reasons not found; world/README.md.)
std::size_t candidates(const Table& t, const std::uint64_t* words, std::size_t want, double* out,
                       std::uint32_t* misses) {
  std::size_t n_miss = 0;
  for (std::size_t c = 0; c < want; ++c) {
    const std::uint32_t h = candidate(words, c);
    const std::uint32_t layer = h & kMask;
    const double u = candidate_u(h);
    out[c] = u * t.x[layer];
    misses[n_miss] = static_cast<std::uint32_t>(c);
    n_miss += std::fabs(u) < t.ratio[layer] ? 0 : 1;
  }
  return n_miss;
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

NormalStream::NormalStream(std::uint64_t seed) : rejected_(derive_seed(seed, std::uint64_t{kLanes})) {
  for (std::size_t l = 0; l < kLanes; ++l) {
    const Rng lane(derive_seed(seed, std::uint64_t{l}));
    for (std::size_t w = 0; w < 4; ++w) lanes_[w][l] = lane.state()[w];
  }
}

void NormalStream::fill(double* out, std::size_t n) {
  const bool avx2 = detail::has_avx2();
  alignas(32) std::uint64_t words[4 * kChunkBlocks];
  std::uint32_t misses[8 * kChunkBlocks];  // candidate indices in the chunk
  for (std::size_t done = 0; done < n;) {
    const std::size_t want = n - done < 8 * kChunkBlocks ? n - done : 8 * kChunkBlocks;
    double* chunk = out + done;
    detail::xoshiro_lanes(lanes_, words, (want + 7) / 8, avx2);
    const std::size_t n_miss = candidates(detail::ziggurat(), words, want, chunk, misses);
    for (std::size_t m = 0; m < n_miss; ++m) {
      const std::uint32_t h = candidate(words, misses[m]);
      chunk[misses[m]] = rejected_.normal_rejected(candidate_u(h), static_cast<int>(h & kMask));
    }
    done += want;
  }
}

}  // namespace plume::world
