// The symmetric effective solver refuses a skew or non-symmetric matrix instead of solving a
// different system (its Cholesky factor reads one triangle only).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <string>
#include <vector>

#include "dynamics/integrators/effective_solver.h"
#include "dynamics/integrators/generalized_alpha.h"

namespace vmbeam::dyn::test {
namespace {

// A constant n x n system with dense M, C, K stored on the full pattern, and a constant load.
class DenseSystem final : public SecondOrderSystem {
 public:
  DenseSystem(const Eigen::MatrixXd& M, const Eigen::MatrixXd& C, const Eigen::MatrixXd& K,
              const Eigen::VectorXd& f)
      : M_(full_pattern(M)), C_(full_pattern(C)), K_(full_pattern(K)), f_(f) {}
  Eigen::Index size() const override { return f_.size(); }
  void update(double) override {}
  const SparseMatrix& mass() const override { return M_; }
  const SparseMatrix& damping() const override { return C_; }
  const SparseMatrix& stiffness() const override { return K_; }
  const Eigen::VectorXd& force() const override { return f_; }
  double highest_frequency() const override { return 1e3; }

 private:
  static SparseMatrix full_pattern(const Eigen::MatrixXd& A) {
    std::vector<Eigen::Triplet<double>> t;
    for (int j = 0; j < A.cols(); ++j)
      for (int i = 0; i < A.rows(); ++i) t.emplace_back(i, j, A(i, j));  // zeros kept
    SparseMatrix S(A.rows(), A.cols());
    S.setFromTriplets(t.begin(), t.end());
    S.makeCompressed();
    return S;
  }
  SparseMatrix M_, C_, K_;
  Eigen::VectorXd f_;
};

// Newmark (1959), average acceleration, on dense matrices with a general LU solve: an
// independent implementation of the recursion GeneralizedAlpha runs with alpha_m = alpha_f = 0.
struct DenseNewmark {
  Eigen::MatrixXd M, C, K;
  Eigen::VectorXd f, u, v, a;
  void start() {
    u.setZero(f.size());
    v.setZero(f.size());
    a = M.partialPivLu().solve(f - C * v - K * u);
  }
  void step(double dt) {
    const double beta = 0.25, gamma = 0.5;
    const Eigen::VectorXd u_p = u + dt * v + (0.5 - beta) * dt * dt * a;
    const Eigen::VectorXd v_p = v + (1.0 - gamma) * dt * a;
    const Eigen::MatrixXd S = M + gamma * dt * C + beta * dt * dt * K;
    a = S.partialPivLu().solve(f - C * v_p - K * u_p);
    u = u_p + beta * dt * dt * a;
    v = v_p + gamma * dt * a;
  }
};

// The 2-dof case: M = I, K = diag(100, 400), a skew (gyroscopic) C = [[0, 30], [-30, 0]].
// Solved with the Cholesky factor of the upper triangle, 10 Newmark steps left an equation
// residual of 0.245 of the load; it must be refused at the first step that forms S.
TEST(IntegratorsSymmetryCheck, SkewDampingIsRefusedNamingC) {
  Eigen::MatrixXd M = Eigen::MatrixXd::Identity(2, 2), K(2, 2), C(2, 2);
  K << 100.0, 0.0, 0.0, 400.0;
  C << 0.0, 30.0, -30.0, 0.0;
  DenseSystem system(M, C, K, Eigen::Vector2d(1.0, 0.0));
  GeneralizedAlpha integ(system, AlphaCoefficients::newmark());
  // The initial solve M a_0 = f - C v_0 - K u_0 has S = M: symmetric, accepted.
  integ.initialize(0.0, Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(2));
  double t = 0.0;
  try {
    integ.step(t, 0.01);
    FAIL() << "a skew damping matrix was solved";
  } catch (const NonSymmetricMatrixError& e) {
    EXPECT_EQ(e.matrix(), "C");
    EXPECT_EQ(e.row(), 0);
    EXPECT_EQ(e.col(), 1);
    EXPECT_EQ(e.value(), 30.0);
    EXPECT_EQ(e.mirror_value(), -30.0);
    // |30 - (-30)| / max(30, 30, sqrt(0 * 0)) = 2, exactly.
    EXPECT_EQ(e.asymmetry(), 2.0);
    EXPECT_EQ(e.tolerance(), 1e-12);
    const std::string what = e.what();
    EXPECT_NE(what.find("damping matrix C is not symmetric"), std::string::npos) << what;
    EXPECT_NE(what.find("C(0, 1) = 30"), std::string::npos) << what;
    EXPECT_NE(what.find("C(1, 0) = -30"), std::string::npos) << what;
  }
  // Nothing is solved after the refusal.
  EXPECT_EQ(integ.solver_stats().solves, 1);
}

// A symmetric C on the same system still runs, and matches a dense Newmark recursion with LU
// solves to 1e-12 after 10 steps (the equation residual M a + C v + K u - f as well).
TEST(IntegratorsSymmetryCheck, SymmetricSystemStillRuns) {
  Eigen::MatrixXd M(2, 2), K(2, 2), C(2, 2);
  M << 2.0, 0.5, 0.5, 1.0;
  K << 100.0, -20.0, -20.0, 400.0;
  C << 3.0, 1.0, 1.0, 2.0;
  const Eigen::Vector2d f(1.0, -0.5);
  DenseSystem system(M, C, K, f);
  GeneralizedAlpha integ(system, AlphaCoefficients::newmark());
  integ.initialize(0.0, Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(2));
  DenseNewmark ref{M, C, K, f, {}, {}, {}};
  ref.start();
  double t = 0.0;
  for (int k = 0; k < 10; ++k) {
    integ.step(t, 0.01);
    ref.step(0.01);
  }
  EXPECT_LT((integ.u() - ref.u).norm(), 1e-12 * ref.u.norm());
  EXPECT_LT((integ.v() - ref.v).norm(), 1e-12 * ref.v.norm());
  const Eigen::VectorXd residual = M * integ.a() + C * integ.v() + K * integ.u() - f;
  EXPECT_LT(residual.norm(), 1e-12 * f.norm());
}

// A non-symmetric mass matrix is named as M; an asymmetry of round-off size (1e-14 of the
// entry) is accepted, one of 1e-10 is refused.
TEST(IntegratorsSymmetryCheck, MassNamedAndToleranceRelativeToTheEntry) {
  auto sparse = [](const Eigen::MatrixXd& A) {
    SparseMatrix S = A.sparseView(0.0, 0.0);
    S.makeCompressed();
    return S;
  };
  Eigen::MatrixXd M(2, 2);
  M << 2.0, 0.5, 0.5, 1.0;
  EffectiveSolver solver;
  SparseMatrix Ms = sparse(M), Zs = Ms;
  Zs.coeffs().setZero();
  solver.analyze(Ms);
  const Eigen::Vector2d b(1.0, 2.0);
  Eigen::VectorXd x(2);

  SparseMatrix near = Ms;
  near.coeffRef(1, 0) = 0.5 * (1.0 + 1e-14);
  EXPECT_NO_THROW(solver.set_matrix(1.0, near, 0.0, Zs, 0.0, Zs));
  solver.solve(b, x);
  EXPECT_LT((M * x - b).norm(), 1e-13 * b.norm());

  SparseMatrix off = Ms;
  off.coeffRef(1, 0) = 0.5 * (1.0 + 1e-10);
  try {
    solver.set_matrix(1.0, off, 0.0, Zs, 0.0, Zs);
    FAIL() << "a non-symmetric mass matrix was accepted";
  } catch (const NonSymmetricMatrixError& e) {
    EXPECT_EQ(e.matrix(), "M");
    EXPECT_EQ(e.row(), 0);
    EXPECT_EQ(e.col(), 1);
    // |0.5 - 0.5 (1 + 1e-10)| / max(0.5 (1 + 1e-10), sqrt(2 * 1)) = 0.5e-10 / sqrt 2.
    EXPECT_NEAR(e.asymmetry(), 0.5e-10 / std::sqrt(2.0), 1e-6 * 0.5e-10);
  }
  EXPECT_THROW(solver.solve(b, x), std::logic_error);
  // A symmetric matrix afterwards is accepted again.
  EXPECT_NO_THROW(solver.set_matrix(1.0, Ms, 0.0, Zs, 0.0, Zs));
  solver.solve(b, x);
  EXPECT_LT((M * x - b).norm(), 1e-13 * b.norm());
}

TEST(IntegratorsSymmetryCheck, NegativeToleranceRefused) {
  SolverOptions o;
  o.symmetry_tolerance = -1.0;
  EXPECT_THROW(EffectiveSolver{o}, std::invalid_argument);
}

}  // namespace
}  // namespace vmbeam::dyn::test
