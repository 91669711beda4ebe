#pragma once
// Blocks of N(0, 1) draws for the filaments' Euler-Maruyama noise (3 per
// filament per step, ~1200 a step at the paper profile: the largest single
// cost of a world step with one generator, whose 64-bit words form one
// dependent chain). Here four xoshiro256** generators run side by side —
// four independent chains, in one AVX2 register when the processor has AVX2,
// interleaved scalar code otherwise; both give the same words — and each
// word feeds two 256-layer ziggurat candidates (8 layer bits and a 24-bit
// uniform each). The 1.5 % of candidates beyond the fast-acceptance bound
// finish on a fifth generator, in index order, at full precision.

#include <array>
#include <cstddef>
#include <cstdint>

#include "world/random.h"

namespace plume::world {

class NormalStream {
 public:
  static constexpr std::size_t kLanes = 4;

  // Lane l is Rng(derive_seed(seed, l)); the rejected candidates' generator
  // is Rng(derive_seed(seed, kLanes)).
  explicit NormalStream(std::uint64_t seed);

  // out[0..n) = N(0, 1) draws. Words are drawn four at a time (eight
  // candidates), so a call uses ceil(n / 8) * 4 words and the stream depends
  // on how draws are split into calls, not only on their total.
  void fill(double* out, std::size_t n);

  bool operator==(const NormalStream& other) const { return lanes_ == other.lanes_ && rejected_ == other.rejected_; }

 private:
  // lanes_[w][l]: state word w of lane l (the AVX2 layout).
  alignas(32) std::array<std::array<std::uint64_t, kLanes>, 4> lanes_{};
  Rng rejected_;
};

namespace detail {
// The generators' step of fill(), with an AVX2 variant (used when
// has_avx2()) and a portable one giving the same words; public for the test
// that they agree.
bool has_avx2();
// words[4 j + l] = lane l's j-th next word, j < blocks; advances the lanes.
void xoshiro_lanes(std::array<std::array<std::uint64_t, 4>, 4>& lanes, std::uint64_t* words, std::size_t blocks,
                   bool avx2);
}  // namespace detail

}  // namespace plume::world
