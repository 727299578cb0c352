#include "fem/gyroscopic_matrix.h"

#include <stdexcept>

namespace vmbeam::fem {

Mat4 beam_slope_rate(const GaussRule& rule, const double* c_q, double h) {
  Mat4 out = Mat4::Zero();
  for (int q = 0; q < rule.size(); ++q) {
    const double s = rule.points[q];
    out.noalias() += (c_q[q] * rule.weights[q] * 0.5 * h) * beam_shape(s, h) * beam_shape_dx(s, h).transpose();
  }
  return out;
}

SlopeRateMatrix::SlopeRateMatrix(const StructuralMatrices& sm)
    : assembler_(sm.assembler()), nq_(sm.quadrature_points()) {
  if (sm.field() != Field::lateral) throw std::invalid_argument("SlopeRateMatrix: lateral field only");
  const Mesh& mesh = sm.body().mesh();
  const GaussRule& rule = numerics::gauss_legendre(nq_);
  table_.resize(static_cast<std::size_t>(mesh.element_count()) * nq_ * 16);
  double* t = table_.data();
  for (int e = 0; e < mesh.element_count(); ++e) {
    const double h = mesh.element_length(e);
    for (int q = 0; q < nq_; ++q) {
      const double s = rule.points[q];
      const Mat4 w = (rule.weights[q] * 0.5 * h) * beam_shape(s, h) * beam_shape_dx(s, h).transpose();
      for (int k = 0; k < 16; ++k) *t++ = w.data()[k];
    }
  }
}

void SlopeRateMatrix::add(std::span<const double> c_q, SparseMatrix& A) const {
  const std::size_t ne = table_.size() / (16 * static_cast<std::size_t>(nq_));
  if (c_q.size() != ne * nq_) throw std::invalid_argument("SlopeRateMatrix::add: wrong c size");
  const double* t = table_.data();
  double ce[16];
  for (std::size_t e = 0; e < ne; ++e) {
    for (double& v : ce) v = 0.0;
    for (int q = 0; q < nq_; ++q) {
      const double c = c_q[e * nq_ + q];
      for (int k = 0; k < 16; ++k) ce[k] += c * t[k];
      t += 16;
    }
    assembler_.add_scaled(static_cast<int>(e), ce, 1.0, A);
  }
}

}  // namespace vmbeam::fem
