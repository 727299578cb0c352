// Solves S x = b for the effective matrix S = c_m M + c_c C + c_k K of a time step.
#pragma once

#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "dynamics/integrators/linear_solver.h"
#include "dynamics/integrators/pattern_ops.h"
#include "dynamics/integrators/second_order_system.h"

namespace vmbeam::dyn {

/// A matrix given to a symmetric backend of the effective solver is not symmetric. A
/// Cholesky factor reads one triangle of S only, so it would silently solve a different
/// system: a skew (gyroscopic) damping or a non-symmetric (follower-load) stiffness needs an
/// LU backend, which a system gets by declaring itself non-symmetric
/// (SecondOrderSystem::symmetric()). Names the matrix and its most asymmetric entry.
class NonSymmetricMatrixError : public LinearSolveError {
 public:
  /// `matrix` is "M", "C" or "K" (or "S" if no single term accounts for it); (row, col) is
  /// the entry whose difference from its mirror (col, row) is largest relative to the scale
  /// max(|a_ij|, |a_ji|, sqrt|a_ii a_jj|) of that entry in S; `asymmetry` is that
  /// difference relative to the same scale of the matrix itself.
  NonSymmetricMatrixError(const std::string& matrix, Eigen::Index row, Eigen::Index col,
                          double value, double mirror_value, double asymmetry, double tolerance);
  /// "M", "C", "K" or "S".
  const std::string& matrix() const { return matrix_; }
  /// Row of the most asymmetric entry.
  Eigen::Index row() const { return row_; }
  /// Column of the most asymmetric entry.
  Eigen::Index col() const { return col_; }
  /// The matrix's value at (row, col).
  double value() const { return value_; }
  /// Its value at (col, row) (0 if that entry is not in the pattern).
  double mirror_value() const { return mirror_value_; }
  /// |a_ij - a_ji| / max(|a_ij|, |a_ji|, sqrt|a_ii a_jj|) of the named matrix.
  double asymmetry() const { return asymmetry_; }
  /// The relative tolerance that S exceeded (SolverOptions::symmetry_tolerance).
  double tolerance() const { return tolerance_; }

 private:
  std::string matrix_;
  Eigen::Index row_, col_;
  double value_, mirror_value_, asymmetry_, tolerance_;
};

/// When the effective solver refactors a changed S.
enum class RefactorPolicy {
  /// every_change for the band backends, the LU backends and a simplicial CHOLMOD factor,
  /// when_drifted for a supernodal one. CHOLMOD goes
  /// supernodal when the factorization is flop-heavy relative to the factor's size, which is
  /// when a refactorization costs many solves (and allocates workspace); for the banded
  /// matrices of slender bodies a simplicial refactorization costs about as much as the
  /// 3 - 4 solves PCG needs (docs/integrators.md).
  automatic,
  /// Refactor whenever S changed: direct solves only, exact to round-off.
  every_change,
  /// PCG with the last factor as preconditioner; refactor when it stops being cheap.
  /// Symmetric backends only (CG needs a symmetric positive definite S): an LU backend
  /// refactors every change whatever is asked.
  when_drifted,
};

/// Which backend factors S, and how the effective solver trades refactorizations against
/// preconditioned CG iterations.
struct SolverOptions {
  /// The factorization; automatic: choose_backend() on the pattern and the declared symmetry.
  SolverBackend backend = SolverBackend::automatic;
  /// When to refactor a changed S.
  RefactorPolicy refactor = RefactorPolicy::automatic;
  /// PCG stops when sqrt(r' F^-1 r) / sqrt(b' F^-1 b), F the old factor, is at most this:
  /// an estimate of the relative error in the energy norm, ||x - x*||_S / ||x*||_S.
  double pcg_tolerance = 1e-12;
  /// when_drifted: a PCG solve that needed more iterations than this schedules a
  /// refactorization of the next matrix (the old factor is no longer a cheap preconditioner).
  int refactor_after_iterations = 3;
  /// PCG gives up after this many iterations, refactors at once and solves directly.
  int max_pcg_iterations = 25;
  /// when_drifted: refactor at least every this many solves with a changed matrix (0: no limit).
  int refactor_interval = 0;
  /// Refactor at once when c_m, c_c or c_k differ from the factored ones by more than this
  /// relative amount (a step-size change, or the first step after the initial M solve).
  double max_coefficient_change = 0.1;
  /// S must be symmetric to this relative tolerance: |s_ij - s_ji| <= tol max(|s_ij|, |s_ji|,
  /// sqrt|s_ii s_jj|) for every entry (the last term is the bound of |s_ij| for a positive
  /// definite S, so entries that cancel to round-off are judged against their row and
  /// column). A symmetric assembly gives mirror entries the same sums, so 1e-12 only admits
  /// round-off; a violation throws NonSymmetricMatrixError.
  double symmetry_tolerance = 1e-12;
};

/// Counters of the solver's work since construction (or the last reset_stats()).
struct SolverStats {
  long solves = 0;          ///< calls to solve()
  long factorizations = 0;  ///< numeric factorizations (the symbolic analysis is done once)
  long direct_solves = 0;   ///< solves with a factor of exactly the current S
  long pcg_solves = 0;      ///< solves by PCG with an older factor as preconditioner
  long pcg_iterations = 0;  ///< total PCG iterations (one factor solve + one S product each)
  int last_iterations = 0;  ///< PCG iterations of the last solve (0 if it was direct)
  double last_error_estimate = 0.0;  ///< sqrt(r' F^-1 r / b' F^-1 b) of the last PCG solve
  long newton_iterations = 0;  ///< Newton iterations of state-dependent steps (0 if linear)
  SolverBackend backend = SolverBackend::automatic;  ///< the backend analyze() chose
};

/// Forms S on the value array of the shared pattern and solves with a LinearSolver backend
/// chosen once in analyze() (choose_backend(): LAPACK's band routines for the banded chain of
/// a slender body, CHOLMOD or KLU otherwise): symbolic analysis once; numeric refactorization
/// only when S has changed (or, policy when_drifted, drifted; in between, conjugate gradients
/// preconditioned by the last factor, to a stated backward-error tolerance). A symmetric
/// backend refuses a non-symmetric S (NonSymmetricMatrixError) and every backend reports a
/// failed pivot (FactorizationError) instead of solving with it. No heap allocation after the
/// first solve (a supernodal CHOLMOD factor's refactorizations excepted).
class EffectiveSolver {
 public:
  explicit EffectiveSolver(const SolverOptions& options = {});
  ~EffectiveSolver();
  EffectiveSolver(const EffectiveSolver&) = delete;
  EffectiveSolver& operator=(const EffectiveSolver&) = delete;

  /// Chooses the backend (options().backend, or from the pattern and `symmetric`, what the
  /// system declares), analyses the shared pattern once and sizes all work storage. The
  /// pattern's values are ignored.
  void analyze(const SparseMatrix& pattern, bool symmetric = true);

  /// Forms S = c_m M + c_c C + c_k K on the value arrays (terms with a zero coefficient are
  /// skipped). M, C, K must share the analysed pattern. With a symmetric backend, throws
  /// NonSymmetricMatrixError if S is not symmetric (checked in O(nnz) without allocation
  /// whenever S differs from the factored matrix).
  void set_matrix(double c_m, const SparseMatrix& M, double c_c, const SparseMatrix& C, double c_k,
                  const SparseMatrix& K);

  /// set_matrix(c_m, M, 0, C, c_k, K) of an undamped symmetric system together with its
  /// right-hand side y = f - K x (by rows, as symmetric_residual): the same doubles as
  /// symmetric_residual(columns, f, K, x, y) followed by set_matrix. Where S's values exceed
  /// kFusedBytes both are formed in one pass over K, which is then read once instead of twice;
  /// smaller values stay in cache between two flat passes, which are faster there. `columns`
  /// are the analysed pattern's (ContiguousColumns); y aliases neither f nor x.
  void set_matrix_with_residual(double c_m, const SparseMatrix& M, const SparseMatrix& C, double c_k,
                                const SparseMatrix& K, const ContiguousColumns& columns,
                                const Eigen::VectorXd& f, const Eigen::VectorXd& x, Eigen::VectorXd& y);
  /// The size of S's value array above which set_matrix_with_residual takes its one pass
  /// (docs/benchmark.md: at 1e5 elements, 9.6 MB, one pass is 4 % faster; at 100 and 1,000
  /// elements, 10 and 100 kB, 6-8 % slower).
  static constexpr std::size_t kFusedBytes = std::size_t{4} << 20;

  /// Solves S x = b for the S of the last set_matrix(); x must be pre-sized and not alias b.
  /// Throws FactorizationError if S cannot be factored.
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x);

  /// The effective matrix of the last set_matrix() (full symmetric storage).
  const SparseMatrix& matrix() const { return s_stale_ ? F_ : S_; }
  /// Work counters.
  const SolverStats& stats() const { return stats_; }
  /// Zeroes the work counters.
  void reset_stats() {
    const SolverBackend backend = stats_.backend;
    stats_ = SolverStats{};
    stats_.backend = backend;
  }
  /// The options in force.
  const SolverOptions& options() const { return options_; }
  /// True if the backend is a supernodal CHOLMOD factor (known after analyze()).
  bool supernodal() const;
  /// The backend analyze() chose (automatic before).
  SolverBackend backend() const { return stats_.backend; }
  /// The policy in force after analyze(): every_change or when_drifted.
  RefactorPolicy policy() const { return policy_; }

 private:
  // The checks of set_matrix's shared pattern; after S is formed, the comparison with the
  // factored values and the symmetry check.
  void require_pattern(const SparseMatrix& M, const SparseMatrix& C, const SparseMatrix& K) const;
  void settle(double c_m, const SparseMatrix& M, double c_c, const SparseMatrix& C, double c_k,
              const SparseMatrix& K);
  void refactor();
  bool coefficients_drifted() const;
  bool pcg(const Eigen::VectorXd& b, Eigen::VectorXd& x);
  bool symmetric() const;
  std::pair<int, int> row_col(int p) const;
  double relative_asymmetry(const double* values, int p, int q) const;
  [[noreturn]] void throw_asymmetry(double c_m, const SparseMatrix& M, double c_c,
                                    const SparseMatrix& C, double c_k, const SparseMatrix& K) const;

  SolverOptions options_;
  RefactorPolicy policy_ = RefactorPolicy::every_change;
  std::unique_ptr<LinearSolver> factor_;
  bool check_symmetry_ = true;  // the backend reads one triangle of S
  bool all_diagonals_ = true;   // every mirrored pair's two diagonal entries are stored
  SparseMatrix S_;  // the effective matrix of the last set_matrix(), shared pattern
  SparseMatrix F_;  // the values of S at the last factorization (same pattern)
  bool s_stale_ = false;  // S_ holds old values after a factorization swapped it with F_
  struct MirrorPair {
    int p, q;  // value positions of (i, j), i < j, and of its mirror (j, i)
    int dp, dq;  // value positions of (i, i) and (j, j), or -1
  };
  std::vector<MirrorPair> pairs_;   // every mirrored off-diagonal pair once
  std::vector<int> pair_p_, pair_q_;  // the same positions apart, for the exact-equality pass
  std::vector<int> unmirrored_;     // off-diagonal entries whose mirror is not in the pattern
  std::vector<int> diagonal_;       // value position of (j, j) for each column j, or -1
  double coefficients_[3] = {0.0, 0.0, 0.0};
  double factored_coefficients_[3] = {0.0, 0.0, 0.0};
  bool analyzed_ = false;
  bool refused_ = false;  // the last set_matrix() was not symmetric
  bool factored_ = false;
  bool differs_from_factor_ = true;
  bool refactor_pending_ = false;
  int solves_since_factor_ = 0;
  Eigen::VectorXd r_, z_, p_, q_;  // PCG work vectors
  SolverStats stats_;
};

}  // namespace vmbeam::dyn
