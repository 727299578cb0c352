// The port grain (fluid::PortBurn integrating r(x, t), fem::PortGrain interpolating it) against
// closed forms: constant pressure and no bore pressure drop (uniform regression), the
// equilibrium pressure of a port and of a port with burning ends (progressive, neutral and
// regressive), the head-end-faster burn against an independent march of the bore flow, and
// the mass balance over a whole burn (what burns passes the throat).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <numbers>
#include <vector>

#include "fem/body.h"
#include "fem/port_grain.h"
#include "fluid/chamber_flow.h"
#include "fluid/port_burn.h"
#include "numerics/gauss_legendre.h"
#include "numerics/parameter_error.h"

using namespace vmbeam;

namespace {

constexpr double kPi = std::numbers::pi;

fem::PortGrainHistory to_fem(const fluid::PortBurnHistory& h, fluid::BurnEnds ends) {
  fem::PortGrainHistory f;
  f.stations = h.stations;
  f.dt = h.dt;
  f.radius = h.radius;
  f.radius_rate = h.radius_rate;
  f.face_aft = h.face_aft;
  f.face_aft_rate = h.face_aft_rate;
  f.face_fwd = h.face_fwd;
  f.face_fwd_rate = h.face_fwd_rate;
  f.aft_face_burns = ends == fluid::BurnEnds::aft || ends == fluid::BurnEnds::both;
  f.fwd_face_burns = ends == fluid::BurnEnds::forward || ends == fluid::BurnEnds::both;
  f.burned_out = h.burned_out;
  return f;
}

// A grain on [-L/2, L/2]: R = 2, r_p = 1, rho_p = 1.5, a = 0.01, n = 0.4.
fluid::PortGrainGeometry geometry(double L, fluid::BurnEnds ends = fluid::BurnEnds::none) {
  return {-0.5 * L, 0.5 * L, 2.0, 1.0, 1.5, 0.01, 0.4, ends};
}

// Classical RK4 of a scalar ODE y' = f(y) to time t in n steps (the test's own reference).
double rk4(const std::function<double(double)>& f, double y, double t, int n) {
  const double h = t / n;
  for (int i = 0; i < n; ++i) {
    const double k1 = f(y), k2 = f(y + 0.5 * h * k1), k3 = f(y + 0.5 * h * k2), k4 = f(y + h * k3);
    y += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return y;
}

}  // namespace

// Constant chamber pressure, no pressure drop: every point regresses at a p^n, so r(t) =
// r_p + a p^n t, m_prop = rho_p pi (R^2 - r^2), the rate -2 rho_p pi r a p^n and burnout at
// (R - r_p) / (a p^n), all to round-off.
TEST(PortGrain, ConstantPressureWithoutDropIsUniformRegression) {
  const double L = 10.0, p = 1000.0;
  const auto geo = geometry(L);
  fluid::PortBurnOptions opt;
  opt.bore_pressure_drop = false;
  const fluid::PortBurn burn(geo, {}, 1.0, 1000.0, std::make_shared<fluid::ConstantPressure>(p), opt);
  const fem::PortGrain grain(geo.outer_radius, geo.density, to_fem(burn.integrate(), geo.ends));
  const double rdot = geo.rate_coefficient * std::pow(p, geo.pressure_exponent);
  const double tb = (geo.outer_radius - geo.port_radius) / rdot;
  EXPECT_NEAR(grain.burnout_time(), tb, 1e-12 * tb);
  EXPECT_NEAR(grain.depletion_time(), tb, 1e-12 * tb);
  for (double t : {0.0, 0.37 * tb, 0.81 * tb, 0.999 * tb}) {
    const double r = geo.port_radius + rdot * t;
    const double m = geo.density * kPi * (4.0 - r * r);
    for (double x : {-4.3, 0.1, 4.9}) {
      EXPECT_NEAR(grain.mass(x, t), m, 1e-12 * geo.density * kPi * 4.0) << "t " << t << " x " << x;
      if (t > 0.0) {
        EXPECT_NEAR(grain.rate(x, t), -2.0 * geo.density * kPi * r * rdot, 1e-11) << t;
      }
      EXPECT_NEAR(grain.port_radius(x, t), r, 1e-12);
    }
    EXPECT_NEAR(fem::propellant_mass(grain, -5.0, 5.0, t), L * m, 1e-12 * L * geo.density * kPi * 4.0);
    if (t > 0.0) {
      EXPECT_NEAR(fem::propellant_mass_rate(grain, -5.0, 5.0, t), -L * 2.0 * geo.density * kPi * r * rdot, 1e-10);
    }
  }
  EXPECT_EQ(grain.mass(0.0, 1.001 * tb), 0.0);
  EXPECT_EQ(grain.rate(0.0, 1.001 * tb), 0.0);
}

// Equilibrium without a pressure drop: p = (a rho_p 2 pi r L c* / A_T)^(1/(1-n)) = K r^(1/(1-n)),
// so r' = a K^n r^(n/(1-n)) and r^q = r_p^q + q a K^n t with q = (1 - 2n)/(1 - n): the
// pressure, the radius and the burnout time in closed form (1e-9).
TEST(PortGrain, EquilibriumPressureOfAPortInClosedForm) {
  const double L = 10.0, A_T = 2.0, c_star = 5000.0;
  const auto geo = geometry(L);
  fluid::PortBurnOptions opt;
  opt.bore_pressure_drop = false;
  const fluid::PortBurn burn(geo, {}, A_T, c_star, nullptr, opt);
  const fluid::PortBurnHistory h = burn.integrate();
  const fem::PortGrain grain(geo.outer_radius, geo.density, to_fem(h, geo.ends));
  const double a = geo.rate_coefficient, n = geo.pressure_exponent, rho = geo.density;
  const double K = std::pow(a * rho * 2.0 * kPi * L * c_star / A_T, 1.0 / (1.0 - n));
  const double q = (1.0 - 2.0 * n) / (1.0 - n);
  auto radius = [&](double t) { return std::pow(std::pow(geo.port_radius, q) + q * a * std::pow(K, n) * t, 1.0 / q); };
  const double tb = (std::pow(geo.outer_radius, q) - std::pow(geo.port_radius, q)) / (q * a * std::pow(K, n));
  EXPECT_NEAR(h.chamber_pressure[0], K * std::pow(geo.port_radius, 1.0 / (1.0 - n)), 1e-12 * h.chamber_pressure[0]);
  EXPECT_NEAR(h.chamber_pressure[0],
              fluid::equilibrium_pressure(a, n, rho, 2.0 * kPi * geo.port_radius * L, c_star, A_T), 1e-9 * h.chamber_pressure[0]);
  EXPECT_NEAR(grain.burnout_time(), tb, 1e-8 * tb);
  for (std::size_t i : {h.times.size() / 5, h.times.size() / 2, h.times.size() - 3}) {
    const double t = h.times[i];
    EXPECT_NEAR(h.chamber_pressure[i], K * std::pow(radius(t), 1.0 / (1.0 - n)), 1e-9 * h.chamber_pressure[i]) << t;
  }
  for (double t : {0.123 * tb, 0.5 * tb, 0.9 * tb}) EXPECT_NEAR(grain.port_radius(1.7, t), radius(t), 1e-9) << t;
  // A cylindrical port alone is progressive: the surface and the pressure grow.
  EXPECT_GT(h.chamber_pressure[h.times.size() / 2], 1.5 * h.chamber_pressure[0]);
}

// A port with both ends burning (no pressure drop): A_b = 2 pi r l + 2 pi (R^2 - r^2), with
// the length l = l0 - 2 (r - r_p), so dA_b/dr = 2 pi (l - 4 r): progressive for l0 > 4 r_p,
// neutral at l0 = 4 r_p, regressive below. The pressure and the grain's mass against the
// test's own integration of the scalar ODE r' = a p(r)^n (1e-9), and the trend of each.
TEST(PortGrain, BurningEndsGiveProgressiveNeutralAndRegressiveBurns) {
  const double A_T = 2.0, c_star = 5000.0;
  std::vector<double> change;
  for (double L : {12.0, 4.0, 1.5}) {
    const auto geo = geometry(L, fluid::BurnEnds::both);
    fluid::PortBurnOptions opt;
    opt.bore_pressure_drop = false;
    opt.stations = 8;
    const fluid::PortBurn burn(geo, {}, A_T, c_star, nullptr, opt);
    const fluid::PortBurnHistory h = burn.integrate();
    const fem::PortGrain grain(geo.outer_radius, geo.density, to_fem(h, geo.ends));
    const double a = geo.rate_coefficient, n = geo.pressure_exponent, rho = geo.density, R = geo.outer_radius;
    auto length = [&](double r) { return L - 2.0 * (r - geo.port_radius); };
    auto pressure = [&](double r) {
      const double Ab = 2.0 * kPi * r * length(r) + 2.0 * kPi * (R * R - r * r);
      return fluid::equilibrium_pressure(a, n, rho, Ab, c_star, A_T);
    };
    EXPECT_NEAR(h.chamber_pressure[0], pressure(geo.port_radius), 1e-12 * h.chamber_pressure[0]) << L;
    for (double f : {0.2, 0.5}) {
      const std::size_t i = static_cast<std::size_t>(f * static_cast<double>(h.times.size()));
      const double t = h.times[i];
      const double r = rk4([&](double y) { return a * std::pow(pressure(y), n); }, geo.port_radius, t, 20000);
      EXPECT_NEAR(h.chamber_pressure[i], pressure(r), 1e-9 * pressure(r)) << L << " t " << t;
      const double M = rho * kPi * (R * R - r * r) * length(r);
      EXPECT_NEAR(fem::propellant_mass(grain, -0.5 * L, 0.5 * L, t), M, 1e-9 * M) << L << " t " << t;
      // The faces carry the ends' burn as concentrated rates (both: -m_prop a p^n).
      const double rate_face = -rho * kPi * (R * R - r * r) * a * std::pow(pressure(r), n);
      ASSERT_EQ(grain.point_rate_count(), 2);
      EXPECT_NEAR(grain.point_rate(0, t).rate, rate_face, 1e-8 * std::abs(rate_face));
      EXPECT_NEAR(grain.point_rate(1, t).rate, rate_face, 1e-8 * std::abs(rate_face));
    }
    // The relative pressure change over the first twentieth of the burn.
    const std::size_t k = h.times.size() / 20;
    change.push_back(h.chamber_pressure[k] / h.chamber_pressure[0] - 1.0);
  }
  EXPECT_GT(change[0], 0.01);   // l0 = 12 > 4 r_p: progressive
  EXPECT_LT(std::abs(change[1]), 0.1 * change[0]);  // l0 = 4 r_p: neutral (second order only)
  EXPECT_LT(change[2], -0.01);  // l0 = 1.5 < 4 r_p: regressive
}

// With the bore's pressure drop (4.12) the nozzle end sees a lower pressure than the head end
// and burns slower. The nozzle-end pressure at ignition against the test's own march of
// dMdot/dx = -2 pi rho_p r_p a p(x)^n, p(x) = p_c ratio(Mdot(x)) (RK4, 20000 steps; 1e-4 of the
// drop), and the radius difference between the ends against a (p_c^n - p_N^n) t.
TEST(PortGrain, HeadEndBurnsFasterWithThePressureDrop) {
  const double L = 10.0, pc = 1000.0;
  fluid::PortGrainGeometry geo = geometry(L);
  geo.density = 3.0e-3;  // a drop of 14 % along the bore with the default gas
  const fluid::GasProperties gas;
  fluid::PortBurnOptions opt;
  opt.stations = 64;
  const fluid::PortBurn burn(geo, gas, 1.0, 1000.0, std::make_shared<fluid::ConstantPressure>(pc), opt);
  std::vector<double> r0(burn.stations().size(), geo.port_radius);
  const fluid::PortBoreState b = burn.bore(0.0, r0, geo.x_aft, geo.x_fwd);
  const double A = kPi * geo.port_radius * geo.port_radius;
  auto p_of = [&](double mdot) { return pc * *fluid::pressure_ratio_from_mass_flow(mdot, A, pc, gas); };
  const double mdot_N = rk4([&](double mdot) {
    return 2.0 * kPi * geo.density * geo.port_radius * geo.rate_coefficient * std::pow(p_of(mdot), geo.pressure_exponent);
  }, 0.0, L, 20000);
  const double pN = p_of(mdot_N);
  ASSERT_GT(pc - pN, 0.05 * pc);
  EXPECT_NEAR(b.pressure.front(), pN, 1e-4 * (pc - pN));
  EXPECT_NEAR(b.nozzle_mass_flow, mdot_N, 1e-5 * mdot_N);
  EXPECT_DOUBLE_EQ(b.pressure.back(), pc);
  for (std::size_t j = 1; j < b.pressure.size(); ++j) EXPECT_GT(b.pressure[j], b.pressure[j - 1]);

  const fem::PortGrain grain(geo.outer_radius, geo.density, to_fem(burn.integrate(), geo.ends));
  const double t = 0.02 * grain.burnout_time();
  const double dr = grain.port_radius(geo.x_fwd, t) - grain.port_radius(geo.x_aft, t);
  const double expected = geo.rate_coefficient * (std::pow(pc, geo.pressure_exponent) - std::pow(pN, geo.pressure_exponent)) * t;
  EXPECT_GT(dr, 0.0);
  EXPECT_NEAR(dr, expected, 0.05 * expected);
  // The head end reaches the case wall first.
  EXPECT_LT(grain.web_burnout_time(), grain.burnout_time());
  EXPECT_GT(grain.mass(geo.x_aft + 0.01, grain.web_burnout_time()), 0.0);
  EXPECT_EQ(grain.mass(geo.x_fwd - 1e-9, 0.5 * (grain.web_burnout_time() + grain.burnout_time())), 0.0);
}

// Mass balance over a whole burn with the pressure drop and both ends burning: the throat's
// flow A_T p_0N / c* of the equilibrium, integrated over [0, t_b] (Gauss, 8 points on each of
// 2000 pieces), is the initial propellant rho_p pi (R^2 - r_p^2) L (1e-5; measured 1.7e-6, from
// the sliver's last steps, where p falls to zero like a power of the burning length); the
// body's mass falls by the same; the grain's mass rate is the bore's gas at every time (1e-6;
// measured below 5e-9).
TEST(PortGrain, WhatBurnsPassesTheThroat) {
  const double L = 10.0, A_T = 0.6;
  fluid::PortGrainGeometry geo = geometry(L, fluid::BurnEnds::both);
  geo.density = 1.0e-3;
  const fluid::GasProperties gas;
  const double c_star = fluid::ideal_characteristic_velocity(gas);
  const fluid::PortBurn burn(geo, gas, A_T, c_star, nullptr);
  const auto grain = std::make_shared<fem::PortGrain>(geo.outer_radius, geo.density, to_fem(burn.integrate(), geo.ends));
  const double tb = grain->burnout_time();
  const double M0 = geo.density * kPi * (geo.outer_radius * geo.outer_radius - geo.port_radius * geo.port_radius) * L;
  std::vector<double> r;
  auto throat_flow = [&](double t) {
    grain->station_radii(t, r);
    const fluid::PortBoreState b = burn.bore(t, r, grain->face_aft(t), grain->face_fwd(t));
    return A_T * b.nozzle_stagnation_pressure / c_star;
  };
  const auto& rule = numerics::gauss_legendre(8);
  double passed = 0.0;
  const int pieces = 2000;
  for (int k = 0; k < pieces; ++k)
    passed += numerics::integrate(throat_flow, tb * k / pieces, tb * (k + 1) / pieces, rule);
  EXPECT_NEAR(passed, M0, 1e-5 * M0);
  for (double f : {0.1, 0.5, 0.9}) {
    const double t = f * grain->web_burnout_time();
    EXPECT_NEAR(-fem::propellant_mass_rate(*grain, -0.5 * L, 0.5 * L, t), throat_flow(t), 1e-6 * throat_flow(t)) << t;
  }
  const fem::Body body(fem::make_mesh({{L, 17, 1.3}}), {{1.0e3, 1.0, 1.0, 0.1}}, {grain}, {});
  EXPECT_NEAR(body.mass_moments(0.0).mass - body.mass_moments(tb).mass, M0, 1e-10 * M0);
}

// The burn's inputs are refused by name.
TEST(PortGrain, BadInputIsRefusedByName) {
  auto refused = [](fluid::PortGrainGeometry g, const char* name) {
    try {
      const fluid::PortBurn burn(g, {}, 1.0, 1000.0, nullptr);
      ADD_FAILURE() << name << " accepted";
    } catch (const numerics::ParameterError& e) {
      EXPECT_EQ(e.parameter(), name);
    }
  };
  auto g = geometry(10.0);
  g.port_radius = 2.0;
  refused(g, "port_radius");
  g = geometry(10.0);
  g.pressure_exponent = 1.0;
  refused(g, "pressure_exponent");
  g = geometry(10.0);
  g.density = -1.0;
  refused(g, "density");
  g = geometry(10.0);
  g.rate_coefficient = 0.0;
  refused(g, "rate_coefficient");
}
