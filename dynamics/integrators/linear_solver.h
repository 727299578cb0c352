// The linear solver behind the effective matrix: one small interface, five backends chosen once.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

#include "dynamics/integrators/second_order_system.h"

namespace vmbeam::dyn {

/// Which factorization solves the effective matrix S.
enum class SolverBackend {
  /// Chosen once from the pattern and the declared symmetry (choose_backend()).
  automatic,
  /// CHOLMOD sparse Cholesky (symmetric positive definite, any pattern).
  cholmod,
  /// LAPACK dpttrf / dpttrs (symmetric positive definite, half-bandwidth <= 1).
  tridiagonal,
  /// LAPACK dpbtrf / dpbtrs (symmetric positive definite band).
  banded_cholesky,
  /// LAPACK dgbtrf / dgbtrs (general band, partial pivoting).
  banded_lu,
  /// SuiteSparse KLU (general sparse).
  klu,
};

/// "automatic", "cholmod", "tridiagonal", "banded-cholesky", "banded-lu" or "klu".
std::string_view backend_name(SolverBackend backend);

/// True for the backends that need (and check) a symmetric positive definite S.
bool symmetric_backend(SolverBackend backend);

/// The backend for a pattern (natural order) and the symmetry its system declares. A
/// pattern is banded when its band (lower + upper + 1 entries per column) holds at most
/// twice its stored entries: the band routines then do no more arithmetic than a sparse
/// factor (a band has no fill outside itself) at far less overhead per call. The single chain
/// of nodes of a slender body always is: half-bandwidth 1 for the axial field, 3 for the
/// lateral (y, theta) pairs. Symmetric: tridiagonal, banded_cholesky or cholmod; not
/// symmetric: banded_lu or klu.
SolverBackend choose_backend(const SparseMatrix& pattern, bool symmetric);

/// The effective matrix could not be factored or solved.
class LinearSolveError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A numeric factorization failed: a pivot that is not positive (a symmetric backend: the
/// matrix is not positive definite) or zero (an LU backend: the matrix is singular). The
/// factor is not used: nothing is solved with it.
class FactorizationError : public LinearSolveError {
 public:
  /// `pivot` is the row/column (0-based, the matrix's own order) of the failing pivot, or
  /// -1 if the backend cannot name it; `context` ends the message (what the matrix is).
  FactorizationError(SolverBackend backend, Eigen::Index pivot, const std::string& context);
  /// The backend that failed.
  SolverBackend backend() const { return backend_; }
  /// The failing pivot, or -1.
  Eigen::Index pivot() const { return pivot_; }

 private:
  SolverBackend backend_;
  Eigen::Index pivot_;
};

/// What a factorization found: the failing pivot, or -1 on success.
struct FactorStatus {
  Eigen::Index failed_pivot = -1;
  bool ok() const { return failed_pivot < 0; }
};

/// A direct solver on a fixed pattern: analyse once, refactor numerically as often as the
/// values change, solve. After analyze() no backend allocates in factorize() or solve()
/// (CHOLMOD's supernodal factor excepted: its factorizations allocate workspace).
class LinearSolver {
 public:
  virtual ~LinearSolver() = default;
  LinearSolver(const LinearSolver&) = delete;
  LinearSolver& operator=(const LinearSolver&) = delete;

  /// The backend this is.
  virtual SolverBackend backend() const = 0;
  /// Analyses the pattern (compressed, square, full storage) once; its values are ignored.
  virtual void analyze(const SparseMatrix& pattern) = 0;
  /// Factors A (on the analysed pattern; a symmetric backend reads one triangle, so the
  /// caller checks symmetry first). A failed pivot is reported, never solved with.
  virtual FactorStatus factorize(const SparseMatrix& A) = 0;
  /// Solves A x = b with the last successful factor; x is pre-sized (it may be b).
  virtual void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) = 0;
  /// True if a refactorization costs about as much as a few solves, so that refactoring at
  /// every change beats preconditioned CG with an old factor (docs/integrators.md). False
  /// for CHOLMOD's supernodal factor only.
  virtual bool cheap_refactorization() const { return true; }

 protected:
  LinearSolver() = default;
};

/// A solver of the given backend (not automatic), not yet analysed.
std::unique_ptr<LinearSolver> make_linear_solver(SolverBackend backend);

}  // namespace vmbeam::dyn
