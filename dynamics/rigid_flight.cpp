#include "dynamics/rigid_flight.h"

#include <cmath>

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

double mass_centre(const fem::Body& body, double t) {
  const fem::Body::MassMoments mm = body.mass_moments(t);
  const double x = mm.first / mm.mass;
  // S sums terms of both signs over the body, so S/M carries a round-off of a few eps L that
  // differs between equivalent grains (a uniform grain and the same as a table); a centre
  // within kCentreRoundOff L of x = 0 is that noise and is the geometric centre.
  return std::abs(x) < kCentreRoundOff * body.length() ? 0.0 : x;
}

}  // namespace vmbeam::dyn
