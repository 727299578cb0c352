#include "dynamics/rocket_loads.h"

#include <span>

namespace vmbeam::dyn {

RocketLoads::RocketLoads(const fem::Body& body, fluid::FlowModel flow)
    : flow_(std::move(flow)), nozzle_(body, {body.mesh().x.front()}) {}

LoadState RocketLoads::at(double t) const {
  LoadState s;
  // The nozzle mass flow enters only the jet-momentum gimbal force; skip the quadrature
  // over the grain when there is no gimbal angle.
  if (flow_.gimbal_active()) nozzle_.mass_flow(t, std::span<double>(&s.nozzle_mass_flow, 1));
  s.ends = flow_.end_forces(t, s.nozzle_mass_flow);
  s.flow_area = flow_.flow_area(t);
  return s;
}

}  // namespace vmbeam::dyn
