// Each `depbench` subcommand lives in its own apps/cmd_*.cpp and registers itself here.
#pragma once

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

namespace depbench::apps {

/// Exit codes shared by every command.
inline constexpr int kExitOk = 0;
inline constexpr int kExitRegression = 1;  // `check`: a group regressed
inline constexpr int kExitBadInput = 2;    // bad file, flag or value: one line on stderr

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

/// Prints "depbench: <message>" to stderr and returns kExitBadInput.
int BadInput(const std::string& message);

}  // namespace depbench::apps
