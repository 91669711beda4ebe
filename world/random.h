#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace plume::world {

namespace detail {
// Ziggurat tables for N(0, 1) (random.cpp): x[0] is the width of the base
// strip (area V including the tail), x[1] = R, x[kLayers] = 0; ratio[i] =
// x[i+1] / x[i] is layer i's fast-acceptance bound; f[i] = exp(-x[i]^2 / 2)
// (f[kLayers] = 1) bounds layer i's wedge.
struct Ziggurat {
  static constexpr int kLayers = 256;
  double x[kLayers + 1];
  double ratio[kLayers];
  double f[kLayers + 1];
};
const Ziggurat& ziggurat();
}  // namespace detail

// Seed derivation for the whole project. A run's seed is
// derive_seed(master, run_index); an instrument's is derive_seed(run_seed,
// vehicle_id); a model derives one stream per sub-model by label. The mixing
// is splitmix64's finaliser, so nearby parents or indices give unrelated
// children and the result depends on nothing but the arguments.
std::uint64_t derive_seed(std::uint64_t parent, std::uint64_t index);
// The label is hashed with 64-bit FNV-1a before mixing.
std::uint64_t derive_seed(std::uint64_t parent, std::string_view label);

// xoshiro256** (Blackman & Vigna 2018), state filled by splitmix64 from the
// seed. Every distribution below is implemented here, not taken from <random>,
// whose distributions are implementation-defined: a seed gives the same
// stream with every standard library.
class Rng {
 public:
  explicit Rng(std::uint64_t seed);

  std::uint64_t next_u64() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  // Uniform on [0, 1), 53 random bits.
  double uniform01() { return static_cast<double>(static_cast<std::int64_t>(next_u64() >> 11)) * 0x1.0p-53; }

  // Standard normal N(0, 1): 256-layer ziggurat (Marsaglia & Tsang 2000, with
  // Doornik's 2005 double-precision variant: the uniform's 53 bits apart from
  // the layer's 8); one 64-bit draw on the fast path (98.5 % of draws).
  double normal() {
    const std::uint64_t bits = next_u64();
    const int layer = static_cast<int>(bits & (detail::Ziggurat::kLayers - 1));
    const double u = signed_unit(bits);  // [-1, 1)
    if (std::fabs(u) < zig_->ratio[layer]) return u * zig_->x[layer];
    return normal_rejected(u, layer);
  }

  // Finishes a ziggurat candidate (u in [-1, 1), its layer) that missed the
  // fast-acceptance bound, with draws from this generator: the wedge test or
  // the tail, then fresh candidates until one is accepted.
  double normal_rejected(double u, int layer);

  // Exponential with the given rate (> 0), mean 1/rate.
  double exponential(double rate);

  // The four state words (to start a stream side by side with this one's seeding).
  const std::array<std::uint64_t, 4>& state() const { return s_; }

  bool operator==(const Rng& other) const { return s_ == other.s_; }
  bool operator!=(const Rng& other) const { return !(*this == other); }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  // Top 53 bits as a uniform on [-1, 1), exactly 2 m 2^-53 - 1. Converted
  // from a signed integer: SSE2 has no fast unsigned 64-bit conversion.
  static double signed_unit(std::uint64_t bits) {
    return static_cast<double>(static_cast<std::int64_t>(bits >> 11) - (std::int64_t{1} << 52)) * 0x1.0p-52;
  }
  std::array<std::uint64_t, 4> s_{};
  const detail::Ziggurat* zig_;
};

}  // namespace plume::world
