// CHOLMOD Cholesky factor on a fixed pattern, refactored and solved without heap allocation.
#pragma once

#include <Eigen/CholmodSupport>
#include <vector>

#include <Eigen/SparseCore>

namespace vmbeam::numerics {

/// Column-major compressed sparse matrix in full symmetric storage.
using SparseMatrix = Eigen::SparseMatrix<double>;

/// Eigen's CholmodDecomposition (symbolic analysis once, numeric factorization on demand) with
/// two changes that keep the per-step work free of heap allocation:
/// - the matrix is handed to CHOLMOD already permuted by its fill-reducing ordering and as its
///   upper triangle, and analysed with the natural ordering: cholmod_factorize_p then reads it
///   in place instead of building a permuted transposed copy on every factorization
///   (4 allocations each, measured; a supernodal factor still allocates its own workspace);
/// - solves go through cholmod_solve2 with persistent X, Y, E instead of cholmod_solve, which
///   allocates its result on every call (cholmod_cholesky.h, SuiteSparse 5).
class CholmodFactor : public Eigen::CholmodDecomposition<SparseMatrix, Eigen::Upper> {
 public:
  CholmodFactor();
  ~CholmodFactor();
  CholmodFactor(const CholmodFactor&) = delete;
  CholmodFactor& operator=(const CholmodFactor&) = delete;

  /// Finds the fill-reducing ordering of the (full, structurally symmetric) pattern, builds the
  /// permuted upper-triangular pattern and analyses it. Values are ignored.
  void analyze_full(const SparseMatrix& pattern);

  /// Numeric factorization of A (full symmetric storage on the analysed pattern).
  void factorize_full(const SparseMatrix& A);

  /// True if the last factorization produced a positive definite factor.
  bool ok() const;

  /// The index (in the caller's order) of the first pivot that is not positive after a
  /// failed factorization, or -1 if the factorization succeeded or none can be named.
  Eigen::Index failed_pivot() const;

  /// True if CHOLMOD chose a supernodal factor (whose factorizations allocate workspace).
  bool supernodal() const;

  /// Solves A x = b with the current factor; x must be pre-sized (it may be b itself).
  void solve_into(const Eigen::VectorXd& b, Eigen::VectorXd& x);

 private:
  std::vector<int> perm_;      // perm_[k] = original index of permuted index k
  std::vector<int> position_;  // value position in U_ of each full-pattern entry, or -1
  SparseMatrix U_;             // upper triangle of P A P'
  Eigen::VectorXd bp_;         // permuted right-hand side
  cholmod_dense* X_ = nullptr;
  cholmod_dense* Y_ = nullptr;
  cholmod_dense* E_ = nullptr;
};

}  // namespace vmbeam::numerics
