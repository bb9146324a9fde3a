#pragma once
// The Intelligent Driver Model (Treiber, Hennecke & Helbing 2000), the synthetic
// driver's car-following intent. Same equations as SUMO's MSCFModel_IDM:
//
//   accel = a [1 - (v/v0)^delta - (s*/s)^2],   s* = s0 + max(0, v T + v dv / (2 sqrt(a b)))
//
// with s the net bumper gap, dv = v - v_lead (> 0 when closing). SUMO names: accel = a,
// decel = b, minGap = s0, tau = T, idmDelta = delta, desired speed v0 = maxSpeed. SUMO's
// vType defaults are a = 2.6, b = 4.5, s0 = 2.5, T = 1, delta = 4 (generic traffic); ours
// follow Treiber's highway car (a = 1, b = 1.5, s0 = 2, T = 1.5, delta = 4), since the
// paper's ideal following is a 1.5-2 s headway. SUMO additionally sub-steps its speed
// update (stepping 0.25 s); our caller integrates at 1/120 s, finer than that.

namespace satsim::car {

struct IdmParams {
  double max_accel_mps2 = 1.0;       // a
  double comfort_decel_mps2 = 1.5;   // b
  double min_gap_m = 2.0;            // s0, jam distance on the net gap
  double time_headway_s = 1.5;       // T
  double delta = 4.0;                // acceleration exponent
  double desired_speed_mps = 33.3;   // v0 (120 km/h)
};

// Desired dynamic gap s*(v, dv), m.
double idm_desired_gap_m(const IdmParams& p, double speed_mps, double closing_speed_mps);

// IDM acceleration behind a leader. gap_m is guarded at 0.01 m (SUMO guards with its
// NUMERICAL_EPS) so a touching gap gives a large finite deceleration.
double idm_accel_mps2(const IdmParams& p, double speed_mps, double gap_m, double lead_speed_mps);

// Acceleration on a free road: a [1 - (v/v0)^delta].
double idm_free_accel_mps2(const IdmParams& p, double speed_mps);

// Equilibrium gap behind a leader at constant speed v: s*(v,0) / sqrt(1 - (v/v0)^delta);
// about s0 + v T when v << v0. Returns +inf for v >= v0.
double idm_equilibrium_gap_m(const IdmParams& p, double speed_mps);

// Throws std::invalid_argument naming the first field out of range.
void check_idm_params(const IdmParams& p);

}  // namespace satsim::car
