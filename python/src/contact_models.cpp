// hertz, compact, full, gt (and the hook for extended) on scalars or NumPy arrays.
//
// Every model is one entry of kModels below: its element inputs (Python names), the extra result
// fields beyond the contract of `solve --json`, and a function that evaluates one element by
// calling the model library. Array calls broadcast the inputs (NumPy rules), release the GIL and
// evaluate the elements on threads (roughsphere::parallel_for); a case that does not converge
// gives NaN in every number and "not_converged" in `status`. Invalid input raises ValueError with
// the model's message (what the CLI prints after the option name) and, for arrays, the index.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "bindings.hpp"
#include "roughsphere/model/compact.hpp"
#include "roughsphere/model/contact.hpp"
#include "roughsphere/model/extended.hpp"
#include "roughsphere/model/full_model.hpp"
#include "roughsphere/model/grid_convergence.hpp"
#include "roughsphere/model/groups.hpp"
#include "roughsphere/model/hertz.hpp"
#include "roughsphere/model/invalid_input.hpp"
#include "roughsphere/model/parallel_for.hpp"
#include "roughsphere/model/parameter_ranges.hpp"
#include "uncertainty_bindings.hpp"

namespace roughsphere::python {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The contract keys of `roughsphere solve --json` (cli/solution_summary.cpp), in this order in
// every model's output row; model-specific fields follow them.
const std::vector<std::string> kContractFields{
    "alpha", "tau", "a_H_m", "P0_H_Pa", "P0_Pa", "P0_ratio", "a_L_m", "a_L_ratio",
    "gamma", "omega_b_edge_m", "kappa_m", "kappa_ratio"};
// The full model's diagnostics, as the CLI names them.
const std::vector<std::string> kFullModelFields{
    "iterations", "load_residual", "nodes", "seconds", "edge_pressure_ratio", "domain_radius_m",
    "omega_b_center_m", "u0_m", "min_lambda", "lambda_star"};
// The extended model's fields beyond the contract (`solve --model extended --json`).
const std::vector<std::string> kExtendedFields{"h", "hardness_ratio"};
// u_num of full and gt solves: the numbers of the CLI's "u_num" object, one field each
// ("u_num.P0_Pa", ...), NaN when the grid convergence is not available or not asked for.
const std::vector<std::string> kGridFields = [] {
  std::vector<std::string> f;
  for (int k = 0; k < uncertainty::n_outputs; ++k) f.push_back(std::string("u_num.") + uncertainty::output_name(k));
  return f;
}();
// The contact inputs every model takes first, named as the `inputs` keys of the CLI's JSON.
const std::vector<std::string> kContactInputs{"rho_m", "Eprime_Pa", "sigma_m", "m", "F_N"};

// A model parameter (InvalidInput::parameter()) as the Python argument that carries it.
std::string python_name(const std::string& parameter) {
  static const std::map<std::string, std::string> names{
      {"load_N", "F_N"}, {"slope", "m"}, {"intervals", "nodes"}, {"H_mic_Pa", "H_mic_Pa"}};
  const auto it = names.find(parameter);
  return it == names.end() ? parameter : it->second;
}

/// What one element's evaluation writes: the row (contract fields, then the model's own) and
/// the report. `in` holds the element's inputs in the order of the model's input names.
using Evaluate = std::function<void(const double* in, double* row, SolveReport& report)>;

/// Options that are the same for every element of a call (tolerance, grid, correlation branch).
struct CallOptions {
  FullModelOptions full;
  CompactOptions compact;
  bool u_num = false;  ///< full, gt: the grid convergence of each usable solve (two more solves)
  /// A scalar call's grid convergence, for the CLI's complete "u_num" object; null for arrays.
  std::optional<FullModelGridConvergence>* scalar_grid = nullptr;
};

// Call-wide parameters: an error in one of them is not an element's (no index in the message).
bool call_wide(const std::string& parameter) {
  return parameter == "tolerance" || parameter == "intervals" || parameter == "max_iterations";
}

struct ModelEntry {
  const char* name;
  std::vector<std::string> inputs;  ///< element inputs after the contact's
  std::vector<std::string> fields;  ///< result fields after the contract's
  std::function<Evaluate(const CallOptions&)> make;
};

ContactParameters contact_of(const double* in) {
  ContactParameters c;
  c.rho_m = in[0];
  c.Eprime_Pa = in[1];
  c.sigma_m = in[2];
  c.slope = in[3];
  c.load_N = in[4];
  return c;
}

// The contract fields shared by name by CompactResult and FullModelResult.
template <class R>
double* write_contract(const R& r, double* row) {
  const double values[] = {r.groups.alpha, r.groups.tau, r.hertz.a_H_m, r.hertz.P0_H_Pa,
                           r.P0_Pa,        r.P0_ratio,   r.a_L_m,       r.a_L_ratio,
                           r.gamma,        r.omega_b_edge_m, r.kappa_m, r.kappa_ratio};
  return std::copy(std::begin(values), std::end(values), row);
}

void write_full_model(const FullModelResult& r, double* row) {
  row = write_contract(r, row);
  const FullModelDiagnostics& d = r.diagnostics;
  const double values[] = {double(d.iterations), d.load_residual, double(d.nodes), d.seconds,
                           d.edge_pressure_ratio, d.domain_radius_m, r.omega_b_center_m, r.u0_m,
                           d.min_lambda, d.lambda_star};
  std::copy(std::begin(values), std::end(values), row);
}

Evaluate hertz_model(const CallOptions&) {
  return [](const double* in, double* row, SolveReport& report) {
    // Hertz as `solve --model hertz` reports it: the smooth contact (summarize_hertz).
    const ContactParameters c = contact_of(in);
    validate(c);
    const HertzResult h = hertz(c);
    const DimensionlessGroups g = groups_of(c, h);
    const double values[] = {g.alpha, g.tau, h.a_H_m, h.P0_H_Pa, h.P0_H_Pa, 1.0, h.a_H_m, 1.0,
                             0.5, h.omega_edge_m, h.kappa_H_m, 1.0};
    std::copy(std::begin(values), std::end(values), row);
    report = {};
  };
}

Evaluate compact(const CallOptions& o) {
  return [options = o.compact](const double* in, double* row, SolveReport& report) {
    const CompactResult r = compact_model(contact_of(in), options);
    write_contract(r, row);
    report = r.report;
  };
}

// Inputs after the contact of full and extended: c1_Pa, c2, H_mic_Pa (NaN when not given: c1
// and c2 then). Each is checked against the ranges table as `solve --c1/--c2/--Hmic` checks it
// (cli/full_model_options.cpp), before the model sees it: the extended model takes any c1 > 0.
MicrohardnessParameters hardness_of(const double* in) {
  if (!std::isnan(in[7])) {
    ranges::require(ranges::H_mic_Pa, in[7]);
    return MicrohardnessParameters::constant(in[7]);
  }
  ranges::require(ranges::c1_Pa, in[5]);
  ranges::require(ranges::c2, in[6]);
  return MicrohardnessParameters{in[5], in[6]};
}

// The u_num fields after the full model's: the grid convergence of a usable solve, as
// `solve --json` computes it (grid_convergence.hpp), when asked for.
template <class Grid>
void write_grid(const CallOptions& o, const FullModelResult& r, Grid grid, double* row) {
  std::fill(row, row + uncertainty::n_outputs, kNaN);
  if (!o.u_num || !r.report.usable()) return;
  const FullModelGridConvergence g = grid();
  if (g.available) std::copy(g.u_num.begin(), g.u_num.end(), row);
  if (o.scalar_grid) *o.scalar_grid = g;
}

Evaluate full(const CallOptions& o) {
  return [o](const double* in, double* row, SolveReport& report) {
    const ContactParameters c = contact_of(in);
    const MicrohardnessParameters hardness = hardness_of(in);
    const FullModelResult r = solve_plastic(c, hardness, o.full);
    write_full_model(r, row);
    write_grid(o, r, [&] { return plastic_grid_convergence(c, hardness, o.full, r); },
               row + kContractFields.size() + kFullModelFields.size());
    report = r.report;
  };
}

Evaluate greenwood_tripp(const CallOptions& o) {
  // Inputs after the contact: mu, or eta_per_m2 and beta_m (mu NaN then).
  return [o](const double* in, double* row, SolveReport& report) {
    const ContactParameters c = contact_of(in);
    const GreenwoodTrippParameters summits =
        std::isnan(in[5]) ? GreenwoodTrippParameters{0.0, in[6], in[7]}
                          : GreenwoodTrippParameters{in[5], 0.0, 0.0};
    const FullModelResult r = solve_greenwood_tripp(c, summits, o.full);
    write_full_model(r, row);
    write_grid(o, r, [&] { return greenwood_tripp_grid_convergence(c, summits, o.full, r); },
               row + kContractFields.size() + kFullModelFields.size());
    report = r.report;
  };
}

Evaluate extended(const CallOptions&) {
  // The shipped coefficients (`solve --model extended` without --coefficients).
  return [](const double* in, double* row, SolveReport& report) {
    const ExtendedResult r = extended_model(contact_of(in), hardness_of(in));
    row = write_contract(r, row);
    row[0] = r.h;
    row[1] = r.hardness_ratio;
    report = r.report;
  };
}

std::vector<std::string> joined(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// THE list of models. A new model is one more entry here plus its m.def(...) in
// register_contact_models.
const std::vector<ModelEntry>& models() {
  static const std::vector<ModelEntry> entries{
      {"hertz", {}, {}, hertz_model},
      {"compact", {}, {}, compact},
      {"extended", {"c1_Pa", "c2", "H_mic_Pa"}, kExtendedFields, extended},
      {"full", {"c1_Pa", "c2", "H_mic_Pa"}, joined(kFullModelFields, kGridFields), full},
      {"gt", {"mu", "eta_per_m2", "beta_m"}, joined(kFullModelFields, kGridFields), greenwood_tripp},
  };
  return entries;
}

const ModelEntry& model(const std::string& name) {
  for (const ModelEntry& e : models())
    if (name == e.name) return e;
  throw std::logic_error("no model " + name);
}

// ---- broadcasting -----------------------------------------------------------------------

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// The element inputs of a call broadcast to one shape; an input of one element is read as a
/// constant, others through a C-contiguous array of the full shape.
struct Inputs {
  std::vector<py::ssize_t> shape;
  std::size_t size = 1;
  bool scalar_call = true;  ///< every input a 0-d value: the result holds floats
  std::vector<DoubleArray> arrays;  ///< empty for a call on Python numbers only
  std::vector<double> numbers;      ///< those numbers
  std::vector<const double*> data;
  std::vector<bool> constant;
  double at(std::size_t k, std::size_t i) const { return constant[k] ? data[k][0] : data[k][i]; }
};

Inputs broadcast(const std::vector<std::string>& names, const std::vector<py::object>& values) {
  Inputs in;
  // Python floats and ints only (the common scalar call): no NumPy round trip.
  if (std::all_of(values.begin(), values.end(), [](const py::object& v) {
        return PyFloat_CheckExact(v.ptr()) || PyLong_CheckExact(v.ptr());
      })) {
    for (const py::object& v : values) in.numbers.push_back(v.cast<double>());
    for (std::size_t k = 0; k < values.size(); ++k) {
      in.data.push_back(&in.numbers[k]);
      in.constant.push_back(true);
    }
    return in;
  }
  py::module_ np = py::module_::import("numpy");
  py::list shapes;
  for (std::size_t k = 0; k < values.size(); ++k) {
    DoubleArray a;
    try {
      a = DoubleArray::ensure(values[k]);
    } catch (const py::error_already_set&) {
    }
    if (!a) throw py::value_error(names[k] + ": not a number or an array of numbers");
    if (a.ndim() > 0) in.scalar_call = false;
    shapes.append(py::tuple(py::cast(std::vector<py::ssize_t>(a.shape(), a.shape() + a.ndim()))));
    in.arrays.push_back(a);
  }
  in.shape = py::cast<std::vector<py::ssize_t>>(np.attr("broadcast_shapes")(*shapes));
  for (py::ssize_t n : in.shape) in.size *= static_cast<std::size_t>(n);
  for (DoubleArray& a : in.arrays) {
    const bool same_shape = std::vector<py::ssize_t>(a.shape(), a.shape() + a.ndim()) == in.shape;
    if (a.size() == 1) {
      in.constant.push_back(true);
    } else {
      if (!same_shape) a = DoubleArray::ensure(np.attr("ascontiguousarray")(np.attr("broadcast_to")(a, py::cast(in.shape))));
      in.constant.push_back(false);
    }
    in.data.push_back(a.data());
  }
  return in;
}

std::string element_index(const std::vector<py::ssize_t>& shape, std::size_t flat) {
  if (shape.size() == 1) return std::to_string(flat);
  std::vector<std::size_t> index(shape.size());
  for (std::size_t d = shape.size(); d-- > 0;) {
    index[d] = flat % static_cast<std::size_t>(shape[d]);
    flat /= static_cast<std::size_t>(shape[d]);
  }
  std::string text = "(";
  for (std::size_t d = 0; d < index.size(); ++d) text += (d ? ", " : "") + std::to_string(index[d]);
  return text + ")";
}

// ---- evaluation -------------------------------------------------------------------------

struct FirstError {
  std::mutex mutex;
  std::atomic<bool> any{false};
  std::size_t index = 0;
  std::string parameter, message;
  bool invalid_input = true;

  void record(std::size_t i, std::string p, std::string msg, bool invalid) {
    std::lock_guard<std::mutex> lock(mutex);
    if (any && i >= index) return;
    index = i;
    parameter = std::move(p);
    message = std::move(msg);
    invalid_input = invalid;
    any = true;
  }
};

// The status codes as an array of names (NumPy indexing, no Python loop over the elements).
// An object array of three shared str objects: 8 bytes an element, where a '<U16' array takes
// 64 (most of the time of a 10^6-element compact call went into writing those).
py::object status_strings(const py::array_t<std::int8_t>& codes) {
  py::module_ np = py::module_::import("numpy");
  py::object names = np.attr("array")(py::make_tuple(to_string(Status::converged),
                                                     to_string(Status::not_converged),
                                                     to_string(Status::outside_validity)),
                                      "object");
  return names[codes];
}

py::object run(const ModelEntry& entry, const std::vector<py::object>& values, CallOptions options,
               int threads) {
  const std::vector<std::string> names = joined(kContactInputs, entry.inputs);
  const std::vector<std::string> fields = joined(kContractFields, entry.fields);
  const Inputs in = broadcast(names, values);
  std::optional<FullModelGridConvergence> scalar_grid;
  if (in.scalar_call) options.scalar_grid = &scalar_grid;
  const Evaluate evaluate = entry.make(options);

  const std::size_t width = fields.size(), n = in.size;
  // The outputs, written in place by the workers: one array per field (or one number each for
  // a scalar call) and the status codes.
  std::vector<py::array_t<double>> columns;
  std::vector<double*> out(width);
  std::vector<double> scalar_out(width);
  py::array_t<std::int8_t> codes_array(in.shape);
  std::int8_t scalar_code = 0;
  std::int8_t* codes = in.scalar_call ? &scalar_code : codes_array.mutable_data();
  for (std::size_t f = 0; f < width; ++f) {
    if (in.scalar_call) {
      out[f] = &scalar_out[f];
    } else {
      columns.emplace_back(in.shape);
      out[f] = columns.back().mutable_data();
    }
  }
  std::map<std::size_t, std::string> messages;  // the non-empty ones
  std::mutex messages_mutex;
  FirstError error;

  constexpr std::size_t max_inputs = 16, max_fields = 32;  // per element, on the stack
  if (names.size() > max_inputs || width > max_fields) throw std::logic_error("too many model inputs or fields");
  auto element = [&](std::size_t i) {
    double x[max_inputs], row[max_fields];
    for (std::size_t k = 0; k < names.size(); ++k) x[k] = in.at(k, i);
    SolveReport report;
    try {
      evaluate(x, row, report);
    } catch (const InvalidInput& e) {
      error.record(i, e.parameter(), e.what(), true);
      return;
    } catch (const std::exception& e) {
      error.record(i, "", e.what(), false);
      return;
    }
    codes[i] = static_cast<std::int8_t>(report.status);
    const bool failed = report.status == Status::not_converged;
    for (std::size_t f = 0; f < width; ++f) out[f][i] = failed ? kNaN : row[f];
    if (!report.message.empty()) {
      std::lock_guard<std::mutex> lock(messages_mutex);
      messages.emplace(i, report.message);
    }
  };

  if (n == 1) {  // one element: no pool, and the GIL is not worth releasing
    element(0);
  } else {
    py::gil_scoped_release release;
    // Chunks of elements per task: few enough tasks to keep the pool's overhead small, enough
    // to balance uneven solves (full-model cases differ in cost).
    const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
    const std::size_t pool = threads > 0 ? static_cast<std::size_t>(threads) : hw;
    const std::size_t chunk = std::clamp<std::size_t>(n / (8 * pool), 1, 4096);
    const std::size_t chunks = (n + chunk - 1) / chunk;
    parallel_for(chunks, threads, [&](std::size_t c) {
      for (std::size_t i = c * chunk; i < std::min(n, (c + 1) * chunk); ++i) {
        if (error.any && i > error.index) return;  // a lower index already failed
        element(i);
      }
    });
  }

  if (error.any) {
    std::string text = (error.parameter.empty() ? "" : python_name(error.parameter) + ": ") + error.message;
    if (!in.scalar_call && !call_wide(error.parameter))
      text += " (element " + element_index(in.shape, error.index) + ")";
    if (error.invalid_input) throw py::value_error(text);
    throw std::runtime_error(text);
  }

  py::object result = new_result();
  py::setattr(result, "model", py::str(entry.name));
  py::dict inputs, u_num;  // u_num: the "u_num." fields of an array call, by output
  bool has_u_num = false;
  auto set_field = [&](std::size_t f, py::object value) {
    static const std::string prefix = "u_num.";
    if (fields[f].compare(0, prefix.size(), prefix) == 0) {
      u_num[fields[f].substr(prefix.size()).c_str()] = value;
      has_u_num = true;
    } else {
      py::setattr(result, fields[f].c_str(), value);
    }
  };
  if (in.scalar_call) {
    for (std::size_t f = 0; f < width; ++f) set_field(f, py::float_(scalar_out[f]));
    py::setattr(result, "status", py::str(std::string(to_string(static_cast<Status>(scalar_code)))));
    py::setattr(result, "message", py::str(messages.count(0) ? messages[0] : std::string()));
    for (std::size_t k = 0; k < kContactInputs.size(); ++k) inputs[kContactInputs[k].c_str()] = in.at(k, 0);
  } else {
    py::module_ np = py::module_::import("numpy");
    for (std::size_t f = 0; f < width; ++f) set_field(f, columns[f]);
    py::setattr(result, "status", status_strings(codes_array));
    py::array message = np.attr("full")(py::cast(in.shape), py::str(""), "object");
    py::object flat = message.attr("reshape")(-1);
    for (const auto& [i, text] : messages) flat[py::int_(i)] = py::str(text);
    py::setattr(result, "message", message);
    for (std::size_t k = 0; k < kContactInputs.size(); ++k)
      inputs[kContactInputs[k].c_str()] = np.attr("broadcast_to")(in.arrays[k], py::cast(in.shape));
  }
  py::setattr(result, "inputs", inputs);
  if (has_u_num) {
    // A scalar call: the CLI's complete object (None when the solve is not usable, where the CLI
    // prints none); an array call: the standard uncertainties per output, NaN where unavailable.
    py::object value = py::none();
    if (in.scalar_call && scalar_grid) value = grid_convergence_to_python(*scalar_grid);
    else if (!in.scalar_call && options.u_num) value = u_num;
    py::setattr(result, "u_num", value);
  }
  return result;
}

FullModelOptions full_options(double tolerance, std::optional<int> nodes, int max_iterations) {
  FullModelOptions o;
  o.tolerance = tolerance;
  if (nodes) o.intervals = *nodes;
  o.max_iterations = max_iterations;
  return o;
}

// Either the one parameter (H_mic, mu) or both of the pair (c1 and c2, eta and beta).
bool exactly_one(bool single, bool first, bool second) {
  return single ? !(first || second) : (first && second);
}

py::object nan_if_none(const py::object& v) { return v.is_none() ? py::object(py::float_(kNaN)) : v; }

// The worker threads of an array call, in the bounds of the CLI's --threads (sweep, scene run).
// Any Python integer is checked (also one too large for a C int), in the ranges table's wording.
int thread_count(const py::object& threads) {
  static constexpr ranges::Range range{"threads", "", 0.0, 1024.0, false, false, "worker threads; 0 takes one per core"};
  if (PyLong_CheckExact(threads.ptr())) {  // the common case, without a Python call
    int overflow = 0;
    const long v = PyLong_AsLongAndOverflow(threads.ptr(), &overflow);
    if (!overflow && v >= 0 && v <= 1024) return static_cast<int>(v);
  }
  py::int_ n;
  try {
    n = py::module_::import("operator").attr("index")(threads);  // also NumPy's integers
  } catch (const py::error_already_set&) {
    throw py::value_error("threads: " + std::string(py::repr(threads)) + " is not an integer");
  }
  if (n < py::int_(0) || n > py::int_(1024))
    throw py::value_error("threads: threads = " + std::string(py::str(n)) + " is outside " + ranges::allowed(range) +
                          " (" + std::string(range.reason) + ")");
  return n.cast<int>();
}

// The keyword arguments of the input-uncertainty propagation, shared by every model call.
PropagationRequest propagation_request(py::object u, std::string method, int samples, std::uint64_t seed) {
  return {std::move(u), std::move(method), samples, seed};
}

// The call's given inputs (Python name, value), the contact's first: what the propagation varies.
using NamedInputs = std::vector<std::pair<std::string, py::object>>;
NamedInputs named(const std::vector<py::object>& contact, NamedInputs more = {}) {
  NamedInputs out;
  for (std::size_t k = 0; k < kContactInputs.size(); ++k) out.emplace_back(kContactInputs[k], contact[k]);
  for (auto& [name, value] : more)
    if (!value.is_none()) out.emplace_back(name, value);
  return out;
}

// Adds `uncertainty` (the CLI's object) to a result when the call asks for a propagation.
void add_propagation(py::object& result, uncertainty::Model model, const NamedInputs& inputs,
                     const PropagationRequest& request, const CallOptions& o) {
  if (request.u.is_none()) return;
  py::setattr(result, "uncertainty", propagate_to_python(model, inputs, request, o.compact, o.full));
}

CallOptions full_call_options(double tolerance, std::optional<int> nodes, int max_iterations, bool u_num) {
  CallOptions o;
  o.full = full_options(tolerance, nodes, max_iterations);
  o.u_num = u_num;
  // Checked once for the call, so that a bad option is not reported against an array element.
  try {
    ranges::require(ranges::tolerance, tolerance);
  } catch (const InvalidInput& e) {
    throw py::value_error(std::string("tolerance: ") + e.what());
  }
  return o;
}

// The asperity law of full and extended, as `solve --json` reports it.
py::dict plastic_asperities(const py::object& c1, const py::object& c2, const py::object& H_mic) {
  using namespace pybind11::literals;
  py::dict asperities("law"_a = "cmy_plastic");
  if (H_mic.is_none()) { asperities["c1_Pa"] = c1; asperities["c2"] = c2; }
  else { asperities["c1_Pa"] = H_mic; asperities["c2"] = 0.0; }
  return asperities;
}

void require_hardness(const py::object& c1, const py::object& c2, const py::object& H_mic) {
  if (!exactly_one(!H_mic.is_none(), !c1.is_none(), !c2.is_none()))
    throw py::value_error("give c1_Pa and c2 (Vickers microhardness, Eq. 6), or H_mic_Pa alone");
}

}  // namespace

void register_contact_models(py::module_& m) {
  using namespace pybind11::literals;
  const std::string contact_doc =
      "rho_m: effective radius of curvature (m); Eprime_Pa: effective modulus E' (Pa); "
      "sigma_m: effective RMS roughness (m); m: effective mean asperity slope; F_N: normal load (N). "
      "Scalars or NumPy arrays (broadcast). threads: 0 (one per core) to 1024. "
      "u={'sigma_m': 1e-7, ...}: standard uncertainties (SI) of scalar inputs, propagated like "
      "`solve --u-NAME` with uncertainty='linear' | 'monte-carlo' (samples, seed): the result's "
      "`uncertainty` is the CLI's object.";
  const PropagationRequest no_u;

  m.def("hertz", [](py::object rho, py::object E, py::object sigma, py::object slope, py::object F, py::object threads,
                    py::object u, std::string method, int samples, std::uint64_t seed) {
        const std::vector<py::object> contact{rho, E, sigma, slope, F};
        CallOptions o;
        py::object r = run(model("hertz"), contact, o, thread_count(threads));
        add_propagation(r, uncertainty::Model::hertz, named(contact), propagation_request(u, method, samples, seed), o);
        return r;
      }, "rho_m"_a, "Eprime_Pa"_a, "sigma_m"_a, "m"_a, "F_N"_a, py::kw_only(), "threads"_a = 0,
      "u"_a = py::none(), "uncertainty"_a = no_u.method, "samples"_a = no_u.samples, "seed"_a = no_u.seed,
      ("Hertz's smooth contact, reported like `solve --model hertz`. " + contact_doc).c_str());

  m.def("compact", [](py::object rho, py::object E, py::object sigma, py::object slope, py::object F,
                      const std::string& radius_correlation, py::object threads, py::object u, std::string method,
                      int samples, std::uint64_t seed) {
        CallOptions o;
        if (radius_correlation == "alt") o.compact.radius_correlation = RadiusCorrelation::alt;
        else if (radius_correlation != "eq18")
          throw py::value_error("radius_correlation: '" + radius_correlation + "' is not eq18 or alt");
        const std::vector<py::object> contact{rho, E, sigma, slope, F};
        py::object r = run(model("compact"), contact, o, thread_count(threads));
        py::setattr(r, "coefficients_source", py::str("paper"));
        add_propagation(r, uncertainty::Model::compact, named(contact), propagation_request(u, method, samples, seed), o);
        return r;
      }, "rho_m"_a, "Eprime_Pa"_a, "sigma_m"_a, "m"_a, "F_N"_a, py::kw_only(),
      "radius_correlation"_a = "eq18", "threads"_a = 0, "u"_a = py::none(), "uncertainty"_a = no_u.method,
      "samples"_a = no_u.samples, "seed"_a = no_u.seed,
      ("The compact model (Eqs. 12-24), paper coefficients; radius_correlation 'eq18' or 'alt'. " + contact_doc).c_str());

  m.def("extended", [](py::object rho, py::object E, py::object sigma, py::object slope, py::object F,
                       py::object c1, py::object c2, py::object H_mic, py::object threads, py::object u) {
        require_hardness(c1, c2, H_mic);
        if (!u.is_none())
          throw py::value_error("u: the input-uncertainty propagation covers hertz, compact, full and gt, not the "
                                "extended model (as `solve --model extended --u-NAME` refuses it)");
        py::object r = run(model("extended"), {rho, E, sigma, slope, F, nan_if_none(c1), nan_if_none(c2), nan_if_none(H_mic)},
                           {}, thread_count(threads));
        py::setattr(r, "asperities", plastic_asperities(c1, c2, H_mic));
        py::setattr(r, "coefficients_source", py::str("shipped"));
        return r;
      }, "rho_m"_a, "Eprime_Pa"_a, "sigma_m"_a, "m"_a, "F_N"_a, py::kw_only(), "c1_Pa"_a = py::none(),
      "c2"_a = py::none(), "H_mic_Pa"_a = py::none(), "threads"_a = 0, "u"_a = py::none(),
      ("The extended compact model (docs/extended-model.md), closed form fitted to the full plastic model, "
       "shipped coefficients: c1_Pa and c2, or H_mic_Pa. Outside its fitted envelope (alpha, tau, c2) the "
       "status is outside_validity. " + contact_doc).c_str());

  m.def("full", [](py::object rho, py::object E, py::object sigma, py::object slope, py::object F,
                   py::object c1, py::object c2, py::object H_mic, double tolerance, std::optional<int> nodes,
                   int max_iterations, bool u_num, py::object threads, py::object u, std::string method, int samples,
                   std::uint64_t seed) {
        require_hardness(c1, c2, H_mic);
        const CallOptions o = full_call_options(tolerance, nodes, max_iterations, u_num);
        const std::vector<py::object> contact{rho, E, sigma, slope, F};
        py::object r = run(model("full"), {rho, E, sigma, slope, F, nan_if_none(c1), nan_if_none(c2), nan_if_none(H_mic)},
                           o, thread_count(threads));
        py::setattr(r, "asperities", plastic_asperities(c1, c2, H_mic));
        add_propagation(r, uncertainty::Model::full, named(contact, {{"c1_Pa", c1}, {"c2", c2}, {"H_mic_Pa", H_mic}}),
                        propagation_request(u, method, samples, seed), o);
        return r;
      }, "rho_m"_a, "Eprime_Pa"_a, "sigma_m"_a, "m"_a, "F_N"_a, py::kw_only(), "c1_Pa"_a = py::none(),
      "c2"_a = py::none(), "H_mic_Pa"_a = py::none(), "tolerance"_a = 1e-3, "nodes"_a = py::none(),
      "max_iterations"_a = FullModelOptions{}.max_iterations, "u_num"_a = true, "threads"_a = 0,
      "u"_a = py::none(), "uncertainty"_a = no_u.method, "samples"_a = no_u.samples, "seed"_a = no_u.seed,
      ("The full numerical model with plastic asperities (Eqs. 3-11): c1_Pa and c2, or H_mic_Pa. u_num=True: "
       "the grid-convergence uncertainty of each usable solve (two more solves each). " + contact_doc).c_str());

  m.def("gt", [](py::object rho, py::object E, py::object sigma, py::object slope, py::object F, py::object mu,
                 py::object eta, py::object beta, double tolerance, std::optional<int> nodes, int max_iterations,
                 bool u_num, py::object threads, py::object u, std::string method, int samples, std::uint64_t seed) {
        if (!exactly_one(!mu.is_none(), !eta.is_none(), !beta.is_none()))
          throw py::value_error("give mu, or eta_per_m2 and beta_m (summit density and radius)");
        const CallOptions o = full_call_options(tolerance, nodes, max_iterations, u_num);
        const std::vector<py::object> contact{rho, E, sigma, slope, F};
        py::object r = run(model("gt"), {rho, E, sigma, slope, F, nan_if_none(mu), nan_if_none(eta), nan_if_none(beta)},
                           o, thread_count(threads));
        py::dict asperities("law"_a = "greenwood_williamson");
        if (!mu.is_none()) {
          asperities["mu"] = mu;
        } else {  // mu from the summits, as the CLI reports it (per element for arrays)
          py::object mu_of = py::module_::import("numpy").attr("vectorize")(py::cpp_function(&greenwood_tripp_mu));
          py::object computed = mu_of(sigma, rho, eta, beta);
          asperities["mu"] = py::array(computed).ndim() == 0 ? py::object(py::float_(computed)) : computed;
          asperities["eta_per_m2"] = eta;
          asperities["beta_m"] = beta;
        }
        py::setattr(r, "asperities", asperities);
        add_propagation(r, uncertainty::Model::gt, named(contact, {{"mu", mu}, {"eta_per_m2", eta}, {"beta_m", beta}}),
                        propagation_request(u, method, samples, seed), o);
        return r;
      }, "rho_m"_a, "Eprime_Pa"_a, "sigma_m"_a, "m"_a, "F_N"_a, py::kw_only(), "mu"_a = py::none(),
      "eta_per_m2"_a = py::none(), "beta_m"_a = py::none(), "tolerance"_a = 1e-3, "nodes"_a = py::none(),
      "max_iterations"_a = FullModelOptions{}.max_iterations, "u_num"_a = true, "threads"_a = 0,
      "u"_a = py::none(), "uncertainty"_a = no_u.method, "samples"_a = no_u.samples, "seed"_a = no_u.seed,
      ("The full numerical model with elastic asperities (Greenwood-Tripp): mu, or eta_per_m2 and beta_m. u_num as "
       "for full. " + contact_doc).c_str());

  m.def("lambert_fletcher_slope", &lambert_fletcher_slope, "sigma_m"_a,
        "Lambert & Fletcher's slope m = 0.076 (sigma / 1 um)^0.52 (the CLI's default --m).");
  m.def("effective_modulus", [](double E1, double nu1, double E2, double nu2) {
        try { return effective_modulus_Pa({E1, nu1}, {E2, nu2}); }
        catch (const InvalidInput& e) { throw py::value_error(python_name(e.parameter()) + ": " + e.what()); }
      }, "E1_Pa"_a, "nu1"_a, "E2_Pa"_a, "nu2"_a, "Eq. 1: E' from the two bodies (Pa).");
}

}  // namespace roughsphere::python
