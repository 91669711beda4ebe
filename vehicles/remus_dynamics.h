#pragma once
// REMUS horizontal-plane model (surge, sway, yaw) after Prestero 2001,
// "Verification of a six-degree of freedom simulation model for the REMUS
// autonomous underwater vehicle" (MIT/WHOI MS thesis). Coefficients: SI units,
// sources in vehicles/README.md. Roll, pitch and heave are held at zero.
//
// Frame: world x east, y north, heading psi counter-clockwise from +x; body u
// forward, v to port, r counter-clockwise. Prestero writes the model in NED
// (v to starboard, r clockwise); the horizontal-plane equations are odd in
// (v, r, delta_r) in Y and N and even in X, so they read the same after the
// mirror. delta_r keeps Prestero's sign: positive rudder yaws clockwise
// (N_uu_delta_r < 0).
#include <Eigen/Core>

#include "vehicles/angles.h"

namespace plume::vehicles {

struct RemusParams {
  double mass_kg = 30.48;                 // m, bounds (0, 1e5]
  double izz_kgm2 = 3.45;                 // I_zz, bounds (0, 1e5]
  double x_udot_kg = -0.93;               // X_u̇ (added mass)
  double x_uu_kgpm = -1.62;               // X_u|u| (axial drag), < 0
  double y_vdot_kg = -35.5;               // Y_v̇
  double y_rdot_kgm = 1.93;               // Y_ṙ
  double n_vdot_kgm = 1.93;               // N_v̇
  double n_rdot_kgm2 = -4.88;             // N_ṙ
  double y_vv_kgpm = -1310.0;             // Y_v|v| (cross-flow drag)
  double y_rr_kgm = 0.632;                // Y_r|r|
  double n_vv_kg = -3.18;                 // N_v|v|
  double n_rr_kgm2 = -94.0;               // N_r|r|
  double y_uv_kgpm = -28.6;               // Y_uv (body + fin lift)
  double y_ur_kg = 5.22;                  // Y_ur (added mass + fin lift)
  double n_uv_kg = -24.0;                 // N_uv (Munk moment + lift)
  double n_ur_kgm = -2.00;                // N_ur (added mass + fin lift)
  double y_uudr_kgpm = 9.64;              // Y_uuδr (rudder lift), per rad
  double n_uudr_kg = -6.15;               // N_uuδr (rudder moment), per rad
  double x_vr_kg = 35.5;                  // X_vr (added-mass coupling)
  double x_rr_kgm = -1.93;                // X_rr (added-mass coupling)
  double rudder_max_rad = deg_to_rad(13.6);  // |δr| limit; bounds (0, 0.5]
  double thrust_max_n = 12.7;             // X_prop limit; -X_u|u| * 2.8^2 = 12.70 N
  double speed_min_mps = 0.25;            // lowest commandable speed (paper, section IV)
  double speed_max_mps = 2.8;             // top speed through the water (paper)
};

// Body velocities and pose. At rest: all zero except the pose.
struct RemusState {
  double x_m = 0.0, y_m = 0.0, psi_rad = 0.0;  // world pose
  double u_mps = 0.0, v_mps = 0.0, r_radps = 0.0;  // body velocities
};

struct RemusInput {
  double thrust_n = 0.0;   // propeller thrust along body x, clamped to [0, thrust_max_n]
  double rudder_rad = 0.0; // Prestero sign convention, clamped to +-rudder_max_rad
};

class RemusDynamics {
 public:
  explicit RemusDynamics(const RemusParams& params);

  const RemusParams& params() const { return params_; }

  // d/dt of the state under a constant input and a constant water current
  // (world frame, m/s; zero when advection is off).
  RemusState derivative(const RemusState& s, const RemusInput& in,
                        const Eigen::Vector2d& current_mps) const;

  // One classical RK4 step of length dt_s with the input held (zero-order
  // hold at the autopilot rate). The heading stays wrapped to [-pi, pi).
  void step(RemusState& s, const RemusInput& in, const Eigen::Vector2d& current_mps,
            double dt_s) const;

 private:
  RemusParams params_;
  double inv_m_u_;          // 1 / (m - X_u̇)
  Eigen::Matrix2d inv_m_vr_;  // inverse of the sway/yaw mass matrix
};

}  // namespace plume::vehicles
