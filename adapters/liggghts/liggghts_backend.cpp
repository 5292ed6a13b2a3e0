#include "liggghts/liggghts_backend.h"

#include <cstdio>
#include <stdexcept>

#include "core/time_step.h"
#include "liggghts/liggghts_deck.h"
#include "liggghts/liggghts_results.h"
#include "protocol/direct_shear_setup.h"
#include "report/run_summary.h"

namespace shearbox::liggghts {

double liggghts_time_step(const scene::SceneSpec& scene, const protocol::WorldDefinition& world) {
  const scene::DemNumerics& numerics = scene.numerics.dem;
  const core::ContactTable contacts(world.materials, world.interactions, numerics.contact_law);
  return core::chosen_time_step(numerics, core::critical_time_step(world, contacts, numerics.reference_overlap).limit);
}

void check_liggghts_request(const scene::SceneSpec& scene, const RequestedFeatures& features, const LaunchOptions& launch) {
  const auto refuse = [](const std::string& what) { throw std::invalid_argument(what); };
  if (features.save_state || features.from_state)
    refuse("--save-state/--from-state: the liggghts backend cannot write or read shearbox packing states (LIGGGHTS "
           "makes and keeps its own packing)");
  if (features.resume || features.checkpoints)
    refuse("--resume/--checkpoint-every: the liggghts backend has no checkpoints (LIGGGHTS-PUBLIC cannot restart "
           "multisphere bodies)");
  if (features.vtk) refuse("--vtk: the liggghts backend writes no VTK series (use LIGGGHTS's own dumps)");
  if (launch.ranks < 1) refuse("--ranks: must be >= 1");
  if (scene.protocol.type != scene::ProtocolType::direct_shear)
    refuse("/protocol/type: the liggghts backend runs only direct_shear");
  if (scene.protocol.packing != scene::PackingMethod::pour)
    refuse("/protocol/packing: the liggghts backend needs \"pour\" (LIGGGHTS cannot grow multisphere clumps); pass "
           "--set /protocol/packing=pour");
  if (scene.protocol.normal_control != scene::NormalControl::constant_load)
    refuse("/protocol/normal_control: the liggghts backend holds a constant load only (its plate is LIGGGHTS's force "
           "servo)");
  if (scene.numerics.dem.contact_law != scene::ContactLaw::hertz_mindlin)
    refuse("/numerics/dem/contact_law: the liggghts backend has only hertz_mindlin (LIGGGHTS's hertz model; the "
           "linear law calibrated on it has no LIGGGHTS equivalent)");
  if (scene.particles.size() != 1)
    refuse("/particles: the liggghts backend takes exactly one population (one particle distribution)");
  if (!scene.particles.front().count)
    refuse("/particles/0/total_mass: the liggghts backend needs a count (fix insert/pack inserts a number of clumps)");
  if (!scene.bodies.empty()) refuse("/bodies: the liggghts backend takes no explicit bodies");
  if (!scene.walls.empty()) refuse("/walls: the liggghts backend takes no scene walls besides the shear box");
  liggghts_time_step(scene, protocol::build_direct_shear_world(scene, nullptr).built);
}

void run_liggghts_direct_shear(const scene::SceneSpec& scene, const std::string& out_directory,
                               const LaunchOptions& launch) {
  // The world every backend gets; its random packing is not used (LIGGGHTS pours its own), but
  // it fixes the box and the DEM's time step, which LIGGGHTS runs at.
  const protocol::DirectShearWorld world = protocol::build_direct_shear_world(scene, nullptr);
  const double time_step = liggghts_time_step(scene, world.built);
  const std::filesystem::path directory(out_directory);
  const LiggghtsDeck deck = write_liggghts_deck(scene, world, time_step, directory);
  std::fprintf(stderr, "liggghts: deck %s, %d rank(s)\n", deck.path.c_str(), launch.ranks);
  LiggghtsRun run;
  run.time_step = time_step;
  run.ranks = launch.ranks;
  run.wall_time_s = run_liggghts(launch, deck.path, directory / kLogFile);
  report::write_summary(out_directory, convert_liggghts_output(scene, world, deck, run, directory));
}

}  // namespace shearbox::liggghts
