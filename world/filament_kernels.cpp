#include "world/filament_kernels.h"

#include <immintrin.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace plume::world {
namespace {

struct Kernel {
  const double* u;
  const double* v;
  double x0, y0, inv_dx, inv_dy;
  double x_min, x_max, y_min, y_max;
  std::int32_t nx, i_max, j_max;  // 32-bit: what the vector conversions give; a grid has < 2^31 nodes
  const double* xs;
  const double* ys;
  const double* zs;
  const float* dw;  // x draws at dw[i], y at dw[n + i], depth at dw[2 n + i]; widened exactly
  std::size_t n;
  double dt_s, spread;
  double* x_out;
  double* y_out;
  double* z_out;
};

// Filaments [begin, end), one at a time: GridSampler::at's arithmetic in its order.
template <int kDraws>
bool advect_scalar(const Kernel& k, std::size_t begin, std::size_t end) {
  bool left = false;
  for (std::size_t i = begin; i < end; ++i) {
    const double fx = (k.xs[i] - k.x0) * k.inv_dx;
    const double fy = (k.ys[i] - k.y0) * k.inv_dy;
    const std::int32_t ci = std::min(static_cast<std::int32_t>(fx), k.i_max);
    const std::int32_t cj = std::min(static_cast<std::int32_t>(fy), k.j_max);
    const double tx = fx - static_cast<double>(ci);
    const double ty = fy - static_cast<double>(cj);
    const std::int32_t c = cj * k.nx + ci;
    const double w00 = (1.0 - tx) * (1.0 - ty);
    const double w10 = tx * (1.0 - ty);
    const double w01 = (1.0 - tx) * ty;
    const double w11 = tx * ty;
    const double u = w00 * k.u[c] + w10 * k.u[c + 1] + w01 * k.u[c + k.nx] + w11 * k.u[c + k.nx + 1];
    const double v = w00 * k.v[c] + w10 * k.v[c + 1] + w01 * k.v[c + k.nx] + w11 * k.v[c + k.nx + 1];
    const double x = k.xs[i] + u * k.dt_s + k.spread * k.dw[i];
    const double y = k.ys[i] + v * k.dt_s + k.spread * k.dw[k.n + i];
    k.x_out[i] = x;
    k.y_out[i] = y;
    k.z_out[i] = kDraws == 3 ? k.zs[i] + k.spread * k.dw[2 * k.n + i] : k.zs[i];
    left |= x < k.x_min || x > k.x_max || y < k.y_min || y > k.y_max;
  }
  return left;
}

// w00 f[c] + w10 f[c + 1] + w01 f[c + nx] + w11 f[c + nx + 1] for 4 cells c,
// summed left to right as GridSampler::at does. The corners are loaded as
// adjacent pairs and transposed: AVX2 gathers are slower on processors with
// the gather-data-sampling microcode fix.
__attribute__((target("avx2"))) inline __m256d bilinear4(const double* f, const std::int32_t* c, std::int32_t nx,
                                                         __m256d w00, __m256d w10, __m256d w01, __m256d w11) {
  // Row j: (f[c], f[c + 1]) of cells 0 and 2 in a, of 1 and 3 in b; row j + 1 likewise.
  const __m256d a0 = _mm256_set_m128d(_mm_loadu_pd(f + c[2]), _mm_loadu_pd(f + c[0]));
  const __m256d b0 = _mm256_set_m128d(_mm_loadu_pd(f + c[3]), _mm_loadu_pd(f + c[1]));
  const __m256d a1 = _mm256_set_m128d(_mm_loadu_pd(f + c[2] + nx), _mm_loadu_pd(f + c[0] + nx));
  const __m256d b1 = _mm256_set_m128d(_mm_loadu_pd(f + c[3] + nx), _mm_loadu_pd(f + c[1] + nx));
  const __m256d f00 = _mm256_unpacklo_pd(a0, b0), f10 = _mm256_unpackhi_pd(a0, b0);
  const __m256d f01 = _mm256_unpacklo_pd(a1, b1), f11 = _mm256_unpackhi_pd(a1, b1);
  __m256d s = _mm256_mul_pd(w00, f00);
  s = _mm256_add_pd(s, _mm256_mul_pd(w10, f10));
  s = _mm256_add_pd(s, _mm256_mul_pd(w01, f01));
  return _mm256_add_pd(s, _mm256_mul_pd(w11, f11));
}

// Four single-precision draws as doubles (exact).
__attribute__((target("avx2"))) inline __m256d widen4(const float* p) { return _mm256_cvtps_pd(_mm_loadu_ps(p)); }

// The kernels' arrays as a local value: a store through an output pointer
// cannot change it (it could change the Kernel behind a reference, whose
// fields the loop would then reload after every store).
struct Streams {
  const double* u;
  const double* v;
  const double* xs;
  const double* ys;
  const double* zs;
  const float* dw_x;
  const float* dw_y;
  const float* dw_z;
  double* x_out;
  double* y_out;
  double* z_out;
  std::int32_t nx;
};
inline Streams streams(const Kernel& k) {
  return {k.u, k.v, k.xs, k.ys, k.zs, k.dw, k.dw + k.n, k.dw + 2 * k.n, k.x_out, k.y_out, k.z_out, k.nx};
}

// 4 filaments a lane group; the remainder one at a time. "Some filament left" is kept as
// the running least and largest x and y, compared with the area once at the
// end: fewer registers than the four bounds and a mask. A NaN position counts
// as inside either way (min/max keep the accumulator, ordered compares fail).
template <int kDraws>
__attribute__((target("avx2"))) bool advect_avx2(const Kernel& k, std::size_t begin, std::size_t n) {
  const Streams a = streams(k);
  const __m256d one = _mm256_set1_pd(1.0);
  const __m256d x0 = _mm256_set1_pd(k.x0), y0 = _mm256_set1_pd(k.y0);
  const __m256d inv_dx = _mm256_set1_pd(k.inv_dx), inv_dy = _mm256_set1_pd(k.inv_dy);
  const __m256d dt = _mm256_set1_pd(k.dt_s), spread = _mm256_set1_pd(k.spread);
  const __m128i nx = _mm_set1_epi32(a.nx), i_max = _mm_set1_epi32(k.i_max), j_max = _mm_set1_epi32(k.j_max);
  const __m128i zero = _mm_setzero_si128();
  const double inf = std::numeric_limits<double>::infinity();
  __m256d lo_x = _mm256_set1_pd(inf), hi_x = _mm256_set1_pd(-inf);
  __m256d lo_y = lo_x, hi_y = hi_x;
  std::size_t i = begin;
  for (; i + 4 <= n; i += 4) {
    const __m256d px = _mm256_loadu_pd(a.xs + i);
    const __m256d py = _mm256_loadu_pd(a.ys + i);
    const __m256d fx = _mm256_mul_pd(_mm256_sub_pd(px, x0), inv_dx);
    const __m256d fy = _mm256_mul_pd(_mm256_sub_pd(py, y0), inv_dy);
    const __m128i ci = _mm_max_epi32(_mm_min_epi32(_mm256_cvttpd_epi32(fx), i_max), zero);
    const __m128i cj = _mm_max_epi32(_mm_min_epi32(_mm256_cvttpd_epi32(fy), j_max), zero);
    const __m256d tx = _mm256_sub_pd(fx, _mm256_cvtepi32_pd(ci));
    const __m256d ty = _mm256_sub_pd(fy, _mm256_cvtepi32_pd(cj));
    alignas(16) std::int32_t cell[4];
    _mm_store_si128(reinterpret_cast<__m128i*>(cell), _mm_add_epi32(_mm_mullo_epi32(cj, nx), ci));
    const __m256d sx = _mm256_sub_pd(one, tx), sy = _mm256_sub_pd(one, ty);
    const __m256d w00 = _mm256_mul_pd(sx, sy), w10 = _mm256_mul_pd(tx, sy);
    const __m256d w01 = _mm256_mul_pd(sx, ty), w11 = _mm256_mul_pd(tx, ty);
    const __m256d u = bilinear4(a.u, cell, a.nx, w00, w10, w01, w11);
    const __m256d v = bilinear4(a.v, cell, a.nx, w00, w10, w01, w11);
    const __m256d x = _mm256_add_pd(_mm256_add_pd(px, _mm256_mul_pd(u, dt)), _mm256_mul_pd(spread, widen4(a.dw_x + i)));
    const __m256d y = _mm256_add_pd(_mm256_add_pd(py, _mm256_mul_pd(v, dt)), _mm256_mul_pd(spread, widen4(a.dw_y + i)));
    _mm256_storeu_pd(a.x_out + i, x);
    _mm256_storeu_pd(a.y_out + i, y);
    const __m256d pz = _mm256_loadu_pd(a.zs + i);
    _mm256_storeu_pd(a.z_out + i, kDraws == 3 ? _mm256_add_pd(pz, _mm256_mul_pd(spread, widen4(a.dw_z + i))) : pz);
    lo_x = _mm256_min_pd(x, lo_x);
    hi_x = _mm256_max_pd(x, hi_x);
    lo_y = _mm256_min_pd(y, lo_y);
    hi_y = _mm256_max_pd(y, hi_y);
  }
  const __m256d left = _mm256_or_pd(
      _mm256_or_pd(_mm256_cmp_pd(lo_x, _mm256_set1_pd(k.x_min), _CMP_LT_OQ),
                   _mm256_cmp_pd(hi_x, _mm256_set1_pd(k.x_max), _CMP_GT_OQ)),
      _mm256_or_pd(_mm256_cmp_pd(lo_y, _mm256_set1_pd(k.y_min), _CMP_LT_OQ),
                   _mm256_cmp_pd(hi_y, _mm256_set1_pd(k.y_max), _CMP_GT_OQ)));
  return advect_scalar<kDraws>(k, i, n) || _mm256_movemask_pd(left) != 0;
}

// (f[c], f[c + 1]) of cells c0..c3 in the four 128-bit lanes.
__attribute__((target("avx512f,avx512dq"))) inline __m512d pairs4(const double* f, std::int32_t c0, std::int32_t c1,
                                                                  std::int32_t c2, std::int32_t c3) {
  __m512d r = _mm512_castpd128_pd512(_mm_loadu_pd(f + c0));
  r = _mm512_insertf64x2(r, _mm_loadu_pd(f + c1), 1);
  r = _mm512_insertf64x2(r, _mm_loadu_pd(f + c2), 2);
  return _mm512_insertf64x2(r, _mm_loadu_pd(f + c3), 3);
}

// bilinear4 for 8 cells: cells 0, 2, 4, 6 in a, 1, 3, 5, 7 in b, so that
// unpacking the lanes gives the corners in cell order.
__attribute__((target("avx512f,avx512dq"))) inline __m512d bilinear8(const double* f, const std::int32_t* c,
                                                                     std::int32_t nx, __m512d w00, __m512d w10,
                                                                     __m512d w01, __m512d w11) {
  const __m512d a0 = pairs4(f, c[0], c[2], c[4], c[6]), b0 = pairs4(f, c[1], c[3], c[5], c[7]);
  const __m512d a1 = pairs4(f + nx, c[0], c[2], c[4], c[6]), b1 = pairs4(f + nx, c[1], c[3], c[5], c[7]);
  const __m512d f00 = _mm512_unpacklo_pd(a0, b0), f10 = _mm512_unpackhi_pd(a0, b0);
  const __m512d f01 = _mm512_unpacklo_pd(a1, b1), f11 = _mm512_unpackhi_pd(a1, b1);
  __m512d s = _mm512_mul_pd(w00, f00);
  s = _mm512_add_pd(s, _mm512_mul_pd(w10, f10));
  s = _mm512_add_pd(s, _mm512_mul_pd(w01, f01));
  return _mm512_add_pd(s, _mm512_mul_pd(w11, f11));
}

__attribute__((target("avx512f,avx512dq"))) inline __m512d widen8(const float* p) {
  return _mm512_cvtps_pd(_mm256_loadu_ps(p));
}

// GCC 12's AVX-512 conversion intrinsics start from an undefined register,
// which -Wmaybe-uninitialized takes for a read of one.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
// advect_avx2's operations on 8 filaments a group (processors whose vector
// units are 512 bits wide run it at twice the filaments a cycle); the rest
// 4 and then 1 at a time.
template <int kDraws>
__attribute__((target("avx2,avx512f,avx512dq"))) bool advect_avx512(const Kernel& k, std::size_t n) {
  const Streams a = streams(k);
  const __m512d one = _mm512_set1_pd(1.0);
  const __m512d x0 = _mm512_set1_pd(k.x0), y0 = _mm512_set1_pd(k.y0);
  const __m512d inv_dx = _mm512_set1_pd(k.inv_dx), inv_dy = _mm512_set1_pd(k.inv_dy);
  const __m512d dt = _mm512_set1_pd(k.dt_s), spread = _mm512_set1_pd(k.spread);
  const __m256i nx = _mm256_set1_epi32(a.nx), i_max = _mm256_set1_epi32(k.i_max), j_max = _mm256_set1_epi32(k.j_max);
  const __m256i zero = _mm256_setzero_si256();
  const double inf = std::numeric_limits<double>::infinity();
  __m512d lo_x = _mm512_set1_pd(inf), hi_x = _mm512_set1_pd(-inf);
  __m512d lo_y = lo_x, hi_y = hi_x;
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    const __m512d px = _mm512_loadu_pd(a.xs + i);
    const __m512d py = _mm512_loadu_pd(a.ys + i);
    const __m512d fx = _mm512_mul_pd(_mm512_sub_pd(px, x0), inv_dx);
    const __m512d fy = _mm512_mul_pd(_mm512_sub_pd(py, y0), inv_dy);
    const __m256i ci = _mm256_max_epi32(_mm256_min_epi32(_mm512_cvttpd_epi32(fx), i_max), zero);
    const __m256i cj = _mm256_max_epi32(_mm256_min_epi32(_mm512_cvttpd_epi32(fy), j_max), zero);
    const __m512d tx = _mm512_sub_pd(fx, _mm512_cvtepi32_pd(ci));
    const __m512d ty = _mm512_sub_pd(fy, _mm512_cvtepi32_pd(cj));
    alignas(32) std::int32_t cell[8];
    _mm256_store_si256(reinterpret_cast<__m256i*>(cell), _mm256_add_epi32(_mm256_mullo_epi32(cj, nx), ci));
    const __m512d sx = _mm512_sub_pd(one, tx), sy = _mm512_sub_pd(one, ty);
    const __m512d w00 = _mm512_mul_pd(sx, sy), w10 = _mm512_mul_pd(tx, sy);
    const __m512d w01 = _mm512_mul_pd(sx, ty), w11 = _mm512_mul_pd(tx, ty);
    const __m512d u = bilinear8(a.u, cell, a.nx, w00, w10, w01, w11);
    const __m512d v = bilinear8(a.v, cell, a.nx, w00, w10, w01, w11);
    const __m512d x = _mm512_add_pd(_mm512_add_pd(px, _mm512_mul_pd(u, dt)), _mm512_mul_pd(spread, widen8(a.dw_x + i)));
    const __m512d y = _mm512_add_pd(_mm512_add_pd(py, _mm512_mul_pd(v, dt)), _mm512_mul_pd(spread, widen8(a.dw_y + i)));
    _mm512_storeu_pd(a.x_out + i, x);
    _mm512_storeu_pd(a.y_out + i, y);
    const __m512d pz = _mm512_loadu_pd(a.zs + i);
    _mm512_storeu_pd(a.z_out + i, kDraws == 3 ? _mm512_add_pd(pz, _mm512_mul_pd(spread, widen8(a.dw_z + i))) : pz);
    lo_x = _mm512_min_pd(x, lo_x);
    hi_x = _mm512_max_pd(x, hi_x);
    lo_y = _mm512_min_pd(y, lo_y);
    hi_y = _mm512_max_pd(y, hi_y);
  }
  const __mmask8 left = _mm512_cmp_pd_mask(lo_x, _mm512_set1_pd(k.x_min), _CMP_LT_OQ) |
                        _mm512_cmp_pd_mask(hi_x, _mm512_set1_pd(k.x_max), _CMP_GT_OQ) |
                        _mm512_cmp_pd_mask(lo_y, _mm512_set1_pd(k.y_min), _CMP_LT_OQ) |
                        _mm512_cmp_pd_mask(hi_y, _mm512_set1_pd(k.y_max), _CMP_GT_OQ);
  return advect_avx2<kDraws>(k, i, n) || left != 0;
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

// The scalar kernel sum: Filaments::concentration's loop.
inline double kernel_term(double d_sq, double r_sq) { return std::exp(-0.5 * d_sq / r_sq) / (r_sq * std::sqrt(r_sq)); }

double kernel_sum_scalar(const double* xs, const double* ys, const double* zs, const double* r_sq, std::size_t begin,
                         std::size_t end, double px, double py, double pz, double c_sq, double sum) {
  for (std::size_t i = begin; i < end; ++i) {
    const double dx = xs[i] - px;
    const double dy = ys[i] - py;
    const double dz = zs[i] - pz;
    const double d_sq = dx * dx + dy * dy + dz * dz;
    if (d_sq < c_sq * r_sq[i]) sum += kernel_term(d_sq, r_sq[i]);
  }
  return sum;
}

__attribute__((target("avx2"))) double kernel_sum_avx2(const double* xs, const double* ys, const double* zs,
                                                       const double* r_sq, std::size_t n, double px, double py,
                                                       double pz, double c_sq) {
  const __m256d vx = _mm256_set1_pd(px), vy = _mm256_set1_pd(py), vz = _mm256_set1_pd(pz), vc = _mm256_set1_pd(c_sq);
  double sum = 0.0;
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    const __m256d dx = _mm256_sub_pd(_mm256_loadu_pd(xs + i), vx);
    const __m256d dy = _mm256_sub_pd(_mm256_loadu_pd(ys + i), vy);
    const __m256d dz = _mm256_sub_pd(_mm256_loadu_pd(zs + i), vz);
    const __m256d d_sq =
        _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)), _mm256_mul_pd(dz, dz));
    int inside = _mm256_movemask_pd(_mm256_cmp_pd(d_sq, _mm256_mul_pd(vc, _mm256_loadu_pd(r_sq + i)), _CMP_LT_OQ));
    if (inside == 0) continue;
    alignas(32) double d[4];
    _mm256_store_pd(d, d_sq);
    for (; inside != 0; inside &= inside - 1) {
      const int j = __builtin_ctz(static_cast<unsigned>(inside));
      sum += kernel_term(d[j], r_sq[i + static_cast<std::size_t>(j)]);
    }
  }
  return kernel_sum_scalar(xs, ys, zs, r_sq, i, n, px, py, pz, c_sq, sum);
}

template <int kDraws>
bool dispatch(const Kernel& k, std::size_t n, KernelIsa isa) {
  switch (isa) {
    case KernelIsa::kAvx512:
      return advect_avx512<kDraws>(k, n);
    case KernelIsa::kAvx2:
      return advect_avx2<kDraws>(k, 0, n);
    default:
      return advect_scalar<kDraws>(k, 0, n);
  }
}

}  // namespace

// Once, on first use (not at static initialisation, which another file's may precede).
KernelIsa best_kernel_isa() {
  static const KernelIsa best = [] {
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq")) return KernelIsa::kAvx512;
    if (__builtin_cpu_supports("avx2")) return KernelIsa::kAvx2;
    return KernelIsa::kPortable;
  }();
  return best;
}

bool advect_all(const GridSampler& grid, const Area& area, const double* xs, const double* ys, const double* zs,
                const float* dw, std::size_t draws, std::size_t n, double dt_s, double spread, double* x_out,
                double* y_out, double* z_out, KernelIsa isa) {
  const Kernel k{grid.u,
                 grid.v,
                 grid.x0_m,
                 grid.y0_m,
                 grid.inv_dx,
                 grid.inv_dy,
                 area.x_min_m,
                 area.x_max_m,
                 area.y_min_m,
                 area.y_max_m,
                 static_cast<std::int32_t>(grid.nx),
                 static_cast<std::int32_t>(grid.i_max),
                 static_cast<std::int32_t>(grid.j_max),
                 xs,
                 ys,
                 zs,
                 dw,
                 n,
                 dt_s,
                 spread,
                 x_out,
                 y_out,
                 z_out};
  if (static_cast<int>(isa) > static_cast<int>(best_kernel_isa())) isa = best_kernel_isa();
  return draws == 3 ? dispatch<3>(k, n, isa) : dispatch<2>(k, n, isa);
}

double kernel_sum(const double* xs, const double* ys, const double* zs, const double* r_sq, std::size_t n, double px,
                  double py, double pz, double c_sq) {
  if (best_kernel_isa() != KernelIsa::kPortable) return kernel_sum_avx2(xs, ys, zs, r_sq, n, px, py, pz, c_sq);
  return kernel_sum_scalar(xs, ys, zs, r_sq, 0, n, px, py, pz, c_sq, 0.0);
}

}  // namespace plume::world
