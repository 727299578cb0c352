// Planar rigid flight: X, Y along and across the initial flight path and the attitude theta (docs/planar.md).
#pragma once

#include <stdexcept>

#include "dynamics/rocket_loads.h"
#include "fem/body.h"

namespace vmbeam::dyn {

/// The implicit rigid step did not settle within PlanarFlight::kMaxIterations (a step far too
/// long for the attitude's rates): the transient reports it as a divergence at its time.
class PlanarIterationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The rigid state of the planar model in the path axes (docs/planar.md Sec. 1): X along the
/// initial flight path, Y across it (+Y to the left of the path, the side +y of the body at
/// phi = 0), phi the attitude of the body axis from the initial path (theta = theta0 + phi).
/// X, Y locate the origin of the body axes (the case frame of the straight model).
struct PlanarState {
  double X = 0.0, Y = 0.0, phi = 0.0;
  double Xdot = 0.0, Ydot = 0.0, phidot = 0.0;
  double Xddot = 0.0, Yddot = 0.0, phiddot = 0.0;
};

/// What drives the rigid equations at one time (docs/planar.md eqs. P.4-P.8).
struct PlanarDrive {
  double thrust = 0.0;        ///< T = F_f - F_a along the body axis (the undeflected axis)
  double side_force = 0.0;    ///< gimbal side force F_s, +y at the nozzle end (3.26-3.28)
  double mass = 0.0;          ///< M(t)
  double inertia = 0.0;       ///< I_cm(t) about the centre of mass
  double arm = 0.0;           ///< x_N - x_cm: nozzle end from the centre of mass (negative)
  double jet_damping = 0.0;   ///< D(t) of the jet damping moment -D phidot (P.7)
};

/// sin and cos of an angle in degrees, exact at multiples of 90 degrees (so a vertical
/// flight has no cross-path gravity from the round-off of pi/2).
void sin_cos_degrees(double degrees, double& s, double& c);

/// The rigid accelerations for state s and drive d (P.4-P.6), gravity g at the initial
/// flight-path angle: g_X = -g sin theta0, g_Y = -g cos theta0.
void planar_accelerations(PlanarState& s, const PlanarDrive& d, double g_X, double g_Y);

/// The planar rigid equations of a body: the mass moments and the jet damping integral
/// over the bore (nothing allocates per call).
class PlanarFlight {
 public:
  /// theta0_deg: the initial flight-path angle (and attitude) in degrees; g >= 0.
  PlanarFlight(const fem::Body& body, double gravity, double theta0_deg);
  /// The drive at time t for the loads at t (mass, inertia about the centre of mass, arm,
  /// D(t) = -2 int (x - x_cm) Mdot(x, t) dx, eq. P.7, evaluated as P.7a from the moments of
  /// the burn rate).
  PlanarDrive drive(double t, const LoadState& loads) const;
  /// Sets the accelerations of s for drive d.
  void accelerate(PlanarState& s, const PlanarDrive& d) const { planar_accelerations(s, d, g_X_, g_Y_); }
  /// Advances s (its accelerations those at t) over dt, d_new the drive at t + dt: the
  /// velocities by the trapezoidal rule, the positions by the linear-acceleration rule
  /// (Newmark 1959, gamma = 1/2, beta = 1/6), the implicit accelerations at t + dt by
  /// fixed-point iteration until they change by less than kTolerance of their scale (at
  /// most kMaxIterations, else PlanarIterationError; docs/planar.md P.10).
  void step(PlanarState& s, const PlanarDrive& d_new, double dt) const;
  double theta0() const { return theta0_; }
  double g_X() const { return g_X_; }
  double g_Y() const { return g_Y_; }

  static constexpr int kMaxIterations = 20;
  static constexpr double kTolerance = 1e-14;

 private:
  const fem::Body& body_;
  double theta0_ = 0.0, g_X_ = 0.0, g_Y_ = 0.0;
};

/// The flight-path angle of the velocity (Xdot, Ydot) in the path axes, theta0 + atan2(Ydot,
/// Xdot); at rest, the attitude theta0 + phi.
double flight_path_angle(const PlanarState& s, double theta0);

}  // namespace vmbeam::dyn
