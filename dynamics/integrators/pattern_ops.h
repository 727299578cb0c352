// Allocation-free operations on the value arrays of sparse matrices that share one pattern.
#pragma once

#include <vector>

#include "dynamics/integrators/second_order_system.h"

namespace vmbeam::dyn {

/// True if a and b are compressed and have identical sizes and outer/inner index arrays.
bool same_pattern(const SparseMatrix& a, const SparseMatrix& b);

/// Throws std::invalid_argument naming `what` unless M, C and K are square, of size n,
/// compressed and on one pattern (checked element by element; meant for set-up, not steps).
void require_shared_pattern(const SparseMatrix& M, const SparseMatrix& C, const SparseMatrix& K,
                            Eigen::Index n, const char* what);

/// y = A x (A in full symmetric or general storage).
void multiply(const SparseMatrix& A, const Eigen::VectorXd& x, Eigen::VectorXd& y);

/// y -= A x + B z in one pass over the shared index arrays of A and B (y aliases neither).
void subtract_products(const SparseMatrix& A, const Eigen::VectorXd& x, const SparseMatrix& B,
                       const Eigen::VectorXd& z, Eigen::VectorXd& y);

/// y -= A x (y must not alias x).
void subtract_product(const SparseMatrix& A, const Eigen::VectorXd& x, Eigen::VectorXd& y);

/// y -= A x for a symmetric A, by rows: row j is read as the stored column j, so each y_j is
/// one dot product over contiguous values (no read-modify-write chain through y). The result
/// differs from subtract_product's by the order of the sums only (round-off) when A's values
/// are symmetric; for a non-symmetric A it is A^T x, so only a system that declares itself
/// symmetric may use it.
void subtract_symmetric_product(const SparseMatrix& A, const Eigen::VectorXd& x, Eigen::VectorXd& y);

/// Where each column's stored rows start, when every column's rows are one contiguous run (the
/// columns of a chain's band): a product by rows then reads one index per column instead of
/// one per value, which at 1e5 elements (values and indices out of cache) is a sixth of its
/// memory traffic.
class ContiguousColumns {
 public:
  ContiguousColumns() = default;
  /// Records the first row of each column of A's (compressed) pattern; contiguous() is false
  /// unless every column's rows run without gaps.
  explicit ContiguousColumns(const SparseMatrix& A);
  /// True if every column's rows are one run, so first_rows() describes the pattern.
  bool contiguous() const { return contiguous_; }
  /// The first stored row of each column (a column with no entries has its own index).
  const std::vector<int>& first_rows() const { return first_; }

 private:
  std::vector<int> first_;
  bool contiguous_ = false;
};

/// y = f - A x for a symmetric A whose pattern's column runs are `columns` (ContiguousColumns of
/// A or of a matrix on its pattern), by rows as subtract_symmetric_product: y = f followed by
/// subtract_symmetric_product(A, x, y) in one pass, the same doubles. y aliases neither f nor x.
void symmetric_residual(const ContiguousColumns& columns, const Eigen::VectorXd& f, const SparseMatrix& A,
                        const Eigen::VectorXd& x, Eigen::VectorXd& y);

/// y -= A x + B z for symmetric A and B, by rows as subtract_symmetric_product.
void subtract_symmetric_products(const SparseMatrix& A, const Eigen::VectorXd& x, const SparseMatrix& B,
                                 const Eigen::VectorXd& z, Eigen::VectorXd& y);

/// x' A x, without a work vector.
double quadratic_form(const SparseMatrix& A, const Eigen::VectorXd& x);

/// True if every stored off-diagonal value of A is exactly zero (a lumped matrix on the
/// shared pattern).
bool is_diagonal(const SparseMatrix& A);

}  // namespace vmbeam::dyn
