#pragma once
// Subsampling a set or a grid down to a size cap, for messages with bounded
// sequences (PlumeSnapshot): keep items 0, s, 2s, ... with the smallest stride
// s that fits, so what is kept is spread evenly over the whole.

#include <cstddef>

namespace plume::world {

// Items kept from `count` with stride `s` (>= 1): ceil(count / s).
inline std::size_t kept_with_stride(std::size_t count, std::size_t s) { return (count + s - 1) / s; }

// The smallest s >= 1 with kept_with_stride(count, s) <= max_count (max_count >= 1).
inline std::size_t stride_to_fit(std::size_t count, std::size_t max_count) {
  return count <= max_count ? 1 : (count + max_count - 1) / max_count;
}

// The smallest s >= 1 keeping at most max_values nodes of an nx x ny grid
// when every s-th node is kept along both axes (max_values >= 1).
inline std::size_t grid_stride_to_fit(std::size_t nx, std::size_t ny, std::size_t max_values) {
  std::size_t s = 1;
  while (kept_with_stride(nx, s) * kept_with_stride(ny, s) > max_values) ++s;
  return s;
}

}  // namespace plume::world
