#include "world/plume_params.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace plume::world {
namespace {

void require(bool ok, const char* name, const char* bound) {
  if (!ok) throw std::invalid_argument(std::string("plume parameter ") + name + " must be " + bound);
}

bool in(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }
bool in_open_low(double v, double lo, double hi) { return std::isfinite(v) && v > lo && v <= hi; }

}  // namespace

void validate(const PlumeParams& p) {
  const Area& a = p.area;
  for (double v : {a.x_min_m, a.x_max_m, a.y_min_m, a.y_max_m}) {
    require(in(v, -1e5, 1e5), "area.x_min_m/x_max_m/y_min_m/y_max_m", "in [-1e5, 1e5] m");
  }
  require(std::isfinite(a.x_min_m) && std::isfinite(a.x_max_m) && a.x_min_m < a.x_max_m, "area.x_min_m/x_max_m",
          "finite with x_min_m < x_max_m");
  require(std::isfinite(a.y_min_m) && std::isfinite(a.y_max_m) && a.y_min_m < a.y_max_m, "area.y_min_m/y_max_m",
          "finite with y_min_m < y_max_m");
  require(p.source_m.allFinite() && a.contains(p.source_m), "source_m", "inside the area");
  require(in(p.source_depth_m, 0.0, 1e4), "source_depth_m", "in [0, 1e4] m");
  require(in_open_low(p.dt_s, 0.0, 1.0), "dt_s", "in (0, 1] s");

  const FlowParams& f = p.flow;
  require(f.mean_mps.allFinite() && f.mean_mps.norm() <= 10.0, "flow.mean_mps", "finite with |mean| <= 10 m/s");
  require(in(f.k_x_m2ps, 0.0, 1000.0), "flow.k_x_m2ps", "in [0, 1000] m^2/s");
  require(in(f.k_y_m2ps, 0.0, 1000.0), "flow.k_y_m2ps", "in [0, 1000] m^2/s");
  require(f.nodes_x >= 3 && f.nodes_x <= 401, "flow.nodes_x", "in [3, 401]");
  require(f.nodes_y >= 3 && f.nodes_y <= 401, "flow.nodes_y", "in [3, 401]");
  require(in(f.noise_gain_m_per_sqrt_s, 0.0, 20.0), "flow.noise_gain_m_per_sqrt_s", "in [0, 20] m/sqrt(s)");
  require(in_open_low(f.noise_damping, 0.0, 10.0), "flow.noise_damping", "in (0, 10]");
  require(in_open_low(f.noise_bandwidth_radps, 0.0, 10.0), "flow.noise_bandwidth_radps", "in (0, 10] rad/s");

  const FilamentParams& m = p.filaments;
  require(in_open_low(m.release_rate_hz, 0.0, 1000.0), "filaments.release_rate_hz", "in (0, 1000] 1/s");
  require(in_open_low(m.r0_sq_m2, 0.0, 100.0), "filaments.r0_sq_m2", "in (0, 100] m^2");
  require(in(m.gamma_m2ps, 0.0, 100.0), "filaments.gamma_m2ps", "in [0, 100] m^2/s");
  require(in(m.centre_rel_dispersion_m_per_sqrt_s, 0.0, 10.0), "filaments.centre_rel_dispersion_m_per_sqrt_s",
          "in [0, 10] m/sqrt(s)");
  require(m.dispersion == FilamentDispersion::k3d || m.dispersion == FilamentDispersion::k2d, "filaments.dispersion",
          "3d or 2d");
  require(in_open_low(m.q_molecules, 0.0, 1e20), "filaments.q_molecules", "in (0, 1e20]");
  require(m.max_filaments >= 1 && m.max_filaments <= 1000000, "filaments.max_filaments", "in [1, 1e6]");
  require(in_open_low(m.concentration_tolerance_per_cm3, 0.0, 1e6), "filaments.concentration_tolerance_per_cm3",
          "in (0, 1e6] molecules/cm^3");
}

void validate(const InstrumentParams& p) {
  require(in_open_low(p.threshold_per_cm3, 0.0, 1e12), "instrument.threshold_per_cm3", "in (0, 1e12] molecules/cm^3");
  require(in(p.flow_noise_std_mps, 0.0, 10.0), "instrument.flow_noise_std_mps", "in [0, 10] m/s");
}

}  // namespace plume::world
