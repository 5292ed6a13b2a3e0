#include "cli/commands.h"

namespace shearbox::cli {

void add_override_option(CLI::App& command, std::vector<std::string>& overrides) {
  command.add_option("--set", overrides,
                     "Override a scene value before validation: /json/pointer=value (value parsed as "
                     "JSON, else taken as a string); repeatable");
}

}  // namespace shearbox::cli
