#include "fluid/distributed_forces.h"

#include "fluid/input_check.h"

namespace vmbeam::fluid {

double coriolis_lateral_force(double theta_dot, double m_F, double v_x) {
  detail::require_finite("theta_dot", theta_dot);
  detail::require_non_negative("m_F", m_F);
  detail::require_finite("v_x", v_x);
  return -2.0 * theta_dot * m_F * v_x;
}

double jet_damping_coefficient(const FlowState& s) {
  // -2 m_F v_x written with m_F v_x = -Mdot, finite even before the gas has density.
  return -2.0 * s.momentum_per_length();
}

double pipe_flow_centrifugal_tension(double m_F, double v) {
  detail::require_non_negative("m_F", m_F);
  return -m_F * v * v;
}

double pipe_flow_centrifugal_tension(const FlowState& s) {
  // m_F v^2 = Mdot v; zero where no gas moves.
  return s.mass_flow == 0.0 ? 0.0 : -s.mass_flow * s.speed;
}

double pipe_flow_coriolis_damping(double m_F, double v_x) {
  detail::require_non_negative("m_F", m_F);
  return 2.0 * m_F * v_x;
}

double pipe_flow_coriolis_damping(const FlowState& s) { return 2.0 * s.momentum_per_length(); }

double coriolis_slope_rate_coefficient(double mass_flow) {
  detail::require_finite("mass_flow", mass_flow);
  // m_F v_x = -rho A_F Mdot / (rho A_F): the density cancels (4.4).
  return -2.0 * mass_flow;
}

double pressure_effective_tension(double p, double flow_area) {
  detail::require_non_negative("chamber_pressure", p);
  detail::require_positive("flow_area", flow_area);
  return -p * flow_area;
}

DistributedFlowCoefficients distributed_coefficients(const FlowState& s,
                                                     const DistributedFlowOptions& options) {
  DistributedFlowCoefficients c;
  c.jet_damping = jet_damping_coefficient(s);
  if (options.pipe_flow || options.coriolis) c.slope_rate_damping = pipe_flow_coriolis_damping(s);
  if (options.pipe_flow) c.tension += pipe_flow_centrifugal_tension(s);
  if (options.pressure_effective_tension) c.tension += pressure_effective_tension(s.p, s.flow_area);
  return c;
}

}  // namespace vmbeam::fluid
