#include "numerics/klu_factor.h"

#include <stdexcept>
#include <string>

namespace vmbeam::numerics {

KluFactor::KluFactor(double min_rcond) : min_rcond_(min_rcond) {
  klu_defaults(&common_);
  // A singular matrix is reported, not factored partially and solved.
  common_.halt_if_singular = 1;
}

KluFactor::~KluFactor() {
  free_numeric();
  if (symbolic_ != nullptr) klu_free_symbolic(&symbolic_, &common_);
}

void KluFactor::free_numeric() {
  if (numeric_ != nullptr) klu_free_numeric(&numeric_, &common_);
  numeric_ = nullptr;
  factored_ = false;
}

void KluFactor::analyze(const Eigen::SparseMatrix<double>& pattern) {
  if (pattern.rows() != pattern.cols() || !pattern.isCompressed()) {
    throw std::invalid_argument("KluFactor::analyze: the pattern must be square and compressed");
  }
  free_numeric();
  if (symbolic_ != nullptr) klu_free_symbolic(&symbolic_, &common_);
  pattern_ = pattern;
  n_ = static_cast<int>(pattern_.rows());
  symbolic_ = klu_analyze(n_, pattern_.outerIndexPtr(), pattern_.innerIndexPtr(), &common_);
  if (symbolic_ == nullptr) {
    throw std::runtime_error("KluFactor: klu_analyze failed (status " + std::to_string(common_.status) + ")");
  }
}

int KluFactor::factorize(const Eigen::SparseMatrix<double>& A) {
  if (symbolic_ == nullptr) throw std::logic_error("KluFactor::factorize before analyze()");
  if (A.nonZeros() != pattern_.nonZeros()) {
    throw std::invalid_argument("KluFactor::factorize: the matrix is not on the analysed pattern");
  }
  // KLU reads the values only; its prototypes are not const-correct.
  double* values = const_cast<double*>(A.valuePtr());
  int* outer = pattern_.outerIndexPtr();
  int* inner = pattern_.innerIndexPtr();
  if (numeric_ != nullptr) {
    factored_ = klu_refactor(outer, inner, values, symbolic_, numeric_, &common_) == 1 &&
                common_.status == KLU_OK && klu_rcond(symbolic_, numeric_, &common_) == 1 &&
                common_.rcond >= min_rcond_;
    if (factored_) return 0;
    free_numeric();  // the old pivot sequence no longer serves: pivot afresh
  }
  numeric_ = klu_factor(outer, inner, values, symbolic_, &common_);
  ++pivoting_;
  if (numeric_ == nullptr || common_.status != KLU_OK) {
    free_numeric();
    if (common_.status == KLU_SINGULAR) return common_.singular_col + 1;
    throw std::runtime_error("KluFactor: klu_factor failed (status " + std::to_string(common_.status) + ")");
  }
  factored_ = true;
  return 0;
}

void KluFactor::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  if (!factored_) throw std::logic_error("KluFactor::solve: no valid factorization");
  if (&x != &b) x = b;
  if (n_ == 0) return;
  if (klu_solve(symbolic_, numeric_, n_, 1, x.data(), &common_) != 1) {
    throw std::runtime_error("KluFactor: klu_solve failed (status " + std::to_string(common_.status) + ")");
  }
}

}  // namespace vmbeam::numerics
