// Counts heap allocations inside time steps, of test systems and of the rocket's own axial and
// lateral systems: this executable replaces malloc and friends with counting wrappers around
// glibc's (glibc manual, "Replacing malloc"), so calls from Eigen, CHOLMOD and libstdc++ are
// all seen. Skipped under ASan, TSan and MSan (tests/support/counting_malloc.h).
#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "dynamics/axial_system.h"
#include "dynamics/integrators/central_difference.h"
#include "dynamics/integrators/generalized_alpha.h"
#include "dynamics/integrators/make_integrator.h"
#include "dynamics/lateral_system.h"
#include "dynamics/rocket_loads.h"
#include "fem/body.h"
#include "fluid/flow_model.h"
#include "frame_chain.h"
#include "test_systems.h"
#include "tests/support/counting_malloc.h"


namespace vmbeam::dyn::test {
namespace {

// Every test counts; in a sanitizer build that replaces malloc itself nothing can be counted.
class IntegratorsNoAllocation : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!vmbeam::test::counting_available) GTEST_SKIP() << vmbeam::test::counting_unavailable_reason;
  }
};

// Allocations in each of `steps` steps of dt after `warmup` steps, and whether the step
// refactored the effective matrix.
struct StepRecord {
  long allocations;
  bool refactored;
};
std::vector<StepRecord> record_steps(Integrator& integ, double dt, int warmup, int steps) {
  double t = integ.time();
  for (int k = 0; k < warmup; ++k) integ.step(t, dt);
  std::vector<StepRecord> records;
  records.reserve(steps);
  for (int k = 0; k < steps; ++k) {
    const long factorizations = integ.solver_stats().factorizations;
    vmbeam::test::allocations = 0;
    vmbeam::test::counting = true;
    integ.step(t, dt);
    vmbeam::test::counting = false;
    records.push_back({vmbeam::test::allocations.load(), integ.solver_stats().factorizations > factorizations});
  }
  return records;
}

// Steps without a refactorization must not allocate; returns how many there were.
int expect_no_allocation_between_refactorizations(const std::vector<StepRecord>& records,
                                                  const char* what) {
  int plain = 0;
  long in_refactor = 0;
  int refactors = 0;
  for (std::size_t k = 0; k < records.size(); ++k) {
    if (records[k].refactored) {
      in_refactor += records[k].allocations;
      ++refactors;
    } else {
      ++plain;
      EXPECT_EQ(records[k].allocations, 0) << what << ", step " << k;
    }
  }
  std::printf(
      "%s: %d steps without refactorization (0 allocations each), %d with (%.1f "
      "allocations each)\n",
      what, plain, refactors, refactors ? double(in_refactor) / refactors : 0.0);
  return plain;
}

TEST_F(IntegratorsNoAllocation, CounterSeesAllocations) {
  vmbeam::test::allocations = 0;
  vmbeam::test::counting = true;
  Eigen::VectorXd v(1000);
  v.setZero();
  vmbeam::test::counting = false;
  EXPECT_GE(vmbeam::test::allocations.load(), 1);
}

TEST_F(IntegratorsNoAllocation, GeneralizedAlphaStepsBetweenRefactorizations) {
  // The paper's frame with burning mass (300 unknowns), generalized-alpha with dt = 1e-5 and
  // the when_drifted policy: the mass changes every step, so every step forms S and solves by
  // PCG with the last factor, refactoring now and then.
  FrameChain frame(99);
  IntegratorOptions options;
  options.solver.refactor = RefactorPolicy::when_drifted;
  GeneralizedAlpha integ(frame, AlphaCoefficients::generalized_alpha(0.8), options);
  integ.initialize(0.0, Eigen::VectorXd::Zero(frame.size()), Eigen::VectorXd::Zero(frame.size()));
  const auto records = record_steps(integ, 1e-5, 3, 200);
  EXPECT_GT(expect_no_allocation_between_refactorizations(records, "generalized-alpha"), 150);
}

TEST_F(IntegratorsNoAllocation, RefactorEveryStepAllocatesNothing) {
  // Refactoring every step: with the matrix pre-permuted into CHOLMOD's upper-triangle,
  // natural-order form, the simplicial numeric factorization reads it in place, so even
  // refactorizations allocate nothing.
  FrameChain frame(99);
  IntegratorOptions options;
  options.solver.refactor = RefactorPolicy::every_change;
  GeneralizedAlpha integ(frame, AlphaCoefficients::newmark(), options);
  integ.initialize(0.0, Eigen::VectorXd::Zero(frame.size()), Eigen::VectorXd::Zero(frame.size()));
  const auto records = record_steps(integ, 1e-5, 3, 50);
  expect_no_allocation_between_refactorizations(records, "newmark, refactor every change");
  for (const StepRecord& r : records) {
    EXPECT_TRUE(r.refactored);
    EXPECT_EQ(r.allocations, 0);
  }
}

TEST_F(IntegratorsNoAllocation, CentralDifferenceLumpedAndConsistent) {
  // Consistent mass (default policy: a simplicial refactorization per step). Lumped: a division.
  FrameChain frame(99);
  CentralDifference consistent(frame);
  consistent.initialize(0.0, Eigen::VectorXd::Zero(frame.size()),
                        Eigen::VectorXd::Zero(frame.size()));
  const auto records = record_steps(consistent, consistent.stable_step(), 3, 200);
  expect_no_allocation_between_refactorizations(records, "central difference, consistent");
  for (const StepRecord& r : records) EXPECT_EQ(r.allocations, 0);

  VariableMassOscillator lumped_system(10.0, 0.1, 1.0);
  CentralDifference lumped(lumped_system);
  lumped.initialize(0.0, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1));
  for (const StepRecord& r : record_steps(lumped, 1e-3, 3, 50)) EXPECT_EQ(r.allocations, 0);
  EXPECT_TRUE(lumped.lumped());
}


// The rocket's own systems, coupled as the transient couples them (axial step, then the
// lateral step with P = EA u_x of the new axial state), on the paper's body (Sec. 5.3:
// L = 100 in, E = 30e6 psi, A_C = 7.53 in^2, m0 = 0.011, mdot = 0.004, p = 2000 psi) with a
// gimbal angle, so that every step also evaluates the nozzle mass flow over the grain, the
// side force and its inertial relief.
struct RocketCase {
  std::string name;
  fem::MassScheme mass = fem::MassScheme::consistent;
  LateralForceModel lateral{};
  bool pipe_flow = false;
  bool mass_rate_term = false;
  std::string method = "newmark";
};

void expect_rocket_steps_allocate_nothing(const RocketCase& c) {
  fem::Section s;
  s.E = 30.0e6;
  s.area = 7.53;
  s.I = 10.48;
  const fem::Body body(fem::make_mesh({{100.0, 60, 1.0}}), {s},
                       {std::make_shared<fem::UniformGrain>(0.011, 0.004)}, {});
  fluid::FlowModel flow;
  flow.pressure = std::make_shared<fluid::ConstantPressure>(2000.0);
  flow.nozzle = {36.4, 18.2};
  flow.gimbal.angle = 0.05;  // rad
  flow.distributed.pipe_flow = c.pipe_flow;
  flow.validate();
  const RocketLoads loads(body, flow);
  AxialSystem axial(body, c.mass, 5, loads, c.mass_rate_term);
  LateralSystem lateral(body, c.mass, 5, loads, c.lateral, c.mass_rate_term);
  auto ia = make_integrator(c.method, axial);
  auto il = make_integrator(c.method, lateral);
  const Eigen::VectorXd zero_a = Eigen::VectorXd::Zero(axial.size());
  const Eigen::VectorXd zero_l = Eigen::VectorXd::Zero(lateral.size());
  ia->initialize(0.0, zero_a, zero_a);
  lateral.couple(axial, ia->u());
  il->initialize(0.0, zero_l, zero_l);
  ASSERT_NE(lateral.force().norm(), 0.0) << c.name << ": the gimbal side force is missing";

  const double dt = 1e-6;  // s, the paper deck's step
  double ta = 0.0, tl = 0.0;
  for (int k = 0; k < 3; ++k) {
    ia->step(ta, dt);
    il->step(tl, dt);
  }
  long total = 0;
  for (int k = 0; k < 20; ++k) {
    vmbeam::test::allocations = 0;
    vmbeam::test::counting = true;
    ia->step(ta, dt);
    il->step(tl, dt);
    vmbeam::test::counting = false;
    EXPECT_EQ(vmbeam::test::allocations.load(), 0) << c.name << ", step " << k;
    total += vmbeam::test::allocations.load();
  }
  std::printf("%s: %ld allocations in 20 coupled steps (%ld + %ld factorizations)\n",
              c.name.c_str(), total, ia->solver_stats().factorizations,
              il->solver_stats().factorizations);
  // The steps did work: the mass burns, so both fields refactor or iterate every step.
  EXPECT_GE(ia->solver_stats().solves, 23);
  EXPECT_GE(il->solver_stats().solves, 23);
}

TEST_F(IntegratorsNoAllocation, RocketSystemsWithGimbalNewmark) {
  expect_rocket_steps_allocate_nothing({"paper body, consistent mass, dynamic P, gimbal"});
}

TEST_F(IntegratorsNoAllocation, RocketSystemsWithGimbalOtherModels) {
  RocketCase lumped{"lumped mass, quasi-static P, effective tension, gimbal"};
  lumped.mass = fem::MassScheme::lumped;
  lumped.lateral.dynamic = false;
  lumped.lateral.effective_tension = true;
  expect_rocket_steps_allocate_nothing(lumped);
  RocketCase pipe{"pipe flow, mass-rate term, gimbal"};
  pipe.pipe_flow = true;
  pipe.mass_rate_term = true;
  expect_rocket_steps_allocate_nothing(pipe);
  RocketCase alpha{"generalized-alpha, consistent mass, gimbal"};
  alpha.method = "generalized-alpha";
  expect_rocket_steps_allocate_nothing(alpha);
}

}  // namespace
}  // namespace vmbeam::dyn::test
