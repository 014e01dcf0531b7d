#pragma once
// The uncertainties of a model call in Python: u_num of full and gt (grid convergence), and the
// propagation of input uncertainties that `solve --u-NAME ... --uncertainty linear|monte-carlo`
// does. Both come back as the CLI prints them in `solve --json` ("u_num", "uncertainty"): the
// objects are the CLI's own JSON writers' (cli/uncertainty_output.cpp), converted to Python.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "roughsphere/model/grid_convergence.hpp"
#include "roughsphere/model/uncertainty.hpp"

namespace roughsphere::python {

/// The CLI's "u_num" object of one solve, as Python dicts, lists, floats and None.
py::object grid_convergence_to_python(const FullModelGridConvergence& grid);

/// What a model call asks of the propagation: `u` maps a Python input name (sigma_m, F_N, ...)
/// to its standard uncertainty (SI, absolute); None: no propagation.
struct PropagationRequest {
  py::object u;
  std::string method = "linear";  ///< "linear" | "monte-carlo"
  int samples = 10000;
  std::uint64_t seed = 1;
};

/// The CLI's "uncertainty" object for a scalar call of `model`. `inputs` are the call's inputs
/// (Python name, value) that were given; the options are the call's. Raises ValueError for an
/// array call, an unknown name in `u`, a name that is not an input of the call, and whatever the
/// model library refuses (naming the input).
py::object propagate_to_python(uncertainty::Model model, const std::vector<std::pair<std::string, py::object>>& inputs,
                               const PropagationRequest& request, const CompactOptions& compact,
                               const FullModelOptions& full);

}  // namespace roughsphere::python
