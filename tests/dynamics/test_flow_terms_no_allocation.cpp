// The coupled rocket step with the gas's Coriolis term and follower end loads allocates
// nothing: the terms refill values on the fixed pattern (docs/flow_terms.md Sec. 2, 5), and
// the lateral field goes through the banded LU backend. Counts every heap allocation
// (tests/support/counting_malloc.h); skipped under ASan, TSan and MSan.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "dynamics/axial_system.h"
#include "dynamics/integrators/make_integrator.h"
#include "dynamics/lateral_system.h"
#include "dynamics/rocket_loads.h"
#include "fem/body.h"
#include "fluid/flow_model.h"
#include "fluid/pressure_history.h"
#include "tests/support/counting_malloc.h"

namespace vmbeam::dyn {
namespace {

struct Case {
  std::string name;
  bool coriolis = false, follower = false, pipe_flow = false, mass_rate = false, dynamic = true;
  std::string method = "newmark";
  double dt = 1e-6;  // s; the explicit scheme needs dt below 2 / omega_max = 3.6e-7
};

void expect_no_allocation(const Case& c) {
  const fem::Body body(fem::make_mesh({{100.0, 60, 1.0}}), {{30.0e6, 7.53, 10.48, 0.0}},
                       {std::make_shared<fem::UniformGrain>(0.011, 0.004)}, {});
  fluid::FlowModel flow;
  flow.pressure = std::make_shared<fluid::ConstantPressure>(2000.0);
  flow.nozzle = {36.4, 18.2};
  flow.gimbal.angle = 0.05;
  flow.distributed.coriolis = c.coriolis;
  flow.distributed.pipe_flow = c.pipe_flow;
  flow.validate();
  const RocketLoads loads(body, flow);
  AxialSystem axial(body, fem::MassScheme::consistent, 5, loads, c.mass_rate);
  LateralSystem lateral(body, fem::MassScheme::consistent, 5, loads, {c.dynamic, false, c.follower}, c.mass_rate);
  EXPECT_EQ(lateral.symmetric(), !(c.coriolis || c.follower)) << c.name;
  auto ia = make_integrator(c.method, axial);
  auto il = make_integrator(c.method, lateral);
  const Eigen::VectorXd za = Eigen::VectorXd::Zero(axial.size()), zl = Eigen::VectorXd::Zero(lateral.size());
  ia->initialize(0.0, za, za);
  lateral.couple(axial, ia->u());
  il->initialize(0.0, zl, zl);
  double ta = 0.0, tl = 0.0;
  for (int k = 0; k < 3; ++k) {
    ia->step(ta, c.dt);
    il->step(tl, c.dt);
  }
  for (int k = 0; k < 20; ++k) {
    vmbeam::test::allocations = 0;
    vmbeam::test::counting = true;
    ia->step(ta, c.dt);
    il->step(tl, c.dt);
    vmbeam::test::counting = false;
    EXPECT_EQ(vmbeam::test::allocations.load(), 0) << c.name << ", step " << k;
  }
  EXPECT_EQ(il->solver_stats().backend, c.coriolis || c.follower ? SolverBackend::banded_lu : SolverBackend::banded_cholesky)
      << c.name;
}

TEST(FlowTermsNoAllocation, CoriolisAndFollowerStepsAllocateNothing) {
  if (!vmbeam::test::counting_available) GTEST_SKIP() << vmbeam::test::counting_unavailable_reason;
  expect_no_allocation({"Coriolis, dynamic P", true});
  expect_no_allocation({"follower end loads, quasi-static P", false, true, false, false, false});
  expect_no_allocation({"pipe flow + Coriolis + follower, mass-rate term", true, true, true, true});
  expect_no_allocation({"Coriolis, generalized-alpha", true, false, false, false, true, "generalized-alpha"});
  expect_no_allocation({"Coriolis, central difference", true, false, false, false, true, "central-difference", 2e-7});
}

}  // namespace
}  // namespace vmbeam::dyn
