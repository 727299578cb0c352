#include "fem/element_kernels.h"

namespace vmbeam::fem {

namespace {

// Hermite functions in xi with the rotation dofs scaled out: N = D Nr, D = diag(1, h/2, 1, h/2).
Vec4 hermite_ref(double s) {
  return {0.25 * (1 - s) * (1 - s) * (2 + s), 0.25 * (1 - s) * (1 - s) * (1 + s),
          0.25 * (1 + s) * (1 + s) * (2 - s), 0.25 * (1 + s) * (1 + s) * (s - 1)};
}

Vec4 hermite_ref_ds(double s) {
  return {0.75 * (s * s - 1), 0.25 * (3 * s * s - 2 * s - 1), 0.75 * (1 - s * s),
          0.25 * (3 * s * s + 2 * s - 1)};
}

Vec4 hermite_ref_dss(double s) {
  return {1.5 * s, 0.25 * (6 * s - 2), -1.5 * s, 0.25 * (6 * s + 2)};
}

Eigen::DiagonalMatrix<double, 4> rotation_scale(double h) {
  return Eigen::DiagonalMatrix<double, 4>(1.0, 0.5 * h, 1.0, 0.5 * h);
}

}  // namespace

Vec2 bar_shape(double xi) { return {0.5 * (1 - xi), 0.5 * (1 + xi)}; }

Vec4 beam_shape(double xi, double h) { return rotation_scale(h) * hermite_ref(xi); }

Vec4 beam_shape_dx(double xi, double h) {
  return (2.0 / h) * (rotation_scale(h) * hermite_ref_ds(xi));
}

Vec4 beam_shape_dxx(double xi, double h) {
  return (4.0 / (h * h)) * (rotation_scale(h) * hermite_ref_dss(xi));
}

Vec2 bar_shape_dx(double h) { return {-1.0 / h, 1.0 / h}; }

Mat2 bar_stiffness(double EA, double h) {
  Mat2 k;
  k << 1, -1, -1, 1;
  return (EA / h) * k;
}

Mat4 beam_stiffness(double EI, double h) {
  Mat4 k;
  const double h2 = h * h;
  k << 12, 6 * h, -12, 6 * h,
       6 * h, 4 * h2, -6 * h, 2 * h2,
       -12, -6 * h, 12, -6 * h,
       6 * h, 2 * h2, -6 * h, 4 * h2;
  return (EI / (h2 * h)) * k;
}

KernelTables::KernelTables(int quadrature_points) : rule_(numerics::gauss_legendre(quadrature_points)) {
  for (int q = 0; q < rule_.size(); ++q) {
    const double s = rule_.points[q], w = rule_.weights[q];
    const Vec2 nb = bar_shape(s);
    const Vec4 nr = hermite_ref(s), dr = hermite_ref_ds(s);
    bar_nn_.push_back(w * nb * nb.transpose());
    beam_nn_.push_back(w * nr * nr.transpose());
    beam_dd_.push_back(w * dr * dr.transpose());
  }
}

Mat2 KernelTables::bar_mass(const double* m_q, double h) const {
  Mat2 m = Mat2::Zero();
  for (int q = 0; q < points(); ++q) m += m_q[q] * bar_nn_[q];
  return (0.5 * h) * m;  // dx = (h/2) dxi
}

Mat4 KernelTables::beam_mass(const double* m_q, double h) const {
  Mat4 m = Mat4::Zero();
  for (int q = 0; q < points(); ++q) m += m_q[q] * beam_nn_[q];
  const auto d = rotation_scale(h);
  return (0.5 * h) * (d * m * d);
}

Mat4 KernelTables::beam_geometric(const double* P_q, double h) const {
  Mat4 g = Mat4::Zero();
  for (int q = 0; q < points(); ++q) g += P_q[q] * beam_dd_[q];
  const auto d = rotation_scale(h);
  // N' = (2/h) D Nr', dx = (h/2) dxi  ->  factor 2/h.
  return (2.0 / h) * (d * g * d);
}

Mat2 lump_bar(const Mat2& m) {
  return m.rowwise().sum().asDiagonal();
}

Mat4 lump_beam(const Mat4& m, double m_total) {
  const Vec4 d = m.diagonal();
  const double translational = d(0) + d(2);
  Mat4 l = Mat4::Zero();
  if (translational > 0.0) l.diagonal() = (m_total / translational) * d;
  return l;
}

}  // namespace vmbeam::fem
