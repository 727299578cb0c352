#include "fem/quasi_static_force.h"

#include <stdexcept>


namespace vmbeam::fem {

QuasiStaticAxialForce::QuasiStaticAxialForce(const Body& body, std::vector<double> x)
    : body_(body), x_(std::move(x)), rule_(numerics::gauss_legendre(6)) {}

template <class Density>
double QuasiStaticAxialForce::aft_integral(double t, Density&& density, std::span<double> out) const {
  const Mesh& mesh = body_.mesh();
  // The rule on each piece where the grain is smooth: m_aft(x) stays exact and continuous in
  // t as a burning front moves through the element.
  auto between = [&](int e, double a, double b) {
    double m = 0.0;
    for_each_smooth_piece(body_.element_grain(e), a, b, t, [&](double p, double q) {
      for (int k = 0; k < rule_.size(); ++k) {
        const double xq = p + 0.5 * (q - p) * (rule_.points[k] + 1.0);
        m += density(e, xq) * rule_.weights[k] * 0.5 * (q - p);
      }
    });
    return m;
  };
  // March along x once: whole elements behind each point plus the part of its own.
  int e = 0;
  double behind = 0.0;
  for (std::size_t k = 0; k < x_.size(); ++k) {
    while (e < mesh.element_count() - 1 && x_[k] > mesh.x[mesh.elements[e].n1]) {
      behind += between(e, mesh.x[mesh.elements[e].n0], mesh.x[mesh.elements[e].n1]);
      ++e;
    }
    out[k] = behind + between(e, mesh.x[mesh.elements[e].n0], x_[k]);
  }
  for (; e < mesh.element_count(); ++e)
    behind += between(e, mesh.x[mesh.elements[e].n0], mesh.x[mesh.elements[e].n1]);
  return behind;
}

void QuasiStaticAxialForce::evaluate(double t, const EndForces& ends, std::span<double> P) const {
  if (x_.size() != P.size()) throw std::invalid_argument("quasi-static axial force: sizes differ");
  double total = aft_integral(t, [&](int e, double x) { return body_.line_mass(e, x, t); }, P);
  for (const PointMass& p : body_.point_masses()) total += p.mass;
  const double acceleration = ends.thrust() / total;
  for (std::size_t k = 0; k < x_.size(); ++k) {
    double m_aft = P[k];
    for (const PointMass& p : body_.point_masses())
      if (p.x < x_[k]) m_aft += p.mass;
    P[k] = ends.nozzle + acceleration * m_aft;
  }
}

void QuasiStaticAxialForce::mass_flow(double t, std::span<double> Mdot) const {
  if (x_.size() != Mdot.size()) throw std::invalid_argument("mass flow: sizes differ");
  double total = aft_integral(t, [&](int e, double x) { return body_.line_mass_rate(e, x, t); }, Mdot);
  // A burning front's concentrated rate: its gas passes every point aft of it.
  for (int s = 0; s < body_.segment_count(); ++s) {
    const Grain& grain = body_.segment_grain(s);
    for (int j = 0; j < grain.point_rate_count(); ++j) {
      const PointRate pr = grain.point_rate(j, t);
      total += pr.rate;
      for (std::size_t k = 0; k < x_.size(); ++k)
        if (pr.x < x_[k]) Mdot[k] += pr.rate;
    }
  }
  for (double& v : Mdot) v = -(total - v);
}

void quasi_static_axial_force(const Body& body, double t, const EndForces& ends,
                              std::span<const double> x, std::span<double> P) {
  QuasiStaticAxialForce(body, std::vector<double>(x.begin(), x.end())).evaluate(t, ends, P);
}

double static_elongation(const Body& body, double t, const EndForces& ends, int quadrature_points) {
  const Mesh& mesh = body.mesh();
  const numerics::GaussRule& rule = numerics::gauss_legendre(quadrature_points);
  const int nq = rule.size();
  std::vector<double> x, P(static_cast<std::size_t>(mesh.element_count()) * nq);
  x.reserve(P.size());
  for (int e = 0; e < mesh.element_count(); ++e)
    for (double s : rule.points) x.push_back(mesh.x[mesh.elements[e].n0] + 0.5 * mesh.element_length(e) * (s + 1.0));
  QuasiStaticAxialForce(body, x).evaluate(t, ends, P);
  double elongation = 0.0;
  for (int e = 0; e < mesh.element_count(); ++e)
    for (int q = 0; q < nq; ++q)
      elongation += P[static_cast<std::size_t>(e) * nq + q] / body.element_section(e).EA() * rule.weights[q] *
                    0.5 * mesh.element_length(e);
  return elongation;
}

}  // namespace vmbeam::fem
