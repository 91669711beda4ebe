#pragma once
// The two loops over every live filament (Filaments::step and
// Filaments::concentration), each with vector variants chosen at run time
// and a portable one; every variant gives bit-identical results.

#include <cstddef>

#include "world/area.h"
#include "world/flow_field.h"

namespace plume::world {

// One Euler-Maruyama step of every live filament at once: p' = p + u(p) dt +
// sigma dW, u bilinear in the flow grid, as if no filament left the area
// (Filaments::step finishes the step from the first that did).
// Filament i takes noise dw[i] (x), dw[n + i] (y) and, when draws == 3,
// dw[2 n + i] (depth; draws == 2: depth is copied). Writes the moved positions to *_out and
// returns whether any lies outside `area`. The positions are bit-identical to
// GridSampler::at followed by the same sums, whichever code runs: an AVX-512
// kernel (8 filaments at a time), an AVX2 one (4) or portable code, the
// widest the processor has unless `isa` names a narrower one (the tests
// compare them); none fuses a multiply with an add. (Kernels with vector
// gathers, AVX2 and AVX-512, measured slower: world/README.md "Measured speed".)
enum class KernelIsa { kPortable, kAvx2, kAvx512 };
KernelIsa best_kernel_isa();
bool advect_all(const GridSampler& grid, const Area& area, const double* xs, const double* ys, const double* zs,
                const float* dw, std::size_t draws, std::size_t n, double dt_s, double spread, double* x_out,
                double* y_out, double* z_out, KernelIsa isa = best_kernel_isa());

// Sum over filaments i with d_i^2 < c_sq r_sq_i of exp(-d_i^2 / (2 r_sq_i)) /
// r_sq_i^(3/2), d_i the 3-D distance to (px, py, pz), in index order. The
// AVX2 variant tests 4 distances at once and sums the few within the cut-off
// one by one, in the same order.
double kernel_sum(const double* xs, const double* ys, const double* zs, const double* r_sq, std::size_t n, double px,
                  double py, double pz, double c_sq);

}  // namespace plume::world
