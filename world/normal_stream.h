#pragma once
// Blocks of N(0, 1) draws for the filaments' Euler-Maruyama noise (3 per
// filament per step, ~1200 a step at the paper profile: the largest single
// cost of a world step). Four xoshiro256** generators run side by side — four
// independent chains, in one AVX2 register when the processor has AVX2,
// interleaved scalar code otherwise; both give the same words — and every
// 8 words become 16 draws by the Box-Muller transform in single precision,
// eight pairs at once (sixteen, two groups, with AVX-512), with no table and
// no rejection. Its logarithm and
// sine/cosine are series evaluated here (not the C library's), so the AVX2
// and portable builds give the same bits. The draws are exact normal
// variates to single precision (relative error ~1e-7) out to
// sqrt(2 ln 2^32) = 6.66 standard deviations, the largest a 32-bit uniform
// reaches (a draw beyond it has probability 2.7e-11).

#include <array>
#include <cstddef>
#include <cstdint>

#include "world/random.h"

namespace plume::world {

class NormalStream {
 public:
  static constexpr std::size_t kLanes = 4;

  // Lane l is Rng(derive_seed(seed, l)).
  explicit NormalStream(std::uint64_t seed);

  // out[0..n) = N(0, 1) draws, in single precision: what the transform
  // computes (a caller widens them exactly). Words are drawn eight at a time (sixteen
  // draws), so a call uses ceil(n / 16) * 8 words and the stream depends on
  // how draws are split into calls, not only on their total.
  void fill(float* out, std::size_t n);

  bool operator==(const NormalStream& other) const { return lanes_ == other.lanes_; }

 private:
  // lanes_[w][l]: state word w of lane l (the AVX2 layout).
  alignas(32) std::array<std::array<std::uint64_t, kLanes>, 4> lanes_{};
};

namespace detail {
// fill()'s two steps, each with variants for the processor's vector units
// that give the same bits; public for the tests that they agree. The words
// come from one AVX2 register of four lanes (any AVX processor) or the
// portable loop; the transform runs 8 lanes (AVX2, or two SSE registers) or
// 16 (AVX-512: two groups at once).
enum class Isa { kPortable, kAvx2, kAvx512 };
Isa best_isa();          // the widest variant this processor runs
bool supported(Isa isa);  // isa is no wider than best_isa()
// words[4 j + l] = lane l's j-th next word, j < blocks; advances the lanes.
void xoshiro_lanes(std::array<std::array<std::uint64_t, 4>, 4>& lanes, std::uint64_t* words, std::size_t blocks,
                   Isa isa);
// out[16 g .. 16 g + 16) from words[8 g .. 8 g + 8), g < groups: radii from
// the first 4 words' 32-bit halves, angles from the last 4's; the 8 cosines
// first, then the 8 sines.
void box_muller_groups(const std::uint64_t* words, std::size_t groups, float* out, Isa isa);
}  // namespace detail

}  // namespace plume::world
