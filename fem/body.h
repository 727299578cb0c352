// The element model of the body: mesh, case sections, grains and point masses.
#pragma once

#include <memory>
#include <vector>

#include "fem/grain.h"
#include "fem/mesh.h"

namespace vmbeam::fem {

/// Case properties of one axial segment (constant in time: the propellant has no stiffness).
struct Section {
  double E = 0.0;
  double area = 0.0;       ///< case cross-section area A_C
  double I = 0.0;          ///< second moment of the case section
  double case_mass = 0.0;  ///< case mass per unit length (without propellant)
  double EA() const { return E * area; }
  double EI() const { return E * I; }
};

/// A concentrated mass (payload, nozzle, closure) at body coordinate x.
struct PointMass {
  double mass = 0.0;
  double inertia = 0.0;  ///< rotary inertia about the lateral axis through the point
  double x = 0.0;
};

/// Mesh + per-segment sections and grains + point masses. Immutable once built.
class Body {
 public:
  /// One section and one grain per segment (a grain with concentrated rates, such as an
  /// end-burner, must not be shared by two segments: its rate would count twice).
  Body(Mesh mesh, std::vector<Section> sections,
       std::vector<std::shared_ptr<const Grain>> grains, std::vector<PointMass> points);

  const Mesh& mesh() const { return mesh_; }
  const Section& section(int segment) const { return sections_[segment]; }
  const Section& element_section(int e) const { return sections_[mesh_.elements[e].segment]; }
  const Grain& element_grain(int e) const { return *grains_[mesh_.elements[e].segment]; }
  const Grain& segment_grain(int segment) const { return *grains_[segment]; }
  const std::vector<PointMass>& point_masses() const { return points_; }
  int segment_count() const { return static_cast<int>(sections_.size()); }
  double length() const { return mesh_.length(); }

  /// Mass per unit length m(x, t) = m_case + m_prop inside element e.
  double line_mass(int e, double x, double t) const;
  /// Its time rate dm/dt inside element e.
  double line_mass_rate(int e, double x, double t) const;
  /// Total mass M(t), first moment S(t) = int m x dx + sum m_p x_p, and second moment
  /// J(t) = int m x^2 dx + sum (m_p x_p^2 + I_p), by Gauss quadrature of the line mass on
  /// each piece of an element where the grain is smooth (Grain::next_breakpoint).
  struct MassMoments {
    double mass = 0.0;
    double first = 0.0;
    double second = 0.0;
  };
  /// With every grain separable in time (Grain::separable_in_time) the default rule's moments
  /// are a constant part plus each segment's time_factor(t) times its profile's moments, both
  /// integrated once at construction by the same rule: no quadrature per call, so a history
  /// row's centre of mass costs a few operations (docs/benchmark.md, "The output row").
  MassMoments mass_moments(double t, int quadrature_points = kMomentRule) const;
  /// The Gauss rule of mass_moments by default (points per smooth piece of an element).
  static constexpr int kMomentRule = 8;
  /// Total mass rate dM/dt = int dm/dt dx plus the grains' concentrated rates (a burning
  /// front's), split as mass_moments (point masses are constant); minus the mass flow the
  /// burning grain sends to the nozzle (4.1 at x = -L/2).
  double mass_rate(double t, int quadrature_points = 8) const;
  /// The moments of the mass rate, int x^k dm/dt dx (k = 0, 1, 2, in mass, first, second)
  /// plus the grains' concentrated rates, split as mass_moments; `mass` is mass_rate(t).
  MassMoments rate_moments(double t, int quadrature_points = 8) const;
  /// The time the last grain is exhausted.
  double burnout_time() const;

 private:
  Mesh mesh_;
  std::vector<Section> sections_;
  std::vector<std::shared_ptr<const Grain>> grains_;
  std::vector<PointMass> points_;
  // The separable form of mass_moments' default rule: empty unless every grain is separable.
  MassMoments constant_moments_;
  std::vector<MassMoments> profile_moments_;  // per segment: int p(x) x^j dx over its elements
};

}  // namespace vmbeam::fem
