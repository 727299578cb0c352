#include "dynamics/integrators/pattern_ops.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace vmbeam::dyn {

bool same_pattern(const SparseMatrix& a, const SparseMatrix& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols() || a.nonZeros() != b.nonZeros()) return false;
  if (!a.isCompressed() || !b.isCompressed()) return false;
  if (a.outerIndexPtr() == b.outerIndexPtr() && a.innerIndexPtr() == b.innerIndexPtr()) return true;
  return std::equal(a.outerIndexPtr(), a.outerIndexPtr() + a.cols() + 1, b.outerIndexPtr()) &&
         std::equal(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros(), b.innerIndexPtr());
}

void require_shared_pattern(const SparseMatrix& M, const SparseMatrix& C, const SparseMatrix& K,
                            Eigen::Index n, const char* what) {
  const std::string where(what);
  if (M.rows() != n || M.cols() != n) {
    throw std::invalid_argument(where + ": mass matrix is " + std::to_string(M.rows()) + " x " +
                                std::to_string(M.cols()) + ", system size is " + std::to_string(n));
  }
  if (!M.isCompressed()) throw std::invalid_argument(where + ": mass matrix is not compressed");
  if (!same_pattern(M, C)) {
    throw std::invalid_argument(where + ": damping matrix does not share the mass pattern");
  }
  if (!same_pattern(M, K)) {
    throw std::invalid_argument(where + ": stiffness matrix does not share the mass pattern");
  }
}

void multiply(const SparseMatrix& A, const Eigen::VectorXd& x, Eigen::VectorXd& y) {
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  const double* val = A.valuePtr();
  y.setZero();
  for (Eigen::Index j = 0; j < A.cols(); ++j) {
    const double xj = x[j];
    for (int k = outer[j]; k < outer[j + 1]; ++k) y[inner[k]] += val[k] * xj;
  }
}

void subtract_products(const SparseMatrix& A, const Eigen::VectorXd& x, const SparseMatrix& B,
                       const Eigen::VectorXd& z, Eigen::VectorXd& y) {
  const int* __restrict outer = A.outerIndexPtr();
  const int* __restrict inner = A.innerIndexPtr();
  const double* __restrict a = A.valuePtr();
  const double* __restrict b = B.valuePtr();
  const double* __restrict xs = x.data();
  const double* __restrict zs = z.data();
  double* __restrict ys = y.data();
  const int n = static_cast<int>(A.cols());
  for (int j = 0; j < n; ++j) {
    const double xj = xs[j];
    const double zj = zs[j];
    const int begin = outer[j], end = outer[j + 1];
    if (begin == end) continue;
    const int first = inner[begin];
    if (inner[end - 1] - first == end - 1 - begin) {  // contiguous rows, as subtract_product
      double* __restrict yy = ys + first;
      for (int t = 0; t < end - begin; ++t) yy[t] -= a[begin + t] * xj + b[begin + t] * zj;
    } else {
      for (int k = begin; k < end; ++k) ys[inner[k]] -= a[k] * xj + b[k] * zj;
    }
  }
}

void subtract_product(const SparseMatrix& A, const Eigen::VectorXd& x, Eigen::VectorXd& y) {
  const int* __restrict outer = A.outerIndexPtr();
  const int* __restrict inner = A.innerIndexPtr();
  const double* __restrict a = A.valuePtr();
  const double* __restrict xs = x.data();
  double* __restrict ys = y.data();  // y never aliases A's values or x (the callers' contract)
  const int n = static_cast<int>(A.cols());
  for (int j = 0; j < n; ++j) {
    const double xj = xs[j];
    const int begin = outer[j], end = outer[j + 1];
    if (begin == end) continue;
    const int first = inner[begin];
    if (inner[end - 1] - first == end - 1 - begin) {
      // Rows first .. first + count - 1 in order (every column of a chain's band): no index
      // loads, and the compiler may vectorize.
      double* __restrict yy = ys + first;
      const double* __restrict aa = a + begin;
      for (int t = 0; t < end - begin; ++t) yy[t] -= aa[t] * xj;
    } else {
      for (int k = begin; k < end; ++k) ys[inner[k]] -= a[k] * xj;
    }
  }
}

namespace {

// Sum over column j of A of a_kj x_k: contiguous rows (every column of a chain's band) without
// index loads.
inline double column_dot(const int* __restrict inner, const double* __restrict a, int begin, int end,
                         const double* __restrict xs) {
  double sum = 0.0;
  const int first = inner[begin];
  if (inner[end - 1] - first == end - 1 - begin) {
    const double* __restrict xx = xs + first;
    const double* __restrict aa = a + begin;
    for (int t = 0; t < end - begin; ++t) sum += aa[t] * xx[t];
  } else {
    for (int k = begin; k < end; ++k) sum += a[k] * xs[inner[k]];
  }
  return sum;
}

}  // namespace

void subtract_symmetric_product(const SparseMatrix& A, const Eigen::VectorXd& x, Eigen::VectorXd& y) {
  const int* __restrict outer = A.outerIndexPtr();
  const int* __restrict inner = A.innerIndexPtr();
  const double* __restrict a = A.valuePtr();
  const double* __restrict xs = x.data();
  double* __restrict ys = y.data();
  const int n = static_cast<int>(A.cols());
  for (int j = 0; j < n; ++j) {
    const int begin = outer[j], end = outer[j + 1];
    if (begin != end) ys[j] -= column_dot(inner, a, begin, end, xs);
  }
}

ContiguousColumns::ContiguousColumns(const SparseMatrix& A) {
  if (!A.isCompressed()) return;
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  const int n = static_cast<int>(A.cols());
  first_.resize(static_cast<std::size_t>(n));
  contiguous_ = true;
  for (int j = 0; j < n; ++j) {
    const int begin = outer[j], end = outer[j + 1];
    first_[j] = begin == end ? j : inner[begin];
    for (int k = begin + 1; k < end; ++k) contiguous_ = contiguous_ && inner[k] == inner[k - 1] + 1;
  }
}

void symmetric_residual(const ContiguousColumns& columns, const Eigen::VectorXd& f, const SparseMatrix& A,
                        const Eigen::VectorXd& x, Eigen::VectorXd& y) {
  if (!columns.contiguous() || columns.first_rows().size() != static_cast<std::size_t>(A.cols())) {
    y = f;
    subtract_symmetric_product(A, x, y);
    return;
  }
  const int* __restrict outer = A.outerIndexPtr();
  const int* __restrict first = columns.first_rows().data();
  const double* __restrict a = A.valuePtr();
  const double* __restrict xs = x.data();
  const double* __restrict fs = f.data();
  double* __restrict ys = y.data();
  const int n = static_cast<int>(A.cols());
  for (int j = 0; j < n; ++j) {
    const int begin = outer[j], count = outer[j + 1] - begin;
    const double* __restrict xx = xs + first[j];
    const double* __restrict aa = a + begin;
    double sum = 0.0;
    for (int t = 0; t < count; ++t) sum += aa[t] * xx[t];
    // An empty column leaves f_j as it is (subtract_symmetric_product skips it).
    ys[j] = count == 0 ? fs[j] : fs[j] - sum;
  }
}

void subtract_symmetric_products(const SparseMatrix& A, const Eigen::VectorXd& x, const SparseMatrix& B,
                                 const Eigen::VectorXd& z, Eigen::VectorXd& y) {
  const int* __restrict outer = A.outerIndexPtr();
  const int* __restrict inner = A.innerIndexPtr();
  const double* __restrict a = A.valuePtr();
  const double* __restrict b = B.valuePtr();
  const double* __restrict xs = x.data();
  const double* __restrict zs = z.data();
  double* __restrict ys = y.data();
  const int n = static_cast<int>(A.cols());
  for (int j = 0; j < n; ++j) {
    const int begin = outer[j], end = outer[j + 1];
    if (begin != end) ys[j] -= column_dot(inner, a, begin, end, xs) + column_dot(inner, b, begin, end, zs);
  }
}

double quadratic_form(const SparseMatrix& A, const Eigen::VectorXd& x) {
  // sum_j x_j (a_j . x) over the columns a_j: x' A' x = x' A x for any A.
  const int* __restrict outer = A.outerIndexPtr();
  const int* __restrict inner = A.innerIndexPtr();
  const double* __restrict val = A.valuePtr();
  const double* __restrict xs = x.data();
  double sum = 0.0;
  const int n = static_cast<int>(A.cols());
  for (int j = 0; j < n; ++j) {
    const int begin = outer[j], end = outer[j + 1];
    if (begin != end) sum += column_dot(inner, val, begin, end, xs) * xs[j];
  }
  return sum;
}

bool is_diagonal(const SparseMatrix& A) {
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  const double* val = A.valuePtr();
  for (Eigen::Index j = 0; j < A.cols(); ++j) {
    for (int k = outer[j]; k < outer[j + 1]; ++k) {
      if (inner[k] != j && val[k] != 0.0) return false;
    }
  }
  return true;
}

}  // namespace vmbeam::dyn
