// Element kernels as free functions on fixed-size matrices: 2-node bar and Hermite beam.
#pragma once

#include <Eigen/Dense>
#include <cstddef>
#include <vector>

#include "numerics/gauss_legendre.h"

namespace vmbeam::fem {

using numerics::GaussRule;

using Mat2 = Eigen::Matrix2d;
using Mat4 = Eigen::Matrix4d;
using Vec2 = Eigen::Vector2d;
using Vec4 = Eigen::Vector4d;

/// Linear bar shape functions at reference coordinate xi in [-1, 1].
Vec2 bar_shape(double xi);
/// Hermite cubic beam shape functions for the dofs (y0, theta0, y1, theta1) of an element
/// of length h at reference coordinate xi (theta = dy/dx).
Vec4 beam_shape(double xi, double h);
/// Their first derivatives d/dx.
Vec4 beam_shape_dx(double xi, double h);
/// Their second derivatives d^2/dx^2: the curvature operator, linear in xi.
Vec4 beam_shape_dxx(double xi, double h);
/// Derivatives d/dx of the linear bar shape functions: the strain operator, (-1, 1) / h.
Vec2 bar_shape_dx(double h);

/// Bar stiffness EA/h [[1, -1], [-1, 1]].
Mat2 bar_stiffness(double EA, double h);
/// Beam bending stiffness for constant EI (the exact Hermite integral of EI N''^T N'').
Mat4 beam_stiffness(double EI, double h);

/// Reference tables of the shape-function products at the quadrature points, shared by all
/// elements: mass and geometric stiffness are then weighted sums with the element's values
/// of m(x) or P(x) at the same points, so a new time or a new P refills them in O(points).
class KernelTables {
 public:
  explicit KernelTables(int quadrature_points);
  const GaussRule& rule() const { return rule_; }
  int points() const { return rule_.size(); }

  /// Consistent bar mass int m N^T N dx from m at the quadrature points (m_q, q = 0..n-1).
  Mat2 bar_mass(const double* m_q, double h) const;
  /// Consistent beam mass int m N^T N dx (translational inertia only).
  Mat4 beam_mass(const double* m_q, double h) const;
  /// Beam geometric stiffness int P N'^T N' dx from the axial force P at the quadrature
  /// points (P > 0 in tension); the unit-force tables are scaled by P point by point.
  Mat4 beam_geometric(const double* P_q, double h) const;
  /// bar_mass into its four values, column by column (the same doubles).
  void bar_mass_values(const double* m_q, double h, double* out) const;
  /// beam_mass into its sixteen values, column by column, from the ten distinct entries of
  /// the symmetric matrix (equal to beam_mass to round-off: the rotation scaling is applied
  /// as one factor per entry).
  void beam_mass_values(const double* m_q, double h, double* out) const;
  /// The packed sums of bar_mass_values for `count` consecutive elements: m_q holds
  /// count * points() values element by element, s receives count * 3 sums (entries (0,0),
  /// (0,1), (1,1) on the reference element, before the h/2 factor); the same doubles as
  /// bar_mass_values before its scaling. One call per run of elements, so the rule's loop
  /// is unrolled once for all of them.
  void bar_mass_sums(const double* m_q, std::size_t count, double* s) const;
  /// The same for beam_mass_values: count * 10 sums, the upper triangle column by column
  /// ((0,0), (0,1), (1,1), (0,2), (1,2), (2,2), (0,3), (1,3), (2,3), (3,3)), before the
  /// factors (h/2) d_r d_c with d = (1, h/2, 1, h/2).
  void beam_mass_sums(const double* m_q, std::size_t count, double* s) const;
  /// The bar's four values, column by column, from its three packed sums (bar_mass_sums) on
  /// an element of length h: dx = (h/2) dxi.
  static void bar_mass_block(const double* s, double h, double* out) {
    const double c = 0.5 * h;
    out[0] = c * s[0];
    out[1] = out[2] = c * s[1];
    out[3] = c * s[2];
  }
  /// The beam's sixteen values, column by column, from its ten packed sums (beam_mass_sums):
  /// (h/2) D m D with D = diag(1, h/2, 1, h/2), entry (r, c) scaled by (h/2) d_r d_c, each
  /// packed entry written to (r, c) and (c, r).
  static void beam_mass_block(const double* s, double h, double* out) {
    const double c1 = 0.5 * h, c2 = c1 * c1, c3 = c2 * c1;
    out[0] = c1 * s[0];
    out[1] = out[4] = c2 * s[1];
    out[5] = c3 * s[2];
    out[2] = out[8] = c1 * s[3];
    out[6] = out[9] = c2 * s[4];
    out[10] = c1 * s[5];
    out[3] = out[12] = c2 * s[6];
    out[7] = out[13] = c3 * s[7];
    out[11] = out[14] = c2 * s[8];
    out[15] = c3 * s[9];
  }

 private:
  GaussRule rule_;
  std::vector<double> bar_packed_;   // per point: w_q N N^T, entries (0,0), (0,1), (1,1)
  std::vector<double> beam_packed_;  // per point: w_q Nr Nr^T, the upper triangle by columns
  std::vector<Mat2> bar_nn_;   // w_q N N^T on the reference element
  std::vector<Mat4> beam_nn_;  // w_q Nr Nr^T with Nr the h-free Hermite functions
  std::vector<Mat4> beam_dd_;  // w_q Nr' Nr'^T (d/dxi)
};

/// Row-sum lumping of a bar mass (the exact total mass on the diagonal).
Mat2 lump_bar(const Mat2& m);
/// HRZ lumping (Hinton, Rock and Zienkiewicz 1976) of a beam mass with element mass
/// m_total: the consistent diagonal scaled so the translational terms add to m_total.
Mat4 lump_beam(const Mat4& m, double m_total);

}  // namespace vmbeam::fem
