// Sparse assembly with the pattern built once and element values scattered in place.
#pragma once

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <vector>

#include "fem/field.h"
#include "fem/mesh.h"

namespace vmbeam::fem {

using SparseMatrix = Eigen::SparseMatrix<double>;

/// Maps the element dofs of a field to positions in the value array of one compressed
/// pattern (full symmetric storage). Every matrix of the field shares this pattern, so a
/// refill is a loop of `values[pos] += ke(a, b)` with no search and no allocation.
class Assembler {
 public:
  Assembler(const Mesh& mesh, Field field);

  Field field() const { return field_; }
  int size() const { return n_; }
  int element_dofs() const { return 2 * dofs_per_node(field_); }
  /// A matrix with the pattern and zero values.
  SparseMatrix zero_matrix() const { return pattern_; }
  /// Global dof of local dof `a` of element `e`.
  int dof(int e, int a) const { return dofs_[e * element_dofs() + a]; }

  /// Adds the element matrix `ke` (element_dofs() square) of element e into A's values.
  template <class Matrix>
  void add(int e, const Matrix& ke, SparseMatrix& A) const {
    const int nd = element_dofs();
    const int* pos = &positions_[static_cast<std::size_t>(e) * nd * nd];
    double* v = A.valuePtr();
    for (int b = 0; b < nd; ++b)
      for (int a = 0; a < nd; ++a) v[pos[b * nd + a]] += ke(a, b);
  }
  /// Adds s times a precomputed element matrix stored column by column (element_dofs()^2).
  void add_scaled(int e, const double* ke, double s, SparseMatrix& A) const {
    const int nd2 = element_dofs() * element_dofs();
    const int* pos = &positions_[static_cast<std::size_t>(e) * nd2];
    double* v = A.valuePtr();
    for (int k = 0; k < nd2; ++k) v[pos[k]] += s * ke[k];
  }
  /// True when each column of each element's block is a run of element_dofs() consecutive
  /// entries of the value array (rows ascending with no other row between them): a chain
  /// of nodes numbered in order, as make_mesh builds it. The block adds below then need
  /// one start per column instead of a position per entry.
  bool contiguous_columns() const { return contiguous_; }
  /// Positions of the first entries (local row 0) of element e's element_dofs() columns
  /// (contiguous_columns() only).
  const int* column_starts(int e) const { return &starts_[static_cast<std::size_t>(e) * element_dofs()]; }
  /// Adds s times the N x N element matrix ke (stored column by column) into A's values
  /// through the column starts: N = element_dofs() fixed at compile time, so the adds
  /// unroll into runs of consecutive values (contiguous_columns() only).
  template <int N>
  void add_scaled_block(int e, const double* ke, double s, SparseMatrix& A) const {
    const int* start = &starts_[static_cast<std::size_t>(e) * N];
    double* v = A.valuePtr();
    // Fixed-size maps: the runs do not overlap ke, so each is a vector multiply-add.
    using Column = Eigen::Matrix<double, N, 1>;
    for (int b = 0; b < N; ++b) Eigen::Map<Column>(v + start[b]) += s * Eigen::Map<const Column>(ke + b * N);
  }
  /// The same without the scale.
  template <int N>
  void add_block(int e, const double* ke, SparseMatrix& A) const {
    const int* start = &starts_[static_cast<std::size_t>(e) * N];
    double* v = A.valuePtr();
    using Column = Eigen::Matrix<double, N, 1>;
    for (int b = 0; b < N; ++b) Eigen::Map<Column>(v + start[b]) += Eigen::Map<const Column>(ke + b * N);
  }
  /// Sets all values of A to zero (pattern kept).
  static void clear(SparseMatrix& A);

 private:
  Field field_;
  int n_;
  SparseMatrix pattern_;
  std::vector<int> dofs_;
  std::vector<int> positions_;
  bool contiguous_ = false;
  std::vector<int> starts_;  // per element and local column: position of local row 0
};

}  // namespace vmbeam::fem
