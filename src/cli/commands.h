// The subcommands of `shearbox`. Each adds itself to the app and sets a callback; a callback
// returns by throwing (SceneError -> exit 2, NumericalFailure -> exit 3) or by setting the
// exit code through `exit_code`.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "scene/scene_parser.h"

namespace shearbox::cli {

// Exit codes (README "Exit codes").
inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitNumericalFailure = 3;
// An exception no command expected (out of memory, a logic error): a bug, not bad input (70 is
// EX_SOFTWARE of sysexits.h).
inline constexpr int kExitInternalError = 70;

// Adds `--set POINTER=VALUE` (repeatable) to a subcommand.
void add_override_option(CLI::App& command, std::vector<std::string>& overrides);
std::vector<scene::Override> to_overrides(const std::vector<std::string>& texts);

void add_check_command(CLI::App& app, int& exit_code);
void add_clump_command(CLI::App& app, int& exit_code);
void add_run_command(CLI::App& app, int& exit_code);
void add_sweep_command(CLI::App& app, int& exit_code);
void add_compare_command(CLI::App& app, int& exit_code);
void add_tradeoff_command(CLI::App& app, int& exit_code);
void add_stress_command(CLI::App& app, int& exit_code);

}  // namespace shearbox::cli
