// No heap allocation from a table, tapered or end-burner grain in a time step: M(t) refilled
// by quadrature and split at a moving front, with every per-step grain path in use (the
// mass-rate term's dM/dt, the gimbal's nozzle mass flow, the quasi-static force and the pipe
// flow's mass flow). This executable replaces malloc and friends with counting wrappers around
// glibc's (glibc manual, "Replacing malloc"), so Eigen, CHOLMOD and libstdc++ are all seen.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "dynamics/axial_system.h"
#include "dynamics/integrators/make_integrator.h"
#include "dynamics/lateral_system.h"
#include "dynamics/rocket_loads.h"
#include "fem/end_burner_grain.h"
#include "fem/port_grain.h"
#include "fem/quasi_static_force.h"
#include "fem/structural_matrices.h"
#include "fem/table_grain.h"
#include "fem/tapered_grain.h"
#include "fluid/flow_model.h"
#include "tests/support/counting_malloc.h"

using namespace vmbeam;

namespace {

constexpr double kL = 100.0;

fluid::FlowModel flow(bool gimbal_and_pipe_flow) {
  fluid::FlowModel f;
  f.pressure = std::make_shared<fluid::ConstantPressure>(2000.0);
  f.nozzle = {36.4, 18.2};
  f.thrust_model = fluid::NozzleCoefficient{0.236};
  if (gimbal_and_pipe_flow) {
    f.gimbal.angle = 0.02;  // the jet-momentum force needs -dM/dt every step
    f.distributed.pipe_flow = true;  // and the lateral field Mdot(x) at its Gauss points
  }
  f.validate();
  return f;
}

// The grains, each over the whole body [-50, 50]; the end-burner's front moves fast enough to
// cross elements during the counted steps.
std::vector<std::shared_ptr<const fem::Grain>> grains() {
  return {std::make_shared<fem::TableGrain>(std::vector<double>{-50.0, -12.5, 20.0, 50.0},
                                            std::vector<double>{0.0, 1.0, 3.0},
                                            std::vector<std::vector<double>>{{0.014, 0.012, 0.008, 0.006},
                                                                             {0.008, 0.007, 0.005, 0.004},
                                                                             {0.0, 0.0, 0.0, 0.0}},
                                            -0.5 * kL, 0.5 * kL),
          std::make_shared<fem::TaperedGrain>(-0.5 * kL, 0.5 * kL, 0.014, 0.006, 2.5, 3.0),
          std::make_shared<fem::EndBurnerGrain>(-0.5 * kL, 0.5 * kL, 0.009, fem::BurnFace::aft, 2.0e4)};
}

fem::Body body(std::shared_ptr<const fem::Grain> g, int elements) {
  fem::Section s;
  s.E = 30.0e6;
  s.area = 7.53;
  s.I = 92.79;
  s.case_mass = 0.002;
  return fem::Body(fem::make_mesh({{kL, elements, 1.0}}), {s}, {std::move(g)}, {});
}

// Steps `steps` coupled axial + lateral Newmark steps of dt after 3 warm-up steps and returns
// the largest allocation count of one step.
long worst_step_allocations(const fem::Body& b, fem::MassScheme scheme, bool quasi_static, bool extras, int steps) {
  dyn::RocketLoads loads(b, flow(extras));
  dyn::AxialSystem axial(b, scheme, 5, loads, extras);
  dyn::LateralForceModel model;
  model.dynamic = !quasi_static;
  dyn::LateralSystem lateral(b, scheme, 5, loads, model, extras);
  dyn::IntegratorParameters p;
  p.options.solver.refactor = dyn::RefactorPolicy::every_change;
  auto ia = dyn::make_integrator("newmark", axial, p);
  auto il = dyn::make_integrator("newmark", lateral, p);
  const Eigen::VectorXd za = Eigen::VectorXd::Zero(axial.size()), zl = Eigen::VectorXd::Zero(lateral.size());
  ia->initialize(0.0, za, za);
  lateral.couple(axial, ia->u());
  il->initialize(0.0, zl, zl);
  const double dt = 5.0e-6;
  double t = 0.0;
  long worst = 0;
  for (int k = 0; k < steps + 3; ++k) {
    double ta = t, tl = t;
    if (k >= 3) {
      vmbeam::test::allocations = 0;
      vmbeam::test::counting = true;
    }
    ia->step(ta, dt);
    il->step(tl, dt);
    vmbeam::test::counting = false;
    if (k >= 3) worst = std::max(worst, vmbeam::test::allocations.load());
    t = ta;
  }
  EXPECT_TRUE(ia->u().allFinite() && il->u().allFinite());
  return worst;
}

TEST(GrainNoAllocation, CounterSeesAllocations) {
  if (!vmbeam::test::counting_available) GTEST_SKIP() << vmbeam::test::counting_unavailable_reason;
  vmbeam::test::allocations = 0;
  vmbeam::test::counting = true;
  Eigen::VectorXd v(1000);
  v.setZero();
  vmbeam::test::counting = false;
  EXPECT_GE(vmbeam::test::allocations.load(), 1);
}

// The grain's own per-step calls, 200 times while the end-burner's front crosses 20 of the 100
// elements: M(t) and dM/dt of every field and scheme, the mass moments and rate, the
// quasi-static force and the mass flow at the Gauss points. Not one allocation.
TEST(GrainNoAllocation, GrainCallsInAStepAllocateNothing) {
  if (!vmbeam::test::counting_available) GTEST_SKIP() << vmbeam::test::counting_unavailable_reason;
  for (const auto& g : grains()) {
    const fem::Body b = body(g, 100);
    for (fem::Field f : {fem::Field::axial, fem::Field::lateral}) {
      for (fem::MassScheme scheme : {fem::MassScheme::consistent, fem::MassScheme::lumped}) {
        fem::StructuralMatrices sm(b, f, scheme, 5);
        fem::SparseMatrix M = sm.assembler().zero_matrix(), R = M;
        fem::QuasiStaticAxialForce qs(b, sm.quadrature_x());
        std::vector<double> P(sm.quadrature_x().size()), Q(P.size());
        fem::EndForces ends;
        ends.forward = 72800.0;
        ends.nozzle = 8590.4;
        double sink = 0.0;
        vmbeam::test::allocations = 0;
        vmbeam::test::counting = true;
        for (int k = 0; k < 200; ++k) {
          const double t = 5.0e-6 * k;
          sm.fill_mass(t, M);
          sm.fill_mass_rate(t, R);
          sink += b.mass_moments(t).first + b.mass_rate(t);
          qs.evaluate(t, ends, P);
          qs.mass_flow(t, Q);
        }
        vmbeam::test::counting = false;
        EXPECT_EQ(vmbeam::test::allocations.load(), 0) << "field " << static_cast<int>(f) << ", scheme " << static_cast<int>(scheme);
        EXPECT_TRUE(std::isfinite(sink));
      }
    }
  }
}

// Whole coupled steps: 200 of each grain, consistent and lumped mass, dynamic and quasi-static
// axial force, with and without the per-step grain extras, allocate no more than the same steps
// of the uniform grain (whatever the flow and integrator layers allocate is the same for both).
TEST(GrainNoAllocation, StepsWithNonUniformGrainsAllocateNoMoreThanUniform) {
  if (!vmbeam::test::counting_available) GTEST_SKIP() << vmbeam::test::counting_unavailable_reason;
  const fem::Body uniform = body(std::make_shared<fem::UniformGrain>(0.009, 0.003), 100);
  for (fem::MassScheme scheme : {fem::MassScheme::consistent, fem::MassScheme::lumped}) {
    for (bool quasi_static : {false, true}) {
      for (bool extras : {false, true}) {
        const long base = worst_step_allocations(uniform, scheme, quasi_static, extras, 50);
        for (const auto& g : grains()) {
          EXPECT_LE(worst_step_allocations(body(g, 100), scheme, quasi_static, extras, 200), base)
              << "scheme " << static_cast<int>(scheme) << ", quasi-static " << quasi_static << ", extras " << extras;
        }
      }
    }
  }
}

// A port grain from a hand-made burn history: three stations, four rows 0.5 s apart, the port
// radius growing from 2.5 at 0.4 per second at the head end and 0.3 at the nozzle end, no
// face burning (docs/grains.md Sec. 4 for the history's layout).
std::shared_ptr<const fem::Grain> port_grain() {
  fem::PortGrainHistory h;
  h.stations = {-0.5 * kL, 0.0, 0.5 * kL};
  h.dt = 0.5;
  const double rate[3] = {0.3, 0.35, 0.4};
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 3; ++j) {
      h.radius.push_back(2.5 + rate[j] * h.dt * i);
      h.radius_rate.push_back(rate[j]);
    }
    h.face_aft.push_back(-0.5 * kL);
    h.face_fwd.push_back(0.5 * kL);
    h.face_aft_rate.push_back(0.0);
    h.face_fwd_rate.push_back(0.0);
  }
  h.burned_out = false;
  return std::make_shared<fem::PortGrain>(5.0, 1.632e-4, std::move(h));
}

// Every grain kind, the gimbal set (so RocketLoads::at integrates the nozzle mass flow over the
// grain each step) and with the pipe flow and the mass-rate term: not one allocation in any of
// 100 coupled steps, for the dynamic and the quasi-static axial force. The kinds: uniform,
// tapered with one burnout time (the separable refill), tapered with two, table, end-burner
// (its front crossing elements) and port.
TEST(GrainNoAllocation, GimballedStepsOfEveryGrainKindAllocateNothing) {
  if (!vmbeam::test::counting_available) GTEST_SKIP() << vmbeam::test::counting_unavailable_reason;
  std::vector<std::shared_ptr<const fem::Grain>> kinds = grains();
  kinds.push_back(std::make_shared<fem::UniformGrain>(0.009, 0.003));
  kinds.push_back(std::make_shared<fem::TaperedGrain>(-0.5 * kL, 0.5 * kL, 0.014, 0.006, 2.75, 2.75));
  kinds.push_back(port_grain());
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    for (bool quasi_static : {false, true}) {
      for (bool extras : {false, true}) {
        EXPECT_EQ(worst_step_allocations(body(kinds[i], 100), fem::MassScheme::consistent, quasi_static, extras, 100), 0)
            << "grain " << i << ", quasi-static " << quasi_static << ", extras " << extras;
      }
    }
  }
}

}  // namespace
