// Spectra operator y = (K - sigma M)^{-1} x through a CHOLMOD factorization.
#pragma once

#include <Eigen/SparseCore>
#include <stdexcept>

#include "numerics/cholmod_factor.h"

namespace vmbeam::fem {

/// K - sigma M has a non-positive pivot at sigma: it is not positive definite, and a
/// shift-invert on it would converge to the wrong end of the spectrum or not at all.
class NotPositiveDefiniteError : public std::runtime_error {
 public:
  explicit NotPositiveDefiniteError(double sigma);
  double sigma() const { return sigma_; }

 private:
  double sigma_;
};

/// Spectra's built-in SymShiftInvert factors with SparseLU; this one uses a CHOLMOD
/// Cholesky factor, so the shift must keep K - sigma M positive definite (sigma < 0 for a
/// free-free body with a semi-definite K). K and M share one pattern. Its round-off is that
/// of the assembled K (of order eps lambda_max): element models go through
/// SquareRootShiftInvert instead (docs/modal_accuracy.md).
class CholmodShiftInvert {
 public:
  using Scalar = double;
  CholmodShiftInvert(const Eigen::SparseMatrix<double>& K, const Eigen::SparseMatrix<double>& M);

  Eigen::Index rows() const { return K_.rows(); }
  Eigen::Index cols() const { return K_.cols(); }
  /// Factors K - sigma M (the symbolic analysis is done once, in the constructor). A
  /// simplicial LDL^T "succeeds" with negative pivots, so D is read, not just info():
  /// NotPositiveDefiniteError for any pivot <= 0 (numerics::CholmodFactor::ok()).
  void set_shift(double sigma);
  /// y_out = (K - sigma M)^{-1} x_in.
  void perform_op(const double* x_in, double* y_out);

 private:
  const Eigen::SparseMatrix<double>& K_;
  const Eigen::SparseMatrix<double>& M_;
  Eigen::SparseMatrix<double> A_;
  numerics::CholmodFactor factor_;
  Eigen::VectorXd b_, x_;
};

}  // namespace vmbeam::fem
