#include "cli/backends.h"

#include <cstdio>
#include <set>
#include <stdexcept>

#include "bullet/bullet_engine.h"
#include "dem/dem_engine.h"

namespace shearbox::cli {

std::vector<std::string> backend_names() { return {"dem", "bullet", "liggghts"}; }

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
