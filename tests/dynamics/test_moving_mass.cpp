// A body whose centre of mass moves through the case as a tapered grain burns: x_cm and the
// rigid motion of the mean axes (docs/moving_mass.md).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "dynamics/integrators/make_integrator.h"
#include "dynamics/rocket_transient.h"
#include "fluid/pressure_history.h"
#include "fem/tapered_grain.h"

using namespace vmbeam;

namespace {

// The paper's case section (Sec. 5.3: E = 30e6 psi, A_C = 7.53 in^2, L = 100 in) with a case
// mass and a grain tapering from 0.015 lb s^2/in^2 aft to 0.009 forward that burns out in
// 0.05 s, so that the centre of mass travels about 5 in during a 10 ms run.
constexpr double kL = 100.0, kCase = 0.002, kA = 0.012, kB = -6e-5, kTb = 0.05;

fem::Body taper_body(int elements) {
  fem::Section s{30e6, 7.53, 10.48, kCase};
  return fem::Body(fem::make_mesh({{kL, elements, 1.0}}), {s},
                   {std::make_shared<fem::TaperedGrain>(-0.5 * kL, 0.5 * kL, kA - 0.5 * kL * kB, kA + 0.5 * kL * kB, kTb, kTb)},
                   {});
}

fluid::FlowModel paper_flow() {
  fluid::FlowModel f;
  f.pressure = std::make_shared<fluid::ConstantPressure>(2000.0);
  f.nozzle = {36.4, 18.2};
  f.validate();
  return f;
}

// Hand integration of the taper m = c + (a + b x) s with s = 1 - t/t_b: M = (c + a s) L and
// S = int (c + (a + b x) s) x dx = b s L^3 / 12.
struct HandMoments {
  double M, S;
};
HandMoments hand(double t) {
  const double s = std::max(1.0 - t / kTb, 0.0);
  return {(kCase + kA * s) * kL, kB * s * kL * kL * kL / 12.0};
}

double at_centre(const fem::Mesh& mesh, const Eigen::VectorXd& u) {
  const auto& el = mesh.elements[mesh.locate(0.0)];
  const double s = (0.0 - mesh.x[el.n0]) / mesh.element_length(mesh.locate(0.0));
  return (1.0 - s) * u[el.n0] + s * u[el.n1];
}

}  // namespace

// The centre of mass S/M against the hand integration of the taper, to round-off (the Gauss
// rule integrates the linear line mass exactly): 1e-12 of L. It starts 3.57 in aft of the
// middle and moves forward through the case to x = 0 at burnout, where only the uniform case
// is left: the heavy aft end burns fastest.
TEST(MovingMass, CentreOfMassOfATaperAgainstHandIntegration) {
  const fem::Body body = taper_body(20);
  double last = -kL;
  for (double t : {0.0, 0.01, 0.03, 0.049, kTb}) {
    const HandMoments h = hand(t);
    const double x = dyn::mass_centre(body, t);
    EXPECT_NEAR(x, h.S / h.M, 1e-12 * kL) << t;
    EXPECT_GT(x, last) << t;
    last = x;
  }
  EXPECT_NEAR(dyn::mass_centre(body, 0.0), -5.0 / 1.4, 1e-12 * kL);
  EXPECT_NEAR(dyn::mass_centre(body, kTb), 0.0, 1e-12 * kL);
}

// history's x_cm is the centre of mass measured from the case's geometric centre in the
// deformed body, S/M - u(0): against the hand S/M and the view's own u at x = 0 to 1e-12 in.
// The elastic part is not negligible here: |u(0)| exceeds 1e-4 in at some output.
TEST(MovingMass, CentreOfMassColumnIncludesTheElasticDisplacement) {
  const fem::Body body = taper_body(40);
  const dyn::RocketLoads loads(body, paper_flow());
  dyn::AxialSystem axial(body, fem::MassScheme::consistent, 5, loads, false);
  dyn::LateralSystem lateral(body, fem::MassScheme::consistent, 5, loads, {}, false);
  dyn::TransientOptions opt;
  opt.step.dt = 1e-5;
  opt.t_end = 0.01;
  opt.output_every = 50;
  double largest_u0 = 0.0;
  int checks = 0;
  dyn::run_transient(axial, lateral, Eigen::VectorXd::Zero(lateral.size()), opt, [&](const dyn::TransientView& v) {
    const HandMoments h = hand(v.t);
    const double u0 = at_centre(body.mesh(), *v.u);
    EXPECT_NEAR(v.x_cm, h.S / h.M - u0, 1e-12) << v.t;
    largest_u0 = std::max(largest_u0, std::abs(u0));
    ++checks;
  });
  EXPECT_GE(checks, 20);
  EXPECT_GT(largest_u0, 1e-4);
}

// X + u(x) is the absolute displacement of the case point x. The integrators' frame (the one
// whose rigid acceleration is T/M - g, 5.8) has int m u_tt = 0 but not int m u = 0, so for a
// non-uniform burn its origin drifts from the mean axes' by c = (1/M) int m u; the view's X
// must carry it. Reconstructed here by stepping the same systems by hand: the absolute
// displacement X_frame + u_frame(x) of every node agrees with X + u_el(x) to 1e-12 in, and
// Xdot with the momentum over the mass, (1/M) int m (X_frame' + u_frame'), to 1e-9 in/s, while
// the drift c itself exceeds 1e-6 in (so an X without it fails the first check).
TEST(MovingMass, XIsTheRigidDisplacementOfTheMeanAxes) {
  const fem::Body body = taper_body(40);
  const dyn::RocketLoads loads(body, paper_flow());
  dyn::TransientOptions opt;
  opt.step.dt = 1e-5;
  opt.t_end = 0.01;
  opt.output_every = 1000;  // the start and the end

  Eigen::VectorXd w_view, u_view;
  double X_view = 0.0, Xdot_view = 0.0;
  {
    dyn::AxialSystem axial(body, fem::MassScheme::consistent, 5, loads, false);
    dyn::LateralSystem lateral(body, fem::MassScheme::consistent, 5, loads, {}, false);
    dyn::run_transient(axial, lateral, Eigen::VectorXd::Zero(lateral.size()), opt, [&](const dyn::TransientView& v) {
      X_view = v.rigid->X;
      Xdot_view = v.rigid->Xdot;
      u_view = *v.u;
    });
  }
  // The same axial field stepped by hand in the integrators' frame.
  dyn::AxialSystem axial(body, fem::MassScheme::consistent, 5, loads, false);
  auto ia = dyn::make_integrator(dyn::Method::newmark, axial);
  ia->initialize(0.0, Eigen::VectorXd::Zero(axial.size()), Eigen::VectorXd::Zero(axial.size()));
  dyn::RigidState rigid;
  rigid.Xddot = dyn::rigid_acceleration(axial.loads().thrust(), axial.total_mass(), 0.0, 0.0);
  double t = 0.0;
  for (int k = 0; k < 1000; ++k) {
    ia->step(t, opt.step.dt);
    rigid = dyn::advance_rigid(rigid, dyn::rigid_acceleration(axial.loads().thrust(), axial.total_mass(), 0.0, 0.0),
                               opt.step.dt);
  }
  ASSERT_NEAR(t, opt.t_end, 1e-15);
  const Eigen::VectorXd& u_frame = ia->u();
  double worst = 0.0;
  for (Eigen::Index i = 0; i < u_frame.size(); ++i) {
    worst = std::max(worst, std::abs((X_view + u_view[i]) - (rigid.X + u_frame[i])));
  }
  EXPECT_LT(worst, 1e-12);
  const double momentum = (axial.mass() * (ia->v() + Eigen::VectorXd::Constant(axial.size(), rigid.Xdot))).sum();
  EXPECT_NEAR(Xdot_view, momentum / axial.total_mass(), 1e-9);
  EXPECT_GT(std::abs(X_view - rigid.X), 1e-6);  // the drift of the frame from the mean axes
}

// A uniform burn without case or point masses burns m_t / m uniformly, so int m_t u_t =
// (m_t / m) int m u_t = 0 and the frame stays on the mean axes: X is the rigid solution of
// (5.8) itself, X = a0/beta^2 ((1 - beta t) ln(1 - beta t) + beta t), to 1e-12 of X.
TEST(MovingMass, UniformBurnKeepsTheMeanAxesOnTheRigidSolution) {
  fem::Section s{30e6, 7.53, 10.48, 0.0};
  const fem::Body body(fem::make_mesh({{kL, 40, 1.0}}), {s}, {std::make_shared<fem::UniformGrain>(0.011, 0.004)}, {});
  const dyn::RocketLoads loads(body, paper_flow());
  dyn::AxialSystem axial(body, fem::MassScheme::consistent, 5, loads, false);
  dyn::LateralSystem lateral(body, fem::MassScheme::consistent, 5, loads, {}, false);
  dyn::TransientOptions opt;
  opt.step.dt = 1e-5;
  opt.t_end = 0.01;
  opt.output_every = 100;
  const double T = loads.at(0.0).thrust(), M0 = 1.1, beta = 0.004 / 0.011;
  dyn::run_transient(axial, lateral, Eigen::VectorXd::Zero(lateral.size()), opt, [&](const dyn::TransientView& v) {
    const double bt = beta * v.t;
    const double X = bt > 0.0 ? T / M0 / (beta * beta) * ((1.0 - bt) * std::log1p(-bt) + bt) : 0.0;
    EXPECT_NEAR(v.rigid->X, X, 1e-10 * X + 1e-15) << v.t;
    EXPECT_NEAR(v.x_cm, -at_centre(body.mesh(), *v.u), 1e-12) << v.t;
  });
}
