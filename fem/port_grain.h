// A cylindrical-port grain: m_prop(x, t) from a port radius r(x, t) integrated on stations.
#pragma once

#include <limits>
#include <vector>

#include "fem/grain.h"

namespace vmbeam::fem {

/// The port radius and the end faces of the grain on a uniform time grid, each with its
/// time rate (the burn's integration, fluid::PortBurn, fills it). Radii may exceed the
/// outer radius: the web is gone where they do (docs/grains.md Sec. 4).
struct PortGrainHistory {
  std::vector<double> stations;     ///< increasing, x_0 = aft end of the grain, x_N = forward end
  double dt = 0.0;                  ///< spacing of the rows, row i at t = i dt
  std::vector<double> radius;       ///< row-major: rows of stations.size() radii
  std::vector<double> radius_rate;  ///< dr/dt, the same layout
  std::vector<double> face_aft, face_aft_rate, face_fwd, face_fwd_rate;  ///< per row
  bool aft_face_burns = false, fwd_face_burns = false;
  bool burned_out = true;  ///< the last row holds no propellant
};

/// m_prop(x, t) = rho_p pi (R^2 - min(r, R)^2) between the end faces, zero outside (G4.3).
/// In time each station's radius and each face are cubic Hermite interpolants of the rows
/// and their rates (C^1, fourth-order accurate); in x the radius is linear between
/// stations. The rate is the exact time derivative of that m_prop, so M(t) and the gas made
/// agree to round-off. Breakpoints: the stations, the faces and the points where the port
/// reaches the case wall; the faces carry concentrated rates (like an end-burner front).
class PortGrain final : public Grain {
 public:
  /// Outer radius R (> 0), propellant density (> 0) and the history (at least two rows,
  /// at least two stations); throws numerics::ParameterError naming "outer_radius",
  /// "density" or "stations".
  PortGrain(double outer_radius, double density, PortGrainHistory history);
  double mass(double x, double t) const override;
  /// mass() at every point with the time slice taken once and the station intervals walked
  /// from the previous point's.
  void mass_at(std::span<const double> x, double t, std::span<double> m) const override;
  /// A sampler that keeps each point's station interval, so a time costs the slice (once)
  /// and the radius on the interval per point: the doubles of mass().
  std::unique_ptr<GrainPointSampler> point_sampler(std::vector<double> x) const override;
  double rate(double x, double t) const override;
  /// The first time the propellant is gone everywhere (the burn's last row, refined to the
  /// instant the interpolated mass vanishes).
  double burnout_time() const override { return burnout_; }
  double next_breakpoint(double x, double t) const override;
  int point_rate_count() const override { return static_cast<int>(faces_.size()); }
  PointRate point_rate(int k, double t) const override;
  /// 0 with a burning end face, else the first time the port reaches the case wall.
  double depletion_time() const override;
  /// The first time the port reaches the case wall somewhere (web burnout).
  double web_burnout_time() const { return web_burnout_; }

  /// The radius of the gas passage at x: min(r(x, t), R) between the faces, R outside them.
  double port_radius(double x, double t) const;
  /// The unclamped station radii at time t (for the bore's state at that time).
  void station_radii(double t, std::vector<double>& r) const;
  /// The face positions at t: aft and forward.
  double face_aft(double t) const;
  double face_fwd(double t) const;
  const PortGrainHistory& history() const { return h_; }

 private:
  class PointSampler;
  struct Time {  // the row interval holding t and the Hermite basis there
    std::size_t i;
    double h00, h10, h01, h11;   // values
    double d00, d10, d01, d11;   // time derivatives (filled by rate_time_at only)
  };
  // The row interval i holding t and the position u in [0, 1] within it (clamped at the ends).
  double interval_at(double t, std::size_t& i) const;
  // The basis for values only (the hot path of M(t)), and with the time derivatives.
  Time time_at(double t) const;
  Time rate_time_at(double t) const;
  double radius(std::size_t j, const Time& T) const;
  double radius_rate(std::size_t j, const Time& T) const;
  double face(const std::vector<double>& v, const std::vector<double>& dv, const Time& T) const;
  double face_rate(const std::vector<double>& v, const std::vector<double>& dv, const Time& T) const;
  // The station interval holding x, and the fraction of the way along it.
  std::size_t interval(double x, double& frac) const;
  // The station interval holding x (clamped to the first and last).
  std::size_t interval(double x) const;

  // The stations' radii, rates and the faces at one time: M(t) is filled by many calls at
  // the same t, so the time interpolation is done once per time, not once per Gauss point.
  // A cache in a const object: a PortGrain is evaluated from one thread (the transient's).
  struct Slice {
    double t = std::numeric_limits<double>::quiet_NaN();
    std::vector<double> r, rdot;
    std::vector<double> r0, r1;  // r = r0[j] + r1[j] x on interval j (linear in x)
    double face_aft = 0.0, face_fwd = 0.0, face_aft_rate = 0.0, face_fwd_rate = 0.0;
    bool at_wall = false;  // some station has reached R: the wall crossings are breakpoints
  };
  const Slice& slice(double t) const;
  mutable Slice slice_;

  double R_, rho_;
  PortGrainHistory h_;
  std::size_t n_stations_ = 0, rows_ = 0;
  double x0_ = 0.0, inv_hx_ = 0.0, inv_dt_ = 0.0;
  std::vector<double> inv_length_;  // 1 / (x_j+1 - x_j)
  double t_last_ = 0.0;
  double burnout_ = 0.0, web_burnout_ = 0.0;
  std::vector<int> faces_;  // 0: aft, 1: forward, for each burning face
};

}  // namespace vmbeam::fem
