#include "dynamics/series/galerkin_series.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "numerics/gauss_legendre.h"
#include "numerics/number_text.h"
#include "numerics/parameter_error.h"

namespace vmbeam::series {

namespace {

constexpr int kRule = 12;  // Gauss points per panel

void require(bool ok, const std::string& name, double value, const std::string& why) {
  if (!ok) throw numerics::ParameterError(name, value, why);
}

// Legendre polynomials P_0..P_n at s (Bonnet's recurrence).
std::vector<double> legendre(int n, double s) {
  std::vector<double> P(static_cast<std::size_t>(n) + 2, 0.0);
  P[0] = 1.0;
  P[1] = s;
  for (int k = 1; k <= n; ++k) P[k + 1] = ((2.0 * k + 1.0) * s * P[k] - k * P[k - 1]) / (k + 1.0);
  return P;
}

// A(k, j) = int_{-1}^{s_k} l_j(s) ds for the Lagrange basis l_j of the Gauss nodes s_j: the
// partial integrals of the interpolating polynomial, exact for degree < kRule. l_j is
// expanded in Legendre polynomials with the rule itself (exact: l_j P_n has degree
// <= 2 kRule - 2), and int_{-1}^s P_n = (P_{n+1} - P_{n-1}) / (2n + 1) (A-S 22.13.9 with
// P_n(-1) = (-1)^n), which keeps the matrix well conditioned.
Eigen::MatrixXd integration_matrix() {
  const numerics::GaussRule& r = numerics::gauss_legendre(kRule);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(kRule, kRule);
  for (int k = 0; k < kRule; ++k) {
    const std::vector<double> Pk = legendre(kRule, r.points[k]);
    for (int j = 0; j < kRule; ++j) {
      const std::vector<double> Pj = legendre(kRule, r.points[j]);
      double a = 0.5 * r.weights[j] * (r.points[k] + 1.0);  // n = 0
      for (int n = 1; n < kRule; ++n) a += 0.5 * r.weights[j] * Pj[n] * (Pk[n + 1] - Pk[n - 1]);
      A(k, j) = a;
    }
  }
  return A;
}

}  // namespace

GalerkinSeries::Quadrature GalerkinSeries::make_quadrature(const GalerkinProblem& p) {
  require(std::isfinite(p.L) && p.L > 0.0, "L", p.L, "must be positive");
  require(std::isfinite(p.EA) && p.EA > 0.0, "EA", p.EA, "must be positive");
  require(p.n_axial >= 1 && p.n_axial <= 400, "n_axial", p.n_axial, "must be in [1, 400]");
  require(p.n_lateral >= 0 && p.n_lateral <= 40, "n_lateral", p.n_lateral, "must be in [0, 40]");
  if (p.n_lateral > 0) require(std::isfinite(p.EI) && p.EI > 0.0, "EI", p.EI, "must be positive with lateral terms");
  require(std::isfinite(p.rtol) && p.rtol > 0.0 && p.rtol <= 1e-3, "rtol", p.rtol, "must be in (0, 1e-3]");
  require(std::isfinite(p.t_end) && p.t_end >= 0.0, "t_end", p.t_end, "must be >= 0");
  require(std::isfinite(p.gravity_axial), "gravity_axial", p.gravity_axial, "must be finite");
  if (!p.mass) throw std::invalid_argument("GalerkinSeries: no mass distribution");
  if (!p.ends) throw std::invalid_argument("GalerkinSeries: no end forces");
  std::vector<double> cuts{-0.5 * p.L};
  std::vector<double> inner = p.breakpoints;
  std::sort(inner.begin(), inner.end());
  for (double b : inner) {
    require(std::isfinite(b) && std::abs(b) <= 0.5 * p.L, "breakpoints", b, "must lie in [-L/2, L/2]");
    if (b - cuts.back() > 1e-12 * p.L && 0.5 * p.L - b > 1e-12 * p.L) cuts.push_back(b);
  }
  cuts.push_back(0.5 * p.L);
  // Panels as in lateral_series.cpp (n_axial + 2 n_lateral + 8), shared among the smooth
  // pieces by length: a panel then holds at most two half-waves of the most oscillatory
  // product phi_i phi_j (i + j <= 2N), which the 12-point rule integrates to ~1e-18 of its
  // scale (A-S 25.4.30 with f^(24) ~ (2 pi / h)^24).
  const int target = p.n_axial + 2 * p.n_lateral + 8;
  Quadrature q;
  for (std::size_t s = 0; s + 1 < cuts.size(); ++s) {
    const double len = cuts[s + 1] - cuts[s];
    const int n = std::max(1, static_cast<int>(std::ceil(target * len / p.L)));
    for (int k = 0; k < n; ++k) {
      q.a.push_back(cuts[s] + len * k / n);
      q.b.push_back(k + 1 == n ? cuts[s + 1] : cuts[s] + len * (k + 1) / n);
    }
  }
  const numerics::GaussRule& r = numerics::gauss_legendre(kRule);
  const Eigen::Index nq = static_cast<Eigen::Index>(q.a.size()) * kRule;
  q.x.resize(nq);
  q.w.resize(nq);
  for (std::size_t k = 0; k < q.a.size(); ++k) {
    const double half = 0.5 * (q.b[k] - q.a[k]), mid = 0.5 * (q.a[k] + q.b[k]);
    for (int j = 0; j < kRule; ++j) {
      q.x[static_cast<Eigen::Index>(k) * kRule + j] = mid + half * r.points[j];
      q.w[static_cast<Eigen::Index>(k) * kRule + j] = half * r.weights[j];
    }
  }
  return q;
}

template <class F>
double GalerkinSeries::integrate(const GalerkinProblem& p, const Quadrature& quad, double t, F&& f, double upto) {
  std::vector<double> cuts;
  if (p.breakpoints_at) p.breakpoints_at(t, cuts);
  std::sort(cuts.begin(), cuts.end());
  const numerics::GaussRule& r = numerics::gauss_legendre(kRule);
  double sum = 0.0;
  auto piece = [&](double a, double b) {
    const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
    for (int j = 0; j < kRule; ++j) {
      const double x = mid + half * r.points[j];
      sum += half * r.weights[j] * p.mass(x, t) * f(x);
    }
  };
  for (std::size_t k = 0; k < quad.a.size(); ++k) {
    const double a = quad.a[k], b = std::min(quad.b[k], upto);
    if (!(b > a)) break;
    double s = a;
    for (double c : cuts) {
      if (c > s && c < b) {
        piece(s, c);
        s = c;
      }
    }
    piece(s, b);
  }
  return sum;
}

double GalerkinSeries::mean_mass(const GalerkinProblem& p, const Quadrature& quad) {
  for (Eigen::Index k = 0; k < quad.x.size(); ++k) {
    const double m = p.mass(quad.x[k], 0.0);
    require(std::isfinite(m) && m > 0.0, "mass", m,
            "the mass per length at x = " + numerics::number_text(quad.x[k]) + ", t = 0 must be positive");
  }
  return integrate(p, quad, 0.0, [](double) { return 1.0; }, 0.5 * p.L) / p.L;
}

GalerkinSeries::GalerkinSeries(GalerkinProblem problem, const GalerkinInitial& ic)
    : p_(std::move(problem)),
      quad_(make_quadrature(p_)),
      m_ref_(mean_mass(p_, quad_)),
      axial_(p_.L, p_.EA, m_ref_),
      beam_(p_.L, p_.n_lateral > 0 ? p_.EI : 1.0, m_ref_, p_.n_lateral) {
  const int N = p_.n_axial;
  na_ = N + 1;
  nr_ = p_.lateral_rigid_modes ? 2 : 0;
  nl_ = p_.n_lateral > 0 ? p_.n_lateral + nr_ : 0;
  g_ = p_.gravity_axial;
  const Eigen::Index nq = quad_.x.size();

  w2_.resize(na_);
  phi_fwd_.resize(na_);
  phi_aft_.resize(na_);
  const double c0 = 1.0 / std::sqrt(m_ref_ * p_.L);
  w2_[0] = 0.0;
  phi_fwd_[0] = phi_aft_[0] = c0;
  for (int i = 1; i <= N; ++i) {
    w2_[i] = axial_.omega(i) * axial_.omega(i);
    phi_fwd_[i] = axial_.phi(i, 0.5 * p_.L);
    phi_aft_[i] = axial_.phi(i, -0.5 * p_.L);
  }
  if (nl_ > 0) {
    Omega2_ = Eigen::VectorXd::Zero(nl_);
    for (int j = 1; j <= p_.n_lateral; ++j) Omega2_[nr_ + j - 1] = beam_.omega(j) * beam_.omega(j);
  }
  // The events, and the largest number of sub-panels a time of [0, t_end] needs (257
  // samples and the events; set_layout() grows the rows if a time needs more).
  for (double e : p_.events) {
    require(std::isfinite(e), "events", e, "must be finite");
    if (e > 0.0 && (p_.t_end == 0.0 || e <= p_.t_end)) events_.push_back(e);
  }
  std::sort(events_.begin(), events_.end());
  events_.erase(std::unique(events_.begin(), events_.end()), events_.end());
  nq_ = nq;
  int most = 0;
  if (p_.breakpoints_at) {
    std::vector<double> probe = events_;
    for (int k = 0; k <= 256; ++k) probe.push_back(p_.t_end * k / 256.0);
    for (double t : probe) {
      cuts_.clear();
      p_.breakpoints_at(t, cuts_);
      most = std::max(most, static_cast<int>(cuts_.size()));
    }
  }
  cuts_.reserve(static_cast<std::size_t>(most) + 8);
  split_.reserve(static_cast<std::size_t>(most) + 8);
  layout_.reserve(quad_.a.size() + 2 * static_cast<std::size_t>(most) + 8);
  now_.reserve(layout_.capacity());
  X_.resize(nq);
  W_.resize(nq);
  Phi_.resize(nq, na_);
  dPhi_.resize(nq, N);
  if (nl_ > 0) {
    Psi_.resize(nq, nl_);
    dPsi_.resize(nq, nl_);
  }
  X_ = quad_.x;
  W_ = quad_.w;
  for (Eigen::Index k = 0; k < nq; ++k) fill_basis_row(k, quad_.x[k]);
  Aint_ = integration_matrix();

  auto sized = [](const Eigen::VectorXd& v, Eigen::Index n, const char* name) {
    if (v.size() == 0) return Eigen::VectorXd(Eigen::VectorXd::Zero(n));
    if (v.size() != n) {
      throw std::invalid_argument(std::string("GalerkinSeries: initial ") + name + " has " + std::to_string(v.size()) +
                                  " coordinates, the basis " + std::to_string(n));
    }
    return v;
  };
  const Eigen::VectorXd q0 = sized(ic.q, na_, "q"), q0_t = sized(ic.q_t, na_, "q_t");
  const Eigen::VectorXd e0 = sized(ic.eta, nl_, "eta"), e0_t = sized(ic.eta_t, nl_, "eta_t");
  // A lateral field at rest stays at rest (the lateral equation is homogeneous): it is
  // then not integrated at all.
  lateral_active_ = nl_ > 0 && (e0.cwiseAbs().maxCoeff() > 0.0 || e0_t.cwiseAbs().maxCoeff() > 0.0);
  const Eigen::Index nls = lateral_active_ ? nl_ : 0;

  U_.resize(na_);
  rhs_a_.resize(na_);
  qd_.resize(N);
  Ma_.resize(na_, na_);
  ldlt_a_ = Eigen::LDLT<Eigen::MatrixXd>(na_);
  if (nl_ > 0) {
    rhs_l_.resize(nl_);
    My_.resize(nl_, nl_);
    KG_.resize(nl_, nl_);
    ldlt_l_ = Eigen::LDLT<Eigen::MatrixXd>(nl_);
  }
  // A split panel needs one sub-panel more than the points inside it: at most twice the points.
  reserve_extra(2 * most);

  // Error scales (DormandPrince: an absolute floor of rtol * scale): the static modal
  // amplitude of the largest end force of [0, t_end] (257 samples) for q, times w_1 for q'.
  double F = 0.0;
  for (int k = 0; k <= 256; ++k) {
    const numerics::EndForces e = p_.ends(p_.t_end * k / 256.0);
    require(std::isfinite(e.forward) && std::isfinite(e.nozzle), "ends", e.forward, "end forces must be finite");
    require(e.lateral == 0.0, "ends", e.lateral, "the Galerkin series has no gimbal side force");
    F = std::max({F, std::abs(e.forward), std::abs(e.nozzle)});
  }
  const double w1 = axial_.omega(1);
  const double q_ref = std::max(F * std::sqrt(2.0 / (m_ref_ * p_.L)) / (w1 * w1) + q0.cwiseAbs().maxCoeff() +
                                    q0_t.cwiseAbs().maxCoeff() / w1,
                                std::numeric_limits<double>::min());
  const double O1 = nl_ > 0 ? beam_.omega(1) : 1.0;
  const double e_ref = nls > 0 ? e0.cwiseAbs().maxCoeff() + e0_t.cwiseAbs().maxCoeff() / O1 : 0.0;

  const Eigen::Index n = 2 * na_ + 2 * nls + 2;
  Eigen::VectorXd y0 = Eigen::VectorXd::Zero(n), scale(n);
  y0.segment(0, na_) = q0;
  y0.segment(na_, na_) = q0_t;
  scale.segment(0, na_).setConstant(q_ref);
  scale.segment(na_, na_).setConstant(w1 * q_ref);
  if (nls > 0) {
    y0.segment(2 * na_, nls) = e0;
    y0.segment(2 * na_ + nls, nls) = e0_t;
    scale.segment(2 * na_, nls).setConstant(e_ref);
    scale.segment(2 * na_ + nls, nls).setConstant(O1 * e_ref);
  }
  scale[n - 2] = q_ref;
  scale[n - 1] = w1 * q_ref;
  AdaptiveOptions opt;
  opt.rtol = p_.rtol;
  opt.scale = scale;
  dp_.emplace([this](double t, const Eigen::VectorXd& y, Eigen::VectorXd& dy) { rhs(t, y, dy); }, 0.0, y0, opt);
  refresh();
}

void GalerkinSeries::fill_basis_row(Eigen::Index r, double x) const {
  // phi_0 = 1/sqrt(m_ref L) is the rigid translation, normalized like the elastic phi_i
  // (int m_ref phi_i phi_j = delta_ij, AxialModes).
  const double c0 = 1.0 / std::sqrt(m_ref_ * p_.L);
  Phi_(r, 0) = c0;
  for (int i = 1; i <= p_.n_axial; ++i) {
    Phi_(r, i) = axial_.phi(i, x);
    dPhi_(r, i - 1) = axial_.dphi(i, x);
  }
  if (nl_ > 0) {
    // Rigid translation 1/sqrt(m_ref L) and rotation x sqrt(12 / (m_ref L^3)), then psi_j.
    if (nr_ > 0) {
      const double cr = std::sqrt(12.0 / (m_ref_ * p_.L * p_.L * p_.L));
      Psi_(r, 0) = c0;
      dPsi_(r, 0) = 0.0;
      Psi_(r, 1) = cr * x;
      dPsi_(r, 1) = cr;
    }
    for (int j = 1; j <= p_.n_lateral; ++j) {
      Psi_(r, nr_ + j - 1) = beam_.psi(j, x);
      dPsi_(r, nr_ + j - 1) = beam_.dpsi(j, x);
    }
  }
}

void GalerkinSeries::reserve_extra(int panels) const {
  const Eigen::Index rows = nq_ + static_cast<Eigen::Index>(std::max(panels, 0)) * kRule;
  if (X_.size() >= rows && m_q_.size() == X_.size()) return;
  const Eigen::Index old = X_.size();
  const Eigen::Index n = std::max(rows, old);
  // The fixed rows are kept; new extra rows start unused (weight 0).
  X_.conservativeResize(n);
  W_.conservativeResize(n);
  Phi_.conservativeResize(n, Eigen::NoChange);
  dPhi_.conservativeResize(n, Eigen::NoChange);
  if (nl_ > 0) {
    Psi_.conservativeResize(n, Eigen::NoChange);
    dPsi_.conservativeResize(n, Eigen::NoChange);
  }
  for (Eigen::Index k = old; k < n; ++k) {
    X_[k] = 0.0;
    W_[k] = 0.0;
    fill_basis_row(k, 0.0);
  }
  for (Eigen::VectorXd* v : {&m_q_, &wm_, &sqrt_wm_, &C0_, &C1_, &Pq_}) v->setZero(n);
  tmp_a_.resize(n, na_);
  if (nl_ > 0) tmp_l_.resize(n, nl_);
}

void GalerkinSeries::set_layout(double t) const {
  if (t == layout_t_) return;
  layout_t_ = t;
  cuts_.clear();
  if (p_.breakpoints_at) p_.breakpoints_at(t, cuts_);
  std::sort(cuts_.begin(), cuts_.end());
  for (std::size_t k : split_) {
    W_.segment(static_cast<Eigen::Index>(k) * kRule, kRule) = quad_.w.segment(static_cast<Eigen::Index>(k) * kRule, kRule);
  }
  split_.clear();
  // Clear the extra rows used before (their weights) and lay the panels out again.
  if (X_.size() > nq_) W_.segment(nq_, X_.size() - nq_).setZero();
  layout_.clear();
  const double tol = 1e-12 * p_.L;
  const numerics::GaussRule& r = numerics::gauss_legendre(kRule);
  Eigen::Index extra = nq_;
  std::size_t c = 0;
  auto sub_panel = [&](double a, double b) {
    if (extra + kRule > X_.size()) reserve_extra(static_cast<int>((X_.size() - nq_) / kRule) + 4);  // rare: more cuts than sampled
    const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
    for (int j = 0; j < kRule; ++j) {
      X_[extra + j] = mid + half * r.points[j];
      W_[extra + j] = half * r.weights[j];
      fill_basis_row(extra + j, X_[extra + j]);
    }
    layout_.push_back({a, b, extra, 0.0, 0.0});
    extra += kRule;
  };
  for (std::size_t k = 0; k < quad_.a.size(); ++k) {
    const double a = quad_.a[k], b = quad_.b[k];
    while (c < cuts_.size() && cuts_[c] <= a + tol) ++c;
    if (c == cuts_.size() || cuts_[c] >= b - tol) {
      layout_.push_back({a, b, static_cast<Eigen::Index>(k) * kRule, 0.0, 0.0});
      continue;
    }
    // The panel holds a breakpoint of this time: a rule on each smooth piece instead.
    split_.push_back(k);
    W_.segment(static_cast<Eigen::Index>(k) * kRule, kRule).setZero();
    double s0 = a;
    for (; c < cuts_.size() && cuts_[c] < b - tol; ++c) {
      if (cuts_[c] - s0 <= tol) continue;
      sub_panel(s0, cuts_[c]);
      s0 = cuts_[c];
    }
    sub_panel(s0, b);
  }
}

double GalerkinSeries::sample_mass(double t) const {
  set_layout(t);
  const Eigen::Index n = X_.size();
  for (Eigen::Index k = 0; k < n; ++k) m_q_[k] = W_[k] != 0.0 ? p_.mass(X_[k], t) : 0.0;
  wm_ = W_.cwiseProduct(m_q_);
  const double M = wm_.sum();
  if (!(M > 0.0) || !std::isfinite(M)) {
    throw std::domain_error("GalerkinSeries: the mass M = " + numerics::number_text(M) + " at t = " +
                            numerics::number_text(t) + " is not positive");
  }
  return M;
}

void GalerkinSeries::axial_matrices(const numerics::EndForces& ends, double a_rel) const {
  // M_a = Phi^T diag(w m) Phi as a rank update of sqrt(w m) Phi: half the work of the
  // full product, and the lower triangle is all the LDLT reads.
  sqrt_wm_ = wm_.cwiseMax(0.0).cwiseSqrt();
  tmp_a_.noalias() = sqrt_wm_.asDiagonal() * Phi_;
  Ma_.setZero();
  Ma_.selfadjointView<Eigen::Lower>().rankUpdate(tmp_a_.transpose());
  // U_i = F_f phi_i(L/2) - F_a phi_i(-L/2) + int f phi_i, f = -m T / M (5.18 with the
  // relief of 5.9); U_0 = (F_f - F_a - T) c0 = 0, set exactly.
  U_.noalias() = Phi_.transpose() * wm_;
  U_ *= -a_rel;
  U_ += ends.forward * phi_fwd_ - ends.nozzle * phi_aft_;
  U_[0] = 0.0;
}

void GalerkinSeries::lateral_mass_matrix() const {
  tmp_l_.noalias() = sqrt_wm_.asDiagonal() * Psi_;
  My_.setZero();
  My_.selfadjointView<Eigen::Lower>().rankUpdate(tmp_l_.transpose());
}

void GalerkinSeries::cumulative() const {
  // Panel by panel in x: the start value plus the integration matrix applied to the panel's
  // samples (exact for polynomials of degree < 12 on the panel). Rows outside the layout
  // (split panels' own, unused extra rows) keep zero.
  C0_.setZero();
  C1_.setZero();
  double c0 = 0.0, c1 = 0.0;
  Eigen::Matrix<double, kRule, 1> xm;
  for (Panel& p : layout_) {
    p.c0 = c0;
    p.c1 = c1;
    const Eigen::Index f = p.row;
    const double half = 0.5 * (p.b - p.a);
    const auto m = m_q_.segment<kRule>(f);
    xm = X_.segment<kRule>(f).cwiseProduct(m);
    C0_.segment<kRule>(f).noalias() = half * (Aint_ * m);
    C1_.segment<kRule>(f).noalias() = half * (Aint_ * xm);
    C0_.segment<kRule>(f).array() += c0;
    C1_.segment<kRule>(f).array() += c1;
    c0 += wm_.segment<kRule>(f).sum();
    c1 += W_.segment<kRule>(f).dot(xm);
  }
}

void GalerkinSeries::rhs(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dy) const {
  const double M = sample_mass(t);
  const numerics::EndForces ends = p_.ends(t);
  const double a_rel = ends.thrust() / M;
  axial_matrices(ends, a_rel);
  const auto q = y.segment(0, na_);
  rhs_a_ = U_;
  rhs_a_.noalias() -= w2_.cwiseProduct(q);
  ldlt_a_.compute(Ma_);
  dy.segment(0, na_) = y.segment(na_, na_);
  dy.segment(na_, na_) = ldlt_a_.solve(rhs_a_);
  Eigen::Index o = 2 * na_;
  if (lateral_active_) {
    // P = P_s + EA sum phi_i' q_d,i at the nodes (the dynamic force of 5.11 in the split
    // form), P_s = F_a + (T / M) int_{-L/2}^x m: the weak form of -(P y')' (docs/series.md Sec. 6).
    for (int i = 0; i < p_.n_axial; ++i) qd_[i] = q[i + 1] - U_[i + 1] / w2_[i + 1];
    cumulative();
    Pq_.noalias() = dPhi_ * qd_;
    Pq_ *= p_.EA;
    Pq_.array() += ends.nozzle + a_rel * C0_.array();
    lateral_mass_matrix();
    tmp_l_.noalias() = W_.cwiseProduct(Pq_).asDiagonal() * dPsi_;
    KG_.noalias() = dPsi_.transpose() * tmp_l_;
    const auto eta = y.segment(o, nl_);
    rhs_l_.noalias() = -(KG_ * eta);
    rhs_l_ -= Omega2_.cwiseProduct(eta);
    ldlt_l_.compute(My_);
    dy.segment(o, nl_) = y.segment(o + nl_, nl_);
    dy.segment(o + nl_, nl_) = ldlt_l_.solve(rhs_l_);
    o += 2 * nl_;
  }
  // The frame's rigid flight (5.8): M X'' = T - M g sin theta, with the relief of the
  // elastic loads in U making int m u'' = 0 in this frame.
  dy[o] = y[o + 1];
  dy[o + 1] = a_rel - g_;
}

void GalerkinSeries::advance_to(double t) {
  if (t > p_.t_end * (1.0 + 1e-12) && p_.t_end > 0.0) {
    throw std::domain_error("GalerkinSeries: t = " + numerics::number_text(t) + " is after t_end = " +
                            numerics::number_text(p_.t_end));
  }
  // Stop at every event on the way and restart there: a step straddling a kink of M(t) or
  // U(t) in t loses the pair's order, and the controller would only cut it down blindly.
  auto e = std::upper_bound(events_.begin(), events_.end(), dp_->time());
  for (; e != events_.end() && *e <= t; ++e) {
    dp_->advance_to(*e);
    dp_->restart();
  }
  dp_->advance_to(t);
  refresh();
}

void GalerkinSeries::refresh() {
  const double t = dp_->time();
  const Eigen::VectorXd& y = dp_->state();
  mass_total_ = sample_mass(t);
  first_moment_ = wm_.dot(X_);
  ends_ = p_.ends(t);
  a_rel_ = ends_.thrust() / mass_total_;
  axial_matrices(ends_, a_rel_);
  cumulative();
  now_ = layout_;
  const auto q = y.segment(0, na_);
  const auto q_t = y.segment(na_, na_);
  qd_now_.resize(p_.n_axial);
  for (int i = 0; i < p_.n_axial; ++i) qd_now_[i] = q[i + 1] - U_[i + 1] / w2_[i + 1];
  // int m phi_j dx for j = 0..N.
  const Eigen::VectorXd mphi = Phi_.transpose() * wm_;
  // Mean axes: u_el = u_s + sum phi_i q_d,i - (1/M) int m (u_s + sum phi_i q_d,i).
  double mus = 0.0;
  for (Eigen::Index k = 0; k < X_.size(); ++k) {
    const double x = X_[k];
    const double us = (ends_.nozzle * (x + 0.5 * p_.L) + a_rel_ * (x * C0_[k] - C1_[k])) / p_.EA;
    mus += wm_[k] * us;
  }
  u_mean_ = (mus + mphi.tail(p_.n_axial).dot(qd_now_)) / mass_total_;
  // The rigid part of the frame's displacement and velocity, (1/M) int m u and int m u_t.
  frame_mean_u_ = mphi.dot(q) / mass_total_;
  frame_mean_v_ = mphi.dot(q_t) / mass_total_;

  y_rigid_a_ = y_rigid_b_ = 0.0;
  eta_now_ = Eigen::VectorXd::Zero(nl_);
  if (lateral_active_) {
    eta_now_ = y.segment(2 * na_, nl_);
    // The rigid part a + b x of y in the m-weighted inner product: int m (y - a - b x) =
    // int m x (y - a - b x) = 0.
    const Eigen::VectorXd yq = Psi_ * eta_now_;
    const double J = wm_.dot(X_.cwiseProduct(X_));
    const double my = wm_.dot(yq), mxy = wm_.dot(X_.cwiseProduct(yq));
    const double det = mass_total_ * J - first_moment_ * first_moment_;
    y_rigid_a_ = (J * my - first_moment_ * mxy) / det;
    y_rigid_b_ = (mass_total_ * mxy - first_moment_ * my) / det;
  }
}

std::pair<double, double> GalerkinSeries::moments_to(double x) const {
  // The panels of time() end at every breakpoint of that time, so m is smooth on [a, x].
  const double t = dp_->time();
  const auto it = std::upper_bound(now_.begin(), now_.end(), x, [](double v, const Panel& p) { return v < p.a; });
  const Panel& p = it == now_.begin() ? now_.front() : *(it - 1);
  const double a = p.a;
  const double b = std::min(std::max(x, a), p.b);
  double c0 = p.c0, c1 = p.c1;
  if (b > a) {
    const numerics::GaussRule& r = numerics::gauss_legendre(kRule);
    const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
    for (int j = 0; j < kRule; ++j) {
      const double s = mid + half * r.points[j];
      const double m = p_.mass(s, t) * half * r.weights[j];
      c0 += m;
      c1 += m * s;
    }
  }
  return {c0, c1};
}

double GalerkinSeries::static_displacement(double x) const {
  // EA u_s' = P_s = F_a + (T / M) int_{-L/2}^x m, so EA u_s(x) = F_a (x + L/2) +
  // (T / M) int_{-L/2}^x (x - s) m(s) ds.
  const auto [c0, c1] = moments_to(x);
  return (ends_.nozzle * (x + 0.5 * p_.L) + a_rel_ * (x * c0 - c1)) / p_.EA;
}

double GalerkinSeries::u(double x) const {
  double v = static_displacement(x) - u_mean_;
  for (int i = 1; i <= p_.n_axial; ++i) v += axial_.phi(i, x) * qd_now_[i - 1];
  return v;
}

double GalerkinSeries::P(double x) const {
  double v = 0.0;
  for (int i = 1; i <= p_.n_axial; ++i) v += axial_.dphi(i, x) * qd_now_[i - 1];
  return ends_.nozzle + a_rel_ * moments_to(x).first + p_.EA * v;
}

double GalerkinSeries::elongation() const {
  // u_s(-L/2) = 0 and u_s(L/2) = [F_a L + (T/M)(M L/2 - S)] / EA.
  double v = (ends_.nozzle * p_.L + a_rel_ * (0.5 * p_.L * mass_total_ - first_moment_)) / p_.EA;
  for (int i = 1; i <= p_.n_axial; ++i) v += (phi_fwd_[i] - phi_aft_[i]) * qd_now_[i - 1];
  return v;
}

double GalerkinSeries::y(double x) const {
  if (!lateral_active_) return 0.0;
  const double c0 = 1.0 / std::sqrt(m_ref_ * p_.L);
  const double cr = std::sqrt(12.0 / (m_ref_ * p_.L * p_.L * p_.L));
  double v = -y_rigid_a_ - y_rigid_b_ * x;
  if (nr_ > 0) v += eta_now_[0] * c0 + eta_now_[1] * cr * x;
  for (int j = 1; j <= p_.n_lateral; ++j) v += eta_now_[nr_ + j - 1] * beam_.psi(j, x);
  return v;
}

Eigen::VectorXd GalerkinSeries::eta() const { return eta_now_; }

double GalerkinSeries::X() const {
  const Eigen::VectorXd& y = dp_->state();
  return y[y.size() - 2] + frame_mean_u_;
}

double GalerkinSeries::Xdot() const {
  const Eigen::VectorXd& y = dp_->state();
  return y[y.size() - 1] + frame_mean_v_;
}

double GalerkinSeries::Xddot() const { return a_rel_ - g_; }

double GalerkinSeries::static_elongation(double t) const {
  const double M = sample_mass(t);
  const double S = wm_.dot(X_);
  const numerics::EndForces e = p_.ends(t);
  return (e.nozzle * p_.L + e.thrust() / M * (0.5 * p_.L * M - S)) / p_.EA;
}

double GalerkinSeries::static_force(double x, double t) const {
  const double M = sample_mass(t);
  const numerics::EndForces e = p_.ends(t);
  const double xc = std::clamp(x, -0.5 * p_.L, 0.5 * p_.L);
  return e.nozzle + e.thrust() / M * integrate(p_, quad_, t, [](double) { return 1.0; }, xc);
}

Eigen::MatrixXd GalerkinSeries::axial_mass(double t) const {
  sample_mass(t);
  axial_matrices(p_.ends(t), 0.0);
  // The evaluators of the current time read none of the scratch overwritten here.
  return Ma_.selfadjointView<Eigen::Lower>();
}

Eigen::VectorXd GalerkinSeries::axial_load(double t) const {
  const double M = sample_mass(t);
  const numerics::EndForces e = p_.ends(t);
  axial_matrices(e, e.thrust() / M);
  return U_;
}

Eigen::MatrixXd GalerkinSeries::lateral_mass(double t) const {
  if (nl_ == 0) return {};
  sample_mass(t);
  sqrt_wm_ = wm_.cwiseMax(0.0).cwiseSqrt();
  lateral_mass_matrix();
  return My_.selfadjointView<Eigen::Lower>();
}

Eigen::VectorXd GalerkinSeries::lateral_mode_shape(int k, double amplitude) const {
  if (nl_ == 0 || k < 1 || k > p_.n_lateral) {
    throw numerics::ParameterError("lateral_mode", k, "must be in [1, n_lateral]");
  }
  const Eigen::MatrixXd M = lateral_mass(0.0);
  const Eigen::MatrixXd K = Omega2_.asDiagonal();
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, M);
  Eigen::VectorXd v = es.eigenvectors().col(nr_ + k - 1);
  const double c0 = 1.0 / std::sqrt(m_ref_ * p_.L);
  const double cr = std::sqrt(12.0 / (m_ref_ * p_.L * p_.L * p_.L));
  auto value = [&](double x) {
    double s = nr_ > 0 ? v[0] * c0 + v[1] * cr * x : 0.0;
    for (int j = 1; j <= p_.n_lateral; ++j) s += v[nr_ + j - 1] * beam_.psi(j, x);
    return s;
  };
  double peak = 0.0;
  for (int i = 0; i <= 2000; ++i) peak = std::max(peak, std::abs(value(-0.5 * p_.L + p_.L * i / 2000.0)));
  const double sign = value(0.5 * p_.L) < 0.0 ? -1.0 : 1.0;
  return v * (sign * amplitude / peak);
}

}  // namespace vmbeam::series
