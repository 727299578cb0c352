#include "fluid/flow_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "fluid/input_check.h"

namespace vmbeam::fluid {

void FlowModel::validate() const {
  if (!pressure) detail::fail_text("chamber_pressure", "", "no pressure history given");
  fluid::validate(nozzle);
  fluid::validate(thrust_model);
  fluid::validate(gas);
  fluid::validate(gimbal);
  if (!gimbal_times.empty() || !gimbal_values.empty()) {
    if (gimbal.angle != 0.0)
      detail::fail("gimbal_angle", gimbal.angle, "give a constant angle or a schedule, not both");
    if (gimbal_times.size() != gimbal_values.size())
      detail::fail_text("gimbal_angle.values", std::to_string(gimbal_values.size()) + " values",
                        "needs one angle per entry of {0}", std::nullopt,
                        {{"gimbal_angle.times", std::to_string(gimbal_times.size()) + " times"}});
    for (std::size_t i = 0; i < gimbal_times.size(); ++i) {
      detail::require_finite("gimbal_angle.times", gimbal_times[i], i);
      if (i == 0 && gimbal_times[0] != 0.0) detail::fail("gimbal_angle.times", gimbal_times[0], "must start at 0", i);
      if (i > 0 && !(gimbal_times[i] > gimbal_times[i - 1]))
        detail::fail("gimbal_angle.times", gimbal_times[i], "must increase strictly", i);
      detail::require_finite("gimbal_angle.values", gimbal_values[i], i);
      if (std::abs(gimbal_values[i]) >= 0.5 * std::numbers::pi)
        detail::fail("gimbal_angle.values", gimbal_values[i], "must satisfy |gamma| < pi/2 (radians)", i);
    }
  }
  detail::require_non_negative("friction_factor", friction.factor);
  detail::require_non_negative("hydraulic_diameter", friction.hydraulic_diameter);
  detail::require_positive("mach_limit", limits.mach_limit);
  detail::require_positive("pressure_drop_limit", limits.pressure_drop_limit);
}

double FlowModel::gimbal_angle(double t) const {
  if (gimbal_times.empty()) return gimbal.angle;
  if (t >= gimbal_times.back()) return gimbal_values.back();
  if (t <= 0.0) return gimbal_values.front();
  const auto it = std::upper_bound(gimbal_times.begin(), gimbal_times.end(), t);
  const std::size_t k = static_cast<std::size_t>(it - gimbal_times.begin());
  const double s = (t - gimbal_times[k - 1]) / (gimbal_times[k] - gimbal_times[k - 1]);
  return (1.0 - s) * gimbal_values[k - 1] + s * gimbal_values[k];
}

bool FlowModel::gimbal_active() const {
  if (gimbal_times.empty()) return gimbal.angle != 0.0;
  return std::any_of(gimbal_values.begin(), gimbal_values.end(), [](double g) { return g != 0.0; });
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
  const Gimbal g = gimbal_at(t);
  if (g.angle != 0.0 && g.model == GimbalModel::jet_momentum && nozzle_mass_flow > 0.0) {
    if (pt == 0.0)
      detail::fail("chamber_pressure", pt,
                   "no gas to carry {0} (the gimbal's jet momentum is undefined)", std::nullopt,
                   {detail::related("nozzle_mass_flow", nozzle_mass_flow)});
    // m_F v^2 = Mdot v = Mdot^2 / (rho A_F), (3.27).
    jet_momentum_flux = nozzle_mass_flow * gas_speed(nozzle_mass_flow, density(gas, pt), geometry.flow_area);
  }
  const double closure = closure_flow_area_history ? closure_flow_area_history(t) : 0.0;
  return fluid::end_forces(pt, geometry, thrust_model, g, jet_momentum_flux, closure);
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
