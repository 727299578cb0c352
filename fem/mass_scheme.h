// The element mass schemes (consistent, lumped, blended, centroid) and the bar masses they build.
#pragma once

#include "fem/element_kernels.h"

namespace vmbeam::fem {

/// How the element mass is formed from m(x, t) (docs/accuracy.md):
/// - consistent: m integrated against the shape functions;
/// - lumped: row-sum for the bar, HRZ for the beam;
/// - blended: the bar mass (M_c + M_l) / 2, whose dispersion error is fourth order in kh
///   (Marfurt 1984; Christon 1999); the beam mass consistent;
/// - centroid: each bar element's mass as a point at its centre of mass (rank one), which
///   with the trapezoidal rule at Courant number c dt / h = 1 propagates every mode of a
///   uniform bar at its exact frequency (docs/accuracy.md Sec. 2); the beam mass consistent.
enum class MassScheme { consistent, lumped, blended, centroid };

/// Share of the consistent bar mass kept in the centroid scheme, so that the assembled mass
/// stays positive definite (the rank-one element masses alone leave the sawtooth mode
/// massless). Its effect on the phase of the paper case is below 1e-5 of a period
/// (docs/accuracy.md Sec. 2).
inline constexpr double centroid_consistent_share = 1e-8;

/// True for the schemes whose bar mass is a transform of the consistent one
/// (scheme_bar_mass), the beam mass staying consistent.
constexpr bool transforms_bar_mass(MassScheme s) {
  return s == MassScheme::blended || s == MassScheme::centroid;
}

/// The bar element mass of a blended or centroid scheme from the consistent one M_c (any
/// line density, integrated by the element's rule). Blended: (M_c + lump_bar(M_c)) / 2.
/// Centroid: (1 - s) w w^T / W + s M_c with w = M_c 1 = int m N dx, W = w_0 + w_1 and
/// s = centroid_consistent_share: the element's mass W at its centre of mass, whose shape
/// function values are w / W. Both keep the row sums (the nodal loads of a rigid
/// acceleration) and so the total mass and its first moment. Other schemes: M_c unchanged.
inline Mat2 scheme_bar_mass(MassScheme s, const Mat2& consistent) {
  switch (s) {
    case MassScheme::blended: return 0.5 * (consistent + lump_bar(consistent));
    case MassScheme::centroid: {
      const Vec2 w = consistent.rowwise().sum();
      const double W = w.sum();
      if (!(W > 0.0)) return consistent;  // an element with no mass has nothing to place
      return (1.0 - centroid_consistent_share) * (w * w.transpose()) / W +
             centroid_consistent_share * consistent;
    }
    case MassScheme::consistent:
    case MassScheme::lumped: break;
  }
  return consistent;
}

/// d/dt of scheme_bar_mass(s, M_c(t)) from M_c and its rate dM_c/dt (a burning front's
/// concentrated rate included in the rate). Blended is linear in M_c; centroid by the
/// product rule on w w^T / W.
inline Mat2 scheme_bar_mass_rate(MassScheme s, const Mat2& consistent, const Mat2& consistent_rate) {
  if (s != MassScheme::centroid) return scheme_bar_mass(s, consistent_rate);
  const Vec2 w = consistent.rowwise().sum();
  const Vec2 wr = consistent_rate.rowwise().sum();
  const double W = w.sum(), Wr = wr.sum();
  if (!(W > 0.0)) return consistent_rate;
  const Mat2 outer = (w * wr.transpose() + wr * w.transpose()) / W - (w * w.transpose()) * (Wr / (W * W));
  return (1.0 - centroid_consistent_share) * outer + centroid_consistent_share * consistent_rate;
}

}  // namespace vmbeam::fem
