// Mass balance over a whole burn: what leaves the grain passes the nozzle (paper 4.1), and the
// centre of mass travels through the case as the bore's flow carries the first moment away.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include "dynamics/rocket_transient.h"
#include "fem/quasi_static_force.h"
#include "fem/tapered_grain.h"
#include "fluid/pressure_history.h"
#include "numerics/gauss_legendre.h"

using namespace vmbeam;

namespace {

// The grain tapers from 0.015 aft to 0.009 forward (lb s^2/in^2) on a case of 0.002, and each
// point burns out at its own time, from 0.02 s at the nozzle to 0.04 s at the closed end: the
// burn front sweeps the 100 in body at 5000 in/s, so the mass flow through a station is not a
// fixed fraction of the nozzle's, and the rate jumps across the front inside the elements it
// crosses.
constexpr double kL = 100.0, kCase = 0.002, kA = 0.012, kB = -6e-5, kT0 = 0.03, kS = 2e-4;

// The propellant initially forward of x: int_x^{L/2} (a + b xi) dxi.
double propellant_forward_of(double x) {
  const double h = 0.5 * kL;
  return kA * (h - x) + 0.5 * kB * (h * h - x * x);
}

double axial_at_centre(const fem::Mesh& mesh, const Eigen::VectorXd& u) {
  const int e = mesh.locate(0.0);
  const auto& el = mesh.elements[e];
  const double s = (0.0 - mesh.x[el.n0]) / mesh.element_length(e);
  return (1.0 - s) * u[el.n0] + s * u[el.n1];
}

}  // namespace

// Over the whole burn, with Mdot(x, t) = -int_x^{L/2} m_t (4.1: what burns forward of x flows
// aft through x; the forward end is closed):
//  - the gas through each station, int Mdot dt, is the propellant that was forward of it, and
//    at the nozzle all of it (hand integration of the taper, 1.2 lb s^2/in);
//  - the loads' nozzle flow (what the gimbal's jet momentum turns, 3.27) is Mdot(-L/2);
//  - the FE run's M(t) (history mass_total) has lost what passed the nozzle by each time;
//  - the first moment S = M (x_cm + u(0)) of the FE run (history x_cm, the elastic u(0) added
//    back: docs/moving_mass.md Sec. 4) follows S' = int x m_t dx = (L/2) Mdot(-L/2) - int Mdot dx
//    (integration by parts with dMdot/dx = m_t), so the centre of mass's travel through the case
//    is the moment the bore flow carries away: from S(0) = b L^3 / 12 = -5 to S = 0 once only the
//    uniform case is left.
// Tolerances: 1e-9 of the propellant for the masses (observed below 1e-10) and 1e-7 of |S(0)|
// for the moment (observed 2.2e-8). Neither side is exact: the rate (a + b x) / t_b(x) is
// rational, so the Gauss rules split at the front are not; the composite 4-point rule in t
// (1e-5 s panels, 1e-3 s outputs) sees the kinks of Mdot(x, t) where the front passes the
// stations; and the x integral of Mdot (4 points on 200 panels) has a kink at the front.
TEST(MassBalance, WhatBurnsFlowsPastTheNozzleAndCarriesTheFirstMoment) {
  const double h = 0.5 * kL;
  // m0 = a + b x and t_b = t0 + s x at the ends x = -+L/2.
  const auto grain = std::make_shared<fem::TaperedGrain>(-h, h, kA - kB * h, kA + kB * h, kT0 - kS * h, kT0 + kS * h);
  const fem::Body body(fem::make_mesh({{kL, 40, 1.0}}), {fem::Section{30e6, 7.53, 10.48, kCase}}, {grain}, {});

  fluid::FlowModel f;
  f.pressure = std::make_shared<fluid::ConstantPressure>(2000.0);
  f.nozzle = {36.4, 18.2};
  f.gimbal.angle = 0.02;  // so that the loads evaluate the nozzle flow
  f.validate();
  const dyn::RocketLoads loads(body, f);

  // Stations: a few for the flow past them, then the Gauss points of the x integral of Mdot.
  const std::vector<double> named{-50.0, -31.0, -10.0, 0.0, 17.3, 35.0, 50.0};
  const numerics::GaussRule& rx = numerics::gauss_legendre(4);
  const int x_panels = 200;
  std::vector<std::pair<double, double>> xw;  // station, weight in the x integral
  for (double x : named) xw.emplace_back(x, 0.0);
  for (int p = 0; p < x_panels; ++p) {
    const double a = -h + kL * p / x_panels, b = a + kL / x_panels;
    for (int q = 0; q < rx.size(); ++q) xw.emplace_back(0.5 * (a + b) + 0.5 * (b - a) * rx.points[q], 0.5 * (b - a) * rx.weights[q]);
  }
  std::sort(xw.begin(), xw.end());  // QuasiStaticAxialForce wants the stations ascending
  std::vector<double> stations, sorted_w;
  for (const auto& [x, w] : xw) {
    stations.push_back(x);
    sorted_w.push_back(w);
  }
  auto station_of = [&](double x) {
    return static_cast<std::size_t>(std::lower_bound(stations.begin(), stations.end(), x) - stations.begin());
  };
  const fem::QuasiStaticAxialForce flow_profile(body, stations);

  // The FE run through burnout; the flow integrated in time in step with its outputs.
  const double t_end = grain->burnout_time() + 0.005;
  dyn::AxialSystem axial(body, fem::MassScheme::consistent, 5, loads, false);
  dyn::LateralSystem lateral(body, fem::MassScheme::consistent, 5, loads, {}, false);
  dyn::TransientOptions opt;
  opt.step.dt = 1e-5;
  opt.t_end = t_end;
  opt.output_every = 100;

  const numerics::GaussRule& rt = numerics::gauss_legendre(4);
  std::vector<double> passed(stations.size(), 0.0), Mdot(stations.size());
  double t_flow = 0.0, nozzle_passed = 0.0, moment_carried = 0.0, worst_loads = 0.0, peak = 0.0;
  auto integrate_flow_to = [&](double t_to) {
    const int panels = static_cast<int>(std::lround((t_to - t_flow) / 1e-5));
    for (int p = 0; p < panels; ++p) {
      const double a = t_flow + (t_to - t_flow) * p / panels, b = t_flow + (t_to - t_flow) * (p + 1) / panels;
      for (int q = 0; q < rt.size(); ++q) {
        const double t = 0.5 * (a + b) + 0.5 * (b - a) * rt.points[q];
        const double w = 0.5 * (b - a) * rt.weights[q];
        flow_profile.mass_flow(t, Mdot);
        double along = 0.0;
        for (std::size_t k = 0; k < stations.size(); ++k) {
          passed[k] += w * Mdot[k];
          along += sorted_w[k] * Mdot[k];
        }
        nozzle_passed += w * Mdot[0];
        moment_carried += w * (h * Mdot[0] - along);
        worst_loads = std::max(worst_loads, std::abs(loads.at(t).nozzle_mass_flow - Mdot[0]));
        peak = std::max(peak, std::abs(Mdot[0]));
      }
    }
    t_flow = t_to;
  };

  const double total = propellant_forward_of(-h);
  ASSERT_NEAR(total, 1.2, 1e-12);  // 0.012 x 100
  const double S0 = kB * kL * kL * kL / 12.0;
  double M0 = 0.0;
  int checks = 0;
  dyn::run_transient(axial, lateral, Eigen::VectorXd::Zero(lateral.size()), opt, [&](const dyn::TransientView& v) {
    integrate_flow_to(v.t);
    const double S = v.mass_total * (v.x_cm + axial_at_centre(body.mesh(), *v.u));
    if (v.step == 0) M0 = v.mass_total;
    EXPECT_NEAR(M0 - v.mass_total, nozzle_passed, 1e-9 * total) << v.t;
    EXPECT_NEAR(S, S0 + moment_carried, 1e-7 * std::abs(S0)) << v.t;
    ++checks;
  });
  EXPECT_GE(checks, 45);
  EXPECT_NEAR(t_flow, t_end, 1e-12);
  EXPECT_NEAR(M0, (kCase + kA) * kL, 1e-12);
  for (double x : named) EXPECT_NEAR(passed[station_of(x)], propellant_forward_of(x), 1e-9 * total) << "x = " << x;
  EXPECT_NEAR(passed.back(), 0.0, 1e-15);  // nothing flows through the closed forward end
  EXPECT_NEAR(nozzle_passed, total, 1e-9 * total);
  EXPECT_NEAR(moment_carried, -S0, 1e-7 * std::abs(S0));  // all of the taper's moment is gone
  EXPECT_LT(worst_loads, 1e-12 * peak);
}
