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
    const Mat2& b = bar_nn_.back();
    bar_packed_.insert(bar_packed_.end(), {b(0, 0), b(0, 1), b(1, 1)});
    const Mat4& m = beam_nn_.back();
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r <= c; ++r) beam_packed_.push_back(m(r, c));
  }
}

namespace {

// s_k = sum_q m_q T_qk over the packed tables (K entries per point), q in order from zero
// (the sums of bar_mass and beam_mass, the same doubles). Q fixed at compile time unrolls
// the whole sum; Q = 0 is the run-time count n.
template <int K, int Q>
void packed_sums(const double* m_q, const double* table, int n, double* s) {
  const int points = Q > 0 ? Q : n;
  // Local sums: s may alias m_q or the table as far as the compiler knows, which would
  // store every partial sum; the sums in registers are vector adds over k.
  double acc[K];
  for (int k = 0; k < K; ++k) acc[k] = 0.0;
  for (int q = 0; q < points; ++q)
    for (int k = 0; k < K; ++k) acc[k] += m_q[q] * table[q * K + k];
  for (int k = 0; k < K; ++k) s[k] = acc[k];
}

template <int K>
void packed_sums(const double* m_q, const double* table, int n, double* s) {
  switch (n) {
    case 2: return packed_sums<K, 2>(m_q, table, n, s);
    case 3: return packed_sums<K, 3>(m_q, table, n, s);
    case 4: return packed_sums<K, 4>(m_q, table, n, s);
    case 5: return packed_sums<K, 5>(m_q, table, n, s);
    case 6: return packed_sums<K, 6>(m_q, table, n, s);
    default: return packed_sums<K, 0>(m_q, table, n, s);
  }
}

// packed_sums for `count` elements of n points each, one after the other.
template <int K, int Q>
void packed_sums_run(const double* m_q, const double* table, int n, std::size_t count, double* s) {
  const std::size_t points = static_cast<std::size_t>(Q > 0 ? Q : n);
  for (std::size_t e = 0; e < count; ++e) packed_sums<K, Q>(m_q + e * points, table, n, s + e * K);
}

template <int K>
void packed_sums_run(const double* m_q, const double* table, int n, std::size_t count, double* s) {
  switch (n) {
    case 2: return packed_sums_run<K, 2>(m_q, table, n, count, s);
    case 3: return packed_sums_run<K, 3>(m_q, table, n, count, s);
    case 4: return packed_sums_run<K, 4>(m_q, table, n, count, s);
    case 5: return packed_sums_run<K, 5>(m_q, table, n, count, s);
    case 6: return packed_sums_run<K, 6>(m_q, table, n, count, s);
    default: return packed_sums_run<K, 0>(m_q, table, n, count, s);
  }
}

}  // namespace

void KernelTables::bar_mass_sums(const double* m_q, std::size_t count, double* s) const {
  packed_sums_run<3>(m_q, bar_packed_.data(), points(), count, s);
}

void KernelTables::beam_mass_sums(const double* m_q, std::size_t count, double* s) const {
  packed_sums_run<10>(m_q, beam_packed_.data(), points(), count, s);
}

void KernelTables::bar_mass_values(const double* m_q, double h, double* out) const {
  double s[3];
  packed_sums<3>(m_q, bar_packed_.data(), points(), s);
  bar_mass_block(s, h, out);
}

void KernelTables::beam_mass_values(const double* m_q, double h, double* out) const {
  double s[10];
  packed_sums<10>(m_q, beam_packed_.data(), points(), s);
  beam_mass_block(s, h, out);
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
