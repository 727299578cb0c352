#include "fem/grain.h"

#include <algorithm>
#include <limits>

#include "numerics/gauss_legendre.h"

namespace vmbeam::fem {

namespace {

// int_a^b f(x) m_prop(x, t) dx, the rule on each smooth piece.
template <class Weight>
double weighted_mass(const Grain& grain, double a, double b, double t, int points, Weight&& f) {
  const numerics::GaussRule& rule = numerics::gauss_legendre(points);
  double sum = 0.0;
  for_each_smooth_piece(grain, a, b, t, [&](double p, double q) {
    sum += numerics::integrate([&](double x) { return f(x) * grain.mass(x, t); }, p, q, rule);
  });
  return sum;
}

// The default sampler: the points kept, Grain::mass_at at each time.
class BatchSampler final : public GrainPointSampler {
 public:
  BatchSampler(const Grain& grain, std::vector<double> x) : grain_(grain), x_(std::move(x)) {}
  std::size_t size() const override { return x_.size(); }
  void mass_at(double t, std::span<double> m) override { grain_.mass_at(x_, t, m); }

 private:
  const Grain& grain_;
  std::vector<double> x_;
};

}  // namespace

std::unique_ptr<GrainPointSampler> Grain::point_sampler(std::vector<double> x) const {
  return std::make_unique<BatchSampler>(*this, std::move(x));
}

void Grain::mass_at(std::span<const double> x, double t, std::span<double> m) const {
  for (std::size_t i = 0; i < x.size(); ++i) m[i] = mass(x[i], t);
}

double propellant_mass(const Grain& grain, double a, double b, double t, int points) {
  return weighted_mass(grain, a, b, t, points, [](double) { return 1.0; });
}

double propellant_moment(const Grain& grain, double a, double b, double t, int points) {
  return weighted_mass(grain, a, b, t, points, [](double x) { return x; });
}

double propellant_mass_rate(const Grain& grain, double a, double b, double t, int points) {
  const numerics::GaussRule& rule = numerics::gauss_legendre(points);
  double sum = 0.0;
  for_each_smooth_piece(grain, a, b, t, [&](double p, double q) {
    sum += numerics::integrate([&](double x) { return grain.rate(x, t); }, p, q, rule);
  });
  for (int k = 0; k < grain.point_rate_count(); ++k) sum += grain.point_rate(k, t).rate;
  return sum;
}

double propellant_mass_min(const Grain& grain, double a, double b, double t) {
  double m = std::min(grain.mass(a, t), grain.mass(b, t));
  for_each_smooth_piece(grain, a, b, t, [&](double p, double q) {
    m = std::min({m, grain.mass(q, t), grain.mass(0.5 * (p + q), t)});
  });
  return m;
}

UniformGrain::UniformGrain(double initial_mass, double burn_rate)
    : m0_(initial_mass), rate_(burn_rate) {}

double UniformGrain::burnout_time() const {
  return rate_ > 0.0 ? m0_ / rate_ : std::numeric_limits<double>::infinity();
}

double UniformGrain::mass(double /*x*/, double t) const {
  if (t <= 0.0) return m0_;
  return t >= burnout_time() ? 0.0 : m0_ - rate_ * t;
}

void UniformGrain::mass_at(std::span<const double> x, double t, std::span<double> m) const {
  std::fill(m.begin(), m.begin() + static_cast<std::ptrdiff_t>(x.size()), mass(0.0, t));
}

double UniformGrain::rate(double /*x*/, double t) const {
  return (t >= 0.0 && t < burnout_time()) ? -rate_ : 0.0;
}

ProportionalGrain::ProportionalGrain(double initial_mass, std::function<double(double)> fraction,
                                     std::function<double(double)> fraction_rate, double burnout_time)
    : m0_(initial_mass), fraction_(std::move(fraction)), fraction_rate_(std::move(fraction_rate)),
      burnout_(burnout_time) {}

double ProportionalGrain::mass(double /*x*/, double t) const {
  return m0_ * (1.0 - std::min(1.0, std::max(0.0, fraction_(t))));
}

double ProportionalGrain::rate(double /*x*/, double t) const { return -m0_ * fraction_rate_(t); }

}  // namespace vmbeam::fem
