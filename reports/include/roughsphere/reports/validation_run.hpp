#pragma once
// Runs data sets through the models (validation/point_comparison.hpp: Hertz, the compact model,
// the full model where the set gives a microhardness, Greenwood-Tripp where it gives mu) and
// turns the per-point comparisons into the report's rows: error statistics and the V&V 20
// validation rows, per set and pooled.
#include <string>
#include <vector>

#include "roughsphere/datasets/dataset.hpp"
#include "roughsphere/reports/comparison.hpp"
#include "roughsphere/reports/report_data.hpp"
#include "roughsphere/validation/point_comparison.hpp"

namespace roughsphere::reports {

using ValidationOptions = validation::Options;

/// Summary of a set for the report's tables (alpha and tau ranges from Hertz at its loads).
SetInfo describe_set(const datasets::DataSet& set, const std::string& file);

struct ValidationRun {
  std::vector<Comparison> comparisons;  ///< as compare_models
  std::vector<ValidationRow> validation;  ///< per set, then pooled (validation_section.hpp)
};

/// One Comparison per set, model and measured quantity, then the pooled rows per kind
/// ("all-measured", "all-synthetic": never one pool of both), model and quantity. Points a model
/// cannot solve are kept with solved = false (and counted). The validation rows likewise.
ValidationRun run_validation(const std::vector<datasets::DataSet>& sets, const ValidationOptions& options);

/// The comparisons of run_validation alone.
std::vector<Comparison> compare_models(const std::vector<datasets::DataSet>& sets,
                                       const ValidationOptions& options);

}  // namespace roughsphere::reports
