// The effective-matrix solver: PCG with an old factor against fresh factorizations, and when
// it refactors.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "dynamics/integrators/effective_solver.h"
#include "frame_chain.h"

namespace vmbeam::dyn::test {
namespace {

// S(s) = s M + c K for the paper's frame (300 unknowns), c from an implicit step
// dt = 1e-4 s with beta = 1/4 (omega_max dt ~ 400): stiffness-dominated and ill-conditioned.
struct Problem {
  FrameChain frame{99};
  double c_k = 0.25 * 1e-4 * 1e-4;
  Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(frame.size(), -1.0, 2.0).array().sin();
};

Eigen::VectorXd fresh_solution(const Problem& p, double s) {
  EffectiveSolver fresh;
  fresh.analyze(p.frame.mass());
  fresh.set_matrix(s, p.frame.mass(), 0.0, p.frame.damping(), p.c_k, p.frame.stiffness());
  Eigen::VectorXd x(p.frame.size());
  fresh.solve(p.b, x);
  EXPECT_EQ(fresh.stats().direct_solves, 1);
  return x;
}

// S assembled independently of the solver, as a dense matrix.
Eigen::MatrixXd dense_S(const Problem& p, double s) {
  return s * Eigen::MatrixXd(p.frame.mass()) + p.c_k * Eigen::MatrixXd(p.frame.stiffness());
}

// Normwise backward error ||b - S x||_2 / (||S||_1 ||x||_2 + ||b||_2).
double backward_error(const Eigen::MatrixXd& S, const Eigen::VectorXd& x,
                      const Eigen::VectorXd& b) {
  const double S_norm = S.cwiseAbs().colwise().sum().maxCoeff();
  return (b - S * x).norm() / (S_norm * x.norm() + b.norm());
}

// ||x - y||_S / ||y||_S, the relative difference in the energy norm of S.
double energy_difference(const Eigen::MatrixXd& S, const Eigen::VectorXd& x,
                         const Eigen::VectorXd& y) {
  const Eigen::VectorXd e = x - y;
  return std::sqrt(e.dot(S * e) / y.dot(S * y));
}

SolverOptions pcg_options(double tolerance = 1e-12) {
  SolverOptions o;
  o.refactor = RefactorPolicy::when_drifted;
  o.pcg_tolerance = tolerance;
  return o;
}

// A PCG solution to tolerance tol and a fresh factorization's solve the same system: their
// difference in the energy norm is at most 10 tol (PCG's estimate is the energy-norm error up
// to the factor F ~ S; the direct solve adds its own round-off, ~1e-15 here), and the fresh
// solve has a normwise backward error of round-off (1e-15).
void expect_same_answer(const Problem& p, double s, const Eigen::VectorXd& x, double tol = 1e-12) {
  const Eigen::MatrixXd S = dense_S(p, s);
  const Eigen::VectorXd x_fresh = fresh_solution(p, s);
  EXPECT_LE(backward_error(S, x_fresh, p.b), 1e-15);
  EXPECT_LE(energy_difference(S, x, x_fresh), 10.0 * tol);
}

// A symmetric band of half-bandwidth 3 (a chain's pattern: every column one run of rows),
// diagonally dominant, values set by `shift`.
SparseMatrix chain_band(int n, double shift) {
  std::vector<Eigen::Triplet<double>> t;
  for (int j = 0; j < n; ++j) {
    t.emplace_back(j, j, 4.0 + shift + std::cos(j));
    for (int i = j + 1; i <= std::min(n - 1, j + 3); ++i) {
      const double v = 0.3 * std::sin(shift * i + j);
      t.emplace_back(i, j, v);
      t.emplace_back(j, i, v);
    }
  }
  SparseMatrix A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  A.makeCompressed();
  return A;
}

// set_matrix_with_residual against symmetric_residual followed by set_matrix: the same S and
// the same right-hand side to the last bit, both below kFusedBytes (two passes) and above it
// (one pass over K), hence the same solution; a non-symmetric K is refused on both paths.
TEST(IntegratorsSolver, MatrixWithResidualIsResidualThenMatrix) {
  for (int n : {200, 80000}) {
    const SparseMatrix M = chain_band(n, 0.5), K = chain_band(n, 2.0);
    SparseMatrix C = M;
    C.coeffs().setZero();
    const bool large = static_cast<std::size_t>(M.nonZeros()) * sizeof(double) > EffectiveSolver::kFusedBytes;
    EXPECT_EQ(large, n == 80000);
    const ContiguousColumns columns(M);
    ASSERT_TRUE(columns.contiguous());
    const Eigen::VectorXd f = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0).array().sin();
    const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(n, 3.0, -2.0).array().cos();
    const double c_m = 0.75, c_k = 1.3e-2;
    EffectiveSolver one, two;
    one.analyze(M);
    two.analyze(M);
    Eigen::VectorXd y1(n), y2(n);
    one.set_matrix_with_residual(c_m, M, C, c_k, K, columns, f, x, y1);
    symmetric_residual(columns, f, K, x, y2);
    two.set_matrix(c_m, M, 0.0, C, c_k, K);
    for (int i = 0; i < n; ++i) ASSERT_EQ(y1[i], y2[i]) << "n " << n << " row " << i;
    const SparseMatrix& S1 = one.matrix();
    const SparseMatrix& S2 = two.matrix();
    for (Eigen::Index p = 0; p < S1.nonZeros(); ++p) ASSERT_EQ(S1.valuePtr()[p], S2.valuePtr()[p]) << p;
    // The right-hand side against a dense product (n = 200 only: the large one is too big).
    if (!large) {
      const Eigen::VectorXd dense = f - Eigen::MatrixXd(K) * x;
      EXPECT_LT((y1 - dense).cwiseAbs().maxCoeff(), 1e-14 * (f.cwiseAbs().maxCoeff() + 6.0));
    }
    Eigen::VectorXd a1(n), a2(n);
    one.solve(y1, a1);
    two.solve(y2, a2);
    EXPECT_EQ((a1 - a2).cwiseAbs().maxCoeff(), 0.0);
    SparseMatrix skew = K;
    skew.valuePtr()[skew.outerIndexPtr()[7] + 1] *= 1.5;  // one entry of column 7 below its diagonal
    EXPECT_THROW(one.set_matrix_with_residual(c_m, M, C, c_k, skew, columns, f, x, y1), NonSymmetricMatrixError);
  }
}

TEST(IntegratorsSolver, PcgWithOldFactorMatchesFreshFactorization) {
  // Factor S(1), then solve with S(1 - 1e-4) (a large step's mass change) by PCG: at most 4
  // iterations (each gains a factor ~1e-4 / 4), no refactorization, the same answer as a
  // fresh factorization.
  Problem p;
  EffectiveSolver solver(pcg_options());
  solver.analyze(p.frame.mass());
  Eigen::VectorXd x(p.frame.size());
  solver.set_matrix(1.0, p.frame.mass(), 0.0, p.frame.damping(), p.c_k, p.frame.stiffness());
  solver.solve(p.b, x);
  EXPECT_EQ(solver.stats().factorizations, 1);
  const double s = 1.0 - 1e-4;
  solver.set_matrix(s, p.frame.mass(), 0.0, p.frame.damping(), p.c_k, p.frame.stiffness());
  solver.solve(p.b, x);
  EXPECT_EQ(solver.stats().factorizations, 1);
  EXPECT_EQ(solver.stats().pcg_solves, 1);
  EXPECT_LE(solver.stats().last_iterations, 4);
  EXPECT_LE(solver.stats().last_error_estimate, 1e-12);
  expect_same_answer(p, s, x);
}

TEST(IntegratorsSolver, TighterToleranceAgreesToRoundOff) {
  // pcg_tolerance = 1e-14: the energy-norm difference from a fresh factorization is 1e-13.
  Problem p;
  EffectiveSolver solver(pcg_options(1e-14));
  solver.analyze(p.frame.mass());
  Eigen::VectorXd x(p.frame.size());
  solver.set_matrix(1.0, p.frame.mass(), 0.0, p.frame.damping(), p.c_k, p.frame.stiffness());
  solver.solve(p.b, x);
  const double s = 1.0 - 1e-4;
  solver.set_matrix(s, p.frame.mass(), 0.0, p.frame.damping(), p.c_k, p.frame.stiffness());
  solver.solve(p.b, x);
  EXPECT_EQ(solver.stats().pcg_solves, 1);
  expect_same_answer(p, s, x, 1e-14);
}

TEST(IntegratorsSolver, UnchangedMatrixReusesFactorForDirectSolve) {
  Problem p;
  EffectiveSolver solver;
  solver.analyze(p.frame.mass());
  Eigen::VectorXd x(p.frame.size());
  for (int k = 0; k < 5; ++k) {
    solver.set_matrix(1.0, p.frame.mass(), 0.0, p.frame.damping(), p.c_k, p.frame.stiffness());
    solver.solve(p.b, x);
  }
  EXPECT_EQ(solver.stats().factorizations, 1);
  EXPECT_EQ(solver.stats().direct_solves, 5);
  EXPECT_EQ(solver.stats().pcg_iterations, 0);
}

TEST(IntegratorsSolver, RefactorsWhenTheMatrixHasDrifted) {
  // The mass shrinks by 2e-5 relative per solve (policy when_drifted). As the factor ages PCG
  // needs more iterations; past refactor_after_iterations = 3 the next matrix is refactored.
  // Sampled solutions give the same answer as a fresh factorization; over 200 solves there are
  // several refactorizations but far fewer than solves.
  Problem p;
  EffectiveSolver solver(pcg_options());
  solver.analyze(p.frame.mass());
  Eigen::VectorXd x(p.frame.size());
  int max_iterations = 0;
  for (int k = 0; k < 200; ++k) {
    const double s = 1.0 - 2e-5 * k;
    solver.set_matrix(s, p.frame.mass(), 0.0, p.frame.damping(), p.c_k, p.frame.stiffness());
    solver.solve(p.b, x);
    max_iterations = std::max(max_iterations, solver.stats().last_iterations);
    if (k % 20 == 7) {
      SCOPED_TRACE("solve " + std::to_string(k));
      expect_same_answer(p, s, x);
    }
  }
  const SolverStats& st = solver.stats();
  std::printf(
      "200 drifting solves: %ld factorizations, %ld PCG solves, %.2f iterations per PCG solve\n",
      st.factorizations, st.pcg_solves, double(st.pcg_iterations) / st.pcg_solves);
  EXPECT_GT(st.factorizations, 2);
  EXPECT_LT(st.factorizations, 60);
  EXPECT_LE(max_iterations, 6);
}

TEST(IntegratorsSolver, OptionsSelectTheStrategy) {
  Problem p;
  Eigen::VectorXd x(p.frame.size());
  EffectiveSolver automatic;
  automatic.analyze(p.frame.mass());
  SolverOptions interval = pcg_options();
  interval.refactor_interval = 4;
  EffectiveSolver periodic(interval);
  periodic.analyze(p.frame.mass());
  for (int k = 0; k < 12; ++k) {
    const double s = 1.0 - 1e-6 * k;
    for (EffectiveSolver* solver : {&automatic, &periodic}) {
      solver->set_matrix(s, p.frame.mass(), 0.0, p.frame.damping(), p.c_k, p.frame.stiffness());
      solver->solve(p.b, x);
    }
  }
  // The banded frame gets a simplicial factor, so the automatic policy refactors every change.
  EXPECT_FALSE(automatic.supernodal());
  EXPECT_EQ(automatic.policy(), RefactorPolicy::every_change);
  EXPECT_EQ(automatic.stats().factorizations, 12);
  EXPECT_EQ(automatic.stats().pcg_solves, 0);
  // Factor at solve 0, then PCG for 3 solves and a refactorization at the 4th: 0, 4, 8.
  EXPECT_EQ(periodic.policy(), RefactorPolicy::when_drifted);
  EXPECT_EQ(periodic.stats().factorizations, 3);
  EXPECT_EQ(periodic.stats().pcg_solves, 9);
}

TEST(IntegratorsSolver, CoefficientJumpRefactorsAtOnce) {
  // From the initial M solve (c_k = 0) to the first step's S: PCG would be hopeless, the
  // coefficient test refactors without trying.
  Problem p;
  EffectiveSolver solver(pcg_options());
  solver.analyze(p.frame.mass());
  Eigen::VectorXd x(p.frame.size());
  solver.set_matrix(1.0, p.frame.mass(), 0.0, p.frame.damping(), 0.0, p.frame.stiffness());
  solver.solve(p.b, x);
  solver.set_matrix(1.0, p.frame.mass(), 0.0, p.frame.damping(), p.c_k, p.frame.stiffness());
  solver.solve(p.b, x);
  EXPECT_EQ(solver.stats().factorizations, 2);
  EXPECT_EQ(solver.stats().pcg_iterations, 0);
}

TEST(IntegratorsSolver, IndefiniteMatrixThrows) {
  // K alone is singular for a free-free frame (three rigid modes): not positive definite.
  Problem p;
  EffectiveSolver solver;
  solver.analyze(p.frame.mass());
  Eigen::VectorXd x(p.frame.size());
  solver.set_matrix(-1.0, p.frame.mass(), 0.0, p.frame.damping(), 0.0, p.frame.stiffness());
  EXPECT_THROW(solver.solve(p.b, x), LinearSolveError);
}

TEST(IntegratorsSolver, DenserPatternSupernodalFactorSolvesCorrectly) {
  // A 400 x 400 SPD matrix with about 40 % fill: CHOLMOD picks a supernodal factor, which
  // the pre-permuted, natural-order analysis must handle as well, and the automatic policy
  // turns to PCG. Against a dense LDLT: backward error 1e-15 for the direct solve, energy-norm
  // difference 1e-11 for PCG after a 1e-4 drift.
  const int n = 400;
  Eigen::MatrixXd B(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) B(i, j) = ((i * 7 + j * 13) % 5 == 0) ? std::sin(i + 2.0 * j) : 0.0;
  const Eigen::MatrixXd A = B.transpose() * B + n * Eigen::MatrixXd::Identity(n, n);
  SparseMatrix S = A.sparseView();
  S.makeCompressed();
  SparseMatrix zero = S;
  zero.coeffs().setZero();
  EffectiveSolver solver;
  solver.analyze(S);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, 0.0, 3.0).array().cos();
  Eigen::VectorXd x(n);
  solver.set_matrix(1.0, S, 0.0, zero, 0.0, zero);
  solver.solve(b, x);
  EXPECT_TRUE(solver.supernodal());
  EXPECT_LE(backward_error(A, x, b), 1e-15);
  EXPECT_LT((x - A.ldlt().solve(b)).norm(), 1e-12 * x.norm());
  solver.set_matrix(1.0 - 1e-4, S, 0.0, zero, 0.0, zero);
  solver.solve(b, x);
  EXPECT_EQ(solver.policy(), RefactorPolicy::when_drifted);
  EXPECT_EQ(solver.stats().pcg_solves, 1);
  EXPECT_LE(energy_difference((1.0 - 1e-4) * A, x, ((1.0 - 1e-4) * A).ldlt().solve(b)), 1e-11);
}

}  // namespace
}  // namespace vmbeam::dyn::test
