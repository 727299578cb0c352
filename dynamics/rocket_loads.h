// The loads of the internal flow on the body at time t, from the fluid model and the grain.
#pragma once

#include "fem/body.h"
#include "fem/quasi_static_force.h"
#include "fluid/flow_model.h"

namespace vmbeam::dyn {

/// What the structural systems need from the flow at one time.
struct LoadState {
  /// p(t), the closure force +x at +L/2, the nozzle force -x at -L/2 and the gimbal side
  /// force +y at -L/2 (3.26-3.28).
  fem::EndForces ends;
  double flow_area = 0.0;  ///< A_F(t)
  double nozzle_mass_flow = 0.0;
  double pressure() const { return ends.p; }
  double thrust() const { return ends.thrust(); }
};

/// Couples the fluid model to the grain: the nozzle mass flow is what the grain burns,
/// Mdot(-L/2) = -int m_t dx (continuity, 4.1 at the nozzle end), taken from the same
/// bore profile fem::QuasiStaticAxialForce::mass_flow that the pipe-flow term uses along
/// the body, so one source drives both (and the loads' flow is that profile's at -L/2 to
/// round-off, whatever the grain's distribution).
class RocketLoads {
 public:
  RocketLoads(const fem::Body& body, fluid::FlowModel flow);
  /// The loads at time t.
  LoadState at(double t) const;
  const fluid::FlowModel& flow() const { return flow_; }

 private:
  fluid::FlowModel flow_;
  fem::QuasiStaticAxialForce nozzle_;  // the bore's mass flow at the nozzle end, x = -L/2
};

}  // namespace vmbeam::dyn
