#include "scene_command.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <iostream>

#include "exit_codes.hpp"
#include "option_error.hpp"
#include "progress.hpp"
#include "roughsphere/datasets/atomic_file.hpp"
#include "roughsphere/datasets/data_error.hpp"
#include "roughsphere/datasets/shipped_data.hpp"
#include "roughsphere/datasets/sweep_table.hpp"
#include "roughsphere/scenes/answers_output.hpp"
#include "roughsphere/scenes/error_envelope.hpp"
#include "roughsphere/scenes/materials.hpp"
#include "roughsphere/scenes/run_scene.hpp"
#include "roughsphere/scenes/scene.hpp"
#include "roughsphere/scenes/scene_error.hpp"
#include "output_options.hpp"
#include "roughsphere/scenes/shipped_files.hpp"

namespace roughsphere::cli {

namespace {

std::string extension_of(const std::string& path) { return std::filesystem::path(path).extension().string(); }

}  // namespace

SceneCommand::SceneCommand(CLI::App& app) {
  command_ = app.add_subcommand("scene", "describe contacts in a TOML scene; get each answer from the cheapest model that meets its tolerance");
  command_->require_subcommand(1);
  materials_ = std::string(scenes::shipped_scenes_dir()) + "/materials.toml";
  envelope_file_ = std::string(scenes::shipped_scenes_dir()) + "/envelope.json";
  sweep_file_ = (datasets::shipped_data().data_dir / "full-model-sweep.h5").string();

  run_ = command_->add_subcommand("run", "answer every contact and load of a scene file");
  add_lock_timeout_option(*run_);
  run_->add_option("file", scene_file_, "scene file (TOML)")->required();
  run_->add_option("--out", out_, "write the answers to FILE.json or FILE.csv (refused if it exists, unless --force); default: JSON on stdout");
  run_->add_option("--model", model_, "use this model everywhere instead of choosing: hertz | compact | extended | full")
      ->check(CLI::IsMember({"hertz", "compact", "extended", "full"}));
  run_->add_option("--materials", materials_, "materials table (TOML)")->capture_default_str();
  run_->add_option("--envelope", envelope_file_, "envelope data (from 'roughsphere scene envelope')")->capture_default_str();
  run_->add_option("--threads", threads_, "worker threads (0: every core)")->capture_default_str();
  run_->add_flag("--force", force_, "overwrite an existing --out file");

  envelope_ = command_->add_subcommand("envelope", "measure Hertz, the compact and the extended model against a full-model sweep (the data model selection uses)");
  envelope_->add_option("--sweep", sweep_file_, "full-model sweep (HDF5, from 'roughsphere sweep')")->capture_default_str();
  envelope_->add_option("--out", envelope_out_, "JSON file to write (refused if it exists, unless --force)")->required();
  envelope_->add_flag("--force", envelope_force_, "overwrite an existing --out file");
  add_lock_timeout_option(*envelope_);
}

int SceneCommand::run() const {
  try {
    return run_->parsed() ? run_scene_file() : write_envelope();
  } catch (const scenes::SceneError& e) {
    std::cerr << "roughsphere: " << e.what() << '\n';
    return exit_bad_input;
  }
}

int SceneCommand::run_scene_file() const {
  if (threads_ < 0 || threads_ > 1024) throw OptionError("--threads", "must be in [0, 1024]");
  const bool to_csv = out_ && extension_of(*out_) == ".csv";
  if (out_) {
    if (!to_csv && extension_of(*out_) != ".json")
      throw OptionError("--out", "'" + *out_ + "': the name must end in .json or .csv");
    check_output_early("--out", *out_, force_);
  }
  // Everything is read and checked before any model runs.
  const scenes::MaterialTable materials = scenes::read_material_table(materials_);
  const scenes::Scene scene = scenes::read_scene(scene_file_, materials);
  scenes::ErrorEnvelope envelope;
  try {
    envelope = scenes::read_envelope(envelope_file_);
  } catch (const std::runtime_error& e) {
    throw OptionError("--envelope", e.what());
  }
  scenes::RunOptions options;
  options.threads = threads_;
  if (model_)
    options.forced = scenes::model_from_name(*model_);
  if (options.forced) scenes::check_forced_model(scene, *options.forced);
  if (to_csv)
    for (std::size_t i = 0; i < scene.contacts.size(); ++i)
      if (scene.contacts[i].outputs.has(scenes::Output::pressure_profile) ||
          scene.contacts[i].outputs.has(scenes::Output::bulk_deformation_profile))
        throw scenes::SceneError(scene.file, scene.contacts[i].line, "contact[" + std::to_string(i) + "].outputs",
                                 "profiles cannot be written to CSV; use --out FILE.json");

  const ProgressLine progress;
  options.progress = [&progress](std::size_t done, std::size_t total) {
    if (done % 16 == 0 || done == total) progress.show(fmt::format("scene: {} of {} cases", done, total));
  };
  const std::vector<scenes::CaseAnswer> answers = scenes::run_scene(scene, envelope, options);
  progress.finish();

  std::string text;
  if (to_csv) {
    text = scenes::answers_to_csv(answers);
  } else {
    text = scenes::answers_to_json(scene, answers, envelope_file_).dump(2) + "\n";
  }
  if (out_) {
    try {
      datasets::write_text_file(*out_, text, force_ ? datasets::Overwrite::allow : datasets::Overwrite::refuse);
    } catch (const datasets::DataError& e) {
      throw OptionError("--out", e.what());
    }
  } else {
    std::cout << text;
  }
  bool all_usable = true;
  for (const auto& a : answers) all_usable = all_usable && a.report.usable();
  if (!all_usable) std::cerr << "roughsphere: some cases have no valid answer (see their status and message)\n";
  return all_usable ? exit_ok : exit_model_failed;
}

int SceneCommand::write_envelope() const {
  check_output_early("--out", envelope_out_, envelope_force_);
  datasets::SweepTable sweep;
  try {
    sweep = datasets::read_sweep_table(sweep_file_);
  } catch (const datasets::DataError& e) {
    throw OptionError("--sweep", e.what());
  }
  const std::string source = std::filesystem::path(sweep_file_).filename().string() + " (" + sweep.generator + " " + sweep.version + ")";
  const scenes::ErrorEnvelope envelope = scenes::envelope_from_sweep(sweep, source);
  try {
    datasets::write_text_file(envelope_out_, scenes::envelope_to_json(envelope),
                              envelope_force_ ? datasets::Overwrite::allow : datasets::Overwrite::refuse);
  } catch (const datasets::DataError& e) {
    throw OptionError("--out", e.what());
  }
  std::size_t hertz = 0, compact = 0, extended = 0;
  for (const auto& r : envelope.rows) {
    hertz += std::isfinite(r.hertz_error[0]) ? 1 : 0;
    compact += std::isfinite(r.compact_error[0]) ? 1 : 0;
    extended += std::isfinite(r.extended_error[0]) ? 1 : 0;
  }
  std::cout << fmt::format(
      "scene envelope: {} sweep cases ({} with a Hertz measurement, {} with a compact one, {} with an extended one) -> {}\n",
      envelope.rows.size(), hertz, compact, extended, envelope_out_);
  return exit_ok;
}

}  // namespace roughsphere::cli
