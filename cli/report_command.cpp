#include "report_command.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "coefficients_file.hpp"
#include "exit_codes.hpp"
#include "option_error.hpp"
#include "output_options.hpp"
#include "roughsphere/datasets/atomic_file.hpp"
#include "roughsphere/datasets/data_error.hpp"
#include "progress.hpp"
#include "roughsphere/reports/gates.hpp"
#include "roughsphere/reports/report.hpp"
#include "roughsphere/build_info.hpp"
#include "roughsphere/datasets/shipped_data.hpp"

namespace roughsphere::cli {
namespace fs = std::filesystem;

namespace {

// The shipped data: every data-set file in datasets/data, the sweep beside them, and the gates
// file that records the shipped sets' known departures.
const fs::path kDataDir = datasets::shipped_data().data_dir;
constexpr const char* kSweepName = "full-model-sweep.h5";
constexpr const char* kGatesName = "gates.toml";

std::vector<std::string> shipped_data_files() {
  std::vector<std::string> files;
  if (fs::is_directory(kDataDir))
    for (const auto& entry : fs::directory_iterator(kDataDir))
      if (entry.path().extension() == ".h5" && entry.path().filename() != kSweepName)
        files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

void require_readable(const std::string& option, const std::string& path) {
  if (!fs::is_regular_file(path)) throw OptionError(option, "'" + path + "' is not a readable file");
}

}  // namespace

ReportCommand::ReportCommand(CLI::App& app) {
  command_ = app.add_subcommand("report", "validation report: every data set through every model, with accuracy gates");
  command_->add_option("--data", data_, "data-set HDF5 file (repeatable; default: the shipped sets in datasets/data)");
  command_->add_option("--sweep", sweep_, "full-model sweep for the validity envelope (default: datasets/data/full-model-sweep.h5)");
  command_->add_option("--coefficients", coefficients_, "correlation coefficients file from `roughsphere fit`");
  command_->add_option("--baseline", baseline_, "an earlier summary.json: fail when an RMS grows beyond the margin");
  command_->add_option("--gates", gates_, "your TOML gates file, merged onto the defaults and the shipped gates (docs/gates.md)");
  command_->add_flag("--no-default-gates-file", no_default_gates_file_, "do not apply datasets/data/gates.toml to the shipped sets");
  command_->add_option("--allow-missing", allow_missing_,
                       "SET or SET/QUANTITY the baseline (or a gates file) names but this run may lack (repeatable)");
  command_->add_option("--out", out_, "output folder (index.html, summary.json, summary.md, gates.junit.xml)")->required();
  command_->add_flag("--force", force_, "replace an existing, non-empty output folder");
  add_lock_timeout_option(*command_);
  command_->add_flag("--no-speed", no_speed_, "skip the speed-against-error timing");
  command_->add_flag("--no-uncertainty", no_uncertainty_, "skip u_input and u_num (the validation section then says they are unknown)");
}

int ReportCommand::run() const {
  reports::ReportRequest request;
  request.data_files = data_.empty() ? shipped_data_files() : data_;
  if (request.data_files.empty())
    throw OptionError("--data", "no data files given and none shipped in " + kDataDir.string());
  for (const std::string& f : request.data_files) require_readable("--data", f);

  if (sweep_) {
    require_readable("--sweep", *sweep_);
    request.sweep_file = *sweep_;
  } else if (fs::is_regular_file(kDataDir / kSweepName)) {
    request.sweep_file = (kDataDir / kSweepName).string();
  }
  // The shipped gates apply to the shipped sets whenever they are in the run (with or without
  // --data); the user's file adds to them.
  if (!no_default_gates_file_ && fs::is_regular_file(kDataDir / kGatesName)) {
    request.shipped_gates_file = (kDataDir / kGatesName).string();
    request.shipped_data_dir = kDataDir.string();
  }
  if (gates_) {
    require_readable("--gates", *gates_);
    request.gates_file = *gates_;
  }
  for (const std::string& entry : allow_missing_) {
    try {
      reports::check_allow_missing_entry(entry);
    } catch (const std::invalid_argument& e) {
      throw OptionError("--allow-missing", e.what());
    }
    request.allow_missing.entries.push_back(entry);
  }
  if (baseline_) {
    require_readable("--baseline", *baseline_);
    request.baseline_file = *baseline_;
  }
  if (coefficients_) {
    request.coefficients = read_coefficients_file(*coefficients_).coefficients;
    request.coefficients_label = *coefficients_;
  }
  request.generator = std::string("roughsphere ") + build_info::version();
  request.speed = !no_speed_;
  request.uncertainties = !no_uncertainty_;
  const ProgressLine progress;
  request.progress = [&progress](const std::string& s) { progress.show("report: " + s); };

  // Refuse an occupied output folder before the work, not after it.
  {
    std::string folder = out_;
    while (folder.size() > 1 && folder.back() == '/') folder.pop_back();
    datasets::TargetKind kind{};
    try {
      kind = datasets::check_output_target(folder);  // "", ".", "..", devices, FIFOs, loops
    } catch (const datasets::DataError& e) {
      throw OptionError("--out", e.what());
    }
    std::error_code ec;
    // A report is a folder: a file of that name (even an empty one) is never replaced, and
    // --force does not change that (it replaces only an earlier report's folder).
    if (kind == datasets::TargetKind::regular_file)
      throw OptionError("--out", "'" + out_ + "' is a file, not a folder; a report is written into a folder "
                                 "(index.html, summary.json, ...): give a folder name, or remove the file yourself");
    if (kind == datasets::TargetKind::directory && !fs::is_empty(folder, ec) && !force_)
      throw OptionError("--out", "'" + out_ + "' exists and is not empty; pass --force to replace it");
  }

  reports::Report report;
  try {
    report = reports::build_report(request);
    reports::write_report(report, out_, force_);
  } catch (const reports::ReportInputError& e) {
    progress.finish();
    throw OptionError("report", e.what());
  }
  progress.finish();
  // A misspelt --allow-missing would otherwise pass unnoticed: its note goes to stderr too.
  for (const std::string& note : report.data.notes)
    if (note.rfind("--allow-missing ", 0) == 0) std::cerr << "roughsphere: warning: " << note << "\n";

  std::size_t failed = 0;
  for (const reports::GateOutcome& g : report.data.gates) {
    if (g.passed) continue;
    ++failed;
    std::cout << "FAIL " << g.kind << " gate: " << reports::describe(g) << "\n";
  }
  std::cout << fmt::format("{} of {} gates passed; report: {}\n", report.data.gates.size() - failed,
                           report.data.gates.size(), (fs::absolute(out_) / "index.html").string());
  return failed ? exit_gate_failed : exit_ok;
}

}  // namespace roughsphere::cli
