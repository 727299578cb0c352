// The planar flight model (docs/planar.md): rigid X, Y, theta with the elastic fields, against
// closed forms, an independent integration of the rigid equations and the straight model.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <cstdio>
#include <string>
#include <vector>

#include "dynamics/rocket_transient.h"
#include "fem/end_burner_grain.h"
#include "fem/quasi_static_force.h"
#include "fem/tapered_grain.h"
#include "fluid/pressure_history.h"
#include "numerics/gauss_legendre.h"
#include "numerics/parameter_error.h"

using namespace vmbeam;

namespace {

// The paper's case (Sec. 5.3): L = 100 in, m0 = 0.011 lb s^2/in^2 burning at 0.004 lb s/in^2
// (beta = 0.3636 1/s), E = 30e6 psi, A_C = 7.53 in^2, I = 10.48 in^4, p = 2000 psi,
// A_F = 36.4 in^2, A_T = 18.2 in^2, k_N = 0.236. All of the mass is propellant (no case mass),
// so M(t) = m(t) L and I_cm(t) = m(t) L^3 / 12.
constexpr double kL = 100.0, kM0 = 0.011, kMdot = 0.004, kG = 386.09;

fem::Body paper_body(int elements) {
  return fem::Body(fem::make_mesh({{kL, elements, 1.0}}), {{30e6, 7.53, 10.48, 0.0}},
                   {std::make_shared<fem::UniformGrain>(kM0, kMdot)}, {});
}

fluid::FlowModel paper_flow() {
  fluid::FlowModel f;
  f.pressure = std::make_shared<fluid::ConstantPressure>(2000.0);
  f.nozzle = {36.4, 18.2};
  return f;
}

// T = p A_F (1 - k_N (1 - A_T / A_F)) (6.20).
double paper_thrust() { return 2000.0 * 36.4 * (1.0 - 0.236 * (1.0 - 0.5)); }
double line_mass(double t) { return kM0 - kMdot * t; }

struct Sample {
  double t, X, Xdot, Y, Ydot, phi, phidot, y_max, u_max, thrust, side;
};

struct Trace {
  std::vector<Sample> rows;
  std::vector<Eigen::VectorXd> y, u;
};

Trace simulate(const fem::Body& body, const fluid::FlowModel& flow, dyn::TransientOptions opt) {
  const dyn::RocketLoads loads(body, flow);
  dyn::AxialSystem axial(body, fem::MassScheme::consistent, 5, loads, false);
  dyn::LateralSystem lateral(body, fem::MassScheme::consistent, 5, loads, {}, false);
  Trace r;
  dyn::run_transient(axial, lateral, Eigen::VectorXd::Zero(lateral.size()), opt, [&](const dyn::TransientView& v) {
    Sample s{};
    s.t = v.t;
    s.X = v.rigid->X;
    s.Xdot = v.rigid->Xdot;
    if (v.planar) {
      s.Y = v.planar->Y;
      s.Ydot = v.planar->Ydot;
      s.phi = v.planar->phi;
      s.phidot = v.planar->phidot;
    }
    s.y_max = v.y->cwiseAbs().maxCoeff();
    s.u_max = v.u->cwiseAbs().maxCoeff();
    s.thrust = v.loads->thrust();
    s.side = v.loads->ends.lateral;
    r.rows.push_back(s);
    r.y.push_back(*v.y);
    r.u.push_back(*v.u);
  });
  return r;
}

std::string sci(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3e", v);
  return b;
}

dyn::TransientOptions options(double dt, double t_end) {
  dyn::TransientOptions o;
  o.step.dt = dt;
  o.t_end = t_end;
  o.flight = dyn::FlightModel::planar;
  return o;
}

}  // namespace

// Paper Sec. 6.2: in vertical flight from rest nothing leaves the body axis. Y stays below
// 1e-7 of X (it is 0: the cross-path gravity of theta0 = 90 deg is exactly 0), theta stays
// at its initial value exactly, and the lateral field is not excited (y = 0 exactly).
TEST(PlanarFlight, VerticalFlightFromRestStaysOnTheAxis) {
  const fem::Body body = paper_body(20);
  dyn::TransientOptions o = options(2e-6, 2e-3);
  o.gravity = kG;
  const Trace r = simulate(body, paper_flow(), o);
  ASSERT_GT(r.rows.back().X, 0.0);
  for (const Sample& s : r.rows) {
    EXPECT_LE(std::abs(s.Y), 1e-7 * std::abs(s.X)) << s.t;
    EXPECT_EQ(s.phi, 0.0) << s.t;
    EXPECT_EQ(s.phidot, 0.0) << s.t;
    EXPECT_EQ(s.y_max, 0.0) << s.t;
  }
}

// At an oblique path angle (30 deg) and zero lateral initial conditions, gravity's
// cross-path part only drops the body: Y = -g cos(theta0) t^2 / 2 to 1e-12 of itself (the
// linear-acceleration rule is exact for a constant acceleration), theta stays constant and
// the lateral field stays at rest (y = 0 exactly: gravity is relieved in body axes, 5.9).
TEST(PlanarFlight, ObliqueFlightFallsAcrossThePathWithoutLateralExcitation) {
  const fem::Body body = paper_body(20);
  dyn::TransientOptions o = options(2e-6, 1e-3);
  o.gravity = kG;
  o.theta0_deg = 30.0;
  o.theta0 = 30.0 * M_PI / 180.0;
  const Trace r = simulate(body, paper_flow(), o);
  for (const Sample& s : r.rows) {
    const double Y = -kG * std::cos(M_PI / 6.0) * s.t * s.t / 2.0;
    EXPECT_NEAR(s.Y, Y, 1e-12 * std::abs(Y) + 1e-300) << s.t;
    EXPECT_EQ(s.phi, 0.0) << s.t;
    EXPECT_EQ(s.y_max, 0.0) << s.t;
  }
}

// A small perturbation (a 1 mrad thrust-vector gimbal, so the attitude turns by about 7 urad
// in 2 ms): the planar model agrees with the straight model, which loads the elastic fields
// with the same relieved side force but keeps the path straight. Differences are of second
// order in the attitude phi: X to 1e-7 of X, the lateral and axial
// elastic fields to 1e-6 of their largest value (observed 3e-11 for y, 5e-9 for u: the
// centrifugal load of P.11); X observed 1.2e-9.
TEST(PlanarFlight, SmallPerturbationsAgreeWithTheStraightModel) {
  const fem::Body body = paper_body(20);
  fluid::FlowModel flow = paper_flow();
  flow.gimbal = {1e-3, fluid::GimbalModel::thrust_vector};
  dyn::TransientOptions planar = options(2e-6, 2e-3);
  dyn::TransientOptions straight = planar;
  straight.flight = dyn::FlightModel::straight;
  const Trace p = simulate(body, flow, planar), s = simulate(body, flow, straight);
  ASSERT_EQ(p.rows.size(), s.rows.size());
  double y_scale = 0.0, u_scale = 0.0;
  for (std::size_t k = 0; k < s.rows.size(); ++k) {
    y_scale = std::max(y_scale, s.rows[k].y_max);
    u_scale = std::max(u_scale, s.rows[k].u_max);
  }
  ASSERT_GT(y_scale, 0.0);
  ASSERT_GT(std::abs(p.rows.back().phi), 1e-6);
  double dX = 0.0, dy = 0.0, du = 0.0;
  for (std::size_t k = 0; k < s.rows.size(); ++k) {
    dX = std::max(dX, std::abs(p.rows[k].X - s.rows[k].X) / std::max(std::abs(s.rows[k].X), 1e-300));
    dy = std::max(dy, (p.y[k] - s.y[k]).cwiseAbs().maxCoeff() / y_scale);
    du = std::max(du, (p.u[k] - s.u[k]).cwiseAbs().maxCoeff() / u_scale);
  }
  EXPECT_LT(dX, 1e-7);
  EXPECT_LT(dy, 1e-6);
  EXPECT_LT(du, 1e-6);
  RecordProperty("relative_X_difference", sci(dX));
  RecordProperty("relative_y_difference", sci(dy));
  RecordProperty("relative_u_difference", sci(du));
}

// A tumbling body (theta'(0) = 1 rad/s, no gravity, no gimbal) is slowed by the jet damping
// alone (P.7-P.9): I theta'' = -D theta' with I = m L^3 / 12 and D = mdot L^3 / 6 for the
// uniform burn gives theta' = theta'_0 (m(t) / m0)^2 and theta = theta'_0 m0 (1 - (m / m0)^3)
// / (3 mdot). Over 1 s the rate falls to 0.405 of its start. The closed form is a quadratic
// rate and a cubic angle in t, which the trapezoidal velocity rule and the linear-acceleration
// position rule integrate exactly: so the run (dt = 1e-3 and 1e-2) matches it to round-off,
// 1e-12 relative (observed 1e-16 to 1e-13), which a wrong D (a factor 3/2 for the exit-flux
// form mdot (L/2)^2) or a missing iteration of the implicit rule (an O(dt) error) would not.
TEST(PlanarFlight, TumblingDecaysByJetDampingAtTheDerivedRate) {
  const fem::Body body = paper_body(10);
  for (double dt : {1e-3, 1e-2}) {
    dyn::TransientOptions o = options(dt, 1.0);
    o.theta_rate0 = 1.0;
    o.output_every = 1000000;
    const Trace r = simulate(body, paper_flow(), o);
    const Sample& s = r.rows.back();
    const double ratio = line_mass(s.t) / kM0;
    const double rate = ratio * ratio;
    const double angle = kM0 * (1.0 - ratio * ratio * ratio) / (3.0 * kMdot);
    EXPECT_NEAR(s.t, 1.0, 1e-12);
    EXPECT_NEAR(rate, 0.405, 1e-3);
    EXPECT_NEAR(s.phidot, rate, 1e-12 * rate) << dt;
    EXPECT_NEAR(s.phi, angle, 1e-12 * angle) << dt;
  }
}

namespace {

// The rigid equations P.4-P.7 for the paper's body with a thrust-vector gimbal gamma(t),
// written out by hand and integrated by the classical fourth-order Runge-Kutta rule: an
// integration independent of dyn::PlanarFlight.
struct Rigid {
  std::array<double, 6> s;  // X, Y, phi, Xdot, Ydot, phidot
};

double gamma_of(double t) { return t < 0.05 ? 0.005 * t / 0.05 : 0.005; }

std::array<double, 6> rhs(double t, const std::array<double, 6>& s, double g_X, double g_Y) {
  const double m = line_mass(t), M = m * kL, I = m * kL * kL * kL / 12.0, D = kMdot * kL * kL * kL / 6.0;
  const double T = paper_thrust(), g = gamma_of(t);
  const double Ta = T * std::cos(g), Fs = T * std::sin(g);
  const double c = std::cos(s[2]), sn = std::sin(s[2]);
  return {s[3], s[4], s[5], (Ta * c - Fs * sn) / M + g_X, (Ta * sn + Fs * c) / M + g_Y,
          (-0.5 * kL * Fs - D * s[5]) / I};
}

Rigid rk4(double t_end, double h, double g_X, double g_Y) {
  Rigid r{{0, 0, 0, 0, 0, 0}};
  double t = 0.0;
  const int n = static_cast<int>(std::llround(t_end / h));
  for (int k = 0; k < n; ++k) {
    auto add = [](const std::array<double, 6>& a, const std::array<double, 6>& b, double f) {
      std::array<double, 6> o;
      for (int i = 0; i < 6; ++i) o[i] = a[i] + f * b[i];
      return o;
    };
    const auto k1 = rhs(t, r.s, g_X, g_Y);
    const auto k2 = rhs(t + h / 2, add(r.s, k1, h / 2), g_X, g_Y);
    const auto k3 = rhs(t + h / 2, add(r.s, k2, h / 2), g_X, g_Y);
    const auto k4 = rhs(t + h, add(r.s, k3, h), g_X, g_Y);
    for (int i = 0; i < 6; ++i) r.s[i] += h / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    t += h;
  }
  return r;
}

}  // namespace

// A gimballed turn from vertical flight (gamma ramped to 5 mrad in 50 ms, thrust-vector
// model, gravity on): over 0.2 s the attitude turns by 0.27 rad. Against the independent
// fourth-order integration of the rigid equations (h = 1e-5 s): theta to 1e-8 rad (observed
// 2e-12), X and Y to 1e-6 of the distance flown (observed 5e-9, 5e-8), with dt = 2e-4.
// Balances of the run's own output (trapezoidal sums over every step, an O(dt^2) quadrature
// of the loads at the output attitude): the linear momentum per unit mass Delta V = int F / M
// dt to 1e-10 of V (observed 2e-14), the angular momentum Delta(I theta') = int (arm F_s -
// D theta' + I' theta') dt and the kinetic energy per unit mass of the translation to 1e-6
// (observed 2e-8, 4e-8); the lateral field is loaded (peak elastic deflection 0.0096 in).
TEST(PlanarFlight, GimballedTurnAgainstIndependentIntegrationAndBalances) {
  const fem::Body body = paper_body(20);
  fluid::FlowModel flow = paper_flow();
  flow.gimbal.model = fluid::GimbalModel::thrust_vector;
  flow.gimbal_times = {0.0, 0.05, 0.2};
  flow.gimbal_values = {0.0, 0.005, 0.005};
  flow.validate();
  const double t_end = 0.2, dt = 2e-4;
  dyn::TransientOptions o = options(dt, t_end);
  o.gravity = kG;
  const Trace r = simulate(body, flow, o);
  const Rigid ref = rk4(t_end, 1e-5, -kG, 0.0);
  const Sample& e = r.rows.back();
  const double dist = std::hypot(ref.s[0], ref.s[1]);
  EXPECT_GT(std::abs(e.phi), 0.1);
  EXPECT_NEAR(e.phi, ref.s[2], 1e-8);
  EXPECT_NEAR(e.X, ref.s[0], 1e-6 * dist);
  EXPECT_NEAR(e.Y, ref.s[1], 1e-6 * dist);
  EXPECT_NEAR(e.phidot, ref.s[5], 1e-5 * std::abs(ref.s[5]));

  // Balances from the output (every step is an output).
  double PX = 0.0, PY = 0.0, H = 0.0, W = 0.0, y_peak = 0.0;
  auto forces = [&](const Sample& s, double& aX, double& aY, double& dH) {
    const double m = line_mass(s.t), M = m * kL, I = m * kL * kL * kL / 12.0, D = kMdot * kL * kL * kL / 6.0;
    const double c = std::cos(s.phi), sn = std::sin(s.phi);
    aX = (s.thrust * c - s.side * sn) / M - kG;
    aY = (s.thrust * sn + s.side * c) / M;
    const double Idot = -kMdot * kL * kL * kL / 12.0;
    dH = -0.5 * kL * s.side - D * s.phidot + Idot * s.phidot;
    (void)I;
  };
  for (std::size_t k = 1; k < r.rows.size(); ++k) {
    const Sample &a = r.rows[k - 1], &b = r.rows[k];
    double aXa, aYa, dHa, aXb, aYb, dHb;
    forces(a, aXa, aYa, dHa);
    forces(b, aXb, aYb, dHb);
    const double h = b.t - a.t;
    PX += 0.5 * h * (aXa + aXb);
    PY += 0.5 * h * (aYa + aYb);
    H += 0.5 * h * (dHa + dHb);
    W += 0.5 * h * (aXa * a.Xdot + aYa * a.Ydot + aXb * b.Xdot + aYb * b.Ydot);
    y_peak = std::max(y_peak, b.y_max);
  }
  const Sample& s0 = r.rows.front();
  const double V = std::hypot(e.Xdot, e.Ydot);
  EXPECT_NEAR(e.Xdot - s0.Xdot, PX, 1e-10 * V);
  EXPECT_NEAR(e.Ydot - s0.Ydot, PY, 1e-10 * V);
  const double I_end = line_mass(e.t) * kL * kL * kL / 12.0;
  EXPECT_NEAR(I_end * e.phidot, H, 1e-6 * std::abs(I_end * e.phidot));
  const double dK = 0.5 * (e.Xdot * e.Xdot + e.Ydot * e.Ydot);
  EXPECT_NEAR(dK, W, 1e-6 * dK);
  EXPECT_GT(y_peak, 0.0);
  RecordProperty("theta_end", sci(e.phi));
  RecordProperty("theta_vs_rk4", sci(e.phi - ref.s[2]));
  RecordProperty("X_vs_rk4", sci((e.X - ref.s[0]) / dist));
  RecordProperty("Y_vs_rk4", sci((e.Y - ref.s[1]) / dist));
  RecordProperty("momentum_X", sci((e.Xdot - s0.Xdot - PX) / V));
  RecordProperty("momentum_Y", sci((e.Ydot - s0.Ydot - PY) / V));
  RecordProperty("angular_momentum", sci((I_end * e.phidot - H) / std::abs(I_end * e.phidot)));
  RecordProperty("energy", sci((dK - W) / dK));
  RecordProperty("lateral_peak", sci(y_peak));
}

// The gimbal schedule is piecewise linear, the last angle held; a bad schedule is refused
// naming its parameter (the deck maps it to flow.gimbal_angle.times / .values).
TEST(PlanarFlight, GimbalScheduleIsPiecewiseLinearAndValidated) {
  fluid::FlowModel f = paper_flow();
  f.gimbal_times = {0.0, 0.1, 0.3};
  f.gimbal_values = {0.0, 0.01, -0.01};
  f.validate();
  EXPECT_DOUBLE_EQ(f.gimbal_angle(0.05), 0.005);
  EXPECT_NEAR(f.gimbal_angle(0.2), 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(f.gimbal_angle(1.0), -0.01);
  EXPECT_TRUE(f.gimbal_active());
  auto refused = [&](fluid::FlowModel g, const std::string& name) {
    try {
      g.validate();
    } catch (const numerics::ParameterError& e) {
      return e.parameter() == name;
    }
    return false;
  };
  fluid::FlowModel g = f;
  g.gimbal_times = {0.1, 0.2, 0.3};
  EXPECT_TRUE(refused(g, "gimbal_angle.times"));
  g = f;
  g.gimbal_times = {0.0, 0.2, 0.2};
  EXPECT_TRUE(refused(g, "gimbal_angle.times"));
  g = f;
  g.gimbal_values = {0.0, 0.01};
  EXPECT_TRUE(refused(g, "gimbal_angle.values"));
  g = f;
  g.gimbal_values = {0.0, std::nan(""), 0.0};
  EXPECT_TRUE(refused(g, "gimbal_angle.values"));
}

// The jet damping D of P.7, -2 int (x - x_cm) Mdot dx with the bore's mass flow Mdot(x) of
// continuity (4.1, fem::QuasiStaticAxialForce::mass_flow, 64 Gauss points on each smooth piece
// of an element), against
// the code's form P.7a from the burn rate's moments, on bodies whose centre of mass is off the
// middle and moves: a tapered grain with a case and a payload, and an end-burner (a concentrated
// rate at its front) beside a uniform segment. Agreement to 1e-10 of D.
TEST(PlanarFlight, JetDampingFromTheRateMomentsEqualsTheBoreIntegral) {
  std::vector<fem::Body> bodies;
  bodies.emplace_back(fem::make_mesh({{100.0, 25, 1.0}}), std::vector<fem::Section>{{30e6, 7.53, 10.48, 0.002}},
                      std::vector<std::shared_ptr<const fem::Grain>>{
                          std::make_shared<fem::TaperedGrain>(-50.0, 50.0, 0.014, 0.006, 2.5, 3.0)},
                      std::vector<fem::PointMass>{{0.2, 5.0, 45.0}});
  bodies.emplace_back(fem::make_mesh({{60.0, 15, 1.0}, {40.0, 10, 1.0}}),
                      std::vector<fem::Section>{{30e6, 7.53, 10.48, 0.002}, {30e6, 7.53, 10.48, 0.002}},
                      std::vector<std::shared_ptr<const fem::Grain>>{
                          std::make_shared<fem::EndBurnerGrain>(-50.0, 10.0, 0.009, fem::BurnFace::aft, 5.0),
                          std::make_shared<fem::UniformGrain>(0.006, 0.002)},
                      std::vector<fem::PointMass>{});
  const fluid::FlowModel flow = paper_flow();
  for (const fem::Body& body : bodies) {
    const dyn::RocketLoads loads(body, flow);
    const dyn::PlanarFlight flight(body, 0.0, 90.0);
    const numerics::GaussRule& rule = numerics::gauss_legendre(64);
    for (double t : {0.0, 0.7, 2.0}) {
      // Mdot jumps at a burning front: the rule runs on each side of it (the grain's breakpoints).
      std::vector<double> x, w;
      for (int e = 0; e < body.mesh().element_count(); ++e) {
        const double a = body.mesh().x[body.mesh().elements[e].n0], b = body.mesh().x[body.mesh().elements[e].n1];
        fem::for_each_smooth_piece(body.element_grain(e), a, b, t, [&](double pa, double pb) {
          for (int q = 0; q < rule.size(); ++q) {
            x.push_back(pa + 0.5 * (pb - pa) * (rule.points[q] + 1.0));
            w.push_back(0.5 * (pb - pa) * rule.weights[q]);
          }
        });
      }
      const fem::QuasiStaticAxialForce bore(body, x);
      std::vector<double> Mdot(x.size());
      const fem::Body::MassMoments mm = body.mass_moments(t);
      const double x_cm = mm.first / mm.mass;
      bore.mass_flow(t, Mdot);
      double D = 0.0;
      for (std::size_t i = 0; i < x.size(); ++i) D -= 2.0 * w[i] * (x[i] - x_cm) * Mdot[i];
      const dyn::PlanarDrive d = flight.drive(t, loads.at(t));
      ASSERT_GT(D, 0.0) << t;
      EXPECT_NEAR(d.jet_damping, D, 1e-10 * D) << t;
      EXPECT_NEAR(d.inertia, mm.second - mm.mass * x_cm * x_cm, 1e-12 * d.inertia) << t;
    }
  }
}

// The implicit rigid step iterates a map that contracts by about dt D / (2 I): with D / I =
// 2 beta = 0.727 1/s on the paper's body a step of 10 s (factor 3.6) cannot settle, and is
// refused with PlanarIterationError instead of returning an unconverged state; a step the
// elastic fields take (1e-4 s, factor 4e-5) settles.
TEST(PlanarFlight, AStepThatCannotSettleIsAnError) {
  const fem::Body body(fem::make_mesh({{100.0, 20, 1.0}}), {{30e6, 7.53, 10.48, 0.0}},
                       {std::make_shared<fem::UniformGrain>(0.011, 0.004)}, {});
  fluid::FlowModel flow;
  flow.pressure = std::make_shared<fluid::ConstantPressure>(2000.0);
  flow.nozzle = {36.4, 18.2};
  const dyn::RocketLoads loads(body, flow);
  const dyn::PlanarFlight flight(body, 386.09, 90.0);
  const dyn::PlanarDrive d = flight.drive(0.0, loads.at(0.0));
  ASSERT_NEAR(d.jet_damping / d.inertia, 2.0 * 0.004 / 0.011, 1e-9);
  dyn::PlanarState s;
  s.phidot = 1.0;
  flight.accelerate(s, d);
  dyn::PlanarState ok = s;
  EXPECT_NO_THROW(flight.step(ok, d, 1e-4));
  EXPECT_LT(ok.phidot, 1.0);
  EXPECT_THROW(flight.step(s, d, 10.0), dyn::PlanarIterationError);
}
