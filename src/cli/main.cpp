// shearbox: the command. Thin: parses arguments and hands over to the library.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>

#include "cli/commands.h"
#include "core/engine.h"
#include "report/build_provenance.h"
#include "scene/scene_error.h"

int main(int argc, char** argv) {
  CLI::App app{"shearbox: DEM simulator of the direct shear test for clumped granular material"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(SHEARBOX_VERSION " (") + shearbox::report::build_git_commit() + ")");
  int exit_code = shearbox::cli::kExitOk;
  shearbox::cli::add_check_command(app, exit_code);
  shearbox::cli::add_clump_command(app, exit_code);
  shearbox::cli::add_run_command(app, exit_code);
  shearbox::cli::add_sweep_command(app, exit_code);
  shearbox::cli::add_compare_command(app, exit_code);
  shearbox::cli::add_tradeoff_command(app, exit_code);
  shearbox::cli::add_stress_command(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? 0 : shearbox::cli::kExitBadInput;
  } catch (const shearbox::scene::SceneError& error) {
    for (const auto& issue : error.issues()) std::fprintf(stderr, "error: %s\n", issue.text().c_str());
    return shearbox::cli::kExitBadInput;
  } catch (const shearbox::protocol::NumericalFailure& error) {
    std::fprintf(stderr, "error: %s\n", error.what());
    return shearbox::cli::kExitNumericalFailure;
  } catch (const std::invalid_argument& error) {  // a refused option, folder or file
    std::fprintf(stderr, "error: %s\n", error.what());
    return shearbox::cli::kExitBadInput;
  } catch (const std::runtime_error& error) {  // a file that cannot be read or written (disk full)
    std::fprintf(stderr, "error: %s\n", error.what());
    return shearbox::cli::kExitBadInput;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "internal error: %s (a bug in shearbox, not in the input)\n", error.what());
    return shearbox::cli::kExitInternalError;
  } catch (...) {
    std::fprintf(stderr, "internal error: an unknown exception (a bug in shearbox, not in the input)\n");
    return shearbox::cli::kExitInternalError;
  }
  return exit_code;
}
