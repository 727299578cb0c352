// Rigid flight of the vehicle along a straight path (paper 5.8) and its centre of mass in the case.
#pragma once

#include "fem/body.h"

namespace vmbeam::dyn {

/// Displacement, velocity and acceleration along the flight path of the case's rigid
/// motion, i.e. of the origin of the mean axes (docs/moving_mass.md). It is not the motion
/// of the centre of mass: for a non-uniform burn the centre of mass moves through the case,
/// by x_cm(t) - x_cm(0) (mass_centre), while every material point moves with the case.
struct RigidState {
  double X = 0.0;
  double Xdot = 0.0;
  double Xddot = 0.0;
};

/// The case's rigid acceleration from paper (5.8) with the m_C v_C term zero (4.2):
/// M(t) Xddot = T(t) - M(t) g sin(theta). Burned propellant leaves the case with the
/// case's own velocity, so the mass loss adds no force on it, wherever along the case it
/// burns; the moving centre of mass adds terms only to the centre of mass's own equation
/// (docs/moving_mass.md, Secs. 2-3).
double rigid_acceleration(double thrust, double mass_total, double g, double theta);

/// Advances X, Xdot over [t, t+dt] by the trapezoidal rule on the acceleration, which is
/// exact for an acceleration linear in time (the paper case has T constant and M linear,
/// so Xddot is smooth and the rule is second-order).
RigidState advance_rigid(const RigidState& s, double Xddot_new, double dt);

/// Below this fraction of the body length a centre of mass is round-off of S = int m x dx.
inline constexpr double kCentreRoundOff = 1e-13;

/// The centre of mass of the undeformed body in case coordinates, S(t) / M(t) from
/// fem::Body::mass_moments (line mass split at the grains' breakpoints, point masses
/// included): where the mass present at t sits in the case, measured from x = 0; exactly 0
/// when |S/M| < kCentreRoundOff L (summation round-off, not a position).
double mass_centre(const fem::Body& body, double t);

}  // namespace vmbeam::dyn
