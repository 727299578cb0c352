#include "apps/field_sampling.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "fem/element_kernels.h"

namespace vmbeam::app {

namespace {

// P = EA u_x of the element containing x.
double force_at(const fem::Mesh& mesh, const std::vector<double>& P, double x) {
  return P[mesh.locate(x)];
}

}  // namespace

double axial_at(const fem::Mesh& mesh, const Eigen::VectorXd& u, double x) {
  const int e = mesh.locate(x);
  const auto& el = mesh.elements[e];
  const double xi = 2.0 * (x - mesh.x[el.n0]) / mesh.element_length(e) - 1.0;
  const Eigen::Vector2d n = fem::bar_shape(xi);
  return n[0] * u[el.n0] + n[1] * u[el.n1];
}

double lateral_at(const fem::Mesh& mesh, const Eigen::VectorXd& y, double x) {
  const int e = mesh.locate(x);
  const auto& el = mesh.elements[e];
  const double h = mesh.element_length(e);
  const double xi = 2.0 * (x - mesh.x[el.n0]) / h - 1.0;
  const Eigen::Vector4d n = fem::beam_shape(xi, h);
  return n[0] * y[2 * el.n0] + n[1] * y[2 * el.n0 + 1] + n[2] * y[2 * el.n1] + n[3] * y[2 * el.n1 + 1];
}

std::string history_header() {
  return "t,mass_total,X,Xdot,Xddot,thrust,pressure,u_aft,u_mid,u_fwd,elongation,y_aft,y_mid,y_fwd,"
         "P_aft,P_mid,P_fwd,energy,x_cm";
}

HistoryRow sample_history(const dyn::TransientView& v) {
  const fem::Mesh& mesh = v.axial->matrices().body().mesh();
  const double L2 = 0.5 * mesh.length();
  HistoryRow r{};
  r.t = v.t;
  r.mass_total = v.mass_total;
  r.x_cm = v.x_cm;
  r.X = v.rigid->X;
  r.Xdot = v.rigid->Xdot;
  r.Xddot = v.rigid->Xddot;
  r.thrust = v.loads->thrust();
  r.pressure = v.loads->pressure();
  r.u_aft = (*v.u)[0];
  r.u_fwd = (*v.u)[v.u->size() - 1];
  r.u_mid = axial_at(mesh, *v.u, 0.0);
  r.elongation = r.u_fwd - r.u_aft;
  r.y_aft = (*v.y)[0];
  r.y_fwd = (*v.y)[v.y->size() - 2];
  r.y_mid = lateral_at(mesh, *v.y, 0.0);
  r.P_aft = force_at(mesh, *v.P, -L2);
  r.P_mid = force_at(mesh, *v.P, 0.0);
  r.P_fwd = force_at(mesh, *v.P, L2);
  r.energy = v.energy;
  return r;
}

std::array<double, 19> history_values(const HistoryRow& r) {
  return {r.t,     r.mass_total, r.X,     r.Xdot,  r.Xddot, r.thrust, r.pressure,
          r.u_aft, r.u_mid,      r.u_fwd, r.elongation, r.y_aft, r.y_mid, r.y_fwd,
          r.P_aft, r.P_mid,      r.P_fwd, r.energy, r.x_cm};
}

void write_history_row(std::ostream& os, const HistoryRow& r) {
  const auto vals = history_values(r);
  for (std::size_t i = 0; i < std::size(vals); ++i) os << (i ? "," : "") << vals[i];
  os << '\n';
}

void write_shape(std::ostream& os, const dyn::TransientView& v) {
  const fem::Mesh& mesh = v.axial->matrices().body().mesh();
  const auto& P = *v.P;
  for (int i = 0; i < mesh.node_count(); ++i) {
    const int left = std::max(i - 1, 0), right = std::min(i, mesh.element_count() - 1);
    const double Pn = 0.5 * (P[left] + P[right]);
    os << v.t << ',' << mesh.x[i] << ',' << (*v.u)[i] << ',' << (*v.y)[2 * i] << ',' << Pn << '\n';
  }
}

void ElongationTracker::add(double t, double e) {
  min_ = std::min(min_, e);
  max_ = std::max(max_, e);
  const double band = 0.25 * std::abs(level_);
  if (has_prev_ && level_ != 0.0) {  // no load, no level to cross
    if (!armed_ && std::abs(e - level_) > band) armed_ = true;
    const bool crosses_up = !above_ && e_prev_ < level_ && e >= level_;
    const bool crosses_down = above_ && e_prev_ > level_ && e <= level_;
    if (armed_ && (crosses_up || crosses_down)) {
      const double tc = t_prev_ + (level_ - e_prev_) / (e - e_prev_) * (t - t_prev_);
      if (crosses_up) {
        up_.push_back(tc);
      } else if (!up_.empty()) {
        maxima_.push_back(0.5 * (up_.back() + tc));
      }
      above_ = crosses_up;
      armed_ = false;
    }
  }
  t_prev_ = t;
  e_prev_ = e;
  has_prev_ = true;
}

nlohmann::json ElongationTracker::json() const {
  nlohmann::json j;
  j["min"] = min_;
  j["max"] = max_;
  j["max_over_static"] = level_ != 0.0 ? nlohmann::json(max_ / level_) : nlohmann::json(nullptr);
  j["cycles"] = maxima_.size();
  j["maxima_times"] = std::vector<double>(maxima_.begin(), maxima_.begin() + std::min<std::size_t>(maxima_.size(), 100));
  if (maxima_.size() >= 2) {
    j["first_period"] = maxima_[1] - maxima_[0];
    j["last_period"] = maxima_.back() - maxima_[maxima_.size() - 2];
  }
  return j;
}

void print_periods(const nlohmann::json& e) {
  if (!e.contains("first_period")) return;
  fmt::print("  elongation period: first cycle {:.6g}, last {:.6g} ({} cycles)\n",
             e["first_period"].get<double>(), e["last_period"].get<double>(), e["cycles"].get<std::size_t>());
}

}  // namespace vmbeam::app
