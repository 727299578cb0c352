// The rocket's coupled transient on the paper's body with the band backends that the
// automatic choice makes, against CHOLMOD and the LU backends: the same solution to round-off.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "dynamics/axial_system.h"
#include "dynamics/integrators/make_integrator.h"
#include "dynamics/lateral_system.h"
#include "dynamics/rocket_loads.h"
#include "fem/body.h"
#include "fluid/flow_model.h"

namespace vmbeam::dyn {
namespace {

// The paper's uniform rocket (Meirovitch & Wesley Sec. 5.3; meshes/paper.toml), 100 elements,
// I = 10.48 in^4, with a gimbal angle so that the lateral field is loaded from the start.
struct PaperRun {
  explicit PaperRun(SolverBackend backend)
      : body(fem::make_mesh({{100.0, 100, 1.0}}), {section()},
             {std::make_shared<fem::UniformGrain>(0.011, 0.004)}, {}),
        loads(body, flow()),
        axial(body, fem::MassScheme::consistent, 5, loads, false),
        lateral(body, fem::MassScheme::consistent, 5, loads, LateralForceModel{}, false) {
    IntegratorParameters p;
    p.options.solver.backend = backend;
    ia = make_integrator("newmark", axial, p);
    il = make_integrator("newmark", lateral, p);
    const Eigen::VectorXd za = Eigen::VectorXd::Zero(axial.size());
    ia->initialize(0.0, za, za);
    lateral.couple(axial, ia->u());
    il->initialize(0.0, Eigen::VectorXd::Zero(lateral.size()), Eigen::VectorXd::Zero(lateral.size()));
  }
  static fem::Section section() {
    fem::Section s;
    s.E = 30.0e6;
    s.area = 7.53;
    s.I = 10.48;
    return s;
  }
  static fluid::FlowModel flow() {
    fluid::FlowModel f;
    f.pressure = std::make_shared<fluid::ConstantPressure>(2000.0);
    f.nozzle = {36.4, 18.2};
    f.gimbal.angle = 0.05;
    f.validate();
    return f;
  }
  void run(int steps, double dt) {
    double ta = ia->time(), tl = il->time();
    for (int k = 0; k < steps; ++k) {
      ia->step(ta, dt);
      il->step(tl, dt);
    }
  }
  fem::Body body;
  RocketLoads loads;
  AxialSystem axial;
  LateralSystem lateral;
  std::unique_ptr<Integrator> ia, il;
};

double relative_difference(const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
  return (x - y).norm() / y.norm();
}

// 2,000 steps of 1e-6 s (two axial periods' worth of wave transits at 100 elements): the
// tridiagonal axial and band lateral solutions equal CHOLMOD's within 1e-11 relative. Each
// step's solve is backward stable in every backend; the difference is round-off carried by
// an undamped scheme over many steps, well below any physical tolerance.
TEST(SolverBackends, BandedAgreesWithCholmodOnThePaperBody) {
  PaperRun banded(SolverBackend::automatic), cholmod(SolverBackend::cholmod), lu(SolverBackend::banded_lu);
  for (PaperRun* r : {&banded, &cholmod, &lu}) r->run(2000, 1e-6);
  EXPECT_EQ(banded.ia->solver_stats().backend, SolverBackend::tridiagonal);
  EXPECT_EQ(banded.il->solver_stats().backend, SolverBackend::banded_cholesky);
  EXPECT_EQ(cholmod.il->solver_stats().backend, SolverBackend::cholmod);
  ASSERT_GT(cholmod.ia->u().norm(), 0.0);
  ASSERT_GT(cholmod.il->u().norm(), 0.0);
  EXPECT_LT(relative_difference(banded.ia->u(), cholmod.ia->u()), 1e-11);
  EXPECT_LT(relative_difference(banded.ia->v(), cholmod.ia->v()), 1e-11);
  EXPECT_LT(relative_difference(banded.il->u(), cholmod.il->u()), 1e-11);
  EXPECT_LT(relative_difference(banded.il->v(), cholmod.il->v()), 1e-11);
  EXPECT_LT(relative_difference(lu.ia->u(), cholmod.ia->u()), 1e-11);
  EXPECT_LT(relative_difference(lu.il->u(), cholmod.il->u()), 1e-11);
  // Every step refactored (the mass and P change) and solved directly.
  EXPECT_EQ(banded.il->solver_stats().factorizations, banded.il->solver_stats().solves);
}

}  // namespace
}  // namespace vmbeam::dyn
