// Quasi-static axial force P_s(x, t) of the free body under its end forces and inertial relief.
#pragma once

#include <span>
#include <vector>

#include "fem/body.h"
#include "numerics/end_forces.h"
#include "numerics/gauss_legendre.h"

namespace vmbeam::fem {

/// The end forces the body carries (F_f +x at x = +L/2, F_a -x at x = -L/2).
using numerics::EndForces;

/// The quasi-static force at fixed points, with the quadrature set up once so repeated
/// evaluations (every time step) allocate nothing.
class QuasiStaticAxialForce {
 public:
  /// Points x must ascend (e.g. the Gauss points of a StructuralMatrices).
  QuasiStaticAxialForce(const Body& body, std::vector<double> x);
  /// P at the points at time t (see quasi_static_axial_force).
  void evaluate(double t, const EndForces& ends, std::span<double> P) const;
  /// The gas mass flow through each point, Mdot(x) = -int_x^{L/2} dm/dt dxi (paper 4.1,
  /// the closed forward end at +L/2): what burns forward of x flows aft through it, a
  /// burning front's concentrated rate included.
  void mass_flow(double t, std::span<double> Mdot) const;
  const std::vector<double>& points() const { return x_; }

 private:
  /// Fills out[k] = int_{-L/2}^{x_k} density(e, xi) dxi (line density only, at time t, split
  /// at the grains' breakpoints) and returns the integral over the whole length.
  template <class Density>
  double aft_integral(double t, Density&& density, std::span<double> out) const;

  const Body& body_;
  std::vector<double> x_;
  numerics::GaussRule rule_;
};

/// Fills P at the given body coordinates (ascending) from the equilibrium of the part aft
/// of each point accelerating with the body: P(x) = F_a + (T / M) m_aft(x), where m_aft(x)
/// is the mass (line and point masses) aft of x. Gravity drops out in body axes (its body
/// force and its share of the inertial relief cancel, paper 5.9). P(+L/2) = F_f, tension
/// positive (DESIGN section 1, sign note). For the uniform paper case
/// P(x) = F_a + T (x + L/2) / L.
void quasi_static_axial_force(const Body& body, double t, const EndForces& ends,
                              std::span<const double> x, std::span<double> P);

/// Static elongation u(+L/2) - u(-L/2) = int P_s / EA dx under the quasi-static force at
/// time t, by Gauss quadrature with `quadrature_points` per element: the level a step
/// response from rest oscillates about (paper case: (F_a + F_f) L / (2 EA)).
double static_elongation(const Body& body, double t, const EndForces& ends, int quadrature_points);

}  // namespace vmbeam::fem
