// Each `depbench` subcommand lives in its own apps/cmd_*.cpp and registers itself here.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "suites/runner.h"

#include <CLI/CLI.hpp>

namespace depbench::apps {

/// `depbench --version`.
inline constexpr const char* kVersion = "depbench 0.1.0";

/// Exit codes shared by every command.
inline constexpr int kExitOk = 0;
inline constexpr int kExitRegression = 1;  // `check`: a group regressed
inline constexpr int kExitBadInput = 2;    // bad file, flag or value: one line on stderr
inline constexpr int kExitIoFailure = 3;   // a file could not be written (disk full, permissions)

/// Adds a subcommand to `app`; its callback stores the exit code in `*exit_code`.
using CommandSetup = void (*)(CLI::App& app, int* exit_code);

void AddRunCommand(CLI::App& app, int* exit_code);
void AddListPlannersCommand(CLI::App& app, int* exit_code);
void AddValidateCommand(CLI::App& app, int* exit_code);
void AddRenderCommand(CLI::App& app, int* exit_code);
void AddSuiteCommand(CLI::App& app, int* exit_code);
void AddCheckCommand(CLI::App& app, int* exit_code);
void AddGenerateCommand(CLI::App& app, int* exit_code);
void AddBenchCommand(CLI::App& app, int* exit_code);

void AddMergeCommand(CLI::App& app, int* exit_code);

/// What `suite` writes after its runs and `merge` after its copies, from the runs on disk in
/// `out`: summary.json, .md, .csv, the pictures (unless `no_png`), report.html, and the table
/// on stdout, the pictures drawn on `threads` threads. `keep` is the --keep the runs were made
/// with (kNone: no trial-0 folders, so no comparison pictures). kExitOk, or kExitIoFailure with
/// the message on stderr.
int WriteSuiteOutputs(const std::string& out, const std::string& suite_name, bool no_png,
                      int threads, suites::KeepRuns keep);

/// Prints "depbench: <message>" to stderr (control characters escaped: one line) and
/// returns kExitBadInput.
int BadInput(const std::string& message);

/// Prints "depbench: <message>" to stderr and returns kExitIoFailure: a result could not be
/// written (disk full, permissions).
int IoFailure(const std::string& message);

/// A CLI11 option parsed by our strict rules instead of CLI11's (which wraps "-1" to
/// 2^64 - 1, saturates out-of-range seeds and accepts "nan"): the value is checked when the
/// command runs, so the message names the flag.
struct SeedOption {
  std::string text;  // as given; empty when absent
  /// False with "--seed: must be a whole number in [0, 18446744073709551615], got '-1'".
  bool Parse(const std::string& flag, std::uint64_t* out, std::string* error) const;
};

/// A finite number in [lo, hi] from a flag's text ("--log-rate: must be a number in
/// [0.1, 1000] Hz, got 'nan'").
bool ParseNumberFlag(const std::string& flag, const std::string& text, double lo, double hi,
                     const std::string& unit, double* out, std::string* error);

}  // namespace depbench::apps
