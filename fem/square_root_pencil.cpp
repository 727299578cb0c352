#include "fem/square_root_pencil.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace vmbeam::fem {

namespace {

double row_dot(int first, std::span<const double> v, const Eigen::VectorXd& x) {
  double s = 0.0;
  for (std::size_t k = 0; k < v.size(); ++k) s += v[k] * x[first + static_cast<int>(k)];
  return s;
}

}  // namespace

SquareRootPencil::SquareRootPencil(const StructuralMatrices& sm, double t,
                                   std::span<const double> P_q, const SparseMatrix& M)
    : sm_(sm), t_(t), P_q_(P_q.begin(), P_q.end()) {
  const Body& body = sm.body();
  const Mesh& mesh = body.mesh();
  for (int e = 0; e < mesh.element_count(); ++e) {
    // The band (and the row order BandedQR needs) rests on nodes numbered along x.
    if (mesh.elements[e].n1 != mesh.elements[e].n0 + 1 || (e > 0 && mesh.elements[e].n0 != mesh.elements[e - 1].n1)) {
      throw std::logic_error("square-root pencil: elements must join consecutive nodes in order");
    }
  }
  if (!P_q_.empty() && P_q_.size() != sm.quadrature_x().size()) {
    throw std::invalid_argument("square-root pencil: wrong P size");
  }
  if (!has_lateral(sm.field())) P_q_.clear();
  for (double P : P_q_) has_compression_ = has_compression_ || P < 0.0;

  const int nq = sm.quadrature_points();
  m_q_.resize(sm.quadrature_x().size());
  for (int e = 0; e < mesh.element_count(); ++e)
    for (int q = 0; q < nq; ++q) {
      const std::size_t i = static_cast<std::size_t>(e) * nq + q;
      m_q_[i] = body.line_mass(e, sm.quadrature_x()[i], t);
    }
  points_by_element_.assign(mesh.element_count(), {});
  for (std::size_t k = 0; k < body.point_masses().size(); ++k)
    points_by_element_[mesh.locate(body.point_masses()[k].x)].push_back(static_cast<int>(k));

  if (sm.mass_scheme() == MassScheme::lumped) {
    if (M.rows() != sm.size()) throw std::invalid_argument("square-root pencil: wrong M size");
    lumped_.assign(sm.size(), 0.0);
    for (int j = 0; j < M.outerSize(); ++j)
      for (SparseMatrix::InnerIterator it(M, j); it; ++it) {
        if (it.row() == it.col()) {
          lumped_[j] = it.value();
        } else if (it.value() != 0.0) {
          throw std::invalid_argument("square-root pencil: a lumped mass matrix must be diagonal");
        }
      }
  }
}

double SquareRootPencil::rayleigh_quotient(const Eigen::VectorXd& x, double* error) const {
  double k = 0.0, m = 0.0;
  double k_first = 0.0, k_noise = 0.0, m_first = 0.0, m_noise = 0.0;
  constexpr double eps = std::numeric_limits<double>::epsilon();
  for_each_row([&](RowKind kind, int first, std::span<const double> v) {
    double d = 0.0, a = 0.0;
    for (std::size_t j = 0; j < v.size(); ++j) {
      const double t = v[j] * x[first + static_cast<int>(j)];
      d += t;
      a += std::abs(t);
    }
    const double e = eps * a;
    switch (kind) {
      case RowKind::stiffness:
      case RowKind::tension: k += d * d; break;
      case RowKind::compression: k -= d * d; break;
      case RowKind::mass: m += d * d; break;
    }
    if (kind == RowKind::mass) {
      m_first += d * d * e * e;
      m_noise += e * e;
    } else {
      k_first += d * d * e * e;
      k_noise += e * e;
    }
  });
  const double lambda = k / m;
  if (error != nullptr) {
    // 10 standard deviations of the random first-order part (Higham & Mary's confidence
    // factor), and the same margin on the noise energy: the measured error reached 3.6 times
    // the unscaled sum (docs/modal_accuracy.md, Sec. 5).
    constexpr double margin = 10.0;
    *error = margin * (2.0 * std::sqrt(k_first) + k_noise + std::abs(lambda) * (2.0 * std::sqrt(m_first) + m_noise)) / m;
  }
  return lambda;
}

void SquareRootPencil::add_product(RowKind kind, double s, const Eigen::VectorXd& x,
                                   Eigen::VectorXd& y) const {
  for_each_row([&](RowKind, int first, std::span<const double> v) {
    const double d = s * row_dot(first, v, x);
    for (std::size_t a = 0; a < v.size(); ++a) y[first + static_cast<int>(a)] += d * v[a];
  }, bit(kind));
}

void SquareRootPencil::factor(double sigma, BandedQR& qr) const {
  if (!(sigma < 0.0)) throw std::invalid_argument("square-root pencil: the shift must be negative");
  const double root = std::sqrt(-sigma);
  std::array<double, 6> scaled{};
  qr.reset();
  // The compressive rows cannot enter a sum of squares.
  for_each_row([&](RowKind kind, int first, std::span<const double> v) {
    if (kind == RowKind::mass) {
      for (std::size_t a = 0; a < v.size(); ++a) scaled[a] = root * v[a];
      qr.add_row(first, std::span<const double>(scaled.data(), v.size()));
    } else {
      qr.add_row(first, v);
    }
  }, bit(RowKind::stiffness) | bit(RowKind::tension) | bit(RowKind::mass));
}

void SquareRootPencil::factor_mass(BandedQR& qr) const {
  qr.reset();
  for_each_row([&](RowKind, int first, std::span<const double> v) { qr.add_row(first, v); }, bit(RowKind::mass));
}

}  // namespace vmbeam::fem
