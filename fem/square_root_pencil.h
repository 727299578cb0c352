// The pencil (K + K_G(P), M) of one field as sums of squares of element rows, for accurate modes.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <span>
#include <vector>

#include "fem/banded_qr.h"
#include "fem/structural_matrices.h"

namespace vmbeam::fem {

/// What a row of the square-root form stands for.
enum class RowKind {
  stiffness,    ///< sqrt(EA h) N' (bar strain) or sqrt(EI w_q h/2) N''(xi_q) (beam curvature)
  tension,      ///< sqrt(P_q w_q h/2) N'(xi_q) where the axial force P_q > 0
  compression,  ///< sqrt(-P_q w_q h/2) N'(xi_q) where P_q < 0 (enters with a minus sign)
  mass,         ///< sqrt(m_q w_q h/2) N(xi_q), point masses, or sqrt(M_ii) of a lumped mass
};

/// The matrices of one field at one frozen time as K = S^T S, K_G = T^T T - C^T C and
/// M = Q^T Q with rows S (strain or curvature at Gauss points, weighted by EA or EI), T and C
/// (slope at Gauss points, weighted by the tensile and compressive parts of P) and Q (the
/// displacement at Gauss points, weighted by the line mass, plus the point masses):
/// the same integrals as StructuralMatrices assembles (docs/modal_accuracy.md, Sec. 3).
/// Quadratic forms and factors built from the rows never form K, whose round-off (of order
/// eps times its largest eigenvalue) destroys the low bending frequencies of a fine mesh.
///
/// Each row lives on the dofs of one element (consecutive, since nodes are numbered along
/// x), and rows are visited in element order, which is the order BandedQR needs.
class SquareRootPencil {
 public:
  /// `P_q` is the axial force at sm.quadrature_x() (empty: unstressed; used by fields with
  /// lateral dofs). `M` is the assembled mass at time t, read for the lumped scheme only.
  SquareRootPencil(const StructuralMatrices& sm, double t, std::span<const double> P_q,
                   const SparseMatrix& M);

  const StructuralMatrices& matrices() const { return sm_; }
  int size() const { return sm_.size(); }
  /// Dofs a row spans: the element's.
  int bandwidth() const { return sm_.assembler().element_dofs(); }
  bool has_compression() const { return has_compression_; }
  double time() const { return t_; }

  /// The Rayleigh quotient x^T (K + K_G) x / x^T M x from the rows.
  double rayleigh_quotient(const Eigen::VectorXd& x) const { return rayleigh_quotient(x, nullptr); }
  /// The same, and in `error` an estimate of its round-off (docs/modal_accuracy.md, Sec. 5):
  /// a row product d = r . x carries an error of about s = eps sum_a |r_a x_a|, from the
  /// rounding of x (any vector stored in double) and of the sum, with random signs
  /// (Higham & Mary 2019, SIAM J. Sci. Comput. 41, A2815: probabilistic error analysis).
  /// The sum of squares then carries 2 sqrt(sum d^2 s^2) (first order, random) plus
  /// sum s^2 (the energy of the noise itself, which does not cancel: it is what a smooth
  /// shape's rounding excites in the highest modes, about eps^2 lambda_max |x|^2); the
  /// estimate is 10 times their sum over x^T M x.
  double rayleigh_quotient(const Eigen::VectorXd& x, double* error) const;
  /// y += s X^T X x for the rows of one kind.
  void add_product(RowKind kind, double s, const Eigen::VectorXd& x, Eigen::VectorXd& y) const;
  /// Factors [S; T; sqrt(-sigma) Q] (sigma < 0): R^T R = K + T^T T - sigma M.
  void factor(double sigma, BandedQR& qr) const;
  /// Factors the mass rows Q alone: R^T R = M.
  void factor_mass(BandedQR& qr) const;

  /// Bit of a kind in a mask of kinds.
  static constexpr unsigned bit(RowKind k) { return 1u << static_cast<unsigned>(k); }
  static constexpr unsigned all_kinds = 0xFu;
  /// Calls f(kind, first dof, values) for every row whose kind is in `kinds`, in
  /// non-decreasing first dof.
  template <class F>
  void for_each_row(F&& f, unsigned kinds = all_kinds) const;

 private:
  // Rows of element e (and the point masses in it), first dof dof(e, 0).
  template <class F>
  void element_rows(int e, F&& f, unsigned kinds) const;

  const StructuralMatrices& sm_;
  double t_;
  std::vector<double> P_q_;       // axial force at the Gauss points (empty: none)
  std::vector<double> m_q_;       // line mass at the Gauss points
  std::vector<double> lumped_;    // diagonal of a lumped M (empty: consistent)
  std::vector<std::vector<int>> points_by_element_;
  bool has_compression_ = false;
};

template <class F>
void SquareRootPencil::element_rows(int e, F&& f, unsigned kinds) const {
  const Body& body = sm_.body();
  const Mesh& mesh = body.mesh();
  const Field field = sm_.field();
  const int nd = bandwidth();
  const int first = sm_.assembler().dof(e, 0);
  const double h = mesh.element_length(e);
  const Section& sec = body.element_section(e);
  const numerics::GaussRule& rule = numerics::gauss_legendre(sm_.quadrature_points());
  const int nq = rule.size();
  // Local dofs of the bar and beam parts in the element's dof order (frame: u, y, theta).
  const int bar[2] = {0, field == Field::frame ? 3 : 1};
  const int beam[4] = {field == Field::frame ? 1 : 0, field == Field::frame ? 2 : 1,
                       field == Field::frame ? 4 : 2, field == Field::frame ? 5 : 3};
  std::array<double, 6> v{};
  auto emit_bar = [&](RowKind kind, double scale, const Vec2& n) {
    v.fill(0.0);
    for (int a = 0; a < 2; ++a) v[bar[a]] = scale * n(a);
    f(kind, first, std::span<const double>(v.data(), nd));
  };
  auto emit_beam = [&](RowKind kind, double scale, const Vec4& n) {
    v.fill(0.0);
    for (int a = 0; a < 4; ++a) v[beam[a]] = scale * n(a);
    f(kind, first, std::span<const double>(v.data(), nd));
  };
  if ((kinds & bit(RowKind::stiffness)) != 0) {
    if (has_axial(field)) emit_bar(RowKind::stiffness, std::sqrt(sec.EA() * h), bar_shape_dx(h));
    if (has_lateral(field)) {
      // EI N''^T N'' is quadratic in xi: the 2-point rule integrates it exactly.
      const numerics::GaussRule& two = numerics::gauss_legendre(2);
      for (int q = 0; q < 2; ++q)
        emit_beam(RowKind::stiffness, std::sqrt(sec.EI() * two.weights[q] * 0.5 * h),
                  beam_shape_dxx(two.points[q], h));
    }
  }
  if (has_lateral(field) && !P_q_.empty() && (kinds & (bit(RowKind::tension) | bit(RowKind::compression))) != 0) {
    for (int q = 0; q < nq; ++q) {
      const double c = P_q_[static_cast<std::size_t>(e) * nq + q] * rule.weights[q] * 0.5 * h;
      if (c > 0.0 && (kinds & bit(RowKind::tension)) != 0)
        emit_beam(RowKind::tension, std::sqrt(c), beam_shape_dx(rule.points[q], h));
      if (c < 0.0 && (kinds & bit(RowKind::compression)) != 0)
        emit_beam(RowKind::compression, std::sqrt(-c), beam_shape_dx(rule.points[q], h));
    }
  }
  if (!lumped_.empty() || (kinds & bit(RowKind::mass)) == 0) return;
  for (int q = 0; q < nq; ++q) {
    const double c = m_q_[static_cast<std::size_t>(e) * nq + q] * rule.weights[q] * 0.5 * h;
    if (c <= 0.0) continue;
    if (has_axial(field)) emit_bar(RowKind::mass, std::sqrt(c), bar_shape(rule.points[q]));
    if (has_lateral(field)) emit_beam(RowKind::mass, std::sqrt(c), beam_shape(rule.points[q], h));
  }
  // The consistent distribution of StructuralMatrices: translation m N N^T, rotary inertia
  // I N'^T N'.
  for (int k : points_by_element_[e]) {
    const PointMass& p = body.point_masses()[k];
    const double xi = 2.0 * (p.x - mesh.x[mesh.elements[e].n0]) / h - 1.0;
    if (has_axial(field)) emit_bar(RowKind::mass, std::sqrt(p.mass), bar_shape(xi));
    if (has_lateral(field)) {
      emit_beam(RowKind::mass, std::sqrt(p.mass), beam_shape(xi, h));
      if (p.inertia > 0.0) emit_beam(RowKind::mass, std::sqrt(p.inertia), beam_shape_dx(xi, h));
    }
  }
}

template <class F>
void SquareRootPencil::for_each_row(F&& f, unsigned kinds) const {
  const Mesh& mesh = sm_.body().mesh();
  const int dpn = dofs_per_node(sm_.field());
  const bool lumped = (kinds & bit(RowKind::mass)) != 0;
  auto diagonal_rows = [&](int node) {
    for (int c = 0; c < dpn; ++c) {
      const int i = node * dpn + c;
      if (lumped_[i] > 0.0) {
        const double r = std::sqrt(lumped_[i]);
        f(RowKind::mass, i, std::span<const double>(&r, 1));
      }
    }
  };
  for (int e = 0; e < mesh.element_count(); ++e) {
    element_rows(e, f, kinds);
    // A lumped mass is diagonal: node e's rows start at or after element e's first dof and
    // before element e + 1's.
    if (lumped && !lumped_.empty()) diagonal_rows(mesh.elements[e].n0);
  }
  if (lumped && !lumped_.empty()) diagonal_rows(mesh.elements.back().n1);
}

}  // namespace vmbeam::fem
