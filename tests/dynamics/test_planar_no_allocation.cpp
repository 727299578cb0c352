// The planar model's per-step work allocates nothing: the rigid drive (mass moments, the jet
// damping integral over the bore), the iterated rigid step, and the axial field's update with
// the centrifugal load (docs/planar.md Sec. 4).
#include <gtest/gtest.h>

#include <memory>

#include "dynamics/rocket_transient.h"
#include "fluid/pressure_history.h"
#include "tests/support/counting_malloc.h"

using namespace vmbeam;

// 200 steps of the paper's body with a gimbal schedule and a tumbling rate: 0 allocations.
TEST(PlanarNoAllocation, DriveStepAndCentrifugalUpdate) {
  if (!vmbeam::test::counting_available) GTEST_SKIP() << vmbeam::test::counting_unavailable_reason;
  const fem::Body body(fem::make_mesh({{100.0, 40, 1.0}}), {{30e6, 7.53, 10.48, 0.0}},
                       {std::make_shared<fem::UniformGrain>(0.011, 0.004)}, {});
  fluid::FlowModel flow;
  flow.pressure = std::make_shared<fluid::ConstantPressure>(2000.0);
  flow.nozzle = {36.4, 18.2};
  flow.gimbal.model = fluid::GimbalModel::thrust_vector;
  flow.gimbal_times = {0.0, 0.01, 0.02};
  flow.gimbal_values = {0.0, 0.005, 0.0};
  const dyn::RocketLoads loads(body, flow);
  dyn::AxialSystem axial(body, fem::MassScheme::consistent, 5, loads, false);
  dyn::PlanarFlight flight(body, 386.09, 90.0);
  dyn::PlanarState s;
  s.phidot = 1.0;
  axial.update(0.0);
  flight.accelerate(s, flight.drive(0.0, axial.loads()));
  const double dt = 1e-4;
  vmbeam::test::allocations = 0;
  vmbeam::test::counting = true;
  for (int k = 1; k <= 200; ++k) {
    axial.set_rotation_rate(s.phidot + dt * s.phiddot);
    axial.update(k * dt);
    flight.step(s, flight.drive(k * dt, axial.loads()), dt);
  }
  vmbeam::test::counting = false;
  EXPECT_EQ(vmbeam::test::allocations.load(), 0);
  EXPECT_LT(s.phidot, 1.0);
}
