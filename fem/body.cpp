#include "fem/body.h"

#include <algorithm>
#include <stdexcept>

#include "numerics/gauss_legendre.h"

namespace vmbeam::fem {

namespace {

// int d(x) (1, x, x^2) dx of a line density d(e, x) (mass or its rate) over the elements,
// each piece on which the grain is smooth with the whole rule: a burning front inside an
// element would otherwise cost O(h) and make M(t) jump as it crosses a Gauss point.
template <class Density>
Body::MassMoments line_moments(const Body& body, double t, const numerics::GaussRule& rule, Density&& d) {
  Body::MassMoments m;
  const Mesh& mesh = body.mesh();
  for (int e = 0; e < mesh.element_count(); ++e) {
    const double x0 = mesh.x[mesh.elements[e].n0];
    for_each_smooth_piece(body.element_grain(e), x0, mesh.x[mesh.elements[e].n1], t, [&](double a, double b) {
      for (int q = 0; q < rule.size(); ++q) {
        const double x = a + 0.5 * (b - a) * (rule.points[q] + 1.0);
        const double dm = d(e, x) * rule.weights[q] * 0.5 * (b - a);
        m.mass += dm;
        m.first += dm * x;
        m.second += dm * x * x;
      }
    });
  }
  return m;
}

}  // namespace

Body::Body(Mesh mesh, std::vector<Section> sections,
           std::vector<std::shared_ptr<const Grain>> grains, std::vector<PointMass> points)
    : mesh_(std::move(mesh)),
      sections_(std::move(sections)),
      grains_(std::move(grains)),
      points_(std::move(points)) {
  if (sections_.size() != grains_.size()) {
    throw std::invalid_argument("body: one grain per segment is required");
  }
  for (const auto& e : mesh_.elements) {
    if (e.segment < 0 || e.segment >= static_cast<int>(sections_.size())) {
      throw std::invalid_argument("body: element refers to a missing segment");
    }
  }
  const bool separable = std::all_of(grains_.begin(), grains_.end(), [](const auto& g) { return g->separable_in_time(); });
  if (!separable) return;
  // A separable grain has no breakpoints, so each element is one smooth piece: the same
  // points and weights as the quadrature of mass_moments, summed once.
  const numerics::GaussRule& rule = numerics::gauss_legendre(kMomentRule);
  profile_moments_.assign(sections_.size(), MassMoments{});
  for (int e = 0; e < mesh_.element_count(); ++e) {
    const double a = mesh_.x[mesh_.elements[e].n0], b = mesh_.x[mesh_.elements[e].n1];
    const int k = mesh_.elements[e].segment;
    for (int q = 0; q < rule.size(); ++q) {
      const double x = a + 0.5 * (b - a) * (rule.points[q] + 1.0);
      const double w = rule.weights[q] * 0.5 * (b - a);
      const double dc = sections_[k].case_mass * w, dp = grains_[k]->mass_profile(x) * w;
      constant_moments_.mass += dc;
      constant_moments_.first += dc * x;
      constant_moments_.second += dc * x * x;
      profile_moments_[k].mass += dp;
      profile_moments_[k].first += dp * x;
      profile_moments_[k].second += dp * x * x;
    }
  }
  for (const auto& p : points_) {
    constant_moments_.mass += p.mass;
    constant_moments_.first += p.mass * p.x;
    constant_moments_.second += p.mass * p.x * p.x + p.inertia;
  }
}

double Body::line_mass(int e, double x, double t) const {
  return element_section(e).case_mass + element_grain(e).mass(x, t);
}

double Body::line_mass_rate(int e, double x, double t) const {
  return element_grain(e).rate(x, t);
}

Body::MassMoments Body::mass_moments(double t, int quadrature_points) const {
  if (!profile_moments_.empty() && quadrature_points == kMomentRule) {
    MassMoments mm = constant_moments_;
    for (std::size_t k = 0; k < profile_moments_.size(); ++k) {
      const double s = grains_[k]->time_factor(t);
      mm.mass += s * profile_moments_[k].mass;
      mm.first += s * profile_moments_[k].first;
      mm.second += s * profile_moments_[k].second;
    }
    return mm;
  }
  MassMoments mm = line_moments(*this, t, numerics::gauss_legendre(quadrature_points),
                                [&](int e, double x) { return line_mass(e, x, t); });
  for (const auto& p : points_) {
    mm.mass += p.mass;
    mm.first += p.mass * p.x;
    mm.second += p.mass * p.x * p.x + p.inertia;
  }
  return mm;
}

double Body::mass_rate(double t, int quadrature_points) const { return rate_moments(t, quadrature_points).mass; }

Body::MassMoments Body::rate_moments(double t, int quadrature_points) const {
  MassMoments r = line_moments(*this, t, numerics::gauss_legendre(quadrature_points),
                               [&](int e, double x) { return line_mass_rate(e, x, t); });
  // A burning front's rate is concentrated at the front (fem::PointRate).
  for (const auto& g : grains_) {
    for (int k = 0; k < g->point_rate_count(); ++k) {
      const PointRate p = g->point_rate(k, t);
      r.mass += p.rate;
      r.first += p.rate * p.x;
      r.second += p.rate * p.x * p.x;
    }
  }
  return r;
}

double Body::burnout_time() const {
  double tb = 0.0;
  for (const auto& g : grains_) tb = std::max(tb, g->burnout_time());
  return tb;
}

}  // namespace vmbeam::fem
