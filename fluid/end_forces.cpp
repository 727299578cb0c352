#include "fluid/end_forces.h"

#include <cmath>
#include <numbers>

#include "fluid/gas.h"
#include "fluid/input_check.h"

namespace vmbeam::fluid {

void validate(const NozzleGeometry& nozzle) {
  detail::require_positive("flow_area", nozzle.flow_area);
  detail::require_positive("throat_area", nozzle.throat_area);
  if (nozzle.throat_area > nozzle.flow_area)
    detail::fail("throat_area", nozzle.throat_area,
                 "larger than {0} (the nozzle must converge to its throat)", std::nullopt,
                 {detail::related("flow_area", nozzle.flow_area)});
}

void validate(const ThrustModel& model) {
  if (const auto* n = std::get_if<NozzleCoefficient>(&model)) {
    detail::require_finite("nozzle_coefficient", n->k_N);
    if (n->k_N < 0.0 || n->k_N > 1.0)
      detail::fail("nozzle_coefficient", n->k_N, "must lie in [0, 1]");
  } else {
    detail::require_positive("thrust_coefficient", std::get<ThrustCoefficient>(model).C_F);
  }
}

double nozzle_coefficient_from_sonic_ratio(double gamma) {
  // (4.16): mean of the linear drop from p_N to the sonic p_T = p* over the converging wall,
  // (p_N - p_T) / 2, per unit p_N.
  return 0.5 * (1.0 - critical_pressure_ratio(gamma));
}

double forward_closure_force(double p, double flow_area) {
  detail::require_non_negative("chamber_pressure", p);
  detail::require_positive("flow_area", flow_area);
  return p * flow_area;
}

double nozzle_force(double p, const NozzleGeometry& nozzle, double k_N) {
  validate(nozzle);
  validate(ThrustModel{NozzleCoefficient{k_N}});
  detail::require_non_negative("chamber_pressure", p);
  return k_N * p * nozzle.flow_area * (1.0 - nozzle.throat_area / nozzle.flow_area);
}

double thrust_from_coefficient(double p, double throat_area, double C_F) {
  detail::require_non_negative("chamber_pressure", p);
  detail::require_positive("throat_area", throat_area);
  detail::require_positive("thrust_coefficient", C_F);
  return C_F * p * throat_area;
}

void validate(const Gimbal& gimbal) {
  detail::require_finite("gimbal_angle", gimbal.angle);
  if (std::abs(gimbal.angle) >= 0.5 * std::numbers::pi)
    detail::fail("gimbal_angle", gimbal.angle, "must satisfy |gamma| < pi/2 (radians)");
}

GimbalForce gimbal_force(double turned_force, double angle) {
  detail::require_finite("turned_force", turned_force);
  validate(Gimbal{angle, GimbalModel::jet_momentum});
  // 1 - cos(gamma) = 2 sin^2(gamma / 2), without cancellation at small angles.
  const double s = std::sin(0.5 * angle);
  return {-turned_force * 2.0 * s * s, turned_force * std::sin(angle)};
}

EndForces end_forces(double p, const NozzleGeometry& nozzle, const ThrustModel& model,
                     const Gimbal& gimbal, double jet_momentum_flux, double closure_area) {
  validate(nozzle);
  validate(model);
  validate(gimbal);
  detail::require_non_negative("jet_momentum_flux", jet_momentum_flux);
  EndForces f;
  f.p = p;
  detail::require_non_negative("closure_area", closure_area);
  f.forward = forward_closure_force(p, closure_area > 0.0 ? closure_area : nozzle.flow_area);
  if (const auto* n = std::get_if<NozzleCoefficient>(&model)) {
    f.nozzle = nozzle_force(p, nozzle, n->k_N);
  } else {
    // T = C_F p A_T fixed; the aft end carries what the closure force does not, so that a
    // free body is accelerated by T (6.20). F_a < 0 means the nozzle end pushes forward.
    f.nozzle = f.forward - thrust_from_coefficient(p, nozzle.throat_area,
                                                   std::get<ThrustCoefficient>(model).C_F);
  }
  if (gimbal.angle != 0.0) {
    const double turned = gimbal.model == GimbalModel::jet_momentum ? jet_momentum_flux
                                                                     : f.forward - f.nozzle;
    const GimbalForce g = gimbal_force(turned, gimbal.angle);
    f.nozzle -= g.axial;  // g.axial <= 0 is a loss of forward force at the nozzle end
    f.lateral = g.lateral;
  }
  return f;
}

}  // namespace vmbeam::fluid
