// The FE transient under the options beyond the paper's model, against independent solutions.
//
// Every run is the rocket transient as `vmbeam run` builds it (dyn::AxialSystem and
// dyn::LateralSystem with the deck's quadrature, dyn::run_transient), on the paper's uniform
// body (Sec. 5.3). The references are closed forms or a Ritz solution written here, derived
// in docs/transient_options.md (section numbers below are that document's). Each option
// test also runs the option off and checks that run against its own reference, so the
// tolerance is shown to separate the two.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <memory>
#include <numbers>
#include <vector>

#include "dynamics/frozen_modes.h"
#include "dynamics/rocket_transient.h"
#include "dynamics/series/lateral_modes.h"
#include "fem/modal_analysis.h"
#include "fluid/gas.h"
#include "fluid/pressure_history.h"
#include "numerics/gauss_legendre.h"
#include "numerics/parameter_error.h"

using namespace vmbeam;

namespace {

constexpr double pi = std::numbers::pi;
// The paper's body and nozzle (Sec. 5.3), k_N of (4.17).
constexpr double L = 100.0, E = 30e6, A_C = 7.53, A_F = 36.4, A_T = 18.2, k_N = 0.236;
constexpr int quadrature_points = 5;  // the deck's default mesh.quadrature_points

// One run: the deck keys that the tests change.
struct RunCase {
  double I = 92.79;          // body.I (meshes/paper.toml: lateral period 4 x axial)
  double m0 = 0.011;         // grain.m0
  double burn_rate = 0.004;  // grain.burn_rate
  double p = 2000.0;         // flow.chamber_pressure
  int elements = 50;
  fem::MassScheme mass = fem::MassScheme::consistent;  // mesh.mass
  dyn::LateralForceModel lateral{};  // model.axial_force, model.pressure_tension
  bool pipe_flow = false;            // model.pipe_flow
  bool mass_rate = false;            // model.mass_rate_term
  double dt = 1e-5, t_end = 0.03;
  int output_every = 1;
  double lateral_amplitude = 0.0;  // initial.lateral_mode = 1 with this y(+L/2)
  double beta() const { return burn_rate / m0; }
  double F_f() const { return p * A_F; }
  double F_a() const { return k_N * p * A_F * (1.0 - A_T / A_F); }
  double thrust() const { return F_f() - F_a(); }
};

// What the tests read from a run, at every step.
struct History {
  std::vector<double> t;
  std::vector<double> y_fwd;   // elastic lateral deflection at x = +L/2
  std::vector<double> q_axial; // first axial modal coordinate (docs Sec. 1)
};

History run(const RunCase& s) {
  const fem::Body body(fem::make_mesh({{L, s.elements, 1.0}}), {{E, A_C, s.I, 0.0}},
                       {std::make_shared<fem::UniformGrain>(s.m0, s.burn_rate)}, {});
  fluid::FlowModel flow;
  flow.pressure = std::make_shared<fluid::ConstantPressure>(s.p);
  flow.nozzle = {A_F, A_T};
  flow.thrust_model = fluid::NozzleCoefficient{k_N};
  flow.distributed.pipe_flow = s.pipe_flow;
  const dyn::RocketLoads loads(body, flow);
  dyn::AxialSystem axial(body, s.mass, quadrature_points, loads, s.mass_rate);
  dyn::LateralSystem lateral(body, s.mass, quadrature_points, loads, s.lateral, s.mass_rate);

  // initial.lateral_mode = 1: the first unstressed bending mode of the field at t = 0.
  Eigen::VectorXd y0 = Eigen::VectorXd::Zero(lateral.size());
  if (s.lateral_amplitude != 0.0) {
    fem::StructuralMatrices sm(body, fem::Field::lateral, s.mass, quadrature_points);
    fem::SparseMatrix M = sm.assembler().zero_matrix();
    sm.fill_mass(0.0, M);
    fem::ModalOptions mo;
    mo.count = 1;
    y0 = fem::solve_modes(sm.stiffness(), M, body.mesh(), fem::Field::lateral, mo).flexible[0].shape;
    y0 *= s.lateral_amplitude / y0[y0.size() - 2];
  }

  // The first free-free axial mode of the uniform bar, cos(pi (x + L/2) / L) at the nodes,
  // is an exact eigenvector of both the lumped and the consistent bar matrices, orthogonal
  // to the others under the trapezoid weights (docs Sec. 1).
  const int n = body.mesh().node_count();
  Eigen::ArrayXd phi(n), w = Eigen::ArrayXd::Ones(n);
  for (int j = 0; j < n; ++j) phi[j] = std::cos(pi * j / (n - 1));
  w[0] = w[n - 1] = 0.5;
  const double norm = (w * phi * phi).sum();

  dyn::TransientOptions opt;
  opt.step.dt = s.dt;
  opt.t_end = s.t_end;
  opt.output_every = s.output_every;
  opt.lateral = s.lateral;
  opt.mass_rate_term = s.mass_rate;
  History h;
  dyn::run_transient(axial, lateral, y0, opt, [&](const dyn::TransientView& v) {
    h.t.push_back(v.t);
    h.y_fwd.push_back((*v.y)[v.y->size() - 2]);
    h.q_axial.push_back((w * phi * v.u->array()).sum() / norm);
  });
  return h;
}

// Burn-corrected time (2/beta)(1 - sqrt(1 - beta t)): the phase of every modal coordinate of
// the uniformly burning body is omega0 times it, omega0 the frequency at t = 0 (5.26; docs Sec. 2).
double burn_time(double t, double beta) {
  return beta == 0.0 ? t : 2.0 / beta * (1.0 - std::sqrt(1.0 - beta * t));
}

// omega0 from event times that are half a period apart in burn-corrected time: pi over the
// least-squares slope of the burn-corrected times against their count.
double omega_from_half_periods(const std::vector<double>& times, double beta) {
  const int n = static_cast<int>(times.size());
  double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  for (int i = 0; i < n; ++i) {
    const double y = burn_time(times[i], beta);
    sx += i;
    sy += y;
    sxx += static_cast<double>(i) * i;
    sxy += i * y;
  }
  return pi * (n * sxx - sx * sx) / (n * sxy - sx * sy);
}

// Zero crossings of s(t), linearly interpolated.
std::vector<double> zero_crossings(const std::vector<double>& t, const std::vector<double>& s) {
  std::vector<double> out;
  for (std::size_t k = 1; k < s.size(); ++k)
    if ((s[k - 1] < 0.0) != (s[k] < 0.0))
      out.push_back(t[k - 1] + (t[k] - t[k - 1]) * s[k - 1] / (s[k - 1] - s[k]));
  return out;
}

// Maxima and minima of s(t), each at the vertex of the parabola through three samples.
std::vector<double> extremes(const std::vector<double>& t, const std::vector<double>& s) {
  std::vector<double> out;
  for (std::size_t k = 1; k + 1 < s.size(); ++k) {
    const bool max = s[k] > s[k - 1] && s[k] >= s[k + 1];
    const bool min = s[k] < s[k - 1] && s[k] <= s[k + 1];
    if (!max && !min) continue;
    const double curvature = s[k - 1] - 2.0 * s[k] + s[k + 1];
    out.push_back(t[k] + 0.5 * (s[k - 1] - s[k + 1]) / curvature * (t[k] - t[k - 1]));
  }
  return out;
}

// The frequency that the trapezoidal rule (Newmark 1/4, 1/2) gives a mode of frequency omega:
// tan(Omega dt / 2) = omega dt / 2 (Hughes, The Finite Element Method, 1987, Sec. 9.3).
double trapezoidal(double omega, double dt) { return 2.0 / dt * std::atan(0.5 * omega * dt); }

// g(t) with g(0) = 1, g'(0) = 0 of the burning modal equation (docs Sec. 2)
//   without the mass-rate term: (1 - beta t) g'' + w2 g = 0            (5.17, 5.19-5.22)
//   with it:                    (1 - beta t) g'' - beta g' + w2 g = 0
// w2 = omega^2 may be negative (the rigid-rotation pseudo-mode under compression).
double free_oscillation(double w2, double beta, double t, bool mass_rate) {
  if (std::abs(w2) < 1e-18) return 1.0;
  const double s = std::sqrt(1.0 - beta * t);
  const double z = 2.0 * std::sqrt(std::abs(w2)) / beta;
  if (w2 > 0.0) {
    if (!mass_rate)
      return 0.5 * pi * z * s * (std::cyl_neumann(0.0, z) * std::cyl_bessel_j(1.0, z * s) -
                                 std::cyl_bessel_j(0.0, z) * std::cyl_neumann(1.0, z * s));
    return 0.5 * pi * z * (std::cyl_bessel_j(1.0, z) * std::cyl_neumann(0.0, z * s) -
                           std::cyl_neumann(1.0, z) * std::cyl_bessel_j(0.0, z * s));
  }
  if (!mass_rate)
    return z * s * (std::cyl_bessel_k(0.0, z) * std::cyl_bessel_i(1.0, z * s) +
                    std::cyl_bessel_i(0.0, z) * std::cyl_bessel_k(1.0, z * s));
  return z * (std::cyl_bessel_k(1.0, z) * std::cyl_bessel_i(0.0, z * s) +
              std::cyl_bessel_i(1.0, z) * std::cyl_bessel_k(0.0, z * s));
}

// Lateral free vibration of the uniform burning body under an axial force P(x) constant in
// time, by Ritz on the rigid translation and rotation and the first N free-free beam
// eigenfunctions (5.27-5.29), each Ritz mode then exactly as free_oscillation (docs Sec. 3).
// No finite element is involved: it is the continuum against which the FE run is measured.
class RitzBeam {
 public:
  RitzBeam(double EI, double m0, const std::function<double(double)>& P, int N = 20)
      : modes_(L, EI, m0, N), M_(Eigen::MatrixXd::Zero(N + 2, N + 2)) {
    const int n = N + 2;
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, n);
    M_(0, 0) = m0 * L;
    M_(1, 1) = m0 * L * L * L / 12.0;
    for (int j = 1; j <= N; ++j) {
      M_(j + 1, j + 1) = 1.0;  // psi_j are m0-normalized and orthogonal to 1 and x
      K(j + 1, j + 1) = modes_.omega(j) * modes_.omega(j);
    }
    // Geometric stiffness int P phi_a' phi_b' dx, 40 panels of 32 Gauss points: exact for
    // polynomial P to round-off and converged for the trigonometric-hyperbolic psi_j'.
    const numerics::GaussRule& rule = numerics::gauss_legendre(32);
    Eigen::VectorXd d(n);
    for (int panel = 0; panel < 40; ++panel) {
      const double a = -L / 2 + L * panel / 40.0, b = a + L / 40.0;
      for (int q = 0; q < rule.size(); ++q) {
        const double x = 0.5 * (a + b) + 0.5 * (b - a) * rule.points[q];
        d[0] = 0.0;
        d[1] = 1.0;
        for (int j = 1; j <= N; ++j) d[j + 1] = modes_.dpsi(j, x);
        K += 0.5 * (b - a) * rule.weights[q] * P(x) * d * d.transpose();
      }
    }
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, M_);
    w2_ = es.eigenvalues();
    V_ = es.eigenvectors();
    Eigen::Index bending = 0;
    V_.row(2).cwiseAbs().maxCoeff(&bending);  // the Ritz mode made mostly of psi_1
    bending_ = bending;
  }

  /// The first bending frequency, rigid modes in the basis (the FE run's full basis).
  double bending_omega() const { return std::sqrt(w2_[bending_]); }

  /// Elastic y(+L/2, t) from rest in the shape a psi_1(x) / psi_1(L/2): the rigid parts of
  /// the Ritz vector dropped, as the run reports deflections from the mean axes.
  std::vector<double> forward_deflection(double a, double beta, bool mass_rate,
                                         const std::vector<double>& times) const {
    const Eigen::Index n = M_.rows();
    Eigen::VectorXd c0 = Eigen::VectorXd::Zero(n), at_fwd = Eigen::VectorXd::Zero(n);
    c0[2] = a / modes_.psi(1, L / 2);
    for (Eigen::Index j = 2; j < n; ++j) at_fwd[j] = modes_.psi(static_cast<int>(j - 1), L / 2);
    const Eigen::VectorXd eta0 = V_.transpose() * (M_ * c0);
    const Eigen::VectorXd shape_at_fwd = V_.transpose() * at_fwd;
    std::vector<double> y;
    y.reserve(times.size());
    for (double t : times) {
      double sum = 0.0;
      for (Eigen::Index i = 0; i < n; ++i)
        if (std::abs(eta0[i]) > 1e-14 * std::abs(c0[2]))
          sum += shape_at_fwd[i] * eta0[i] * free_oscillation(w2_[i], beta, t, mass_rate);
      y.push_back(sum);
    }
    return y;
  }

 private:
  series::FreeFreeBeamModes modes_;
  Eigen::MatrixXd M_, V_;
  Eigen::VectorXd w2_;
  Eigen::Index bending_ = 0;
};

// The quasi-static axial force of the uniform body (docs Sec. 3): the part aft of x
// accelerates with T/M, so P_s = F_a + T (x + L/2) / L, F_a at the nozzle and F_f at the closure.
std::function<double(double)> quasi_static_force(const RunCase& s) {
  return [s](double x) { return s.F_a() + s.thrust() * (x + L / 2) / L; };
}

double max_abs_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double e = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) e = std::max(e, std::abs(a[k] - b[k]));
  return e;
}

}  // namespace

// mesh.mass = "lumped": the row-sum lumped bar is the lumped chain, whose first free-free
// mode has omega = (2c/h) sin(kh/2), k = pi/L (docs Sec. 1): at 10 elements 0.41 % below
// c pi / L and 0.82 % below the consistent bar's (2c/h) sin(kh/2) sqrt(3/(2 + cos kh)).
// The frequency of the first axial modal coordinate after the step load, from its 42 maxima
// and minima in burn-corrected time, matches the closed form carried through the
// trapezoidal rule's frequency map within 2e-6 (measured 4e-8); the consistent run matches
// its own closed form as closely and lies 0.82 % above the lumped one.
TEST(TransientOptions, LumpedMassBarRingsAtTheLumpedChainFrequency) {
  RunCase s;
  s.elements = 10;
  s.dt = 2e-6;
  s.t_end = 0.03;
  const double c = std::sqrt(E * A_C / s.m0), h = L / s.elements, kh = pi / s.elements;
  const double lumped = 2.0 * c / h * std::sin(kh / 2);
  const double consistent = lumped * std::sqrt(3.0 / (2.0 + std::cos(kh)));
  ASSERT_GT(consistent / lumped - 1.0, 8e-3);

  for (fem::MassScheme scheme : {fem::MassScheme::lumped, fem::MassScheme::consistent}) {
    s.mass = scheme;
    const double expected = scheme == fem::MassScheme::lumped ? lumped : consistent;
    const History r = run(s);
    const std::vector<double> ext = extremes(r.t, r.q_axial);
    ASSERT_GE(ext.size(), 40u);
    const double measured = omega_from_half_periods(ext, s.beta());
    EXPECT_NEAR(measured / trapezoidal(expected, s.dt), 1.0, 2e-6) << "mass scheme " << static_cast<int>(scheme);
  }

  // The frozen-time modes of the same lumped body (what `vmbeam modes` reports) agree.
  s.mass = fem::MassScheme::lumped;
  const fem::Body body(fem::make_mesh({{L, s.elements, 1.0}}), {{E, A_C, s.I, 0.0}},
                       {std::make_shared<fem::UniformGrain>(s.m0, s.burn_rate)}, {});
  const auto modes = dyn::frozen_modes(body, s.mass, quadrature_points, 0.0, {}, {}, 1);
  EXPECT_NEAR(modes.axial.flexible[0].omega / lumped, 1.0, 1e-10);
}

// model.axial_force = "quasi-static" on meshes/paper.toml's body (I = 92.79): the bending
// stiffness is K_EI + K_G(P_s) with P_s constant in time, so every lateral mode follows the
// burning free oscillation (5.22) exactly. The run from the first unstressed mode
// (y(+L/2) = 0.1) is checked against the Ritz solution under the closed-form P_s:
//  - the first bending frequency from the 11 zero crossings of y(+L/2), against the same
//    estimate on the Ritz history within 1e-5 (measured 7e-7) and against the Ritz
//    frequency 1133.594 rad/s within 1e-4 (measured 7e-6); unstressed it is 1125.498, 0.72 %
//    lower, and a P_s of the wrong sign gives 1117.4;
//  - the whole history of y(+L/2), within 5e-4 of the amplitude (measured 4.5e-5). The
//    default dynamic force, oscillating about P_s at the axial frequencies, drives the
//    parametric side bands of (5.10)-(5.11) and misses it by 2.7e-3 (asserted > 2e-3).
TEST(TransientOptions, QuasiStaticForceGivesTheFrozenPrestressedBending) {
  RunCase s;
  s.lateral.dynamic = false;
  s.lateral_amplitude = 0.1;
  s.dt = 2.5e-6;
  s.t_end = 0.03;
  const RitzBeam ritz(E * s.I, s.m0, quasi_static_force(s));
  const RitzBeam unstressed(E * s.I, s.m0, [](double) { return 0.0; });
  EXPECT_NEAR(ritz.bending_omega(), 1133.594, 1e-3);  // the README's 1133.6
  ASSERT_GT(ritz.bending_omega() / unstressed.bending_omega() - 1.0, 7e-3);

  const History r = run(s);
  const std::vector<double> ref = ritz.forward_deflection(s.lateral_amplitude, s.beta(), false, r.t);
  const std::vector<double> zc = zero_crossings(r.t, r.y_fwd);
  ASSERT_GE(zc.size(), 9u);
  const double measured = omega_from_half_periods(zc, s.beta());
  EXPECT_NEAR(measured / omega_from_half_periods(zero_crossings(r.t, ref), s.beta()), 1.0, 1e-5);
  EXPECT_NEAR(measured / ritz.bending_omega(), 1.0, 1e-4);
  EXPECT_LT(max_abs_difference(r.y_fwd, ref), 5e-4 * s.lateral_amplitude);

  s.lateral.dynamic = true;
  const History d = run(s);
  EXPECT_GT(max_abs_difference(d.y_fwd, ref), 2e-3 * s.lateral_amplitude);
}

// model.pressure_tension = "effective" at I = 10.48: the bending sees P - p A_F, for the
// uniform body -T (L/2 - x)/L, the compression of the inertial relief (docs Sec. 3); the
// Ritz frequency is 358.503 rad/s against 401.545 with the wall force (README, Physics
// notes). The first bending frequency from the 7 zero crossings of y(+L/2) over 0.06 s is
// compared with the same estimate on the Ritz history (which carries the statically
// unstable pseudo-mode, omega^2 < 0): with the quasi-static force within 1e-5 (measured
// 5e-7), with the dynamic force (the default) within 1e-4 (measured 2.8e-5: its
// oscillation about P_s shifts the mean frequency at second order). The quasi-static
// history matches the Ritz one within 5e-4 of the amplitude (measured 1.4e-4, the higher
// modes' trapezoidal phase lag). The wall runs match the wall reference as closely and lie
// 12 % above the effective frequency.
TEST(TransientOptions, EffectiveTensionBendsAtTheEffectivePrestress) {
  RunCase s;
  s.I = 10.48;
  s.lateral_amplitude = 0.1;
  s.dt = 5e-6;
  s.t_end = 0.06;
  const auto P_s = quasi_static_force(s);
  const double pA = s.p * A_F;
  const RitzBeam effective(E * s.I, s.m0, [&](double x) { return P_s(x) - pA; });
  const RitzBeam wall(E * s.I, s.m0, P_s);
  EXPECT_NEAR(effective.bending_omega(), 358.503, 1e-3);
  EXPECT_NEAR(wall.bending_omega(), 401.545, 1e-3);

  for (bool effective_tension : {true, false}) {
    const RitzBeam& ritz = effective_tension ? effective : wall;
    for (bool dynamic : {true, false}) {
      s.lateral = {dynamic, effective_tension};
      const History r = run(s);
      const std::vector<double> ref = ritz.forward_deflection(s.lateral_amplitude, s.beta(), false, r.t);
      const std::vector<double> zc = zero_crossings(r.t, r.y_fwd);
      ASSERT_GE(zc.size(), 6u);
      const double measured = omega_from_half_periods(zc, s.beta());
      const double reference = omega_from_half_periods(zero_crossings(r.t, ref), s.beta());
      EXPECT_NEAR(measured / reference, 1.0, dynamic ? 1e-4 : 1e-5)
          << "effective " << effective_tension << ", dynamic " << dynamic;
      if (!dynamic) {
        EXPECT_LT(max_abs_difference(r.y_fwd, ref), 5e-4 * s.lateral_amplitude);
      }
      if (!effective_tension) {
        EXPECT_GT(std::abs(measured / effective.bending_omega() - 1.0), 0.1);
      }
    }
  }
}

// The centrifugal part of model.pipe_flow: the gas's term m_F v^2 y'' acts as a compression
// m_F v^2 = Mdot(x)^2 / (rho A_F), with Mdot(x) = r (L/2 - x) from continuity (4.1, 4.4) and
// rho = p/(R T) (4.5) (docs Sec. 4). To make it measurable the grain burns at twice the
// paper's rate (r = 0.008 lb s/in^2, nozzle Mach 0.34, still inside the 0.4 of Sec. 4.1) and
// I = 10.48: the Ritz frequency under P_s - m_F v^2 is 399.038 rad/s, 0.63 % below the
// 401.545 without the term. As in the effective-tension test, the runs with the
// quasi-static and the dynamic force match the zero-crossing estimate on the Ritz history
// within 1e-5 (measured 7e-7) and 1e-4 (measured 5e-6), the quasi-static history within
// 5e-4 of the amplitude (measured 1.6e-4); without the option the runs match the reference
// without the term and lie 0.63 % above the pipe-flow frequency.
TEST(TransientOptions, PipeFlowCompressionLowersTheBendingFrequency) {
  RunCase s;
  s.I = 10.48;
  s.burn_rate = 0.008;
  s.lateral_amplitude = 0.1;
  s.dt = 5e-6;
  s.t_end = 0.06;
  const double rho = fluid::density(fluid::GasProperties{}, s.p);
  const double mach = s.burn_rate * L / (rho * A_F) / fluid::sound_speed(fluid::GasProperties{});
  ASSERT_LT(mach, 0.4);  // inside the paper's validity limit (Sec. 4.1)
  const auto P_s = quasi_static_force(s);
  const RitzBeam pipe(E * s.I, s.m0, [&](double x) {
    const double Mdot = s.burn_rate * (L / 2 - x);
    return P_s(x) - Mdot * Mdot / (rho * A_F);
  });
  const RitzBeam plain(E * s.I, s.m0, P_s);
  EXPECT_NEAR(pipe.bending_omega(), 399.038, 1e-3);
  ASSERT_GT(plain.bending_omega() / pipe.bending_omega() - 1.0, 6e-3);

  for (bool pipe_flow : {true, false}) {
    const RitzBeam& ritz = pipe_flow ? pipe : plain;
    for (bool dynamic : {true, false}) {
      s.pipe_flow = pipe_flow;
      s.lateral.dynamic = dynamic;
      const History r = run(s);
      const std::vector<double> ref = ritz.forward_deflection(s.lateral_amplitude, s.beta(), false, r.t);
      const std::vector<double> zc = zero_crossings(r.t, r.y_fwd);
      ASSERT_GE(zc.size(), 6u);
      const double measured = omega_from_half_periods(zc, s.beta());
      const double reference = omega_from_half_periods(zero_crossings(r.t, ref), s.beta());
      EXPECT_NEAR(measured / reference, 1.0, dynamic ? 1e-4 : 1e-5)
          << "pipe flow " << pipe_flow << ", dynamic " << dynamic;
      if (!dynamic) {
        EXPECT_LT(max_abs_difference(r.y_fwd, ref), 5e-4 * s.lateral_amplitude);
      }
      if (!pipe_flow) {
        EXPECT_GT(measured / pipe.bending_omega() - 1.0, 5e-3);
      }
    }
  }
}

// model.mass_rate_term: the inertia d(m u_t)/dt (3.13, 3.25) turns each modal equation of
// the uniformly burning body into (1 - beta t) q'' - beta q' + w^2 q = U, solved by Bessel
// functions of order 0 (docs Sec. 5), whose oscillation grows as (1 - beta t)^(-1/4) where
// the paper's (5.22) decays as (1 - beta t)^(1/4). With a fast burn (beta = 5/s, the mass
// falls to 0.6 m0 by t = 0.08 s) the two differ by 29 % of the oscillation at the end:
//  - axial: the first modal coordinate after the step load (its frequency and load from the
//    closed forms of docs Sec. 1), within 1e-2 of its static value (measured 4.0e-3, the
//    trapezoidal rule's phase lag int omega^3 dt^2 / 12 = 3.6e-3 rad);
//  - lateral, quasi-static force (K constant in time): y(+L/2) from the first bending mode
//    within 1e-3 of the amplitude of the Ritz solution with the order-0 functions (measured
//    2.7e-4).
// Without the term both fields match the paper's order-1 solution as closely, and each run
// misses the other solution by 0.25.
TEST(TransientOptions, MassRateTermFollowsTheOrderZeroBesselSolution) {
  RunCase s;
  s.elements = 20;
  s.burn_rate = 0.055;  // beta = 5 / s
  s.lateral.dynamic = false;
  s.lateral_amplitude = 0.1;
  s.dt = 2e-6;
  s.t_end = 0.08;
  s.output_every = 10;  // 4000 samples, 13 per axial period: the references cost more than the run
  const double beta = s.beta();

  // The closed forms, checked against classical RK4 (Kutta 1901) at a step of 1e-7 s.
  const int N = s.elements;
  const double kh = pi / N;
  const double kappa = 2.0 * E * A_C * N * N / L * std::pow(std::sin(kh / 2), 2);  // phi' K phi
  const double mu = s.m0 * L / 2 * (2.0 + std::cos(kh)) / 3.0;                        // phi' M0 phi
  const double w2 = kappa / mu;
  {
    double q = 1.0, v = 0.0, t = 0.0;
    const double h = 1e-7;
    auto acc = [&](double tt, double qq, double vv) { return (beta * vv - w2 * qq) / (1.0 - beta * tt); };
    while (t < s.t_end - 0.5 * h) {
      const double k1q = v, k1v = acc(t, q, v);
      const double k2q = v + 0.5 * h * k1v, k2v = acc(t + 0.5 * h, q + 0.5 * h * k1q, v + 0.5 * h * k1v);
      const double k3q = v + 0.5 * h * k2v, k3v = acc(t + 0.5 * h, q + 0.5 * h * k2q, v + 0.5 * h * k2v);
      const double k4q = v + h * k3v, k4v = acc(t + h, q + h * k3q, v + h * k3v);
      q += h / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
      v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
      t += h;
    }
    ASSERT_NEAR(q, free_oscillation(w2, beta, t, true), 1e-8);
  }
  // The end forces load cos(pi (x + L/2)/L) by its end values -1 (forward) and +1 (aft);
  // the inertial relief is orthogonal to it.
  const double q_static = -(s.F_f() + s.F_a()) / kappa;
  const RitzBeam ritz(E * s.I, s.m0, quasi_static_force(s));

  for (bool mass_rate : {true, false}) {
    s.mass_rate = mass_rate;
    const History r = run(s);
    double axial_error = 0.0, axial_other = 0.0;
    for (std::size_t k = 0; k < r.t.size(); ++k) {
      const double q = r.q_axial[k] / q_static;
      axial_error = std::max(axial_error, std::abs(q - (1.0 - free_oscillation(w2, beta, r.t[k], mass_rate))));
      axial_other = std::max(axial_other, std::abs(q - (1.0 - free_oscillation(w2, beta, r.t[k], !mass_rate))));
    }
    EXPECT_LT(axial_error, 1e-2) << "mass rate " << mass_rate;
    EXPECT_GT(axial_other, 0.2) << "mass rate " << mass_rate;

    const std::vector<double> ref = ritz.forward_deflection(s.lateral_amplitude, beta, mass_rate, r.t);
    const std::vector<double> other = ritz.forward_deflection(s.lateral_amplitude, beta, !mass_rate, r.t);
    EXPECT_LT(max_abs_difference(r.y_fwd, ref), 1e-3 * s.lateral_amplitude) << "mass rate " << mass_rate;
    EXPECT_GT(max_abs_difference(r.y_fwd, other), 0.2 * s.lateral_amplitude) << "mass rate " << mass_rate;
  }
}

// model.pipe_flow divides by the gas density rho = p / (R T) (4.5): with an ignition ramp the
// pressure is 0 at t = 0 while the grain already burns, and m_F v^2 = Mdot^2 / (rho A_F) has
// no value. The run is refused with a typed error naming the chamber pressure, not left to
// fill K with NaN and stop as a diverging solution ("reduce solver.dt").
TEST(TransientOptions, PipeFlowRefusesGasFlowWithoutDensity) {
  const fem::Body body(fem::make_mesh({{L, 10, 1.0}}), {{E, A_C, 10.48, 0.0}},
                       {std::make_shared<fem::UniformGrain>(0.011, 0.004)}, {});
  fluid::FlowModel flow;
  flow.pressure =
      std::make_shared<fluid::RampedPressure>(std::make_shared<fluid::ConstantPressure>(2000.0), 1e-3);
  flow.nozzle = {A_F, A_T};
  flow.distributed.pipe_flow = true;
  const dyn::RocketLoads loads(body, flow);
  dyn::AxialSystem axial(body, fem::MassScheme::consistent, quadrature_points, loads, false);
  dyn::LateralSystem lateral(body, fem::MassScheme::consistent, quadrature_points, loads, {}, false);
  dyn::TransientOptions opt;
  opt.step.dt = 1e-5;
  opt.t_end = 2e-3;
  try {
    dyn::run_transient(axial, lateral, Eigen::VectorXd::Zero(lateral.size()), opt,
                       [](const dyn::TransientView&) {});
    ADD_FAILURE() << "no error";
  } catch (const numerics::ParameterError& e) {
    EXPECT_EQ(e.parameter(), "chamber_pressure");
    EXPECT_EQ(e.value(), "0");
  }
}

// Where no gas moves the pipe-flow term is zero whatever the density: after burnout and a
// tail-off to zero pressure the body carries no axial force at all (|P| <= 1e-9 F_f at every
// Gauss point, exact value 0), where 0/0 used to put NaN into K.
TEST(TransientOptions, PipeFlowTermVanishesWhereNoGasFlows) {
  const double case_mass = 0.011, propellant = 1e-5;  // burns out at 2 ms at 1.25 x the paper's rate
  const fem::Body body(fem::make_mesh({{L, 10, 1.0}}), {{E, A_C, 10.48, case_mass}},
                       {std::make_shared<fem::UniformGrain>(propellant, propellant / 2e-3)}, {});
  fluid::FlowModel flow;
  flow.pressure =
      std::make_shared<fluid::RampedPressure>(std::make_shared<fluid::ConstantPressure>(2000.0), 0.0, 2e-3, 3e-3);
  flow.nozzle = {A_F, A_T};
  flow.distributed.pipe_flow = true;
  const dyn::RocketLoads loads(body, flow);
  const dyn::LateralForceModel quasi_static{false, false};
  dyn::AxialSystem axial(body, fem::MassScheme::consistent, quadrature_points, loads, false);
  dyn::LateralSystem lateral(body, fem::MassScheme::consistent, quadrature_points, loads, quasi_static, false);
  dyn::TransientOptions opt;
  opt.step.dt = 1e-5;
  opt.t_end = 4e-3;
  opt.lateral = quasi_static;
  double P_last = -1.0;
  dyn::run_transient(axial, lateral, Eigen::VectorXd::Zero(lateral.size()), opt, [&](const dyn::TransientView& v) {
    P_last = 0.0;
    for (double P : v.lateral->tension()) P_last = std::max(P_last, std::abs(P));
  });
  EXPECT_LE(P_last, 1e-9 * 2000.0 * A_F);
}
