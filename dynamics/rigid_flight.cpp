#include "dynamics/rigid_flight.h"

#include <cmath>

#include "numerics/gauss_legendre.h"

namespace vmbeam::dyn {

double rigid_acceleration(double thrust, double mass_total, double g, double theta) {
  return thrust / mass_total - g * std::sin(theta);
}

RigidState advance_rigid(const RigidState& s, double Xddot_new, double dt) {
  RigidState n;
  n.Xddot = Xddot_new;
  n.Xdot = s.Xdot + 0.5 * dt * (s.Xddot + Xddot_new);
  // Position from the same quadratic-in-time velocity: exact when Xddot is linear in t.
  n.X = s.X + dt * s.Xdot + dt * dt * (2.0 * s.Xddot + Xddot_new) / 6.0;
  return n;
}

MassCentre mass_centre(const fem::Body& body, double t, int quadrature_points) {
  const fem::Body::MassMoments mm = body.mass_moments(t, quadrature_points);
  // The rates of M and S: point masses are constant, the line mass changes at m_t.
  const numerics::GaussRule& rule = numerics::gauss_legendre(quadrature_points);
  const fem::Mesh& mesh = body.mesh();
  double M_t = 0.0, S_t = 0.0;
  for (int e = 0; e < mesh.element_count(); ++e) {
    const double x0 = mesh.x[mesh.elements[e].n0];
    const double h = mesh.element_length(e);
    for (int q = 0; q < rule.size(); ++q) {
      const double x = x0 + 0.5 * h * (rule.points[q] + 1.0);
      const double dm = body.line_mass_rate(e, x, t) * rule.weights[q] * 0.5 * h;
      M_t += dm;
      S_t += dm * x;
    }
  }
  MassCentre c;
  c.x = mm.first / mm.mass;
  c.xdot = (S_t - c.x * M_t) / mm.mass;
  return c;
}

}  // namespace vmbeam::dyn
