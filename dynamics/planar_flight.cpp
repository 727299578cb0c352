#include "dynamics/planar_flight.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vmbeam::dyn {

void sin_cos_degrees(double degrees, double& s, double& c) {
  const double q = degrees / 90.0;
  if (q == std::round(q)) {
    const long k = ((static_cast<long>(std::round(q)) % 4) + 4) % 4;
    constexpr double sv[] = {0.0, 1.0, 0.0, -1.0}, cv[] = {1.0, 0.0, -1.0, 0.0};
    s = sv[k];
    c = cv[k];
    return;
  }
  const double r = degrees * std::numbers::pi / 180.0;
  s = std::sin(r);
  c = std::cos(r);
}

void planar_accelerations(PlanarState& s, const PlanarDrive& d, double g_X, double g_Y) {
  const double c = std::cos(s.phi), sn = std::sin(s.phi);
  // P.4-P.5: thrust along the body axis e_x = (cos phi, sin phi), the side force along
  // e_y = (-sin phi, cos phi), gravity fixed in the path axes.
  s.Xddot = (d.thrust * c - d.side_force * sn) / d.mass + g_X;
  s.Yddot = (d.thrust * sn + d.side_force * c) / d.mass + g_Y;
  // P.6: the side force's moment about the centre of mass and the jet damping (P.7).
  s.phiddot = (d.arm * d.side_force - d.jet_damping * s.phidot) / d.inertia;
}

PlanarFlight::PlanarFlight(const fem::Body& body, double gravity, double theta0_deg)
    : body_(body), theta0_(theta0_deg * std::numbers::pi / 180.0) {
  double s = 0.0, c = 0.0;
  sin_cos_degrees(theta0_deg, s, c);
  g_X_ = -gravity * s;
  g_Y_ = -gravity * c;
}

PlanarDrive PlanarFlight::drive(double t, const LoadState& loads) const {
  const fem::Body::MassMoments mm = body_.mass_moments(t);
  PlanarDrive d;
  d.thrust = loads.thrust();
  d.side_force = loads.ends.lateral;
  d.mass = mm.mass;
  const double x_cm = mm.first / mm.mass;
  // Parallel axes: I_cm = int m x^2 (+ the point masses' own inertia) - M x_cm^2.
  d.inertia = mm.second - mm.first * x_cm;
  d.arm = body_.mesh().x.front() - x_cm;
  // P.7: the Coriolis force -2 phidot m_F v (3.4) of the gas, m_F v = -Mdot (the gas runs
  // aft), has the moment 2 phidot int (x - x_cm) Mdot dx about the centre of mass. By parts,
  // with dMdot/dx = dm/dt, Mdot(+L/2) = 0 and Mdot(x_N) = -int dm/dt (4.1), P.7a:
  // D = int (-dm/dt) [(x_N - x_cm)^2 - (x - x_cm)^2] dx, from the rate's moments alone.
  const fem::Body::MassMoments r = body_.rate_moments(t);  // int x^k dm/dt dx, k = 0, 1, 2
  const double arm2 = d.arm * d.arm;
  const double spread = r.second - 2.0 * x_cm * r.first + x_cm * x_cm * r.mass;  // int dm/dt (x - x_cm)^2
  d.jet_damping = -(arm2 * r.mass - spread);
  return d;
}

void PlanarFlight::step(PlanarState& s, const PlanarDrive& d_new, double dt) const {
  const PlanarState old = s;
  // Velocities by the trapezoidal rule and positions by the linear-acceleration rule
  // (Newmark 1959, gamma = 1/2, beta = 1/6: exact for an acceleration linear in t, the rule
  // of the straight model's advance_rigid). The accelerations at t + dt depend on the new
  // phi and phidot (P.10), so the implicit rule is iterated from the old accelerations; the
  // map contracts by about dt D / (2 I) + dt^2 |T| / (6 M |arm|), far below 1 for any step
  // the elastic fields take.
  PlanarState n = old;
  const double a_scale = std::abs(d_new.thrust) / d_new.mass + std::hypot(g_X_, g_Y_) +
                         std::abs(d_new.side_force) / d_new.mass;
  const double r_scale = a_scale / std::abs(d_new.arm) + std::abs(d_new.jet_damping * old.phidot / d_new.inertia);
  auto kinematics = [&] {
    n.Xdot = old.Xdot + 0.5 * dt * (old.Xddot + n.Xddot);
    n.Ydot = old.Ydot + 0.5 * dt * (old.Yddot + n.Yddot);
    n.phidot = old.phidot + 0.5 * dt * (old.phiddot + n.phiddot);
    n.X = old.X + dt * old.Xdot + dt * dt * (2.0 * old.Xddot + n.Xddot) / 6.0;
    n.Y = old.Y + dt * old.Ydot + dt * dt * (2.0 * old.Yddot + n.Yddot) / 6.0;
    n.phi = old.phi + dt * old.phidot + dt * dt * (2.0 * old.phiddot + n.phiddot) / 6.0;
  };
  bool settled = false;
  for (int k = 0; k < kMaxIterations && !settled; ++k) {
    kinematics();
    const double aX = n.Xddot, aY = n.Yddot, aphi = n.phiddot;
    accelerate(n, d_new);
    settled = std::abs(n.Xddot - aX) <= kTolerance * a_scale && std::abs(n.Yddot - aY) <= kTolerance * a_scale &&
              std::abs(n.phiddot - aphi) <= kTolerance * r_scale;
  }
  if (!settled) throw PlanarIterationError("the planar rigid step did not settle within its iteration limit");
  kinematics();
  s = n;
}

double flight_path_angle(const PlanarState& s, double theta0) {
  if (s.Xdot == 0.0 && s.Ydot == 0.0) return theta0 + s.phi;
  return theta0 + std::atan2(s.Ydot, s.Xdot);
}

}  // namespace vmbeam::dyn
