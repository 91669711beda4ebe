#pragma once
// A vehicle id as a small number for the swarm queue (Lcdp::vehicle_key):
// FNV-1a (32 bit) of the id, never 0 (0 is the vehicle itself). The same on
// every bus, as it depends on the id alone. Two ids with one key (odds about
// 2^-32 per pair) would count as one vehicle: the cautious side.
#include <cstdint>
#include <string_view>

namespace plume::vehicles {

inline std::uint32_t vehicle_key(std::string_view id) {
  std::uint32_t h = 2166136261u;  // FNV-1a offset basis
  for (const unsigned char c : id) {
    h ^= c;
    h *= 16777619u;  // FNV prime
  }
  return h == 0 ? 1u : h;
}

}  // namespace plume::vehicles
