// The propellant grain: propellant mass per unit length m_prop(x, t) and its time rate.
#pragma once

#include <functional>
#include <limits>
#include <memory>
#include <span>
#include <vector>

namespace vmbeam::fem {

/// A concentrated part of the propellant's time rate: dm_prop/dt holds rate * delta(x - x_p).
/// A burning front carries its rate so: the propellant at a point goes from present to gone
/// in an instant as the front passes it (docs/grains.md, Sec. 3).
struct PointRate {
  double x = 0.0;     ///< body coordinate of the front
  double rate = 0.0;  ///< mass per unit time (<= 0 while burning, 0 otherwise)
};

class Grain;

/// m_prop at a fixed set of points at many times (the Gauss points of a mesh, refilled every
/// step), made for its points by Grain::point_sampler. It may keep what depends on the points
/// alone (a table's x interval of each point) and what changes seldom in time (a table's two
/// rows at the points within one time interval), so it holds state and is used from one
/// thread; the grain it samples stays immutable and may be shared.
class GrainPointSampler {
 public:
  virtual ~GrainPointSampler() = default;
  /// The number of points.
  virtual std::size_t size() const = 0;
  /// m_prop(x_i, t) at the points into m (size() values), each the same double as
  /// Grain::mass(x_i, t). No allocation.
  virtual void mass_at(double t, std::span<double> m) = 0;
};

/// The one door through which time enters the material data (the case's EA, EI and mass
/// stay constant; paper Sec. 1.3, 4.1: the propellant carries no stiffness).
class Grain {
 public:
  virtual ~Grain() = default;
  /// Propellant mass per unit length at body coordinate x and time t (>= 0).
  virtual double mass(double x, double t) const = 0;
  /// m_prop(x_i, t) for every point x_i into m_i (m.size() == x.size()), each value the
  /// same double as mass(x_i, t). M(t) is refilled from the mass at all Gauss points of a
  /// segment at one time, so a grain can do its time interpolation once per call instead of
  /// once per point; points in increasing order are the fast case (a table walks its x
  /// entries forward), any order is correct. The default calls mass() point by point.
  virtual void mass_at(std::span<const double> x, double t, std::span<double> m) const;
  /// A sampler of m_prop at the points x, for a caller that asks at the same points at many
  /// times (fem::LineMassSampler); the grain must outlive it. The default keeps the points
  /// and calls mass_at.
  virtual std::unique_ptr<GrainPointSampler> point_sampler(std::vector<double> x) const;
  /// Time rate d m_prop / dt at (x, t) (<= 0 while burning, 0 after burnout), without the
  /// concentrated rates of point_rate().
  virtual double rate(double x, double t) const = 0;
  /// Time at which the grain is exhausted everywhere.
  virtual double burnout_time() const = 0;
  /// True when m_prop does not depend on x (the paper's uniform burn, 4.2): the mass
  /// matrices are then a constant matrix scaled in time, refilled without quadrature.
  virtual bool uniform_in_x() const { return false; }
  /// True when m_prop(x, t) = mass_profile(x) * time_factor(t) for every x and t, with no
  /// breakpoints and no concentrated rates: M(t) is then a constant case part plus
  /// time_factor(t) times one constant matrix of the profile (and dM/dt time_factor_rate(t)
  /// times that matrix), refilled by one combination of precomputed values. A grain uniform
  /// in x is separable with the profile 1.
  virtual bool separable_in_time() const { return uniform_in_x(); }
  /// The x-profile p(x) of a separable grain (1 for a grain uniform in x).
  virtual double mass_profile(double /*x*/) const { return 1.0; }
  /// The time factor s(t) of a separable grain, m_prop = p(x) s(t) (m_prop itself for a
  /// grain uniform in x).
  virtual double time_factor(double t) const { return mass(0.0, t); }
  /// Its time derivative ds/dt (the rate itself for a grain uniform in x).
  virtual double time_factor_rate(double t) const { return rate(0.0, t); }
  /// The first body coordinate after x (strictly) where m_prop(., t) or its rate is not
  /// smooth (a jump at a burning front, a kink at a table's x entry), +infinity if none.
  /// Integrals over x are split there, so that a Gauss rule on each piece integrates a
  /// smooth function instead of a step (which would cost O(h) and a jump in M(t) each time
  /// the front crosses a Gauss point).
  virtual double next_breakpoint(double /*x*/, double /*t*/) const {
    return std::numeric_limits<double>::infinity();
  }
  /// How many concentrated rates the grain has (a burning front has one). A grain with
  /// concentrated rates belongs to one segment.
  virtual int point_rate_count() const { return 0; }
  /// The k-th concentrated rate at time t, 0 <= k < point_rate_count().
  virtual PointRate point_rate(int /*k*/, double /*t*/) const { return {}; }
  /// The first time at which m_prop is zero somewhere on the grain while the rest may still
  /// burn: burnout_time() for a grain that burns out everywhere at once, earlier for a
  /// grain burning out point by point (0 for an end-burner, whose propellant is gone
  /// behind the front as soon as it moves). A segment without case mass has a vanishing
  /// mass per length from this time on.
  virtual double depletion_time() const { return burnout_time(); }
};

/// Calls piece(a_i, b_i) for the consecutive pieces of [a, b] between the grain's
/// breakpoints at time t, so that m_prop(., t) and its rate are smooth on each piece.
template <class Piece>
void for_each_smooth_piece(const Grain& grain, double a, double b, double t, Piece&& piece) {
  double x = a;
  while (x < b) {
    double next = grain.next_breakpoint(x, t);
    if (!(next > x) || next > b) next = b;
    piece(x, next);
    x = next;
  }
}

/// Propellant mass int_a^b m_prop(x, t) dx by Gauss quadrature with `points` per smooth
/// piece (exact for a piecewise polynomial of degree < 2 points).
double propellant_mass(const Grain& grain, double a, double b, double t, int points = 8);
/// First moment int_a^b x m_prop(x, t) dx, the same way.
double propellant_moment(const Grain& grain, double a, double b, double t, int points = 8);
/// The propellant's time rate over [a, b]: int_a^b dm_prop/dt dx plus every concentrated
/// rate of the grain (the grain is taken to belong to [a, b]); minus the gas it makes.
double propellant_mass_rate(const Grain& grain, double a, double b, double t, int points = 8);
/// The smallest m_prop(x, t) over [a, b], from the values at the ends and on each side of
/// every breakpoint (exact for a grain linear in x between breakpoints).
double propellant_mass_min(const Grain& grain, double a, double b, double t);

/// Uniform burn of the paper (5.15): m_prop = m_prop0 - r t until the propellant is gone,
/// then zero. The burn rate r is mass per unit length per unit time.
class UniformGrain final : public Grain {
 public:
  /// Initial propellant mass per length and burn rate (both > 0; rate 0 means no burn).
  UniformGrain(double initial_mass, double burn_rate);
  double mass(double x, double t) const override;
  void mass_at(std::span<const double> x, double t, std::span<double> m) const override;
  double rate(double x, double t) const override;
  double burnout_time() const override;
  bool uniform_in_x() const override { return true; }

 private:
  double m0_;
  double rate_;
};

/// A grain burning in step with a whole-motor mass-flow history: m_prop = m_prop0 (1 - f(t)),
/// with f the fraction burned (the history's integral over the grain's total propellant),
/// so what leaves the grain is exactly what the history sends through the nozzle.
class ProportionalGrain final : public Grain {
 public:
  /// fraction(t) in [0, 1] and its time derivative; burnout_time when fraction reaches 1.
  ProportionalGrain(double initial_mass, std::function<double(double)> fraction,
                    std::function<double(double)> fraction_rate, double burnout_time);
  double mass(double x, double t) const override;
  double rate(double x, double t) const override;
  double burnout_time() const override { return burnout_; }
  bool uniform_in_x() const override { return true; }

 private:
  double m0_;
  std::function<double(double)> fraction_, fraction_rate_;
  double burnout_;
};

}  // namespace vmbeam::fem
