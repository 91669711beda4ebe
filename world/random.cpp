#include "world/random.h"

#include <cmath>

namespace plume::world {
namespace {

constexpr std::uint64_t kGolden = 0x9E3779B97F4A7C15ULL;

// splitmix64 finaliser (Steele, Lea & Flood 2014): a bijection on 64 bits.
std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

std::uint64_t fnv1a64(std::string_view text) {
  std::uint64_t h = 0xCBF29CE484222325ULL;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001B3ULL;
  }
  return h;
}

constexpr int kLayers = detail::Ziggurat::kLayers;
// R (the base strip's edge) and V (each layer's area, the strip's including
// its tail, for f(x) = exp(-x^2/2)) for 256 layers: Marsaglia & Tsang 2000,
// "The ziggurat method for generating random variables", section 4.
constexpr double kZigR = 3.6541528853610088;
constexpr double kZigV = 4.92867323399e-3;

detail::Ziggurat make_ziggurat() {
  detail::Ziggurat t{};
  double f = std::exp(-0.5 * kZigR * kZigR);
  t.x[0] = kZigV / f;
  t.x[1] = kZigR;
  t.x[kLayers] = 0.0;
  for (int i = 2; i < kLayers; ++i) {
    t.x[i] = std::sqrt(-2.0 * std::log(kZigV / t.x[i - 1] + f));
    f = std::exp(-0.5 * t.x[i] * t.x[i]);
  }
  for (int i = 0; i < kLayers; ++i) t.ratio[i] = t.x[i + 1] / t.x[i];
  for (int i = 0; i <= kLayers; ++i) t.f[i] = std::exp(-0.5 * t.x[i] * t.x[i]);
  return t;
}

}  // namespace

const detail::Ziggurat& detail::ziggurat() {
  static const Ziggurat tables = make_ziggurat();
  return tables;
}

std::uint64_t derive_seed(std::uint64_t parent, std::uint64_t index) {
  return mix64(mix64(parent + kGolden) ^ (index * kGolden + 0x632BE59BD9B4E019ULL));
}

std::uint64_t derive_seed(std::uint64_t parent, std::string_view label) {
  return derive_seed(parent, fnv1a64(label));
}

Rng::Rng(std::uint64_t seed) : zig_(&detail::ziggurat()) {
  std::uint64_t z = seed;
  for (auto& word : s_) {
    z += kGolden;
    word = mix64(z);
  }
}

double Rng::normal_rejected(double u, int layer) {
  const detail::Ziggurat& t = *zig_;
  for (;;) {
    if (layer == 0) {
      // Tail beyond R (Marsaglia 1964): x = -ln(U1)/R accepted when
      // -2 ln(U2) > x^2.
      double x = 0.0;
      double y = 0.0;
      do {
        x = std::log(1.0 - uniform01()) / kZigR;
        y = std::log(1.0 - uniform01());
      } while (-2.0 * y < x * x);
      return u < 0.0 ? x - kZigR : kZigR - x;
    }
    // The wedge of layer i: accept x when a uniform height between f(x_i)
    // and f(x_{i+1}) falls under the density.
    const double x = u * t.x[layer];
    if (t.f[layer] + uniform01() * (t.f[layer + 1] - t.f[layer]) < std::exp(-0.5 * x * x)) return x;
    const std::uint64_t bits = next_u64();
    layer = static_cast<int>(bits & (kLayers - 1));
    u = signed_unit(bits);
    if (std::fabs(u) < t.ratio[layer]) return u * t.x[layer];
  }
}

double Rng::exponential(double rate) { return -std::log(1.0 - uniform01()) / rate; }

}  // namespace plume::world
