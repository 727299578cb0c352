#include "fem/port_grain.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "numerics/parameter_error.h"

namespace vmbeam::fem {

namespace {

using numerics::ParameterError;
constexpr double kPi = std::numbers::pi;

}  // namespace

PortGrain::PortGrain(double outer_radius, double density, PortGrainHistory history)
    : R_(outer_radius), rho_(density), h_(std::move(history)) {
  if (!(std::isfinite(R_) && R_ > 0.0)) throw ParameterError("outer_radius", R_, "must be a finite radius > 0");
  if (!(std::isfinite(rho_) && rho_ > 0.0)) throw ParameterError("density", rho_, "must be a finite density > 0");
  n_stations_ = h_.stations.size();
  if (n_stations_ < 2) throw ParameterError("stations", std::to_string(n_stations_), "needs at least two stations");
  rows_ = h_.face_aft.size();
  if (rows_ < 2 || h_.radius.size() != rows_ * n_stations_ || h_.radius_rate.size() != rows_ * n_stations_ ||
      h_.face_aft_rate.size() != rows_ || h_.face_fwd.size() != rows_ || h_.face_fwd_rate.size() != rows_ ||
      !(h_.dt > 0.0)) {
    throw ParameterError("stations", std::to_string(rows_) + " rows", "the burn history is incomplete");
  }
  x0_ = h_.stations.front();
  inv_hx_ = static_cast<double>(n_stations_ - 1) / (h_.stations.back() - x0_);
  inv_dt_ = 1.0 / h_.dt;
  inv_length_.resize(n_stations_ - 1);
  for (std::size_t j = 0; j + 1 < n_stations_; ++j) {
    if (!(h_.stations[j + 1] > h_.stations[j]))
      throw ParameterError("stations", h_.stations[j + 1], "must increase strictly", j + 1);
    inv_length_[j] = 1.0 / (h_.stations[j + 1] - h_.stations[j]);
  }
  t_last_ = h_.dt * static_cast<double>(rows_ - 1);
  slice_.r.resize(n_stations_);
  slice_.rdot.resize(n_stations_);
  slice_.r0.resize(n_stations_ - 1);
  slice_.r1.resize(n_stations_ - 1);
  if (h_.aft_face_burns) faces_.push_back(0);
  if (h_.fwd_face_burns) faces_.push_back(1);

  // Burnout: the instant in the last row interval at which the interpolated propellant
  // vanishes (bisection; the mass there decreases monotonically).
  burnout_ = std::numeric_limits<double>::infinity();
  const double xa = h_.stations.front(), xf = h_.stations.back();
  if (h_.burned_out) {
    double lo = t_last_ - h_.dt, hi = t_last_;
    for (int k = 0; k < 200 && hi - lo > 1e-15 * hi; ++k) {
      const double mid = 0.5 * (lo + hi);
      (propellant_mass(*this, xa, xf, mid) > 0.0 ? lo : hi) = mid;
    }
    burnout_ = hi;
  }
  // Web burnout: the first time the largest station radius reaches R.
  auto max_radius = [&](double t) {
    const Time T = time_at(t);
    double m = -std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < n_stations_; ++j) m = std::max(m, radius(j, T));
    return m;
  };
  web_burnout_ = burnout_;
  for (std::size_t i = 1; i < rows_; ++i) {
    const double* row = &h_.radius[i * n_stations_];
    if (*std::max_element(row, row + n_stations_) >= R_) {
      double lo = h_.dt * static_cast<double>(i - 1), hi = h_.dt * static_cast<double>(i);
      for (int k = 0; k < 200 && hi - lo > 1e-15 * hi; ++k) {
        const double mid = 0.5 * (lo + hi);
        (max_radius(mid) < R_ ? lo : hi) = mid;
      }
      web_burnout_ = std::min(hi, burnout_);
      break;
    }
  }
}

double PortGrain::interval_at(double t, std::size_t& i) const {
  double u = t * inv_dt_;
  i = 0;
  if (u <= 0.0) return 0.0;  // before the first row: its values
  if (u >= static_cast<double>(rows_ - 1)) {  // after the last row: its values
    i = rows_ - 2;
    return 1.0;
  }
  i = std::min(static_cast<std::size_t>(u), rows_ - 2);
  return u - static_cast<double>(i);
}

PortGrain::Time PortGrain::time_at(double t) const {
  Time T{};
  const double u = interval_at(t, T.i);
  const double u2 = u * u, dt = h_.dt;
  T.h01 = u2 * (3.0 - 2.0 * u);
  T.h00 = 1.0 - T.h01;
  T.h10 = u * (u - 1.0) * (u - 1.0) * dt;
  T.h11 = u2 * (u - 1.0) * dt;
  return T;
}

PortGrain::Time PortGrain::rate_time_at(double t) const {
  Time T{};
  const double u = interval_at(t, T.i);
  // Cubic Hermite basis on the row interval (values, and d/dt with the interval dt folded in).
  const double u2 = u * u, u3 = u2 * u, dt = h_.dt;
  T.h00 = 2.0 * u3 - 3.0 * u2 + 1.0;
  T.h10 = (u3 - 2.0 * u2 + u) * dt;
  T.h01 = -2.0 * u3 + 3.0 * u2;
  T.h11 = (u3 - u2) * dt;
  T.d00 = (6.0 * u2 - 6.0 * u) / dt;
  T.d10 = 3.0 * u2 - 4.0 * u + 1.0;
  T.d01 = (-6.0 * u2 + 6.0 * u) / dt;
  T.d11 = 3.0 * u2 - 2.0 * u;
  return T;
}

double PortGrain::radius(std::size_t j, const Time& T) const {
  const std::size_t a = T.i * n_stations_ + j, b = a + n_stations_;
  return T.h00 * h_.radius[a] + T.h10 * h_.radius_rate[a] + T.h01 * h_.radius[b] + T.h11 * h_.radius_rate[b];
}

double PortGrain::radius_rate(std::size_t j, const Time& T) const {
  const std::size_t a = T.i * n_stations_ + j, b = a + n_stations_;
  return T.d00 * h_.radius[a] + T.d10 * h_.radius_rate[a] + T.d01 * h_.radius[b] + T.d11 * h_.radius_rate[b];
}

double PortGrain::face(const std::vector<double>& v, const std::vector<double>& dv, const Time& T) const {
  // A face that does not burn stays at its end exactly (the Hermite basis sums to 1 only to
  // round-off).
  if (&v == &h_.face_aft && !h_.aft_face_burns) return h_.stations.front();
  if (&v == &h_.face_fwd && !h_.fwd_face_burns) return h_.stations.back();
  return T.h00 * v[T.i] + T.h10 * dv[T.i] + T.h01 * v[T.i + 1] + T.h11 * dv[T.i + 1];
}

double PortGrain::face_rate(const std::vector<double>& v, const std::vector<double>& dv, const Time& T) const {
  if ((&v == &h_.face_aft && !h_.aft_face_burns) || (&v == &h_.face_fwd && !h_.fwd_face_burns)) return 0.0;
  return T.d00 * v[T.i] + T.d10 * dv[T.i] + T.d01 * v[T.i + 1] + T.d11 * dv[T.i + 1];
}

std::size_t PortGrain::interval(double x) const {
  const auto& s = h_.stations;
  const std::size_t last = n_stations_ - 2;
  const double u = (x - x0_) * inv_hx_;
  std::size_t j = u <= 0.0 ? 0 : std::min(static_cast<std::size_t>(u), last);
  while (j > 0 && x < s[j]) --j;
  while (j < last && x >= s[j + 1]) ++j;
  return j;
}

std::size_t PortGrain::interval(double x, double& frac) const {
  // A guess from the mean spacing (exact for uniform stations), then the neighbours: the
  // stations may be element nodes (graded, or summed with round-off).
  const auto& s = h_.stations;
  const std::size_t last = n_stations_ - 2;
  const double u = (x - x0_) * inv_hx_;
  std::size_t j = u <= 0.0 ? 0 : std::min(static_cast<std::size_t>(u), last);
  while (j > 0 && x < s[j]) --j;
  while (j < last && x >= s[j + 1]) ++j;
  frac = std::clamp((x - s[j]) * inv_length_[j], 0.0, 1.0);
  return j;
}

const PortGrain::Slice& PortGrain::slice(double t) const {
  if (t == slice_.t) return slice_;
  const Time T = rate_time_at(t);
  for (std::size_t j = 0; j < n_stations_; ++j) {
    slice_.r[j] = radius(j, T);
    slice_.rdot[j] = radius_rate(j, T);
  }
  slice_.at_wall = *std::max_element(slice_.r.begin(), slice_.r.end()) >= R_;
  for (std::size_t j = 0; j + 1 < n_stations_; ++j) {
    slice_.r1[j] = (slice_.r[j + 1] - slice_.r[j]) * inv_length_[j];
    slice_.r0[j] = slice_.r[j] - slice_.r1[j] * h_.stations[j];
  }
  slice_.face_aft = face(h_.face_aft, h_.face_aft_rate, T);
  slice_.face_fwd = face(h_.face_fwd, h_.face_fwd_rate, T);
  slice_.face_aft_rate = face_rate(h_.face_aft, h_.face_aft_rate, T);
  slice_.face_fwd_rate = face_rate(h_.face_fwd, h_.face_fwd_rate, T);
  slice_.t = t;
  return slice_;
}

double PortGrain::face_aft(double t) const { return face(h_.face_aft, h_.face_aft_rate, time_at(t)); }
double PortGrain::face_fwd(double t) const { return face(h_.face_fwd, h_.face_fwd_rate, time_at(t)); }

void PortGrain::station_radii(double t, std::vector<double>& r) const {
  const Time T = time_at(t);
  r.resize(n_stations_);
  for (std::size_t j = 0; j < n_stations_; ++j) r[j] = radius(j, T);
}

double PortGrain::port_radius(double x, double t) const {
  if (t >= burnout_) return R_;
  const Slice& S = slice(t);
  if (x < S.face_aft || x > S.face_fwd) return R_;
  double f;
  const std::size_t j = interval(x, f);
  return std::min(R_, (1.0 - f) * S.r[j] + f * S.r[j + 1]);
}

double PortGrain::mass(double x, double t) const {
  if (t >= burnout_) return 0.0;
  const Slice& S = slice(t);
  if (!faces_.empty() && (x < S.face_aft || x > S.face_fwd)) return 0.0;
  const std::size_t j = interval(x);
  const double r = std::min(R_, S.r0[j] + S.r1[j] * x);
  return rho_ * kPi * (R_ * R_ - r * r);  // G4.2
}

void PortGrain::mass_at(std::span<const double> x, double t, std::span<double> m) const {
  const std::size_t n = x.size();
  if (t >= burnout_) {
    std::fill(m.begin(), m.begin() + static_cast<std::ptrdiff_t>(n), 0.0);
    return;
  }
  const Slice& S = slice(t);
  const auto& s = h_.stations;
  const std::size_t last = n_stations_ - 2;
  std::size_t j = interval(n > 0 ? x[0] : x0_);
  for (std::size_t k = 0; k < n; ++k) {
    const double xk = x[k];
    if (!faces_.empty() && (xk < S.face_aft || xk > S.face_fwd)) {
      m[k] = 0.0;
      continue;
    }
    // The interval of interval(xk), found from the previous point's.
    while (j > 0 && xk < s[j]) --j;
    while (j < last && xk >= s[j + 1]) ++j;
    const double r = std::min(R_, S.r0[j] + S.r1[j] * xk);
    m[k] = rho_ * kPi * (R_ * R_ - r * r);  // G4.2
  }
}

// Each point's station interval (interval(x), as mass() finds it), fixed with the points.
class PortGrain::PointSampler final : public GrainPointSampler {
 public:
  PointSampler(const PortGrain& g, std::vector<double> x) : g_(g), x_(std::move(x)), j_(x_.size()) {
    for (std::size_t k = 0; k < x_.size(); ++k) j_[k] = g.interval(x_[k]);
  }
  std::size_t size() const override { return x_.size(); }
  void mass_at(double t, std::span<double> m) override {
    const std::size_t n = x_.size();
    if (t >= g_.burnout_) {
      std::fill(m.begin(), m.begin() + static_cast<std::ptrdiff_t>(n), 0.0);
      return;
    }
    const Slice& S = g_.slice(t);
    const double R = g_.R_, rho_pi = g_.rho_ * kPi;
    const double* r0 = S.r0.data();
    const double* r1 = S.r1.data();
    const bool faces = !g_.faces_.empty();
    for (std::size_t k = 0; k < n; ++k) {
      const double xk = x_[k];
      if (faces && (xk < S.face_aft || xk > S.face_fwd)) {
        m[k] = 0.0;
        continue;
      }
      const std::size_t j = j_[k];
      const double r = std::min(R, r0[j] + r1[j] * xk);
      m[k] = rho_pi * (R * R - r * r);  // G4.2, as mass()
    }
  }

 private:
  const PortGrain& g_;
  std::vector<double> x_;
  std::vector<std::size_t> j_;
};

std::unique_ptr<GrainPointSampler> PortGrain::point_sampler(std::vector<double> x) const {
  return std::make_unique<PointSampler>(*this, std::move(x));
}

double PortGrain::rate(double x, double t) const {
  if (t < 0.0 || t >= burnout_) return 0.0;
  const Slice& S = slice(t);
  if (x < S.face_aft || x > S.face_fwd) return 0.0;
  double f;
  const std::size_t j = interval(x, f);
  const double r = (1.0 - f) * S.r[j] + f * S.r[j + 1];
  if (r >= R_) return 0.0;
  const double rdot = (1.0 - f) * S.rdot[j] + f * S.rdot[j + 1];
  return -2.0 * rho_ * kPi * r * rdot;  // d/dt of G4.2
}

double PortGrain::next_breakpoint(double x, double t) const {
  const auto& s = h_.stations;
  constexpr double none = std::numeric_limits<double>::infinity();
  if (x >= s.back()) return none;
  if (x < s.front()) return s.front();
  const std::size_t j = interval(x);  // s[j] <= x < s[j + 1]
  double next = s[j + 1];
  if (t >= burnout_) return next;
  const Slice& S = slice(t);
  if (!faces_.empty()) {
    for (double xf : {S.face_aft, S.face_fwd})
      if (xf > x && xf < next) next = xf;
  }
  // Where the port reaches the case wall inside the interval of x, m_prop has a kink.
  if (S.at_wall) {
    const double r0 = S.r[j], r1 = S.r[j + 1];
    if ((r0 - R_) * (r1 - R_) < 0.0) {
      const double xc = s[j] + (R_ - r0) / (r1 - r0) * (s[j + 1] - s[j]);
      if (xc > x && xc < next) next = xc;
    }
  }
  return next;
}

PointRate PortGrain::point_rate(int k, double t) const {
  const bool aft = faces_[static_cast<std::size_t>(k)] == 0;
  const Slice& S = slice(t);
  const double sa = S.face_aft, sf = S.face_fwd;
  const double x = aft ? sa : sf;
  if (t < 0.0 || t >= burnout_ || !(sf > sa)) return {x, 0.0};
  // The face leaves behind it the propellant it passes: -m_prop(face) |dx_face/dt| (G4.12).
  const double speed = aft ? S.face_aft_rate : -S.face_fwd_rate;
  return {x, -mass(x, t) * std::max(0.0, speed)};
}

double PortGrain::depletion_time() const { return faces_.empty() ? web_burnout_ : 0.0; }

}  // namespace vmbeam::fem
