// Banded QR factorization by sequential Givens rotations: R^T R = A^T A without forming A^T A.
#pragma once

#include <Eigen/Dense>
#include <span>
#include <vector>

namespace vmbeam::fem {

/// The triangular factor R of a tall banded matrix A, built one row of A at a time.
///
/// Each row of A holds its nonzeros in `bandwidth` consecutive columns starting at `first`;
/// rows must arrive with non-decreasing `first`. Each row is rotated into R by at most
/// `bandwidth` Givens rotations, and R keeps the upper bandwidth of A: with the rows in this
/// order no rotation fills a column beyond the band (the sequential row-wise Givens QR of
/// banded least squares: Bjorck 1996, "Numerical Methods for Least Squares Problems", on
/// banded problems; Golub & Van Loan 2013, "Matrix Computations", 4th ed., sec. 5.2.5). Givens QR is
/// backward stable: R is the exact factor of A + dA with ||dA|| of order eps ||A|| (Higham
/// 2002, "Accuracy and Stability of Numerical Algorithms", ch. 19). Solves with R^T R are
/// then as accurate as the data in A, whereas a Cholesky factor of the assembled A^T A
/// carries an error of order eps ||A||^2 (docs/modal_accuracy.md). Time O(rows bandwidth^2),
/// storage n bandwidth; no allocation after construction.
class BandedQR {
 public:
  BandedQR(int n, int bandwidth);

  int size() const { return n_; }
  int bandwidth() const { return w_; }
  /// Starts a new factorization (R = 0).
  void reset();
  /// Rotates the row with entries values[k] at columns first + k into R. `first` must not
  /// be smaller than that of the previous row since reset(), and first + values.size() must
  /// not exceed size(); values.size() <= bandwidth().
  void add_row(int first, std::span<const double> values);
  /// The smallest |R_ii| over max |R_ii|: zero when A is rank deficient.
  double diagonal_ratio() const;
  /// Solves R^T R x = b in place (b in, x out).
  void solve(Eigen::Ref<Eigen::VectorXd> x) const {
    solve_transposed(x);
    solve_triangular(x);
  }
  /// Solves R^T z = b in place.
  void solve_transposed(Eigen::Ref<Eigen::VectorXd> x) const;
  /// Solves R x = z in place.
  void solve_triangular(Eigen::Ref<Eigen::VectorXd> x) const;
  /// y = R^T R x, the product in factored form.
  void multiply(const Eigen::VectorXd& x, Eigen::VectorXd& y, Eigen::VectorXd& scratch) const {
    scratch.resize(n_);
    y.resize(n_);
    multiply_triangular(x, scratch);
    multiply_transposed(scratch, y);
  }
  /// y = R x.
  void multiply_triangular(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> y) const;
  /// y = R^T x.
  void multiply_transposed(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> y) const;
  /// R_ij for j - i in [0, bandwidth) (tests).
  double r(int i, int j) const { return R_[static_cast<std::size_t>(i) * w_ + (j - i)]; }

 private:
  int n_;
  int w_;
  int last_first_ = 0;
  std::vector<double> R_;    // R(i, i + k) at i * w + k
  std::vector<double> row_;  // the row being rotated, aligned with its current column
};

}  // namespace vmbeam::fem
