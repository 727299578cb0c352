// The effective solver's backends: chosen once from the pattern and the declared symmetry,
// agreeing with each other and with dense factorizations, and refusing what they cannot factor.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <string>
#include <vector>

#include "dynamics/integrators/effective_solver.h"
#include "frame_chain.h"
#include "test_systems.h"

namespace vmbeam::dyn::test {
namespace {

SparseMatrix sparse_of(const Eigen::MatrixXd& A, double drop = 0.0) {
  std::vector<Eigen::Triplet<double>> t;
  for (int j = 0; j < A.cols(); ++j)
    for (int i = 0; i < A.rows(); ++i)
      if (std::abs(A(i, j)) > drop || i == j) t.emplace_back(i, j, A(i, j));
  SparseMatrix S(A.rows(), A.cols());
  S.setFromTriplets(t.begin(), t.end());
  S.makeCompressed();
  return S;
}

// A general (non-symmetric) n x n band matrix, diagonally dominant, half-bandwidths kl, ku.
Eigen::MatrixXd general_band(int n, int kl, int ku) {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = std::max(0, j - ku); i <= std::min(n - 1, j + kl); ++i)
      A(i, j) = i == j ? 4.0 + 0.01 * i : std::sin(1.0 + 3.0 * i + 7.0 * j);
  return A;
}

// Solves S x = b with one backend through the effective solver (S = 1 * A on A's pattern).
Eigen::VectorXd solve_with(SolverBackend backend, const SparseMatrix& A, const Eigen::VectorXd& b,
                           bool symmetric, SolverBackend* chosen = nullptr) {
  SolverOptions o;
  o.backend = backend;
  EffectiveSolver solver(o);
  solver.analyze(A, symmetric);
  if (chosen != nullptr) *chosen = solver.backend();
  const SparseMatrix Z = 0.0 * A;
  solver.set_matrix(1.0, A, 0.0, Z, 0.0, Z);
  Eigen::VectorXd x(b.size());
  solver.solve(b, x);
  EXPECT_EQ(solver.stats().backend, solver.backend());
  return x;
}

double relative_difference(const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
  return (x - y).norm() / y.norm();
}

// The single chain of nodes is banded: tridiagonal for one unknown per node, a band for three;
// a pattern with 40 % fill is not; the declared symmetry picks Cholesky or LU.
TEST(IntegratorsLinearSolver, BackendFollowsPatternAndDeclaredSymmetry) {
  SpringChain chain(50, 1.0, 1.0, false);
  chain.update(0.0);
  EXPECT_EQ(choose_backend(chain.mass(), true), SolverBackend::tridiagonal);
  EXPECT_EQ(choose_backend(chain.mass(), false), SolverBackend::banded_lu);
  FrameChain frame(30);
  EXPECT_EQ(choose_backend(frame.mass(), true), SolverBackend::banded_cholesky);
  EXPECT_EQ(choose_backend(frame.mass(), false), SolverBackend::banded_lu);
  const Eigen::MatrixXd R = Eigen::MatrixXd::Random(200, 200);
  const SparseMatrix scattered = sparse_of(R + R.transpose(), 1.2);  // about 40 % kept
  EXPECT_EQ(choose_backend(scattered, true), SolverBackend::cholmod);
  EXPECT_EQ(choose_backend(scattered, false), SolverBackend::klu);
  for (SolverBackend b : {SolverBackend::cholmod, SolverBackend::tridiagonal, SolverBackend::banded_cholesky,
                          SolverBackend::banded_lu, SolverBackend::klu}) {
    EXPECT_FALSE(backend_name(b).empty());
  }
}

// On the frame's S = M + c K (300 unknowns, ill-conditioned: omega_max dt ~ 400) the band
// Cholesky, band LU and KLU solutions equal CHOLMOD's to round-off: within 1e-12 relative in
// the energy norm, where each is backward stable (Golub & Van Loan, 4th ed., Thm. 4.2.2).
TEST(IntegratorsLinearSolver, SymmetricBackendsAgreeWithCholmod) {
  FrameChain frame(99);
  frame.update(0.1);
  const double c_k = 0.25 * 1e-4 * 1e-4;
  const SparseMatrix S = frame.mass() + c_k * frame.stiffness();
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(frame.size(), -1.0, 2.0).array().sin();
  const Eigen::VectorXd x_c = solve_with(SolverBackend::cholmod, S, b, true);
  const Eigen::MatrixXd D(S);
  auto energy = [&](const Eigen::VectorXd& x) {
    const Eigen::VectorXd e = x - x_c;
    return std::sqrt(e.dot(D * e) / x_c.dot(D * x_c));
  };
  SolverBackend chosen = SolverBackend::automatic;
  const Eigen::VectorXd x_a = solve_with(SolverBackend::automatic, S, b, true, &chosen);
  EXPECT_EQ(chosen, SolverBackend::banded_cholesky);
  EXPECT_LT(energy(x_a), 1e-12);
  EXPECT_LT(energy(solve_with(SolverBackend::banded_lu, S, b, true)), 1e-12);
  EXPECT_LT(energy(solve_with(SolverBackend::klu, S, b, true)), 1e-12);
  // The dense LDL^T as an independent reference.
  EXPECT_LT(relative_difference(x_c, D.ldlt().solve(b)), 1e-9);

  SpringChain chain(200, 3.0, 0.5, false);
  chain.update(0.0);
  const SparseMatrix T = chain.mass() + 0.01 * chain.stiffness();
  const Eigen::VectorXd bt = Eigen::VectorXd::LinSpaced(chain.size(), 0.0, 5.0).array().cos();
  const Eigen::VectorXd y_c = solve_with(SolverBackend::cholmod, T, bt, true);
  const Eigen::VectorXd y_t = solve_with(SolverBackend::automatic, T, bt, true, &chosen);
  EXPECT_EQ(chosen, SolverBackend::tridiagonal);
  EXPECT_LT(relative_difference(y_t, y_c), 1e-13);
}

// Non-symmetric band and scattered matrices: banded LU and KLU against Eigen's dense partial-
// pivoting LU, to 1e-13 (these are well conditioned, diagonally dominant).
TEST(IntegratorsLinearSolver, LuBackendsSolveNonSymmetricMatrices) {
  const Eigen::MatrixXd A = general_band(60, 2, 3);
  const SparseMatrix S = sparse_of(A);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(60, 1.0, -1.0);
  const Eigen::VectorXd x = A.partialPivLu().solve(b);
  SolverBackend chosen = SolverBackend::automatic;
  EXPECT_LT(relative_difference(solve_with(SolverBackend::automatic, S, b, false, &chosen), x), 1e-13);
  EXPECT_EQ(chosen, SolverBackend::banded_lu);
  EXPECT_LT(relative_difference(solve_with(SolverBackend::klu, S, b, false), x), 1e-13);

  Eigen::MatrixXd B = Eigen::MatrixXd::Random(80, 80);
  for (int i = 0; i < 80; ++i) B(i, i) = 30.0;
  const SparseMatrix scattered = sparse_of(B, 0.5);
  const Eigen::MatrixXd Bd(scattered);
  const Eigen::VectorXd c = Eigen::VectorXd::Ones(80);
  EXPECT_LT(relative_difference(solve_with(SolverBackend::automatic, scattered, c, false, &chosen),
                                Bd.partialPivLu().solve(c)), 1e-13);
  EXPECT_EQ(chosen, SolverBackend::klu);
}

// A symmetric backend refuses a non-symmetric S; an LU backend takes it.
TEST(IntegratorsLinearSolver, SymmetricBackendsRefuseNonSymmetricMatrices) {
  const SparseMatrix S = sparse_of(general_band(20, 1, 1));
  for (SolverBackend b : {SolverBackend::automatic, SolverBackend::tridiagonal, SolverBackend::cholmod}) {
    SolverOptions o;
    o.backend = b;
    EffectiveSolver solver(o);
    solver.analyze(S, true);
    EXPECT_THROW(solver.set_matrix(1.0, S, 0.0, S, 0.0, S), NonSymmetricMatrixError) << backend_name(b);
  }
  EffectiveSolver lu;
  lu.analyze(S, false);
  EXPECT_NO_THROW(lu.set_matrix(1.0, S, 0.0, S, 0.0, S));
  EXPECT_EQ(lu.backend(), SolverBackend::banded_lu);
}

// An indefinite S (one negative pivot) or a singular one is reported as a FactorizationError
// naming the backend and the failing pivot, never solved with.
TEST(IntegratorsLinearSolver, FailedPivotIsATypedError) {
  // Tridiagonal, with a_33 making the leading 4 x 4 minor indefinite: pivots 2, 3/2, 4/3, -3/4.
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(6, 6);
  for (int i = 0; i < 6; ++i) T(i, i) = 2.0;
  for (int i = 0; i + 1 < 6; ++i) T(i, i + 1) = T(i + 1, i) = -1.0;
  T(3, 3) = 0.0;
  const SparseMatrix S = sparse_of(T);
  for (SolverBackend b : {SolverBackend::tridiagonal, SolverBackend::banded_cholesky, SolverBackend::cholmod}) {
    SolverOptions o;
    o.backend = b;
    EffectiveSolver solver(o);
    solver.analyze(S, true);
    solver.set_matrix(1.0, S, 0.0, S, 0.0, S);
    Eigen::VectorXd x(6);
    try {
      solver.solve(Eigen::VectorXd::Ones(6), x);
      ADD_FAILURE() << backend_name(b) << " solved an indefinite matrix";
    } catch (const FactorizationError& e) {
      EXPECT_EQ(e.backend(), b);
      if (b != SolverBackend::cholmod) {
        EXPECT_EQ(e.pivot(), 3) << backend_name(b);  // LAPACK's info is the 1-based pivot 4
      }
    }
  }
  // A zero column: singular for both LU backends.
  Eigen::MatrixXd Z = general_band(8, 1, 1);
  Z.col(5).setZero();
  const SparseMatrix Zs = sparse_of(Z);
  for (SolverBackend b : {SolverBackend::banded_lu, SolverBackend::klu}) {
    SolverOptions o;
    o.backend = b;
    EffectiveSolver solver(o);
    solver.analyze(Zs, false);
    solver.set_matrix(1.0, Zs, 0.0, Zs, 0.0, Zs);
    Eigen::VectorXd x(8);
    EXPECT_THROW(solver.solve(Eigen::VectorXd::Ones(8), x), FactorizationError) << backend_name(b);
  }
}

}  // namespace
}  // namespace vmbeam::dyn::test
