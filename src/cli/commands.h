// The subcommands of `shearbox`. Each adds itself to the app and sets a callback; a callback
// returns by throwing (SceneError -> exit 2, NumericalFailure -> exit 3) or by setting the
// exit code through `exit_code`.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "study/exit_codes.h"

namespace shearbox::cli {

// Exit codes (README "Exit codes").
using study::kExitBadInput;
using study::kExitInternalError;
using study::kExitNumericalFailure;
using study::kExitOk;

// Adds `--set POINTER=VALUE` (repeatable) to a subcommand (study::scene_overrides reads them).
void add_override_option(CLI::App& command, std::vector<std::string>& overrides);

void add_check_command(CLI::App& app, int& exit_code);
void add_clump_command(CLI::App& app, int& exit_code);
void add_run_command(CLI::App& app, int& exit_code);
void add_sweep_command(CLI::App& app, int& exit_code);
void add_compare_command(CLI::App& app, int& exit_code);
void add_tradeoff_command(CLI::App& app, int& exit_code);
void add_stress_command(CLI::App& app, int& exit_code);

}  // namespace shearbox::cli
