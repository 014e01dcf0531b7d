#include "datasets_command.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

#include "datasets_summary.hpp"
#include "datasets_truth.hpp"
#include "exit_codes.hpp"
#include "option_error.hpp"
#include "output_options.hpp"
#include "roughsphere/datasets/atomic_file.hpp"
#include "roughsphere/datasets/write_lock.hpp"
#include "roughsphere/datasets/csv_export.hpp"
#include "roughsphere/datasets/data_error.hpp"
#include "roughsphere/datasets/shipped_data.hpp"
#include "roughsphere/datasets/generator.hpp"
#include "roughsphere/datasets/metadata.hpp"
#include "roughsphere/datasets/number_format.hpp"
#include "roughsphere/units/plausibility.hpp"
#include "roughsphere/datasets/store.hpp"
#include "roughsphere/datasets/sweep_table.hpp"
#include "roughsphere/model/invalid_input.hpp"
#include "roughsphere/build_info.hpp"


namespace roughsphere::cli {
namespace fs = std::filesystem;
using datasets::DataError;
using datasets::DataFile;
using datasets::DataSet;
using datasets::Overwrite;

std::string default_data_dir() { return datasets::shipped_data().data_dir.string(); }

namespace {

// The data-set files to read: the ones named, or every data-set file of the default folder
// (sweep tables there are skipped by their schema attribute).
std::vector<DataFile> load_files(const std::vector<std::string>& named) {
  std::vector<DataFile> files;
  if (!named.empty()) {
    for (const auto& f : named) files.push_back(datasets::read_data_file(f));
    return files;
  }
  const fs::path dir = default_data_dir();
  if (!fs::is_directory(dir))
    throw DataError(dir.string(), 0, "data folder does not exist (name files, or set ROUGHSPHERE_DATA_DIR)");
  std::vector<fs::path> paths;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".h5") paths.push_back(e.path());
  std::sort(paths.begin(), paths.end());
  for (const auto& p : paths) {
    try {
      files.push_back(datasets::read_data_file(p));
    } catch (const DataError& e) {
      // A sweep table shares the folder; anything else wrong with a file is an error.
      if (std::string(e.what()).find("is 'roughsphere-sweep'") == std::string::npos) throw;
    }
  }
  return files;
}

// Accepted values that are almost surely a unit slip: rho, sigma from the metadata, the largest
// load from the CSV (issue 12).
std::vector<std::string> plausibility_warnings(const DataSet& s, const std::string& meta_file,
                                               const std::string& csv_file) {
  using units::PlausibleQuantity;
  std::vector<std::string> out;
  auto check = [&](PlausibleQuantity q, double si, const std::string& who) {
    const std::string text = datasets::shortest_repr(si);
    if (auto w = units::implausible_value(q, si, who, text, text)) out.push_back(*w);
  };
  check(PlausibleQuantity::radius, s.rho_m, meta_file + ": set '" + s.name + "': rho =");
  check(PlausibleQuantity::roughness, s.sigma_m, meta_file + ": set '" + s.name + "': sigma =");
  auto modulus = [&](double Pa, const char* key) {
    if (auto w = units::implausible_modulus(Pa, meta_file + ": set '" + s.name + "': " + key + " =")) out.push_back(*w);
  };
  if (s.has_body_moduli() || !s.Eprime_Pa) modulus(s.E1_Pa, "E1"), modulus(s.E2_Pa, "E2");
  if (s.Eprime_Pa) modulus(*s.Eprime_Pa, "Eprime");
  double max_load = 0.0;
  for (double F : s.load_N) max_load = std::max(max_load, F);
  const auto& limit = units::plausibility_limit(PlausibleQuantity::load);
  if (max_load > limit.above_SI)
    out.push_back(csv_file + ": set '" + s.name + "': the largest load is " + datasets::shortest_repr(max_load) +
                  " N, above " + limit.limit_text + " (accepted, but likely a unit slip): check the load "
                  "column's unit (columns as written: " +
                  (s.import_provenance ? s.import_provenance->source_units : std::string("?")) + ")");
  return out;
}

Overwrite overwrite_if(bool force) { return force ? Overwrite::allow : Overwrite::refuse; }

}  // namespace

DatasetsCommand::DatasetsCommand(CLI::App& app) {
  command_ = app.add_subcommand("datasets", "the data-set store: import, export, list, show, validate, generate");
  command_->require_subcommand(1);

  import_ = command_->add_subcommand("import", "import points (CSV or WebPlotDigitizer CSV) + TOML metadata into an HDF5 file");
  import_->add_option("--csv", csv_files_, "points: CSV with header 'load [N], contact_radius [mm], ...', or a "
                                           "WebPlotDigitizer export (metadata has [webplotdigitizer]); repeatable")
      ->required();
  import_->add_option("--meta", meta_files_, "TOML metadata, one per --csv, in the same order")->required();
  import_->add_option("--out", out_file_, "HDF5 file to write")->required();
  import_->add_flag("--append", append_, "add the sets to an existing file (names must be new)");
  import_->add_flag("--force", force_, "replace an existing file");
  add_lock_timeout_option(*import_);

  export_ = command_->add_subcommand("export", "export one set's points to CSV (SI units, exact numbers)");
  export_->add_option("files", files_, "HDF5 data-set files to search (default: the data folder)");
  export_->add_option("--set", set_name_, "set name (may be omitted when the files hold one set)");
  export_->add_option("--csv", export_csv_, "CSV to write, or - for standard output")->required();
  export_->add_option("--meta", export_meta_, "also write the set's attributes as TOML metadata (- for standard output)");
  export_->add_flag("--force", force_, "replace existing files");
  add_lock_timeout_option(*export_);

  list_ = command_->add_subcommand("list", "every set with source, synthetic flag, point count, alpha and tau range");
  list_->add_option("files", files_, "HDF5 data-set files (default: every .h5 in the data folder)");
  list_->add_flag("--json", json_, "print one JSON object");

  show_ = command_->add_subcommand("show", "one set: attributes and points with alpha and tau");
  show_->add_option("files", files_, "HDF5 data-set files to search (default: the data folder)");
  show_->add_option("--set", set_name_, "set name (may be omitted when the files hold one set)");
  show_->add_flag("--json", json_, "print one JSON object");

  validate_ = command_->add_subcommand("validate", "check data-set files and sweep tables against their schema (exit 2 on the first bad file)");
  validate_->add_option("files", files_, "HDF5 data-set files (default: the data folder)");

  generate_ = command_->add_subcommand("generate", "generate the synthetic measurement-style sets (seeded, reproducible)");
  generate_->add_option("--out", out_dir_, "folder to write synthetic-<truth>.h5 files into")->required();
  seed_ = datasets::default_master_seed;
  generate_->add_option("--seed", seed_, "master seed")->capture_default_str();
  generate_->add_option("--truth", truth_, "use this truth model for every family (e.g. compact, for a test run)");
  generate_->add_flag("--force", force_, "replace existing files");
  add_lock_timeout_option(*generate_);
}

int DatasetsCommand::run() const {
  try {
    if (import_->parsed()) return run_import();
    if (export_->parsed()) return run_export();
    if (list_->parsed()) return run_list();
    if (show_->parsed()) return run_show();
    if (validate_->parsed()) return run_validate();
    if (generate_->parsed()) return run_generate();
  } catch (const DataError& e) {
    std::cerr << "roughsphere datasets: " << e.what() << '\n';
    return exit_bad_input;
  } catch (const OptionError& e) {
    std::cerr << "roughsphere datasets: " << e.what() << '\n';
    return exit_bad_input;
  } catch (const InvalidInput& e) {
    std::cerr << "roughsphere datasets: " << e.what() << '\n';
    return exit_bad_input;
  }
  return exit_bad_input;
}

int DatasetsCommand::run_import() const {
  if (csv_files_.size() != meta_files_.size())
    throw OptionError("--meta", "give one --meta per --csv (" + std::to_string(csv_files_.size()) +
                                    " --csv, " + std::to_string(meta_files_.size()) + " --meta)");
  if (append_ && force_) throw OptionError("--append", "cannot be combined with --force");
  check_output_early("--out", out_file_, /*force=*/true);  // kind and folder; "exists" below
  // The new sets are read and checked first: a bad input leaves nothing, not even a lock file.
  std::vector<DataSet> added;
  struct Where {
    std::string file;
    std::size_t line;
  };
  std::map<std::string, Where> defined;  // new set name -> its metadata file and line
  for (std::size_t i = 0; i < csv_files_.size(); ++i) {
    const datasets::ImportMetadata meta = datasets::read_metadata_toml(meta_files_[i]);
    auto define = [&](const std::string& name, const std::string& from) {
      if (const auto it = defined.find(name); it != defined.end())
        throw DataError(meta.file, meta.name_line,
                        "duplicate set name '" + name + "'" + from + ": already in " + it->second.file + ":" +
                            std::to_string(it->second.line));
      defined[name] = Where{meta.file, meta.name_line};
    };
    define(meta.set.name, "");
    for (DataSet& s : datasets::import_data_sets(
             csv_files_[i], meta,
             {build_info::version(), build_info::git_commit(), datasets::utc_now_iso8601()})) {
      // A wide WebPlotDigitizer export gives several sets; their names must be new, too.
      if (s.name != meta.set.name) define(s.name, " (from " + csv_files_[i] + ")");
      for (const std::string& w : plausibility_warnings(s, meta.file, csv_files_[i]))
        std::cerr << "roughsphere datasets: warning: " << w << '\n';
      added.push_back(std::move(s));
    }
  }
  // The read of --append and the write are one step under the file's lock: two appenders at once
  // each wait for the other, and each adds its sets to what the other wrote.
  const datasets::WriteLock lock(out_file_);
  std::vector<DataSet> sets;
  const bool appending = append_ && datasets::check_output_target(out_file_) == datasets::TargetKind::regular_file;
  if (appending)
    for (DataSet& s : datasets::read_data_file(out_file_).sets) {
      if (const auto it = defined.find(s.name); it != defined.end())
        throw DataError(it->second.file, it->second.line, "duplicate set name '" + s.name + "': already in " + out_file_);
      sets.push_back(std::move(s));
    }
  else if (fs::exists(out_file_) && !force_)
    throw DataError(out_file_, 0, "file exists; not overwritten (pass --force to replace it, or --append)");
  const std::size_t kept = sets.size();  // the sets of the file appended to
  for (DataSet& s : added) sets.push_back(std::move(s));
  datasets::write_data_file(out_file_, sets, appending || force_ ? Overwrite::allow : Overwrite::refuse);
  std::cout << "wrote " << out_file_ << ": " << sets.size() << " set(s), " << (sets.size() - kept)
            << " imported\n";
  return exit_ok;
}

void DatasetsCommand::refuse_old_form(const char* verb) const {
  // The old form `show NAME FILE`: a first argument that is no file but could be a set name.
  if (set_name_.empty() && !files_.empty() && !fs::exists(files_.front()) &&
      datasets::is_valid_set_name(files_.front()) && fs::path(files_.front()).extension() != ".h5")
    throw OptionError("--set", "'" + files_.front() + "' is not a file; name the set with --set: "
                               "roughsphere datasets " + verb + " [FILE...] --set " + files_.front());
}

DatasetsCommand::Found DatasetsCommand::find_set(const std::vector<DataFile>& files) const {
  std::vector<Found> all;
  for (const DataFile& f : files)
    for (const DataSet& s : f.sets)
      if (set_name_.empty() || s.name == set_name_) all.push_back({&s, f.path});
  const std::string where = files_.empty() ? default_data_dir() : files_.front();
  if (set_name_.empty()) {
    if (all.size() == 1) return all.front();
    std::string names;
    for (const auto& x : all) names += (names.empty() ? "" : ", ") + x.set->name;
    throw OptionError("--set", "the files hold " + std::to_string(all.size()) +
                                   " sets; name one with --set NAME" +
                                   (names.empty() ? std::string() : " (one of: " + names + ")"));
  }
  if (all.empty())
    throw DataError(where, 0, "no set named '" + set_name_ + "'" +
                                  (files_.size() > 1 ? " in the files given" : ""));
  return all.front();  // files are read in order; the first file holding the name wins
}

int DatasetsCommand::run_export() const {
  refuse_old_form("export");
  const std::vector<DataFile> files = load_files(files_);
  const Found found = find_set(files);
  const DataSet* s = found.set;
  const std::string& export_file_ = found.file;
  // The file as the user named it; a shipped one by its name alone, not by the absolute path of
  // this installation's (or build tree's) data folder, which means nothing on another machine.
  const std::string from =
      files_.empty() ? fs::path(export_file_).filename().string() + " (shipped data)" : export_file_;
  const std::string comment = "set '" + s->name + "' exported from " + from + " by roughsphere " +
                              build_info::version() + " (values in SI)";
  const std::string csv = datasets::to_points_csv(*s, comment);
  const bool csv_to_stdout = export_csv_ == "-", meta_to_stdout = export_meta_ == "-";
  if (csv_to_stdout && meta_to_stdout)
    throw OptionError("--meta", "'-' (standard output) is already taken by --csv -; give --meta a file");
  // Both targets are checked before either is written: a refusal leaves no half of the export.
  std::vector<std::string> targets;
  if (!csv_to_stdout) targets.push_back(export_csv_);
  if (!export_meta_.empty() && !meta_to_stdout) targets.push_back(export_meta_);
  if (!csv_to_stdout) check_output_early("--csv", export_csv_, force_);
  if (!export_meta_.empty() && !meta_to_stdout) check_output_early("--meta", export_meta_, force_);
  if (targets.size() == 2) {
    std::error_code ec0, ec1, ec2;
    const fs::path a = fs::weakly_canonical(targets[0], ec0), b = fs::weakly_canonical(targets[1], ec1);
    const bool same = (!ec0 && !ec1 && a == b) || fs::equivalent(targets[0], targets[1], ec2);
    if (same) throw OptionError("--meta", "'" + export_meta_ + "' is also the --csv file; give two different files");
  }
  const std::string meta = export_meta_.empty() ? std::string() : datasets::to_metadata_toml(*s);
  if (csv_to_stdout) std::cout << csv;
  if (meta_to_stdout) std::cout << meta;
  // With two files, both locks are held and both kinds checked before the first is written.
  std::vector<std::unique_ptr<datasets::WriteLock>> locks;
  for (const std::string& target : targets) locks.push_back(std::make_unique<datasets::WriteLock>(target));
  for (const std::string& target : targets)
    if (!force_ && datasets::check_output_target(target) != datasets::TargetKind::missing)
      throw DataError(target, 0, "file exists; not overwritten (pass --force to replace it)");
  if (!csv_to_stdout) datasets::write_text_file(export_csv_, csv, overwrite_if(force_));
  if (!export_meta_.empty() && !meta_to_stdout)
    datasets::write_text_file(export_meta_, meta, overwrite_if(force_));
  return exit_ok;
}

int DatasetsCommand::run_list() const {
  const std::vector<DataFile> files = load_files(files_);
  if (json_) {
    nlohmann::json j{{"files", nlohmann::json::array()}};
    for (const auto& f : files) {
      nlohmann::json sets = nlohmann::json::array();
      for (const auto& s : f.sets) sets.push_back(set_summary_json(s));
      j["files"].push_back({{"path", f.path}, {"sets", std::move(sets)}});
    }
    std::cout << j.dump(2) << '\n';
    return exit_ok;
  }
  for (const auto& f : files) {
    std::cout << f.path << " (" << f.sets.size() << " set" << (f.sets.size() == 1 ? "" : "s") << ")\n";
    for (const auto& s : f.sets) std::cout << set_summary_line(s);
  }
  if (files.empty()) std::cout << "no data-set files\n";
  return exit_ok;
}

int DatasetsCommand::run_show() const {
  refuse_old_form("show");
  const std::vector<DataFile> files = load_files(files_);
  const Found found = find_set(files);
  if (json_)
    std::cout << set_details_json(*found.set, found.file).dump(2) << '\n';
  else
    std::cout << set_details_text(*found.set, found.file);
  return exit_ok;
}

int DatasetsCommand::run_validate() const {
  std::vector<std::string> paths = files_;
  if (paths.empty()) {
    const fs::path dir = default_data_dir();
    if (!fs::is_directory(dir))
      throw DataError(dir.string(), 0, "data folder does not exist (name files, or set ROUGHSPHERE_DATA_DIR)");
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file() && e.path().extension() == ".h5") paths.push_back(e.path().string());
    std::sort(paths.begin(), paths.end());
  }
  std::size_t sets = 0;
  for (const auto& path : paths) {
    try {
      const DataFile f = datasets::read_data_file(path);
      for (const auto& s : f.sets) point_groups(s);  // the model accepts every point, too
      sets += f.sets.size();
      std::cout << "ok " << path << " (" << f.sets.size() << " data sets)\n";
    } catch (const DataError& e) {
      if (std::string(e.what()).find("is 'roughsphere-sweep'") == std::string::npos) throw;
      const datasets::SweepTable t = datasets::read_sweep_table(path);
      std::cout << "ok " << path << " (sweep table, " << t.rows() << " rows, " << t.columns.size()
                << " columns)\n";
    }
  }
  std::cout << paths.size() << " file(s) valid, " << sets << " data set(s)\n";
  return exit_ok;
}

int DatasetsCommand::run_generate() const {
  if (!fs::is_directory(out_dir_)) throw OptionError("--out", "'" + out_dir_ + "' is not a folder");
  datasets::GeneratorOptions options;
  options.master_seed = seed_;
  options.program_version = build_info::version();
  options.truths = datasets_truth_models();
  if (!truth_.empty()) {
    if (!options.truths.count(truth_)) {
      std::string names;
      for (const auto& [n, m] : options.truths) names += (names.empty() ? "" : ", ") + n;
      throw OptionError("--truth", "unknown truth model '" + truth_ + "' (available: " + names + ")");
    }
    options.truth_override = truth_;
  }
  const auto files = datasets::generate_synthetic_sets(datasets::shipped_families(), options);
  // Refuse before writing anything, so that a run never leaves some files new and some old.
  if (!force_)
    for (const auto& [name, sets] : files)
      if (fs::exists(fs::path(out_dir_) / name))
        throw DataError((fs::path(out_dir_) / name).string(), 0,
                        "file exists; not overwritten (pass --force to replace it)");
  for (const auto& [name, sets] : files) {
    const fs::path path = fs::path(out_dir_) / name;
    datasets::write_data_file(path, sets, overwrite_if(force_));
    std::size_t points = 0;
    for (const auto& s : sets) points += s.size();
    std::cout << "wrote " << path.string() << ": " << sets.size() << " sets, " << points << " points\n";
  }
  return exit_ok;
}

}  // namespace roughsphere::cli
