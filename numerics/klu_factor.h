// SuiteSparse KLU sparse LU on a fixed pattern: ordered once, refactored and solved in place.
#pragma once

#include <Eigen/SparseCore>
#include <klu.h>

namespace vmbeam::numerics {

/// KLU (Davis & Palamadai Natarajan 2010, "Algorithm 907: KLU, a direct sparse solver for
/// circuit simulation problems", ACM TOMS 37(3)) for a general (non-symmetric) matrix whose
/// pattern is fixed: the ordering (BTF + AMD) once in analyze(); the first factorize() chooses
/// the pivots, later ones refactor with the same pivot sequence (klu_refactor, no allocation)
/// and pivot afresh only when the refactored U has a pivot ratio below `min_rcond` (KLU's
/// rcond: min |u_ii| / max |u_ii|), which a drifting matrix may need once in a while.
class KluFactor {
 public:
  /// `min_rcond`: the pivot ratio below which a refactorization is repeated with pivoting.
  explicit KluFactor(double min_rcond = 1e-10);
  ~KluFactor();
  KluFactor(const KluFactor&) = delete;
  KluFactor& operator=(const KluFactor&) = delete;

  /// Orders and analyses the pattern (compressed, square); its values are ignored.
  void analyze(const Eigen::SparseMatrix<double>& pattern);
  /// Factors A on the analysed pattern. Returns 0 on success, or k > 0 if A is singular
  /// (k - 1 is the first column found without a non-zero pivot).
  int factorize(const Eigen::SparseMatrix<double>& A);
  /// Solves A x = b with the last successful factor; x must be pre-sized (it may be b).
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x);
  /// Factorizations that chose pivots (the first and those the pivot ratio forced).
  long pivoting_factorizations() const { return pivoting_; }

 private:
  void free_numeric();

  double min_rcond_;
  klu_common common_{};
  klu_symbolic* symbolic_ = nullptr;
  klu_numeric* numeric_ = nullptr;
  Eigen::SparseMatrix<double> pattern_;  // KLU takes non-const index arrays
  int n_ = 0;
  bool factored_ = false;
  long pivoting_ = 0;
};

}  // namespace vmbeam::numerics
