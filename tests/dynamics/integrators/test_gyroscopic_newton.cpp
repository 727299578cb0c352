// Non-symmetric (gyroscopic) systems through the LU backends, and Newton's iteration for
// state-dependent systems inside the generalized-alpha step.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <vector>

#include "dynamics/integrators/generalized_alpha.h"

namespace vmbeam::dyn::test {
namespace {

SparseMatrix full_pattern(const Eigen::MatrixXd& A) {
  std::vector<Eigen::Triplet<double>> t;
  for (int j = 0; j < A.cols(); ++j)
    for (int i = 0; i < A.rows(); ++i) t.emplace_back(i, j, A(i, j));  // zeros kept
  SparseMatrix S(A.rows(), A.cols());
  S.setFromTriplets(t.begin(), t.end());
  S.makeCompressed();
  return S;
}

// M a + G v + K u = f, constant, with a skew G (gyroscopic), declared non-symmetric.
class GyroscopicSystem final : public SecondOrderSystem {
 public:
  GyroscopicSystem(const Eigen::MatrixXd& M, const Eigen::MatrixXd& G, const Eigen::MatrixXd& K,
                   const Eigen::VectorXd& f, bool declared_symmetric = false)
      : M_(full_pattern(M)), C_(full_pattern(G)), K_(full_pattern(K)), f_(f), symmetric_(declared_symmetric) {}
  Eigen::Index size() const override { return f_.size(); }
  void update(double) override {}
  const SparseMatrix& mass() const override { return M_; }
  const SparseMatrix& damping() const override { return C_; }
  const SparseMatrix& stiffness() const override { return K_; }
  const Eigen::VectorXd& force() const override { return f_; }
  double highest_frequency() const override { return 20.0; }
  bool symmetric() const override { return symmetric_; }

 private:
  SparseMatrix M_, C_, K_;
  Eigen::VectorXd f_;
  bool symmetric_;
};

// The case: M = I, K = diag(100, 400), G = [[0, 30], [-30, 0]].
struct SkewCase {
  Eigen::MatrixXd M = Eigen::MatrixXd::Identity(2, 2);
  Eigen::MatrixXd K = Eigen::Vector2d(100.0, 400.0).asDiagonal();
  Eigen::MatrixXd G = (Eigen::MatrixXd(2, 2) << 0.0, 30.0, -30.0, 0.0).finished();
};

// Exact solution of M a + G v + K u = f (constant f) from (u0, v0): u = u_s + w with the
// static u_s = K^-1 f (G u_s' = 0) and z = (w, w') = exp(A t) z0, A = [0 I; -M^-1 K -M^-1 G],
// through the eigen-decomposition of A (distinct eigenvalues +-i w1, +-i w2 here).
struct ExactSolution {
  Eigen::VectorXd u_s;
  Eigen::MatrixXcd V, V_inv;
  Eigen::VectorXcd lambda, z0;
  ExactSolution(const SkewCase& c, const Eigen::VectorXd& f, const Eigen::VectorXd& u0,
                const Eigen::VectorXd& v0) {
    const int n = static_cast<int>(f.size());
    u_s = c.K.lu().solve(f);
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
    A.topRightCorner(n, n).setIdentity();
    A.bottomLeftCorner(n, n) = -c.M.lu().solve(c.K);
    A.bottomRightCorner(n, n) = -c.M.lu().solve(c.G);
    Eigen::EigenSolver<Eigen::MatrixXd> es(A);
    V = es.eigenvectors();
    lambda = es.eigenvalues();
    V_inv = V.inverse();
    Eigen::VectorXd z(2 * n);
    z << u0 - u_s, v0;
    z0 = V_inv * z.cast<std::complex<double>>();
  }
  Eigen::VectorXd state(double t) const {
    Eigen::VectorXcd e = z0;
    for (int k = 0; k < e.size(); ++k) e[k] *= std::exp(lambda[k] * t);
    Eigen::VectorXd z = (V * e).real();
    z.head(u_s.size()) += u_s;
    return z;
  }
};

// Newmark average acceleration on the skew case against the exact solution: second order
// (observed order within 0.05 of 2 over two halvings), the error within the phase error, and the equation of motion satisfied
// at each step to round-off (relative residual < 1e-12; it was 0.245 with the Cholesky solve).
TEST(IntegratorsGyroscopic, SkewDampingMatchesTheExactSolution) {
  const SkewCase c;
  const Eigen::VectorXd f = Eigen::Vector2d(1.0, 0.0);
  const Eigen::VectorXd u0 = Eigen::Vector2d::Zero(), v0 = Eigen::Vector2d::Zero();
  const ExactSolution exact(c, f, u0, v0);
  const double t_end = 1.0;
  std::vector<double> errors;
  for (int steps : {400, 800, 1600}) {
    GyroscopicSystem sys(c.M, c.G, c.K, f);
    GeneralizedAlpha newmark(sys, AlphaCoefficients::newmark());
    newmark.initialize(0.0, u0, v0);
    const double dt = t_end / steps;
    double t = 0.0;
    for (int k = 0; k < steps; ++k) {
      newmark.step(t, dt);
      const Eigen::VectorXd r = c.M * newmark.a() + c.G * newmark.v() + c.K * newmark.u() - f;
      ASSERT_LT(r.norm() / f.norm(), 1e-12) << "step " << k;
    }
    EXPECT_EQ(newmark.solver_stats().backend, SolverBackend::banded_lu);
    Eigen::VectorXd z(4);
    z << newmark.u(), newmark.v();
    errors.push_back((z - exact.state(t)).norm() / exact.state(t).norm());
  }
  for (std::size_t i = 1; i < errors.size(); ++i) {
    EXPECT_NEAR(std::log2(errors[i - 1] / errors[i]), 2.0, 0.05) << errors[i - 1] << " " << errors[i];
  }
  // The scheme's phase error bounds the error: the faster mode, w^4 - 1400 w^2 + 40000 = 0,
  // w1 = 37.0 rad/s, lags by (w1 dt)^2 / 12 w1 t = 1.6e-3 rad at dt = 1/1600 (Hughes 2000,
  // Sec. 9.3, the trapezoidal rule's period error).
  EXPECT_LT(errors.back(), 1.6e-3);
}

// The first 10 steps of the experiment: the LU backends agree with a dense LU solve of
// each step's effective system to round-off (1e-14 relative); declared symmetric, the same
// system is refused instead of being solved wrongly.
TEST(IntegratorsGyroscopic, EveryStepIsTheDenseLuSolve) {
  const SkewCase c;
  const Eigen::VectorXd f = Eigen::Vector2d(1.0, 0.0);
  const double dt = 0.01, beta = 0.25, gamma = 0.5;
  const Eigen::MatrixXd S = c.M + gamma * dt * c.G + beta * dt * dt * c.K;
  for (SolverBackend backend : {SolverBackend::automatic, SolverBackend::klu}) {
    GyroscopicSystem sys(c.M, c.G, c.K, f);
    IntegratorOptions o;
    o.solver.backend = backend;
    GeneralizedAlpha newmark(sys, AlphaCoefficients::newmark(), o);
    newmark.initialize(0.0, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
    Eigen::VectorXd u = Eigen::Vector2d::Zero(), v = u, a = c.M.lu().solve(f);
    double t = 0.0;
    for (int k = 0; k < 10; ++k) {
      const Eigen::VectorXd us = u + dt * v + (0.5 - beta) * dt * dt * a;
      const Eigen::VectorXd vs = v + (1.0 - gamma) * dt * a;
      a = S.partialPivLu().solve(f - c.G * vs - c.K * us);
      u = us + beta * dt * dt * a;
      v = vs + gamma * dt * a;
      newmark.step(t, dt);
      EXPECT_LT((newmark.a() - a).norm() / a.norm(), 1e-14) << backend_name(backend) << " step " << k;
      EXPECT_LT((newmark.u() - u).norm() / u.norm(), 1e-14) << backend_name(backend) << " step " << k;
    }
  }
  GyroscopicSystem declared_symmetric(c.M, c.G, c.K, f, true);
  GeneralizedAlpha refused(declared_symmetric, AlphaCoefficients::newmark());
  refused.initialize(0.0, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());  // S = M here
  double t = 0.0;
  EXPECT_THROW(refused.step(t, dt), NonSymmetricMatrixError);
}

// Gyroscopic forces do no work, and average-acceleration Newmark (the trapezoidal rule)
// conserves 1/2 v'Mv + 1/2 u'Ku exactly for M a + G v + K u = 0 with G skew: the energy change
// of a step is -(dt/4) (v_n + v_{n+1})' G (v_n + v_{n+1}) = 0 (Hughes 2000, Sec. 9.1.3's
// energy argument with a skew C). 10,000 steps keep it to 1e-12 relative.
TEST(IntegratorsGyroscopic, AverageAccelerationConservesEnergy) {
  Eigen::MatrixXd M(3, 3), K(3, 3), G = Eigen::MatrixXd::Zero(3, 3);
  M << 2.0, 0.5, 0.0, 0.5, 1.0, 0.2, 0.0, 0.2, 1.5;
  K << 300.0, -100.0, 0.0, -100.0, 250.0, -50.0, 0.0, -50.0, 150.0;
  G(0, 1) = 40.0, G(1, 0) = -40.0, G(1, 2) = -25.0, G(2, 1) = 25.0, G(0, 2) = 10.0, G(2, 0) = -10.0;
  GyroscopicSystem sys(M, G, K, Eigen::VectorXd::Zero(3));
  GeneralizedAlpha newmark(sys, AlphaCoefficients::newmark());
  const Eigen::Vector3d u0(0.1, -0.05, 0.02), v0(0.0, 1.0, -0.5);
  newmark.initialize(0.0, u0, v0);
  auto energy = [&] {
    return 0.5 * newmark.v().dot(M * newmark.v()) + 0.5 * newmark.u().dot(K * newmark.u());
  };
  const double E0 = energy();
  double t = 0.0, worst = 0.0;
  for (int k = 0; k < 10000; ++k) {
    newmark.step(t, 2e-3);
    worst = std::max(worst, std::abs(energy() - E0) / E0);
  }
  EXPECT_LT(worst, 1e-12);
  // The motion is not trivial: the gyroscopic coupling moved energy between the unknowns.
  EXPECT_GT(std::abs(newmark.u()[2]), 1e-3);
}

// Two masses on cubic springs, ground - 1 - 2: s(d) = k d + k3 d^3, g(u) = [s(u1) - s(u2 - u1),
// s(u2 - u1)] + c v, K_T = dg/du, C_T = c I; M(t) = (1 - beta t) I, f = [0, F].
class CubicChain final : public StateDependentSystem {
 public:
  CubicChain(double k, double k3, double c, double F) : k_(k), k3_(k3), c_(c), F_(F) {
    const Eigen::MatrixXd ones = Eigen::MatrixXd::Ones(2, 2);
    M_ = full_pattern(ones);
    C_ = full_pattern(ones);
    K_ = full_pattern(ones);
    f_.setZero(2);
    g_.setZero(2);
    u_.setZero(2);
    v_.setZero(2);
    update(0.0, u_, v_);
  }
  Eigen::Index size() const override { return 2; }
  void update(double t) override { update(t, u_, v_); }
  void update(double t, const Eigen::VectorXd& u, const Eigen::VectorXd& v) override {
    u_ = u;
    v_ = v;
    const double mass = 1.0 - 0.1 * t;
    const double d = u[1] - u[0];
    const double s1 = k_ * u[0] + k3_ * u[0] * u[0] * u[0], ds1 = k_ + 3.0 * k3_ * u[0] * u[0];
    const double s2 = k_ * d + k3_ * d * d * d, ds2 = k_ + 3.0 * k3_ * d * d;
    set(M_, mass, 0.0, 0.0, mass);
    set(C_, c_, 0.0, 0.0, c_);
    set(K_, ds1 + ds2, -ds2, -ds2, ds2);
    g_ << s1 - s2 + c_ * v[0], s2 + c_ * v[1];
    f_ << 0.0, F_;
    ++updates_;
  }
  const Eigen::VectorXd& internal_force() const override { return g_; }
  const SparseMatrix& mass() const override { return M_; }
  const SparseMatrix& damping() const override { return C_; }
  const SparseMatrix& stiffness() const override { return K_; }
  const Eigen::VectorXd& force() const override { return f_; }
  double highest_frequency() const override { return 100.0; }
  long updates() const { return updates_; }

 private:
  static void set(SparseMatrix& A, double a00, double a10, double a01, double a11) {
    double* x = A.valuePtr();  // column-major full pattern: (0,0), (1,0), (0,1), (1,1)
    x[0] = a00, x[1] = a10, x[2] = a01, x[3] = a11;
  }
  double k_, k3_, c_, F_;
  SparseMatrix M_, C_, K_;
  Eigen::VectorXd f_, g_, u_, v_;
  long updates_ = 0;
};

// Newton's iteration converges quadratically: each residual is about the square of the one
// before (Dennis & Schnabel 1996, Thm. 5.2.1), so the observed order
// log(r_{k+1}/r_k) / log(r_k/r_{k-1}) is at least 1.8 wherever r_{k+1} is above round-off.
TEST(IntegratorsNewton, ConvergesQuadratically) {
  CubicChain chain(100.0, 5e4, 0.5, 40.0);
  GeneralizedAlpha integ(chain, AlphaCoefficients::generalized_alpha(0.8));
  integ.initialize(0.0, Eigen::Vector2d(0.05, 0.12), Eigen::Vector2d(1.0, -2.0));
  double t = 0.0;
  int checked = 0;
  for (int k = 0; k < 20; ++k) {
    integ.step(t, 0.02);  // large: the cubic term changes K_T several-fold within a step
    const auto r = integ.newton_residuals();
    ASSERT_GE(r.size(), 2u);
    EXPECT_LE(r.back(), integ.options().newton.tolerance);
    for (std::size_t i = 1; i + 1 < r.size(); ++i) {
      if (r[i + 1] < 1e-14 || r[i] > 1e-2) continue;  // at round-off, or not yet near
      EXPECT_GE(std::log(r[i + 1] / r[i]) / std::log(r[i] / r[i - 1]), 1.8)
          << "step " << k << " iterate " << i << ": " << r[i - 1] << " " << r[i] << " " << r[i + 1];
      ++checked;
    }
  }
  EXPECT_GE(checked, 10);
  EXPECT_GT(integ.solver_stats().newton_iterations, 40);
  // The converged state satisfies the equation of motion at the new time.
  const Eigen::Vector2d a = integ.a();
  chain.update(t, integ.u(), integ.v());
  const Eigen::VectorXd r = chain.force() - Eigen::MatrixXd(chain.mass()) * a - chain.internal_force();
  EXPECT_LT(r.norm() / chain.internal_force().norm(), 1e-9);
}

// A step that does not converge within the limit is an error naming the time it was to reach.
TEST(IntegratorsNewton, NonConvergenceNamesTheTime) {
  CubicChain chain(100.0, 5e4, 0.5, 40.0);
  IntegratorOptions o;
  o.newton.max_iterations = 2;
  GeneralizedAlpha integ(chain, AlphaCoefficients::newmark(), o);
  integ.initialize(0.0, Eigen::Vector2d(0.05, 0.12), Eigen::Vector2d(1.0, -2.0));
  double t = 0.0;
  try {
    integ.step(t, 0.02);
    ADD_FAILURE() << "two Newton iterations were enough";
  } catch (const NewtonConvergenceError& e) {
    EXPECT_DOUBLE_EQ(e.time(), 0.02);
    EXPECT_EQ(e.iterations(), 2);
    EXPECT_GT(e.residual(), o.newton.tolerance);
  }
}

}  // namespace
}  // namespace vmbeam::dyn::test
