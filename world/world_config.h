#pragma once

#include <nlohmann/json.hpp>

#include "components/json/vector2_json.h"
#include "world/area.h"
#include "world/plume_params.h"

// The one place world JSON is read and written. Keys are the struct member
// names, listed once per struct below; Eigen 2-vectors are [x, y] arrays
// (components/json/vector2_json.h). from_json requires every key (the
// scenario loader fills defaults from the JSON Schema first, so a missing key
// here means the schema and the struct disagree) and throws nlohmann::json
// exceptions on missing keys or wrong types; bounds are checked by validate()
// in plume_params.h.
namespace plume::world {

// "3d" / "2d". Not NLOHMANN_JSON_SERIALIZE_ENUM: that maps an unknown string
// to the first entry, and a scenario's typo must fail instead.
inline void to_json(nlohmann::json& j, FilamentDispersion d) { j = d == FilamentDispersion::k2d ? "2d" : "3d"; }
inline void from_json(const nlohmann::json& j, FilamentDispersion& d) {
  if (j == "3d") {
    d = FilamentDispersion::k3d;
  } else if (j == "2d") {
    d = FilamentDispersion::k2d;
  } else {
    throw nlohmann::json::type_error::create(302, "expected \"3d\" or \"2d\", got " + j.dump(), &j);
  }
}

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Area, x_min_m, x_max_m, y_min_m, y_max_m)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(FlowParams, mean_mps, k_x_m2ps, k_y_m2ps, nodes_x, nodes_y,
                                   noise_gain_m_per_sqrt_s, noise_damping, noise_bandwidth_radps)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(FilamentParams, release_rate_hz, r0_sq_m2, gamma_m2ps,
                                   centre_rel_dispersion_m_per_sqrt_s, dispersion, q_molecules, max_filaments,
                                   concentration_tolerance_per_cm3)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(PlumeParams, area, source_m, source_depth_m, dt_s, flow, filaments)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(InstrumentParams, threshold_per_cm3, flow_noise_std_mps)

}  // namespace plume::world
