#include "fluid/flow_model.h"

#include <stdexcept>

#include "fluid/input_check.h"

namespace vmbeam::fluid {

void FlowModel::validate() const {
  if (!pressure) detail::fail_text("chamber_pressure", "", "no pressure history given");
  fluid::validate(nozzle);
  fluid::validate(thrust_model);
  fluid::validate(gas);
  fluid::validate(gimbal);
  detail::require_non_negative("friction_factor", friction.factor);
  detail::require_non_negative("hydraulic_diameter", friction.hydraulic_diameter);
  detail::require_positive("mach_limit", limits.mach_limit);
  detail::require_positive("pressure_drop_limit", limits.pressure_drop_limit);
}

double FlowModel::p(double t) const {
  if (!pressure) detail::fail_text("chamber_pressure", "", "no pressure history given");
  return pressure->value(t);
}

double FlowModel::flow_area(double t) const {
  if (!flow_area_history) return nozzle.flow_area;
  const double a = flow_area_history(t);
  fluid::validate(NozzleGeometry{a, nozzle.throat_area});
  return a;
}

EndForces FlowModel::end_forces(double t, double nozzle_mass_flow) const {
  detail::require_non_negative("nozzle_mass_flow", nozzle_mass_flow);
  const double pt = p(t);
  const NozzleGeometry geometry{flow_area(t), nozzle.throat_area};
  double jet_momentum_flux = 0.0;
  if (gimbal.angle != 0.0 && gimbal.model == GimbalModel::jet_momentum && nozzle_mass_flow > 0.0) {
    if (pt == 0.0)
      detail::fail("chamber_pressure", pt,
                   "no gas to carry {0} (the gimbal's jet momentum is undefined)", std::nullopt,
                   {detail::related("nozzle_mass_flow", nozzle_mass_flow)});
    // m_F v^2 = Mdot v = Mdot^2 / (rho A_F), (3.27).
    jet_momentum_flux = nozzle_mass_flow * gas_speed(nozzle_mass_flow, density(gas, pt), geometry.flow_area);
  }
  const double closure = closure_flow_area_history ? closure_flow_area_history(t) : 0.0;
  return fluid::end_forces(pt, geometry, thrust_model, gimbal, jet_momentum_flux, closure);
}

FlowState FlowModel::flow_state(double t, const ChamberFlowProfile& profile, double x) const {
  return fluid::flow_state(profile, x, p(t), flow_area(t), gas);
}

DistributedFlowCoefficients FlowModel::distributed_coefficients(
    double t, const ChamberFlowProfile& profile, double x) const {
  return fluid::distributed_coefficients(flow_state(t, profile, x), distributed);
}

ChamberDiagnostics FlowModel::diagnostics(double t, const ChamberFlowProfile& profile,
                                          double acceleration) const {
  return diagnose_chamber(profile, p(t), flow_area(t), gas, acceleration, friction, limits);
}

}  // namespace vmbeam::fluid
