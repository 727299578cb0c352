// The Galerkin matrix of a slope-rate force c(x) y_xt on the Hermite beam: the gas's Coriolis term.
#pragma once

#include <span>
#include <vector>

#include "fem/assembler.h"
#include "fem/element_kernels.h"
#include "fem/structural_matrices.h"

namespace vmbeam::fem {

/// Element matrix int_e c(x) N N'^T dx of the term c y_xt (row: test function N_i, column:
/// the slope N_j' of the velocity), from c at the n points of `rule` mapped to the element
/// of length h. For c = 2 m_F v this is the Coriolis force of the gas flowing at v relative
/// to the bending bore (Paidoussis 1998, eq. 3.38; docs/flow_terms.md Sec. 2).
Mat4 beam_slope_rate(const GaussRule& rule, const double* c_q, double h);

/// The assembled C_F = int c N N'^T dx of a lateral field on its shared pattern, refilled
/// in place from c at the Gauss points of a StructuralMatrices (quadrature_x() order): the
/// products w_q N N'^T of every element and point are tabulated once, so a refill is
/// O(elements * points * 16) with no allocation. C_F is not symmetric: its skew part is the
/// gyroscopic coupling, its symmetric part the jet damping (docs/flow_terms.md Sec. 3).
class SlopeRateMatrix {
 public:
  /// For the lateral field of `sm` (another field throws std::invalid_argument).
  explicit SlopeRateMatrix(const StructuralMatrices& sm);
  /// Adds int c N N'^T dx to A's values (A on sm's pattern; nothing is cleared).
  void add(std::span<const double> c_q, SparseMatrix& A) const;

 private:
  const Assembler& assembler_;
  int nq_;
  std::vector<double> table_;  // element, point, then 16 values column by column
};

}  // namespace vmbeam::fem
