#include "cli/backends.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cstdio>
#include <set>
#include <stdexcept>

#include "bullet/bullet_engine.h"
#include "dem/dem_engine.h"

namespace shearbox::cli {

std::vector<std::string> backend_names() { return {"dem", "bullet", "liggghts"}; }

CLI::Option* add_backends_option(CLI::App& command, std::vector<std::string>& backends, const std::string& description) {
  const CLI::Validator known(
      [](std::string& name) {
        const std::vector<std::string> names = backend_names();
        if (std::find(names.begin(), names.end(), name) != names.end()) return std::string();
        return fmt::format("unknown backend '{}' (known: {})", name, fmt::join(names, ", "));
      },
      "BACKEND");
  return command.add_option("--backends", backends, description)->delimiter(',')->check(known)->capture_default_str();
}

void check_distinct_backends(const std::vector<std::string>& backends) {
  for (std::size_t i = 0; i < backends.size(); ++i)
    if (std::find(backends.begin(), backends.begin() + static_cast<std::ptrdiff_t>(i), backends[i]) !=
        backends.begin() + static_cast<std::ptrdiff_t>(i))
      throw std::invalid_argument(fmt::format("--backends: '{}' is given twice", backends[i]));
}

std::unique_ptr<protocol::Engine> make_engine(const std::string& backend, const protocol::WorldDefinition& world,
                                              const scene::SceneSpec& scene, int threads) {
  if (backend == "dem") {
    scene::DemNumerics numerics = scene.numerics.dem;
    if (threads > 0) numerics.threads = threads;
    return std::make_unique<dem::DemEngine>(world, numerics);
  }
  // Bullet runs one thread: `threads` does not apply.
  if (backend == "bullet") {
    auto engine = std::make_unique<bullet::BulletEngine>(world, scene.numerics.bullet);
    // Soft contacts that the step cannot resolve, once per process (the elementary cases build many engines).
    static std::set<std::string> printed;
    for (const bullet::SoftContactCheck& check : engine->soft_contact_checks())
      if (const std::string warning = bullet::soft_contact_warning(check, scene.numerics.bullet.time_step);
          printed.insert(warning).second)
        std::fprintf(stderr, "%s\n", warning.c_str());
    return engine;
  }
  if (backend == kLiggghtsBackend)
    throw std::invalid_argument("--backend liggghts: LIGGGHTS runs as a separate process (`shearbox run`), not as an "
                                "in-process engine");
  throw std::invalid_argument("--backend: unknown backend '" + backend + "'");
}

}  // namespace shearbox::cli
