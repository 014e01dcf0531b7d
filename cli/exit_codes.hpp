#pragma once
// The CLI's exit codes: part of the contract scripts and CI build on.
namespace roughsphere::cli {
enum ExitCode : int {
  exit_ok = 0,
  exit_gate_failed = 1,   ///< report: an accuracy gate failed
  exit_bad_input = 2,     ///< bad option, value, unit or file; message on stderr
  exit_model_failed = 3,  ///< the model could not produce a valid result; JSON still printed
  exit_internal_error = 4,  ///< a bug: an exception nothing else expected; message on stderr
};
}  // namespace roughsphere::cli
