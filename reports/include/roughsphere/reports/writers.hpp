#pragma once
// The machine-readable and text outputs of a report.
#include <nlohmann/json.hpp>
#include <string>

#include "roughsphere/reports/report_data.hpp"

namespace roughsphere::reports {

nlohmann::json summary_json(const ReportData& r);  ///< every number in the tables
std::string summary_markdown(const ReportData& r);
std::string junit_xml(const ReportData& r);  ///< one <testcase> per gate
std::string xml_escape(const std::string& s);
/// The validity envelope as data: one row per sweep case of the slice (alpha, tau, the compact
/// model's signed relative errors in P0' and a_L' against the full model, converged flag).
std::string envelope_csv(const Envelope& e);

}  // namespace roughsphere::reports
