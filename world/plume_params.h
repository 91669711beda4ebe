#pragma once

#include <cstddef>

#include <Eigen/Core>

#include "world/area.h"

// Parameters of the plume world. Defaults are the paper profile (Li's SIZ
// paper, its simulation section, built on Farrell et al. 2002); world/README.md
// gives the source of every value and how the dt-dependent literature values
// map onto the time-step-invariant forms used here.
namespace plume::world {

struct FlowParams {
  // Mean flow at the four grid corners (the coloured noise is added to it),
  // m/s. Any direction; |mean| <= 10.
  Eigen::Vector2d mean_mps{2.0, 0.0};
  // Diffusivities of u_t = -(u.grad)u + 1/2 (K_x u_xx + K_y u_yy), m^2/s,
  // in [0, 1000].
  double k_x_m2ps = 10.0;
  double k_y_m2ps = 10.0;
  // Grid nodes along x and y (spacing = area size / (nodes - 1)), in [3, 401].
  std::size_t nodes_x = 21;
  std::size_t nodes_y = 21;
  // Corner noise, per velocity component, second-order filter driven by
  // white noise xi(t) of unit intensity (Euler-Maruyama form):
  //   n'' + 2 zeta omega n' + omega^2 n = G omega^2 xi(t).
  // G here = G_orig * sqrt(dt_orig) = 20 m/s * sqrt(0.01 s) = 2 m/sqrt(s);
  // stationary std of n = G sqrt(omega / (4 zeta)) = 1.41 m/s.
  // Gain in [0, 20] m/sqrt(s), damping in (0, 10], bandwidth in (0, 10] rad/s.
  double noise_gain_m_per_sqrt_s = 2.0;
  double noise_damping = 0.1;
  double noise_bandwidth_radps = 0.2;
};

// Whether centre-relative dispersion also moves filaments vertically.
// k3d: in x, y and z with the same sigma (Farrell et al. 2002; pompy's
// default model_z_disp=True); the flow stays horizontal, so z is a random
// walk about the source depth. k2d: in x and y only; every filament stays at
// the source depth (pompy's model_z_disp=False).
enum class FilamentDispersion { k3d, k2d };

struct FilamentParams {
  // Poisson release rate at the source, filaments/s, in (0, 1000].
  double release_rate_hz = 10.0;
  // Initial squared radius R0^2, m^2, in (0, 100].
  double r0_sq_m2 = 0.001;
  // Growth of R^2 = R0^2 + gamma * age, m^2/s, in [0, 100].
  double gamma_m2ps = 0.001;
  // Centre-relative dispersion (white noise on the filament velocity),
  // Euler-Maruyama form: dp = u dt + sigma dW. sigma = 2 m/s * sqrt(0.01 s)
  // = 0.2 m/sqrt(s) from the original per-step form. In [0, 10].
  double centre_rel_dispersion_m_per_sqrt_s = 0.2;
  // In which directions that dispersion acts (see FilamentDispersion).
  FilamentDispersion dispersion = FilamentDispersion::k3d;
  // Odour per filament Q, molecules, in (0, 1e20].
  double q_molecules = 8.3e8;
  // Capacity of the filament store; releases beyond it are dropped and
  // counted. In [1, 1e6].
  std::size_t max_filaments = 4000;
  // Largest total error the kernel cut-off may add to a concentration,
  // molecules/cm^3, in (0, 1e6]. Each filament farther than c R from the query
  // point is skipped, with c chosen so that a skipped filament contributes at
  // most tolerance / max_filaments.
  double concentration_tolerance_per_cm3 = 0.01;
};

struct PlumeParams {
  Area area;
  // Odour source, m; must lie inside the area.
  Eigen::Vector2d source_m{20.0, 0.0};
  // Depth of the source, m, positive down, in [0, 1e4]. The model has no
  // surface or bottom (the flow is horizontal and the same at every depth),
  // so only a vehicle's depth relative to this one matters.
  double source_depth_m = 10.0;
  // World time step, s, in (0, 1].
  double dt_s = 0.01;
  FlowParams flow;
  FilamentParams filaments;
};

struct InstrumentParams {
  // Detection when concentration > threshold, molecules/cm^3, in (0, 1e12].
  double threshold_per_cm3 = 100.0;
  // Std of the white Gaussian noise added to each measured flow component,
  // m/s, in [0, 10]. The paper states that the noise exists, not its size.
  double flow_noise_std_mps = 0.1;
};

// Throws std::invalid_argument naming the first parameter outside its bounds.
// The bounds are those of scenarios/scenario.schema.json, their authority
// (tests/scenarios/schema_bounds_test.cpp holds the two equal), plus what a
// schema cannot say: x_min_m < x_max_m, y_min_m < y_max_m, the source inside
// the area, |flow.mean_mps| <= 10 m/s.
void validate(const PlumeParams& params);
void validate(const InstrumentParams& params);

}  // namespace plume::world
