#include "fem/cholmod_shift_invert.h"

#include "numerics/number_text.h"

namespace vmbeam::fem {

NotPositiveDefiniteError::NotPositiveDefiniteError(double sigma)
    : std::runtime_error("shift-invert: K - sigma M is not positive definite at sigma = " +
                         numerics::number_text(sigma)),
      sigma_(sigma) {}

CholmodShiftInvert::CholmodShiftInvert(const Eigen::SparseMatrix<double>& K,
                                       const Eigen::SparseMatrix<double>& M)
    : K_(K), M_(M), A_(K), b_(K.rows()), x_(K.rows()) {
  if (K.nonZeros() != M.nonZeros()) {
    throw std::invalid_argument("shift-invert: K and M must share one sparsity pattern");
  }
  factor_.analyze_full(A_);
}

void CholmodShiftInvert::set_shift(double sigma) {
  const double* k = K_.valuePtr();
  const double* m = M_.valuePtr();
  double* a = A_.valuePtr();
  for (Eigen::Index i = 0; i < A_.nonZeros(); ++i) a[i] = k[i] - sigma * m[i];
  factor_.factorize_full(A_);
  if (!factor_.ok()) throw NotPositiveDefiniteError(sigma);
}

void CholmodShiftInvert::perform_op(const double* x_in, double* y_out) {
  b_ = Eigen::Map<const Eigen::VectorXd>(x_in, rows());
  factor_.solve_into(b_, x_);
  Eigen::Map<Eigen::VectorXd>(y_out, rows()) = x_;
}

}  // namespace vmbeam::fem
