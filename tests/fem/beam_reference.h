// Independent reference eigenvalues for the modal tests: the continuous free-free beam under a
// linear axial force (power series) and the discrete free-free bar (closed form).
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <vector>

namespace vmbeam::fem::test_support {

/// EI y'''' - (P y')' = lambda m y on [-s, s] with P = a + b x, EI and m constant, and the
/// free ends of the paper (3.40-3.41): y'' = 0 and EI y''' - P y' = 0 at x = +-s.
struct LinearlyPrestressedBeam {
  long double EI, m, a, b, s;
};

/// det of the 4 x 4 boundary-condition matrix of the four power-series solutions
/// y = sum d_n (x/s)^n with (d_0..d_3) the unit vectors. The series follows from the
/// equation term by term: EI (n+1)(n+2)(n+3)(n+4) d_{n+4} = a s^2 (n+1)(n+2) d_{n+2}
/// + b s^3 (n+1)^2 d_{n+1} + lambda m s^4 d_n; the coefficients are polynomial, so the series
/// converges on the whole body (300 terms in long double reach round-off for
/// sqrt(lambda m / EI) s^2 < 60).
inline long double boundary_determinant(const LinearlyPrestressedBeam& p, long double lambda) {
  using T = long double;
  constexpr int terms = 300;
  Eigen::Matrix<T, 4, 4> B;
  const T s = p.s, s2 = s * s, s3 = s2 * s, s4 = s2 * s2;
  for (int basis = 0; basis < 4; ++basis) {
    T d[terms] = {};
    d[basis] = 1.0L;
    for (int n = 0; n + 4 < terms; ++n)
      d[n + 4] = (p.a * s2 * (n + 1) * (n + 2) * d[n + 2] + p.b * s3 * T(n + 1) * (n + 1) * d[n + 1] +
                  lambda * p.m * s4 * d[n]) /
                 (p.EI * T(n + 1) * (n + 2) * (n + 3) * (n + 4));
    for (int side = 0; side < 2; ++side) {
      const T sign = side == 0 ? 1.0L : -1.0L;
      // s y', s^2 y'', s^3 y''' at x = sign * s.
      T y1 = 0, y2 = 0, y3 = 0, power = 1;  // power = sign^(n-1)
      for (int n = 1; n < terms; ++n) {
        y1 += n * d[n] * power;
        y2 += T(n) * (n - 1) * d[n] * power * sign;
        y3 += T(n) * (n - 1) * (n - 2) * d[n] * power;
        power *= sign;
      }
      const T P = p.a + p.b * sign * s;
      B(2 * side, basis) = y2;
      B(2 * side + 1, basis) = y3 - P * s2 / p.EI * y1;
    }
  }
  return B.determinant();
}

/// The eigenvalues lambda with sign(lambda) sqrt|lambda| in (w_lo, w_hi): sign changes of the
/// determinant on `steps` equal steps in w, each refined by bisection to round-off. The rigid
/// translation's root lambda = 0 is returned when the range crosses it as a sign change (a
/// double root, without prestress, is not).
inline std::vector<double> beam_eigenvalues(const LinearlyPrestressedBeam& p, double w_lo, double w_hi, int steps) {
  auto lambda_of = [](long double w) { return std::copysign(w * w, w); };
  std::vector<double> roots;
  long double x0 = lambda_of(w_lo), f0 = boundary_determinant(p, x0);
  for (int i = 1; i <= steps; ++i) {
    const long double x1 = lambda_of(w_lo + (w_hi - w_lo) * i / steps);
    const long double f1 = boundary_determinant(p, x1);
    if ((f0 < 0) != (f1 < 0)) {
      long double lo = x0, hi = x1, flo = f0;
      for (int it = 0; it < 200; ++it) {
        const long double mid = 0.5L * (lo + hi);
        if (mid == lo || mid == hi) break;
        const long double fm = boundary_determinant(p, mid);
        if ((fm < 0) == (flo < 0)) {
          lo = mid;
          flo = fm;
        } else {
          hi = mid;
        }
      }
      roots.push_back(static_cast<double>(0.5L * (lo + hi)));
    }
    x0 = x1;
    f0 = f1;
  }
  return roots;
}

/// Exact eigenvalue k (1, 2, ...) of the free-free bar of n linear elements with consistent
/// mass, uniform EA and m: u_j = cos(j k pi / n) solves every nodal equation, so
/// w^2 = (6 EA / (m h^2)) (1 - cos t) / (2 + cos t), t = k pi / n.
inline double bar_eigenvalue(double EA, double m, double L, int n, int k) {
  const double h = L / n, t = k * 3.14159265358979323846 / n;
  const double one_minus_cos = 2.0 * std::sin(0.5 * t) * std::sin(0.5 * t);
  return 6.0 * EA / (m * h * h) * one_minus_cos / (2.0 + std::cos(t));
}

}  // namespace vmbeam::fem::test_support
