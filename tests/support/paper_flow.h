// The reference paper's internal flow (Sec. 5.3) for tests that build the rocket's systems.
#pragma once

#include <memory>

#include "fluid/flow_model.h"

namespace vmbeam::test {

/// Chamber pressure 2000 psi, flow area 36.4 in^2, throat 18.2 in^2, nozzle coefficient
/// k_N = 0.236 (paper 6.8): the paper deck's loads.
inline fluid::FlowModel paper_flow() {
  fluid::FlowModel f;
  f.pressure = std::make_shared<fluid::ConstantPressure>(2000.0);
  f.nozzle = {36.4, 18.2};
  f.thrust_model = fluid::NozzleCoefficient{0.236};
  f.validate();
  return f;
}

}  // namespace vmbeam::test
