#include "apps/deck_limits.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <fstream>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>
#include <fmt/core.h>

#include "apps/deck_reader.h"
#include "apps/input_error.h"
#include "fem/element_kernels.h"

namespace vmbeam::app {

namespace {

// A derived quantity outside this range in magnitude is refused: its squares and products
// with the other model numbers (matrix entries, energies) would over- or underflow.
constexpr double kLargestDerived = 1e290;
constexpr double kSmallestDerived = 1e-290;
// Beyond 10 % static strain no case material is elastic and the linear theory (DESIGN
// section 1: EA u_x with small strain) stops holding.
constexpr double kLargestStrain = 0.1;
// The initial deflection is a small perturbation (paper 6.1); a tenth of the length is far
// outside small-deflection theory.
constexpr double kLargestDeflectionRatio = 0.1;
// Measured peak resident memory of `vmbeam run` / `modes` per element (3.4 kB at 1e5 and
// 1e6 elements, docs/benchmark.md), with a margin, and a fixed base.
constexpr double kBytesPerElement = 4096.0;
constexpr double kBaseBytes = 64.0 * 1024 * 1024;

// One factor of a derived quantity: the deck key it comes from, its value and power.
struct Factor {
  std::string key;
  double value;
  double power;
};

// The factor that dominates the magnitude of a product (the largest |power log10|value||).
const Factor& dominant(const std::vector<Factor>& factors) {
  const Factor* best = &factors.front();
  double size = -1.0;
  for (const Factor& f : factors) {
    const double s = f.value == 0.0 ? std::numeric_limits<double>::infinity()
                                    : std::abs(f.power * std::log10(std::abs(f.value)));
    if (s > size) {
      size = s;
      best = &f;
    }
  }
  return *best;
}

// Refuses `what` = q unless it is finite and of a magnitude in [lo, hi] (0 allowed if zero_ok).
void require_range(const std::string& what, double q, const std::vector<Factor>& factors,
                   bool zero_ok = false, double lo = kSmallestDerived, double hi = kLargestDerived) {
  const double a = std::abs(q);
  if (std::isfinite(q) && ((zero_ok && q == 0.0) || (a >= lo && a <= hi))) return;
  const Factor& f = dominant(factors);
  throw InputError(f.key, format_value(f.value),
                   "makes " + what + " = " + format_value(q) + ", outside the magnitudes vmbeam computes with (" +
                       format_value(lo) + " to " + format_value(hi) + ")");
}

// Keys of one segment: "body" / "grain" for the [body] form, "segment.N" / its grain otherwise;
// `mass` is the key that sets the segment's smallest mass per length at t = 0.
struct SegmentKeys {
  std::string section, grain, elements, mass;
};

SegmentKeys keys_of(const Deck& d, std::size_t k) {
  SegmentKeys s;
  if (d.segments.size() == 1 && d.short_form) {
    s.section = "body";
    s.grain = "grain";
    s.elements = "mesh.elements";
  } else {
    s.section = "segment." + std::to_string(k);
    s.grain = d.segments[k].own_grain ? s.section + ".grain" : "grain";
    s.elements = s.section + ".elements";
  }
  const SegmentSpec& seg = d.segments[k];
  s.mass = seg.grain.propellant_mass_min > 0.0 ? s.grain + "." + seg.grain.mass_key() : s.section + ".case_mass";
  return s;
}

// The smallest mass per length of a segment at t = 0: it sets the largest wave speed and
// element eigenvalues (for a uniform grain it is the segment's mass per length).
double line_mass_min(const SegmentSpec& s) { return s.case_mass + s.grain.propellant_mass_min; }

// The smallest element length of a segment (the graded lengths of fem::make_mesh).
double smallest_element(const SegmentSpec& s) {
  if (s.grading == 1.0 || s.elements <= 2) return s.length / s.elements;
  const int half = (s.elements - 1) / 2;
  const double r = std::pow(s.grading, 1.0 / std::max(half, 1));
  double sum = 0.0, smallest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < s.elements; ++i) {
    const double w = std::pow(r, std::min(i, s.elements - 1 - i));
    sum += w;
    smallest = std::min(smallest, w);
  }
  return s.length * smallest / sum;
}

// lambda_max of a unit element (EA = m = h = 1, or EI = m = h = 1): the eigenvalue bound
// scales as EA / (m h^2) for the bar and EI / (m h^4) for the beam.
double unit_element_eigenvalue(bool beam, fem::MassScheme scheme, int quadrature_points) {
  const fem::KernelTables tables(quadrature_points);
  const std::vector<double> ones(static_cast<std::size_t>(quadrature_points), 1.0);
  if (!beam) {  // closed forms of the 2x2 pencil (docs/accuracy.md Secs. 1-2)
    if (scheme == fem::MassScheme::lumped) return 4.0;
    if (scheme == fem::MassScheme::blended) return 6.0;
    if (scheme == fem::MassScheme::centroid) return 12.0 / fem::centroid_consistent_share;
    return 12.0;
  }
  fem::Mat4 M = tables.beam_mass(ones.data(), 1.0);
  if (scheme == fem::MassScheme::lumped) M = fem::lump_beam(M, 1.0);
  const Eigen::GeneralizedSelfAdjointEigenSolver<fem::Mat4> es(fem::beam_stiffness(1.0, 1.0), M,
                                                               Eigen::EigenvaluesOnly);
  return es.eigenvalues().maxCoeff();
}

// Bytes from /proc/meminfo's MemAvailable, or infinity where the system does not say.
double available_memory() {
  std::ifstream in("/proc/meminfo");
  std::string name;
  double kb = 0.0;
  std::string unit;
  while (in >> name >> kb >> unit) {
    if (name == "MemAvailable:") return kb * 1024.0;
  }
  return std::numeric_limits<double>::infinity();
}

}  // namespace

void check_memory(const Deck& d) {
  long long elements = 0;
  std::size_t largest = 0;
  for (std::size_t k = 0; k < d.segments.size(); ++k) {
    elements += d.segments[k].elements;
    if (d.segments[k].elements > d.segments[largest].elements) largest = k;
  }
  const double need = kBaseBytes + kBytesPerElement * static_cast<double>(elements);
  const double have = available_memory();
  if (need > have) {
    const SegmentKeys keys = keys_of(d, largest);
    throw InputError(keys.elements, std::to_string(d.segments[largest].elements),
                     "the element model of " + std::to_string(elements) + " elements needs about " +
                         format_value(std::round(need / 1e9 * 10) / 10) + " GB, more than the " +
                         format_value(std::round(have / 1e9 * 10) / 10) + " GB of memory available");
  }
}

double highest_element_frequency(const Deck& d) {
  const double bar = unit_element_eigenvalue(false, d.mesh.mass, d.mesh.quadrature_points);
  const double beam = unit_element_eigenvalue(true, d.mesh.mass, d.mesh.quadrature_points);
  double lambda = 0.0;
  for (const SegmentSpec& s : d.segments) {
    const double m = line_mass_min(s);
    const double h = smallest_element(s);
    lambda = std::max({lambda, bar * s.E * s.area / (m * h * h), beam * s.E * s.I / (m * h * h * h * h)});
  }
  return std::sqrt(lambda);
}

void check_derived_quantities(const Deck& d) {
  const double bar = unit_element_eigenvalue(false, d.mesh.mass, d.mesh.quadrature_points);
  const double beam = unit_element_eigenvalue(true, d.mesh.mass, d.mesh.quadrature_points);
  double mass = 0.0;
  double stiffest_EA = 0.0, softest_EA = std::numeric_limits<double>::infinity();
  std::size_t softest = 0;
  for (std::size_t k = 0; k < d.segments.size(); ++k) {
    const SegmentSpec& s = d.segments[k];
    const SegmentKeys keys = keys_of(d, k);
    const double m = line_mass_min(s);
    if (!(m > 0.0)) {
      if (!s.grain.uniform()) {
        throw InputError(keys.mass, format_value(m),
                         "the mass per length of segment " + std::to_string(k) + " is 0 at t = 0 where the " +
                             std::string(option_name(s.grain.kind)) +
                             " grain has no propellant and there is no case mass: the wave speed there is "
                             "unbounded; give " + keys.section + ".case_mass");
      }
      throw InputError(keys.mass, format_value(m),
                       "segment " + std::to_string(k) + " has no mass at t = 0 (no propellant and no case mass): "
                       "its mass matrix is singular; give " + keys.section + ".case_mass or a grain");
    }
    const double h = smallest_element(s);
    const std::vector<Factor> EA{{keys.section + ".E", s.E, 1}, {keys.section + ".area", s.area, 1}};
    const std::vector<Factor> EI{{keys.section + ".E", s.E, 1}, {keys.section + ".I", s.I, 1}};
    require_range("the axial stiffness EA", s.E * s.area, EA);
    require_range("the bending stiffness EI", s.E * s.I, EI);
    std::vector<Factor> c2 = EA;
    c2.push_back({keys.mass, m, -1});
    require_range("the squared wave speed EA/m", s.E * s.area / m, c2);
    std::vector<Factor> bar_f = c2, beam_f = EI;
    bar_f.push_back({keys.section + ".length", s.length, -2});
    bar_f.push_back({keys.elements, static_cast<double>(s.elements), 2});
    beam_f.push_back({keys.mass, m, -1});
    beam_f.push_back({keys.section + ".length", s.length, -4});
    beam_f.push_back({keys.elements, static_cast<double>(s.elements), 4});
    require_range("the highest axial element eigenvalue omega_max^2", bar * s.E * s.area / (m * h * h), bar_f);
    require_range("the highest bending element eigenvalue omega_max^2", beam * s.E * s.I / (m * h * h * h * h), beam_f);
    mass += (s.case_mass + s.grain.propellant_mass) * s.length;
    stiffest_EA = std::max(stiffest_EA, s.E * s.area);
    if (s.E * s.area < softest_EA) {
      softest_EA = s.E * s.area;
      softest = k;
    }
  }
  for (const PointMassSpec& p : d.point_masses) mass += p.mass;

  // The largest end force of the pressure history (a table's largest value, an oscillation's
  // peak); F_f = p A_F (6.7) bounds both ends' forces for the nozzle models of README.
  const double p_max = d.flow.model.pressure->peak();
  // A port grain's bore grows to the case's inner radius (docs/grains.md Sec. 4).
  std::string area_key = "flow.flow_area";
  double area_max = d.flow.model.nozzle.flow_area;
  for (const SegmentSpec& s : d.segments) {
    if (s.grain.kind != GrainKind::port) continue;
    area_key = s.grain.key + ".outer_radius";
    area_max = std::numbers::pi * s.grain.outer_radius * s.grain.outer_radius;
  }
  const std::vector<Factor> force{{"flow.chamber_pressure", p_max, 1}, {area_key, area_max, 1}};
  const double F = p_max * area_max;
  require_range("the closure force p A_F", F, force, true);
  std::vector<Factor> accel = force;
  accel.push_back({keys_of(d, 0).mass, mass, -1});
  require_range("the rigid acceleration of order p A_F / M", F / mass, accel, true);
  const SegmentKeys soft = keys_of(d, softest);
  std::vector<Factor> strain = force;
  strain.push_back({soft.section + ".E", d.segments[softest].E, -1});
  strain.push_back({soft.section + ".area", d.segments[softest].area, -1});
  const double eps = F / softest_EA;
  require_range("the static strain p A_F / EA", eps, strain, true);
  if (eps > kLargestStrain) {
    const Factor& f = dominant(strain);
    throw InputError(f.key, format_value(f.value),
                     "makes the static strain p A_F / EA = " + format_value(eps) + " of segment " +
                         std::to_string(softest) + ", beyond the small-strain range of the model (at most " +
                         format_value(kLargestStrain) + ")");
  }
  std::vector<Factor> energy = force;
  energy.push_back(force[0]);
  energy.push_back(force[1]);
  energy.push_back({soft.section + ".length", d.length(), 1});
  require_range("the strain-energy scale (p A_F)^2 L / EA", F * F * d.length() / softest_EA, energy, true);
  (void)stiffest_EA;

  const double a = d.initial.lateral_amplitude;
  if (!std::isfinite(a)) throw InputError("initial.lateral_amplitude", format_value(a), "must be a finite number");
  if (std::abs(a) > kLargestDeflectionRatio * d.length()) {
    throw InputError("initial.lateral_amplitude", format_value(a),
                     "larger than " + format_value(kLargestDeflectionRatio) + " L = " +
                         format_value(kLargestDeflectionRatio * d.length()) +
                         ": the initial shape is a small deflection (paper 6.1)");
  }
}

double estimated_steps(const Deck& d) {
  const double t_end = d.solver.t_end;
  if (!d.solver.dt_values.empty()) {
    double steps = 0.0;
    for (std::size_t i = 0; i < d.solver.dt_values.size(); ++i) {
      const double t0 = d.solver.dt_times[i];
      if (t0 >= t_end) break;
      const double t1 = i + 1 < d.solver.dt_times.size() ? std::min(d.solver.dt_times[i + 1], t_end) : t_end;
      steps += std::ceil((t1 - t0) / d.solver.dt_values[i]);
    }
    return steps;
  }
  double dt = d.solver.dt;
  if (!(dt > 0.0)) dt = d.solver.safety * 2.0 / highest_element_frequency(d);  // central difference
  return std::ceil(t_end / dt);
}

void check_transient_work(const Deck& d) {
  const double steps = estimated_steps(d);
  if (!(steps <= static_cast<double>(d.solver.max_steps))) {
    const std::string key = !d.solver.dt_values.empty() ? "solver.dt_schedule.values" : "solver.dt";
    const std::string value = !d.solver.dt_values.empty() ? "" : format_value(d.solver.dt);
    throw InputError(key, value,
                     "the run to solver.t_end = " + format_value(d.solver.t_end) + " needs " + format_value(steps) +
                         " steps, more than solver.max_steps = " + std::to_string(d.solver.max_steps) +
                         " (raise the step, shorten the run or raise solver.max_steps)");
  }
  // A conditionally stable scheme with a given step: Newmark with 2 beta < gamma (Hughes 2000,
  // Sec. 9.1: Omega_crit = 1 / sqrt(gamma/2 - beta)) and central difference (Omega_crit = 2).
  double omega_crit = std::numeric_limits<double>::infinity();
  if (d.solver.method == dyn::Method::central_difference) omega_crit = 2.0;
  if (d.solver.method == dyn::Method::newmark && 2.0 * d.solver.beta < d.solver.gamma)
    omega_crit = 1.0 / std::sqrt(0.5 * d.solver.gamma - d.solver.beta);
  if (std::isfinite(omega_crit)) {
    const double limit = omega_crit / highest_element_frequency(d);
    double dt_max = d.solver.dt;
    for (double v : d.solver.dt_values) dt_max = std::max(dt_max, v);
    if (dt_max > limit) {
      const std::string key = d.solver.dt_values.empty() ? "solver.dt" : "solver.dt_schedule.values";
      throw InputError(key, format_value(dt_max),
                       "above the stability limit " + format_value(limit) + " of \"" +
                           std::string(option_name(d.solver.method)) +
                           (d.solver.method == dyn::Method::newmark ? "\" with 2 beta < gamma" : "\"") +
                           " at t = 0 (Omega_crit / omega_max, omega_max = " +
                           format_value(highest_element_frequency(d)) + " from the element bound)");
    }
  }
  // A shape time after the end is most often a deck shortened with --set solver.t_end: the
  // run is still what was asked for, so this is said, not refused.
  for (std::size_t i = 0; i < d.output.shape_times.size(); ++i) {
    const double ts = d.output.shape_times[i];
    if (ts > d.solver.t_end) {
      fmt::print(stderr, "vmbeam: warning: output.shape_times{} = {} is after solver.t_end = {}: no shape is written for it\n",
                 numerics::index_text(i), format_value(ts), format_value(d.solver.t_end));
    }
  }
}

}  // namespace vmbeam::app
