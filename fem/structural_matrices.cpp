#include "fem/structural_matrices.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vmbeam::fem {

namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;

// Element matrix of the field from its bar and beam parts; frame dof order per node is
// (u, y, theta), so the bar sits on local dofs {0, 3} and the beam on {1, 2, 4, 5}.
Mat6 field_matrix(Field f, const Mat2& bar, const Mat4& beam) {
  Mat6 k = Mat6::Zero();
  switch (f) {
    case Field::axial: k.topLeftCorner<2, 2>() = bar; break;
    case Field::lateral: k.topLeftCorner<4, 4>() = beam; break;
    case Field::frame: {
      constexpr int ba[2] = {0, 3};
      constexpr int be[4] = {1, 2, 4, 5};
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) k(ba[i], ba[j]) = bar(i, j);
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) k(be[i], be[j]) = beam(i, j);
      break;
    }
  }
  return k;
}

}  // namespace

StructuralMatrices::StructuralMatrices(const Body& body, Field field, MassScheme scheme,
                                       int quadrature_points)
    : body_(body),
      assembler_(body.mesh(), field),
      scheme_(scheme),
      tables_(quadrature_points),
      mq_(quadrature_points) {
  const Mesh& mesh = body.mesh();
  xq_.reserve(static_cast<std::size_t>(mesh.element_count()) * quadrature_points);
  K_ = assembler_.zero_matrix();
  for (int e = 0; e < mesh.element_count(); ++e) {
    const double x0 = mesh.x[mesh.elements[e].n0];
    const double h = mesh.element_length(e);
    for (double s : tables_.rule().points) xq_.push_back(x0 + 0.5 * h * (s + 1.0));
    const Section& sec = body.element_section(e);
    assembler_.add(e, field_matrix(field, bar_stiffness(sec.EA(), h), beam_stiffness(sec.EI(), h)),
                   K_);
  }
  precompute_fast_paths();
}

void StructuralMatrices::precompute_fast_paths() {
  const Mesh& mesh = body_.mesh();
  const int nd = assembler_.element_dofs();
  const int nq = tables_.points();
  // Unit-force geometric stiffness of each element, in the assembler's entry order.
  if (has_lateral(field())) {
    unit_geometric_.resize(static_cast<std::size_t>(mesh.element_count()) * nd * nd);
    const std::vector<double> ones(nq, 1.0);
    for (int e = 0; e < mesh.element_count(); ++e) {
      const Mat6 g = field_matrix(field(), Mat2::Zero(), tables_.beam_geometric(ones.data(), mesh.element_length(e)));
      for (int b = 0; b < nd; ++b)
        for (int a = 0; a < nd; ++a) unit_geometric_[(static_cast<std::size_t>(e) * nd + b) * nd + a] = g(a, b);
    }
  }
  uniform_mass_ = true;
  for (int k = 0; k < body_.segment_count(); ++k) {
    for (int e = 0; e < mesh.element_count(); ++e)
      if (mesh.elements[e].segment == k && !body_.element_grain(e).uniform_in_x()) uniform_mass_ = false;
  }
  if (!uniform_mass_) return;
  SparseMatrix M = assembler_.zero_matrix();
  add_point_masses(M);
  point_mass_values_.assign(M.valuePtr(), M.valuePtr() + M.nonZeros());
  unit_mass_by_segment_.assign(body_.segment_count(), {});
  SparseMatrix U = assembler_.zero_matrix();
  for (int k = 0; k < body_.segment_count(); ++k) {
    Assembler::clear(U);
    fill_line_mass(0.0, [&](int e, double) { return mesh.elements[e].segment == k ? 1.0 : 0.0; }, false, false, U);
    for (Eigen::Index i = 0; i < U.nonZeros(); ++i)
      if (U.valuePtr()[i] != 0.0) unit_mass_by_segment_[k].push_back({static_cast<int>(i), U.valuePtr()[i]});
  }
}

void StructuralMatrices::fill_geometric_per_element(std::span<const double> P_e, SparseMatrix& KG) const {
  Assembler::clear(KG);
  add_geometric_per_element(P_e, KG);
}

void StructuralMatrices::add_geometric_per_element(std::span<const double> P_e, SparseMatrix& KG) const {
  if (P_e.size() != static_cast<std::size_t>(body_.mesh().element_count()))
    throw std::invalid_argument("geometric stiffness: wrong P size");
  if (!has_lateral(field())) return;
  const int nd2 = assembler_.element_dofs() * assembler_.element_dofs();
  for (std::size_t e = 0; e < P_e.size(); ++e)
    assembler_.add_scaled(static_cast<int>(e), &unit_geometric_[e * nd2], P_e[e], KG);
}

template <class Density>
void StructuralMatrices::element_mass(int e, double t, Density&& density, bool split, double* m_q,
                                      ElementMass& out) const {
  const Mesh& mesh = body_.mesh();
  const double x0 = mesh.x[mesh.elements[e].n0];
  const double x1 = mesh.x[mesh.elements[e].n1];
  const double h = x1 - x0;
  const GaussRule& rule = tables_.rule();
  const int nq = rule.size();
  const Grain& grain = body_.element_grain(e);
  out.total = 0.0;
  if (!split || !(grain.next_breakpoint(x0, t) < x1)) {
    // Smooth on the element: the density at the shared Gauss points and the reference tables.
    for (int q = 0; q < nq; ++q) {
      m_q[q] = density(e, xq_[static_cast<std::size_t>(e) * nq + q]);
      out.total += m_q[q] * rule.weights[q] * 0.5 * h;
    }
    out.bar = has_axial(field()) ? tables_.bar_mass(m_q, h) : Mat2::Zero();
    out.beam = has_lateral(field()) ? tables_.beam_mass(m_q, h) : Mat4::Zero();
    return;
  }
  // A breakpoint (a burning front, a table entry) inside the element: the rule on each smooth
  // piece, with the shape functions at the mapped points, so the integral stays exact for a
  // piecewise-polynomial density and continuous in t as the front moves.
  out.bar.setZero();
  out.beam.setZero();
  for_each_smooth_piece(grain, x0, x1, t, [&](double a, double b) {
    for (int q = 0; q < nq; ++q) {
      const double x = a + 0.5 * (b - a) * (rule.points[q] + 1.0);
      const double xi = 2.0 * (x - x0) / h - 1.0;
      const double dm = density(e, x) * rule.weights[q] * 0.5 * (b - a);
      out.total += dm;
      if (has_axial(field())) {
        const Vec2 n = bar_shape(xi);
        out.bar.noalias() += dm * n * n.transpose();
      }
      if (has_lateral(field())) {
        const Vec4 n = beam_shape(xi, h);
        out.beam.noalias() += dm * n * n.transpose();
      }
    }
  });
}

void StructuralMatrices::lump(ElementMass& m) const {
  m.bar = lump_bar(m.bar);
  m.beam = lump_beam(m.beam, m.total);
}

template <class Density>
void StructuralMatrices::fill_line_mass(double t, Density&& density, bool split, bool with_points, SparseMatrix& M) {
  Assembler::clear(M);
  ElementMass em;
  for (int e = 0; e < body_.mesh().element_count(); ++e) {
    element_mass(e, t, density, split, mq_.data(), em);
    if (scheme_ == MassScheme::lumped) lump(em);
    assembler_.add(e, field_matrix(field(), em.bar, em.beam), M);
  }
  if (with_points) add_point_masses(M);
}

void StructuralMatrices::fill_mass(double t, SparseMatrix& M) {
  if (uniform_mass_) {
    std::copy(point_mass_values_.begin(), point_mass_values_.end(), M.valuePtr());
    double* v = M.valuePtr();
    for (int k = 0; k < body_.segment_count(); ++k) {
      const double m = body_.section(k).case_mass + body_.segment_grain(k).mass(0.0, t);
      for (const Entry& en : unit_mass_by_segment_[k]) v[en.pos] += m * en.value;
    }
    return;
  }
  fill_line_mass(t, [&](int e, double x) { return body_.line_mass(e, x, t); }, true, true, M);
}

void StructuralMatrices::fill_mass_rate(double t, SparseMatrix& Mdot) {
  if (uniform_mass_) {
    Assembler::clear(Mdot);
    double* v = Mdot.valuePtr();
    for (int k = 0; k < body_.segment_count(); ++k) {
      const double r = body_.segment_grain(k).rate(0.0, t);
      for (const Entry& en : unit_mass_by_segment_[k]) v[en.pos] += r * en.value;
    }
    return;
  }
  auto rate = [&](int e, double x) { return body_.line_mass_rate(e, x, t); };
  if (scheme_ == MassScheme::consistent) {
    fill_line_mass(t, rate, true, false, Mdot);
    for (int e = 0; e < body_.mesh().element_count(); ++e) {
      ElementMass em;
      if (add_point_rates(e, t, em)) assembler_.add(e, field_matrix(field(), em.bar, em.beam), Mdot);
    }
    return;
  }
  // Lumped: the derivative of the lumped M_e(t), whose HRZ scale changes with time when m is
  // not uniform in the element, so both M_e and dM_e/dt are needed.
  Assembler::clear(Mdot);
  std::vector<double>& m_q = mq_;
  ElementMass em, er;
  for (int e = 0; e < body_.mesh().element_count(); ++e) {
    element_mass(e, t, [&](int el, double x) { return body_.line_mass(el, x, t); }, true, m_q.data(), em);
    element_mass(e, t, rate, true, m_q.data(), er);
    ElementMass point;
    if (add_point_rates(e, t, point)) {
      er.bar += point.bar;
      er.beam += point.beam;
      er.total += point.total;
    }
    er.bar = lump_bar(er.bar);
    const Vec4 d = em.beam.diagonal(), dd = er.beam.diagonal();
    const double trans = d(0) + d(2), trans_rate = dd(0) + dd(2);
    Mat4 beam = Mat4::Zero();
    if (trans > 0.0) {
      // HRZ: (total / trans) diag(M_e); its derivative by the quotient rule.
      const double s = em.total / trans;
      const double s_rate = er.total / trans - em.total * trans_rate / (trans * trans);
      beam.diagonal() = s * dd + s_rate * d;
    }
    assembler_.add(e, field_matrix(field(), er.bar, beam), Mdot);
  }
}

bool StructuralMatrices::add_point_rates(int e, double t, ElementMass& out) const {
  // A front's rate r delta(x - x_f) integrates against the shape functions to r N(x_f) N(x_f)^T,
  // in the element that holds x_f (Mesh::locate: at a node, the one forward of it; the nodal
  // shape functions make the assembled result the same either way).
  const Mesh& mesh = body_.mesh();
  const Grain& grain = body_.element_grain(e);
  bool any = false;
  out.bar.setZero();
  out.beam.setZero();
  out.total = 0.0;
  const double x0 = mesh.x[mesh.elements[e].n0];
  const double h = mesh.element_length(e);
  for (int j = 0; j < grain.point_rate_count(); ++j) {
    const PointRate pr = grain.point_rate(j, t);
    if (pr.rate == 0.0 || pr.x < x0 || pr.x > x0 + h || mesh.locate(pr.x) != e) continue;
    const double xi = std::clamp(2.0 * (pr.x - x0) / h - 1.0, -1.0, 1.0);
    if (has_axial(field())) {
      const Vec2 n = bar_shape(xi);
      out.bar.noalias() += pr.rate * n * n.transpose();
    }
    if (has_lateral(field())) {
      const Vec4 n = beam_shape(xi, h);
      out.beam.noalias() += pr.rate * n * n.transpose();
    }
    out.total += pr.rate;
    any = true;
  }
  return any;
}

void StructuralMatrices::add_point_masses(SparseMatrix& M) const {
  const Mesh& mesh = body_.mesh();
  for (const PointMass& p : body_.point_masses()) {
    const int e = mesh.locate(p.x);
    const double x0 = mesh.x[mesh.elements[e].n0];
    const double h = mesh.element_length(e);
    const double xi = 2.0 * (p.x - x0) / h - 1.0;
    // Consistent distribution through the shape functions: exact rigid-body inertia for a
    // point anywhere in the element (translation m, rotation m x^2 + I).
    const Vec2 nb = bar_shape(xi);
    const Vec4 n = beam_shape(xi, h), dn = beam_shape_dx(xi, h);
    Mat2 bar = p.mass * nb * nb.transpose();
    Mat4 beam = p.mass * n * n.transpose() + p.inertia * dn * dn.transpose();
    if (scheme_ == MassScheme::lumped) {
      bar = lump_bar(bar);
      const double rot = (p.inertia * dn * dn.transpose()).diagonal().sum();
      beam = lump_beam(p.mass * n * n.transpose(), p.mass);
      // Rotary inertia on the rotation dofs, shared as the shape functions share it.
      const Vec4 d = (p.inertia * dn * dn.transpose()).diagonal();
      if (rot > 0.0) {
        beam(1, 1) += p.inertia * d(1) / (d(1) + d(3));
        beam(3, 3) += p.inertia * d(3) / (d(1) + d(3));
      }
    }
    assembler_.add(e, field_matrix(field(), bar, beam), M);
  }
}

void StructuralMatrices::fill_geometric(std::span<const double> P_q, SparseMatrix& KG) const {
  const int nq = tables_.points();
  if (P_q.size() != xq_.size()) throw std::invalid_argument("fill_geometric: wrong P size");
  Assembler::clear(KG);
  if (!has_lateral(field())) return;
  const Mesh& mesh = body_.mesh();
  for (int e = 0; e < mesh.element_count(); ++e) {
    const Mat4 g = tables_.beam_geometric(&P_q[static_cast<std::size_t>(e) * nq],
                                          mesh.element_length(e));
    assembler_.add(e, field_matrix(field(), Mat2::Zero(), g), KG);
  }
}

std::vector<StructuralMatrices::ElementEigenBound> StructuralMatrices::element_eigen_bounds(
    double t) const {
  const Mesh& mesh = body_.mesh();
  const int nq = tables_.points();
  const int nd = assembler_.element_dofs();
  std::vector<double> m(nq), unit(nq, 1.0);
  std::vector<ElementEigenBound> out(mesh.element_count());
  auto lambda_max = [nd](const Mat6& K, const Mat6& M) {
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(
        K.topLeftCorner(nd, nd), M.topLeftCorner(nd, nd), Eigen::EigenvaluesOnly);
    return es.eigenvalues().maxCoeff();
  };
  ElementMass em;
  for (int e = 0; e < mesh.element_count(); ++e) {
    const double h = mesh.element_length(e);
    element_mass(e, t, [&](int el, double x) { return body_.line_mass(el, x, t); }, true, m.data(), em);
    if (scheme_ == MassScheme::lumped) lump(em);
    const Section& sec = body_.element_section(e);
    const Mat6 Me = field_matrix(field(), em.bar, em.beam);
    out[e].stiffness = lambda_max(
        field_matrix(field(), bar_stiffness(sec.EA(), h), beam_stiffness(sec.EI(), h)), Me);
    if (has_lateral(field())) {
      out[e].geometric =
          lambda_max(field_matrix(field(), Mat2::Zero(), tables_.beam_geometric(unit.data(), h)), Me);
    }
  }
  return out;
}

double StructuralMatrices::highest_frequency_bound(const std::vector<ElementEigenBound>& at_t0,
                                                   double mass_ratio,
                                                   std::span<const double> P_q) const {
  const int nq = tables_.points();
  double lambda = 0.0;
  for (std::size_t e = 0; e < at_t0.size(); ++e) {
    double P_max = 0.0;
    if (!P_q.empty())
      for (int q = 0; q < nq; ++q) P_max = std::max(P_max, P_q[e * nq + q]);
    lambda = std::max(lambda, at_t0[e].stiffness + P_max * at_t0[e].geometric);
  }
  return std::sqrt(lambda / mass_ratio);
}

double StructuralMatrices::highest_frequency_bound(double t, std::span<const double> P_q) const {
  return highest_frequency_bound(element_eigen_bounds(t), 1.0, P_q);
}

}  // namespace vmbeam::fem
