#include "solve_batch_command.hpp"

#include <fstream>
#include <iostream>

#include "exit_codes.hpp"
#include "option_error.hpp"
#include "output_options.hpp"
#include "roughsphere/batch/run_batch.hpp"
#include "roughsphere/datasets/atomic_file.hpp"
#include "roughsphere/datasets/data_error.hpp"
#include "roughsphere/datasets/streamed_file.hpp"

namespace roughsphere::cli {

void SolveBatchOptions::register_on(CLI::App& solve) {
  solve
      .add_option_function<std::string>(
          "--batch",
          [this, &solve](const std::string& file) {
            input = file;
            // The table gives the contact: what solve requires of one contact it no longer does.
            for (const char* name : {"--sigma", "--F"}) solve.get_option(name)->required(false);
          },
          "solve every row of this CSV table (- for standard input); header: the flags with units, "
          "e.g. 'rho [mm], Eprime [GPa], sigma [um], F [N]', optional model, m, c1 [GPa], c2, ...")
      ->trigger_on_parse()
      ->type_name("FILE|-");
  solve.add_option("--out", out, "--batch: write the results to this file, .csv or .jsonl (default: CSV on standard output)");
  solve.add_option("--threads", threads, "--batch: worker threads (0: every core)")->capture_default_str();
  solve.add_flag("--strict", strict, "--batch: stop at the first bad row (exit 2)");
}

namespace {

/// The command line's values for every row, parsed once (a bad one is an error of its flag).
batch::RowInputs fixed_inputs(const ContactOptions& c, const FullModelCliOptions& f) {
  using batch::Input;
  const std::pair<Input, const std::optional<std::string>*> given[] = {
      {Input::rho, &c.rho},   {Input::rho1, &c.rho1}, {Input::rho2, &c.rho2}, {Input::Eprime, &c.Eprime},
      {Input::E1, &c.E1},     {Input::nu1, &c.nu1},   {Input::E2, &c.E2},     {Input::nu2, &c.nu2},
      {Input::sigma, &c.sigma}, {Input::m, &c.slope}, {Input::F, &c.load},    {Input::c1, &f.c1},
      {Input::c2, &f.c2},     {Input::Hmic, &f.Hmic}, {Input::mu, &f.mu},     {Input::eta, &f.eta},
      {Input::beta, &f.beta}, {Input::tolerance, &f.tolerance}};
  batch::RowInputs fixed;
  for (const auto& [input, text] : given)
    if (*text) {
      const std::string flag = "--" + std::string(batch::input_name(input));
      fixed[input] = parse_option(flag, **text, batch::input_dimension(input));
    }
  return fixed;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

int SolveBatchOptions::run(const CLI::App& solve, const ContactOptions& contact, const FullModelCliOptions& full,
                           const std::string& model, bool json) const {
  for (const char* flag : {"--profile", "--coefficients", "--nodes", "--radius-correlation", "--uncertainty",
                           "--samples", "--seed"})
    if (solve.count(flag)) throw OptionError(flag, "is not used with --batch (a table solves each row once, with defaults)");
  for (const CLI::Option* o : solve.get_options())
    if (o->get_name().rfind("--u-", 0) == 0 && o->count())
      throw OptionError(o->get_name(), "is not used with --batch (no uncertainty propagation per row)");
  if (threads < 0 || threads > 1024) throw OptionError("--threads", "must be in [0, 1024]");
  if (full.force && !out) throw OptionError("--force", "overwrites an existing --out file: give --out");

  batch::BatchSettings settings;
  settings.fixed = fixed_inputs(contact, full);
  if (solve.count("--model")) settings.fixed.model = model;
  settings.threads = threads;
  settings.strict = strict;
  settings.format = json ? batch::OutputFormat::jsonl : batch::OutputFormat::csv;
  if (out) {
    if (ends_with(*out, ".jsonl"))
      settings.format = batch::OutputFormat::jsonl;
    else if (ends_with(*out, ".csv"))
      settings.format = batch::OutputFormat::csv;
    else
      throw OptionError("--out", "'" + *out + "': name a .csv or a .jsonl file");
    if (json) throw OptionError("--json", "with --batch prints JSON lines on standard output; with --out, name a .jsonl file");
    check_output_early("--out", *out, full.force);
  }

  const std::string name = *input == "-" ? std::string("standard input") : *input;
  std::ifstream file;
  if (*input != "-") {
    // As every input file (input_file.hpp): a regular file, checked before opening (a FIFO with no
    // writer would block). Not capped by --max-file-size: the table is streamed, not held.
    std::error_code ec;
    const auto st = std::filesystem::status(*input, ec);
    if (!std::filesystem::exists(st)) throw datasets::DataError(name, 0, "no such file");
    if (st.type() != std::filesystem::file_type::regular)
      throw datasets::DataError(name, 0, st.type() == std::filesystem::file_type::directory
                                             ? "is a directory, not a CSV table"
                                             : "is not a regular file (a FIFO, device or socket): give a file, or - for standard input");
    file.open(*input, std::ios::binary);
    if (!file) throw datasets::DataError(name, 0, "cannot be read (missing or no permission)");
  }
  std::istream& in = *input == "-" ? std::cin : file;
  const auto bad_row = [&](std::size_t line, const std::string& message) {
    std::cerr << "roughsphere: " << name << ":" << line << ": " << message << '\n';
  };
  const auto run_into = [&](const std::function<void(std::string_view)>& write) {
    try {
      return batch::run_batch(in, settings, write, bad_row);
    } catch (const std::invalid_argument& e) {  // the header
      throw datasets::DataError(name, 1, std::string(e.what()).substr(std::string("line 1: ").size()));
    }
  };

  batch::BatchCounts counts;
  if (out) {
    const auto overwrite = full.force ? datasets::Overwrite::allow : datasets::Overwrite::refuse;
    struct Stopped {};  // --strict: leave no file behind
    try {
      datasets::write_atomically(*out, overwrite, [&](const std::filesystem::path& temporary) {
        datasets::StreamedFile f(temporary, *out);
        counts = run_into([&f](std::string_view bytes) { f.write(bytes); });
        f.close();
        if (counts.stopped) throw Stopped{};
      });
    } catch (const Stopped&) {
      std::cerr << "roughsphere: --strict: stopped at the first bad row; " << *out << " not written\n";
    }
  } else {
    counts = run_into([](std::string_view bytes) { std::cout.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); });
  }
  if (counts.bad_input > 0) return exit_bad_input;
  return counts.model_failed > 0 ? exit_model_failed : exit_ok;
}

}  // namespace roughsphere::cli
