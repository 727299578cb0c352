// The Python module `vmbeam`: the program's verbs as functions on a deck file or a dict.
//
// A deck goes through the same C++ reader as on the command line (parse_deck), so a deck
// validated here is validated by the same code; results carry the names of the CSV and JSON
// outputs. Bad input raises vmbeam.InputError (a ValueError) with .key, .value and .reason.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <sstream>
#include <string>
#include <toml++/toml.h>
#include <vector>

#include "apps/deck.h"
#include "apps/deck_modes.h"
#include "apps/field_sampling.h"
#include "apps/input_error.h"
#include "apps/model_builder.h"
#include "apps/summary_json.h"
#include "apps/transient_setup.h"
#include "apps/verbs.h"

namespace py = pybind11;

namespace vmbeam::app {
namespace {

py::object to_python(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null: return py::none();
    case nlohmann::json::value_t::boolean: return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(j.get<long long>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(j.get<unsigned long long>());
    case nlohmann::json::value_t::number_float: return py::float_(j.get<double>());
    case nlohmann::json::value_t::string: return py::str(j.get<std::string>());
    case nlohmann::json::value_t::array: {
      py::list l;
      for (const auto& v : j) l.append(to_python(v));
      return std::move(l);
    }
    case nlohmann::json::value_t::object: {
      py::dict d;
      for (const auto& [k, v] : j.items()) d[py::str(k)] = to_python(v);
      return std::move(d);
    }
    default: return py::none();
  }
}

// A Python value as a TOML node; `key` names it in the error for a value TOML cannot hold.
toml::table to_table(const py::dict& d, const std::string& prefix);

void append(toml::array& a, const py::handle& v, const std::string& key);

template <class Put>
void put_value(const py::handle& v, const std::string& key, Put&& put) {
  if (py::isinstance<py::bool_>(v)) {
    put(toml::value<bool>(v.cast<bool>()));
  } else if (py::isinstance<py::int_>(v)) {
    put(toml::value<int64_t>(v.cast<int64_t>()));
  } else if (py::isinstance<py::float_>(v)) {
    put(toml::value<double>(v.cast<double>()));
  } else if (py::isinstance<py::str>(v)) {
    put(toml::value<std::string>(v.cast<std::string>()));
  } else if (py::isinstance<py::dict>(v)) {
    put(to_table(v.cast<py::dict>(), key));
  } else if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    toml::array a;
    for (const auto& item : v) append(a, item, key);
    put(std::move(a));
  } else if (py::hasattr(v, "__float__")) {  // NumPy scalars
    put(toml::value<double>(v.cast<double>()));
  } else {
    throw InputError(key, py::str(v).cast<std::string>(), "is not a TOML value (bool, int, float, str, list or dict)");
  }
}

void append(toml::array& a, const py::handle& v, const std::string& key) {
  put_value(v, key, [&](auto&& node) { a.push_back(std::forward<decltype(node)>(node)); });
}

toml::table to_table(const py::dict& d, const std::string& prefix) {
  toml::table t;
  for (const auto& [k, v] : d) {
    const std::string name = py::str(k).cast<std::string>();
    const std::string key = prefix.empty() ? name : prefix + "." + name;
    put_value(v, key, [&](auto&& node) { t.insert_or_assign(name, std::forward<decltype(node)>(node)); });
  }
  return t;
}

// --set overrides from a dict: {"mesh.elements": 20} becomes "mesh.elements=20". Strings are
// quoted as TOML strings, so {"solver.method": "hht"} needs no inner quotes.
std::vector<std::string> overrides(const py::object& set) {
  std::vector<std::string> out;
  if (set.is_none()) return out;
  for (const auto& [k, v] : set.cast<py::dict>()) {
    const std::string key = py::str(k).cast<std::string>();
    toml::table one;
    put_value(v, key, [&](auto&& node) { one.insert_or_assign("v", std::forward<decltype(node)>(node)); });
    std::ostringstream os;
    os << toml::toml_formatter(one);
    std::string text = os.str();  // "v = ..."
    const auto eq = text.find('=');
    text = text.substr(eq + 1);
    while (!text.empty() && (text.front() == ' ')) text.erase(0, 1);
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    out.push_back(key + "=" + text);
  }
  return out;
}

Deck deck_of(const py::object& deck, const py::object& set) {
  if (py::isinstance<py::dict>(deck)) return parse_deck(to_table(deck.cast<py::dict>(), ""), overrides(set), "<dict>");
  const std::string path = py::str(py::module_::import("os").attr("fspath")(deck)).cast<std::string>();
  return load_deck(path, overrides(set));
}

py::array_t<double> column(const std::vector<double>& v) { return py::array_t<double>(v.size(), v.data()); }

py::dict check(const py::object& deck, const py::object& set) { return to_python(check_report(deck_of(deck, set))); }

// Mode shapes as an (nodes x modes) array per kind, flexible modes only, as the CSV columns.
py::array_t<double> shapes(const fem::ModalResult& r, int stride) {
  const py::ssize_t modes = static_cast<py::ssize_t>(r.flexible.size());
  const py::ssize_t nodes = modes ? r.flexible[0].shape.size() / stride : 0;
  py::array_t<double> a({nodes, modes});
  auto w = a.mutable_unchecked<2>();
  for (py::ssize_t k = 0; k < modes; ++k)
    for (py::ssize_t i = 0; i < nodes; ++i) w(i, k) = r.flexible[k].shape[stride * i];
  return a;
}

py::dict modes(const py::object& deck_obj, const py::object& set, const py::object& time, const py::object& count) {
  const Deck deck = deck_of(deck_obj, set);
  const double t = time.is_none() ? deck.modes.time : time.cast<double>();
  const int n = count.is_none() ? deck.modes.count : count.cast<int>();
  if (!(t >= 0.0)) throw InputError("time", py::str(time).cast<std::string>(), "must be a finite number >= 0");
  if (n < 1) throw InputError("count", std::to_string(n), "must be at least 1");
  deck.check_mass_positive_until(t, time.is_none() ? "modes.time" : "time");
  const fem::Body body = build_body(deck);
  if (n > body.mesh().node_count() - 2) {
    throw InputError(count.is_none() ? "modes.count" : "count", std::to_string(n),
                     "more flexible modes than the mesh carries; refine " + deck.elements_key(0));
  }
  const dyn::FrozenModes m = deck_frozen_modes(deck, body, t, n);
  py::dict d = to_python(modes_json(m));
  d["x"] = column(body.mesh().x);
  d["axial_shapes"] = shapes(m.axial, 1);
  d["lateral_shapes"] = shapes(m.lateral, 2);
  d["lateral_unstressed_shapes"] = shapes(m.lateral_unstressed, 2);
  return d;
}

// history.csv's columns by name, shapes.csv's as flat columns, and summary.json.
py::dict run(const py::object& deck_obj, const py::object& set) {
  const Deck deck = deck_of(deck_obj, set);
  TransientSetup setup(deck);
  std::vector<std::string> names;
  {
    std::stringstream header(history_header());
    for (std::string n; std::getline(header, n, ',');) names.push_back(n);
  }
  std::vector<std::vector<double>> history(names.size());
  std::vector<std::vector<double>> shape_cols(5);  // t, x, u, y, P
  ElongationTracker tracker(setup.static_elongation());
  std::ostringstream shape_text;
  shape_text.precision(17);
  const auto output = [&](const dyn::TransientView& v) {
    // The values in the CSV writer's own column order (history_values), so the columns cannot drift apart.
    const auto vals = history_values(sample_history(v));
    for (std::size_t c = 0; c < names.size() && c < vals.size(); ++c) history[c].push_back(vals[c]);
    tracker.add(v.t, (*v.u)[v.u->size() - 1] - (*v.u)[0]);
    if (v.shape) {
      shape_text.str("");
      write_shape(shape_text, v);
      std::stringstream lines(shape_text.str());
      for (std::string line; std::getline(lines, line);) {
        std::stringstream ls(line);
        std::size_t k = 0;
        for (std::string f; std::getline(ls, f, ',') && k < 5; ++k) shape_cols[k].push_back(std::stod(f));
      }
    }
  };
  // Ctrl-C in Python stops the run within a step and raises KeyboardInterrupt.
  const auto stop = [] { return PyErr_CheckSignals() != 0; };
  dyn::TransientStats stats;
  try {
    stats = setup.run({output, stop});
  } catch (const dyn::StopRequested&) {
    throw py::error_already_set();
  }
  nlohmann::json summary = setup.summary(stats);
  summary["elongation"] = tracker.json();
  py::dict h, s;
  for (std::size_t c = 0; c < names.size(); ++c) h[py::str(names[c])] = column(history[c]);
  const char* shape_names[] = {"t", "x", "u", "y", "P"};
  for (std::size_t k = 0; k < 5; ++k) s[shape_names[k]] = column(shape_cols[k]);
  py::dict d;
  d["history"] = h;
  d["shapes"] = s;
  d["summary"] = to_python(summary);
  return d;
}

}  // namespace
}  // namespace vmbeam::app

PYBIND11_MODULE(_vmbeam, m) {
  using namespace vmbeam::app;
  m.doc() = "vmbeam: finite elements for slender bodies of variable mass (the program's verbs).";
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      py::object err = py::reinterpret_borrow<py::object>(input_error.ptr())(e.what());
      err.attr("key") = e.key();
      err.attr("value") = e.value();
      err.attr("reason") = e.reason();
      PyErr_SetObject(input_error.ptr(), err.ptr());
    }
  });
  const auto set_doc = "set: --set overrides as a dict, {'mesh.elements': 20}";
  m.def("check", &check, py::arg("deck"), py::kw_only(), py::arg("set") = py::none(),
        (std::string("The derived quantities at t = 0, as `vmbeam check --json` (README, Outputs).\n"
                     "deck: a deck file's path or a dict of its tables; ") + set_doc).c_str());
  m.def("modes", &modes, py::arg("deck"), py::kw_only(), py::arg("set") = py::none(), py::arg("time") = py::none(),
        py::arg("count") = py::none(),
        (std::string("Frozen-time modes, as `vmbeam modes --json`, with x and the mass-normalized shapes\n"
                     "(axial_shapes, lateral_shapes, lateral_unstressed_shapes: nodes x modes).\n") + set_doc).c_str());
  m.def("run", &run, py::arg("deck"), py::kw_only(), py::arg("set") = py::none(),
        (std::string("The FE transient: {'history': columns of history.csv, 'shapes': columns of shapes.csv,\n"
                     "'summary': summary.json}, as NumPy arrays and dicts.\n") + set_doc).c_str());
}
