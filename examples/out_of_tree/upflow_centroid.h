#pragma once
// "upflow_centroid": a study's own declarator. Like SIZ_F (paper eq. 7) the
// zone is every LCDP within radius_m of p1, the most up-flow LCDP under the
// current flow, and it declares when more than n_min are in it; but it
// declares their weighted centroid instead of p1 alone:
//   x = sum_i w_i p_i / sum_i w_i,   w_i = exp(-(k_1 - k_i) / length_m)
// with k the projection on the current up-flow unit vector (k_1 >= k_i).
// Why up-flow weights: p1 carries the cross-flow scatter of a single LCDP,
// which averaging the zone reduces; a plain mean of the zone would move the
// declaration down-flow, where LCDPs pile up behind the source, while weights
// that fall off with the distance behind p1 keep its along-flow position.
// length_m -> 0 gives p1 (SIZ_F's point), length_m -> infinity the plain mean.
// One pass over the queue, no allocation.
#include "vehicles/declarator.h"

namespace study {

struct UpflowCentroidParams {
  double radius_m = 6.0;  // zone radius, as SIZ_F's epsilon_F
  int n_min = 6;          // declare when MORE than n_min LCDPs are in the zone
  double length_m = 2.0;  // e-folding distance of the weights behind p1
};

class UpflowCentroid final : public plume::vehicles::Declarator {
 public:
  explicit UpflowCentroid(const UpflowCentroidParams& params) : params_(params) {}
  std::string_view name() const override { return "upflow_centroid"; }
  std::optional<plume::vehicles::DeclaredPoint> evaluate(const plume::vehicles::LcdpQueue& queue) const override;

 private:
  UpflowCentroidParams params_;
};

}  // namespace study
