#pragma once
// SIZ_F (paper, eq. 7): a zone of constant radius ε_F centred on the most
// up-flow LCDP under the CURRENT flow direction.
#include <limits>

#include "vehicles/declarator.h"

namespace plume::vehicles {

// eq. (7)'s survivors around a centre: the LCDPs with |p_i − centre| <= radius_m
// (and, for a cooperative declarator's older zone, last detected at or before
// detected_by_t_s).
std::uint32_t lcdps_within(const LcdpQueue& queue, const Eigen::Vector2d& centre_m, double radius_m,
                           double detected_by_t_s = std::numeric_limits<double>::infinity());

struct SizFParams {
  bool enabled = true;
  double epsilon_m = 6.0;  // ε_F, zone radius (paper: 6 m), bounds (0, 100]
  int n_min = 6;           // declare only if MORE than n_min LCDPs remain (paper: 6), bounds [0, 1000]
};

class SizF final : public Declarator {
 public:
  explicit SizF(const SizFParams& params);
  std::string_view name() const override { return "siz_f"; }
  // eq. (7) loop: p1 = most up-flow LCDP; while D_max = max_i |p_i - p1| > ε_F,
  // remove the farthest point. The loop stops exactly when every remaining
  // point is within ε_F of p1, and it removes only points beyond ε_F, so the
  // survivors are {p_i : |p_i - p1| <= ε_F} (p1 included); this counts them in
  // one O(N) pass (tests compare it with the literal loop). Declares p1 when
  // that count > n_min.
  std::optional<DeclaredPoint> evaluate(const LcdpQueue& queue) const override;

 private:
  SizFParams params_;
};

}  // namespace plume::vehicles
