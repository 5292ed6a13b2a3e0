#include "cli/commands.h"

namespace shearbox::cli {

void add_override_option(CLI::App& command, std::vector<std::string>& overrides) {
  command.add_option("--set", overrides,
                     "Override a scene value before validation: /json/pointer=value (value parsed as "
                     "JSON, else taken as a string); repeatable");
}

std::vector<scene::Override> to_overrides(const std::vector<std::string>& texts) {
  std::vector<scene::Override> overrides;
  overrides.reserve(texts.size());
  for (const auto& text : texts) overrides.push_back(scene::parse_override(text));
  return overrides;
}

}  // namespace shearbox::cli
