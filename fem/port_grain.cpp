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
  hx_ = (h_.stations.back() - x0_) / static_cast<double>(n_stations_ - 1);
  t_last_ = h_.dt * static_cast<double>(rows_ - 1);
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

PortGrain::Time PortGrain::time_at(double t) const {
  Time T{};
  double u = t / h_.dt;
  std::size_t i = 0;
  if (u <= 0.0) {
    u = 0.0;
  } else if (u >= static_cast<double>(rows_ - 1)) {
    i = rows_ - 2;
    u = 1.0;
  } else {
    i = std::min(static_cast<std::size_t>(u), rows_ - 2);
    u -= static_cast<double>(i);
  }
  T.i = i;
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

std::size_t PortGrain::interval(double x, double& frac) const {
  const double u = (x - x0_) / hx_;
  const double last = static_cast<double>(n_stations_ - 2);
  double jf = std::floor(u);
  jf = std::clamp(jf, 0.0, last);
  frac = std::clamp(u - jf, 0.0, 1.0);
  return static_cast<std::size_t>(jf);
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
  const Time T = time_at(t);
  if (x < face(h_.face_aft, h_.face_aft_rate, T) || x > face(h_.face_fwd, h_.face_fwd_rate, T)) return R_;
  double f;
  const std::size_t j = interval(x, f);
  return std::min(R_, (1.0 - f) * radius(j, T) + f * radius(j + 1, T));
}

double PortGrain::mass(double x, double t) const {
  if (t >= burnout_) return 0.0;
  const Time T = time_at(t);
  if (x < face(h_.face_aft, h_.face_aft_rate, T) || x > face(h_.face_fwd, h_.face_fwd_rate, T)) return 0.0;
  double f;
  const std::size_t j = interval(x, f);
  const double r = std::min(R_, (1.0 - f) * radius(j, T) + f * radius(j + 1, T));
  return rho_ * kPi * (R_ * R_ - r * r);  // G4.3
}

double PortGrain::rate(double x, double t) const {
  if (t < 0.0 || t >= burnout_) return 0.0;
  const Time T = time_at(t);
  if (x < face(h_.face_aft, h_.face_aft_rate, T) || x > face(h_.face_fwd, h_.face_fwd_rate, T)) return 0.0;
  double f;
  const std::size_t j = interval(x, f);
  const double r = (1.0 - f) * radius(j, T) + f * radius(j + 1, T);
  if (r >= R_) return 0.0;
  const double rdot = (1.0 - f) * radius_rate(j, T) + f * radius_rate(j + 1, T);
  return -2.0 * rho_ * kPi * r * rdot;  // d/dt of G4.3
}

double PortGrain::next_breakpoint(double x, double t) const {
  const auto& s = h_.stations;
  const auto it = std::upper_bound(s.begin(), s.end(), x);
  double next = it == s.end() ? std::numeric_limits<double>::infinity() : *it;
  if (t >= burnout_) return next;
  const Time T = time_at(t);
  for (double xf : {face(h_.face_aft, h_.face_aft_rate, T), face(h_.face_fwd, h_.face_fwd_rate, T)})
    if (xf > x && xf < next) next = xf;
  // Where the port reaches the case wall inside the interval of x, m_prop has a kink.
  if (it != s.begin() && it != s.end()) {
    const std::size_t j = static_cast<std::size_t>(it - s.begin()) - 1;
    const double r0 = radius(j, T), r1 = radius(j + 1, T);
    if ((r0 - R_) * (r1 - R_) < 0.0) {
      const double xc = s[j] + (R_ - r0) / (r1 - r0) * (s[j + 1] - s[j]);
      if (xc > x && xc < next) next = xc;
    }
  }
  return next;
}

PointRate PortGrain::point_rate(int k, double t) const {
  const bool aft = faces_[static_cast<std::size_t>(k)] == 0;
  const Time T = time_at(t);
  const double sa = face(h_.face_aft, h_.face_aft_rate, T), sf = face(h_.face_fwd, h_.face_fwd_rate, T);
  const double x = aft ? sa : sf;
  if (t < 0.0 || t >= burnout_ || !(sf > sa)) return {x, 0.0};
  // The face leaves behind it the propellant it passes: -m_prop(face) |dx_face/dt| (G4.12).
  const double speed = aft ? face_rate(h_.face_aft, h_.face_aft_rate, T) : -face_rate(h_.face_fwd, h_.face_fwd_rate, T);
  return {x, -mass(x, t) * std::max(0.0, speed)};
}

double PortGrain::depletion_time() const { return faces_.empty() ? web_burnout_ : 0.0; }

}  // namespace vmbeam::fem
