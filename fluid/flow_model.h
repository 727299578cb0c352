// The internal-flow model the dynamics holds: pressure history, nozzle, gas and options.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "fluid/chamber_flow.h"
#include "fluid/distributed_forces.h"
#include "fluid/end_forces.h"
#include "fluid/gas.h"
#include "fluid/pressure_history.h"

namespace vmbeam::fluid {

/// The pieces that define the loads of the internal flow, as plain values (a copy shares
/// only the immutable pressure history). The grain's burn rate is not held here: the caller
/// owns it and passes the nozzle mass flow or a ChamberFlowProfile built from it at time t.
struct FlowModel {
  std::shared_ptr<const PressureHistory> pressure;  ///< p(t), required
  NozzleGeometry nozzle;                            ///< A_F (at t = 0) and A_T
  /// A_F(t) when the bore grows as the grain burns (the paper updates A_F each step,
  /// Sec. 6.1); empty means the constant nozzle.flow_area.
  std::function<double(double)> flow_area_history;
  /// A_F(t) at the forward closure when the bore is not uniform (a port grain burns faster
  /// at the head end); empty means flow_area(t). Used for F_f = p A_F (6.7).
  std::function<double(double)> closure_flow_area_history;
  ThrustModel thrust_model = NozzleCoefficient{};   ///< paper: k_N = 0.236
  GasProperties gas;                                ///< defaults reproduce Sec. IV
  Gimbal gimbal;                                    ///< paper: none
  /// A gimbal schedule gamma(t): piecewise linear through (times, values), times strictly
  /// increasing from 0, the last value held after the last time; empty means the constant
  /// gimbal.angle (whose model gimbal.model applies to both).
  std::vector<double> gimbal_times, gimbal_values;
  Friction friction;                                ///< for the (4.14) estimate
  DiagnosticLimits limits;                          ///< paper: Mach 0.4
  DistributedFlowOptions distributed;               ///< paper: Coriolis term only

  /// Throws numerics::ParameterError naming the first invalid parameter.
  void validate() const;
  /// The gimbal angle at t: the schedule's value, or the constant gimbal.angle.
  double gimbal_angle(double t) const;
  /// The gimbal with its angle at t (the model of gimbal.model).
  Gimbal gimbal_at(double t) const { return {gimbal_angle(t), gimbal.model}; }
  /// True when the gimbal angle is not zero at some time.
  bool gimbal_active() const;
  /// Chamber pressure p(t).
  double p(double t) const;
  /// Flow area A_F(t) (validated against the throat area at each call).
  double flow_area(double t) const;
  /// End forces at t; nozzle_mass_flow (Mdot at x = -L/2) enters only the jet-momentum
  /// gimbal force m_F v^2 = Mdot^2 / (rho A_F).
  EndForces end_forces(double t, double nozzle_mass_flow) const;
  /// Gas state at section x at time t, for a profile built from the grain at time t.
  FlowState flow_state(double t, const ChamberFlowProfile& profile, double x) const;
  /// Distributed-load coefficients at section x at time t (the options above).
  DistributedFlowCoefficients distributed_coefficients(double t, const ChamberFlowProfile& profile,
                                                       double x) const;
  /// Uniform-pressure checks at t for axial acceleration a (Sec. 4.1).
  ChamberDiagnostics diagnostics(double t, const ChamberFlowProfile& profile,
                                 double acceleration) const;
};

}  // namespace vmbeam::fluid
