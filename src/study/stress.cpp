#include "study/stress.h"

#include <fmt/format.h>

#include <filesystem>
#include <memory>

#include "study/scene_overrides.h"
#include "core/time_step.h"
#include "protocol/direct_shear_setup.h"
#include "report/stress_report.h"
#include "report/subprocess.h"
#include "study/exit_codes.h"
#include "study/run_folder.h"

namespace shearbox::study {
namespace {


// One change of the inputs: the scene's --set values per backend and the elementary cases' change.
struct StressCase {
  std::string name;
  std::string description;
  std::vector<std::string> dem_overrides, bullet_overrides;
  bool dem_only = false;
  bool elementary = true;  // the change applies to the elementary cases
  std::function<void(protocol::ElementaryParameters&, scene::SceneSpec&)> change_elementary;
};

// The DEM's stability limit for the scene's grains and walls, s, from the world definition at
// the start of growth (core/time_step.h: the limit does not depend on where the grains are).
double dem_time_step_limit(const scene::SceneSpec& scene) {
  const protocol::DirectShearWorld world = protocol::build_direct_shear_world(scene, nullptr);
  const protocol::WorldDefinition& definition = world.built;
  const core::ContactTable contacts(definition.materials, definition.interactions, scene.numerics.dem.contact_law);
  return core::critical_time_step(definition, contacts, scene.numerics.dem.reference_overlap).limit;
}

std::vector<StressCase> stress_cases(const scene::SceneSpec& scene, double limit) {
  std::vector<StressCase> cases;
  auto both = [](std::vector<std::string> overrides) { return std::pair{overrides, overrides}; };
  auto add = [&cases](std::string name, std::string description,
                      std::pair<std::vector<std::string>, std::vector<std::string>> overrides,
                      std::function<void(protocol::ElementaryParameters&, scene::SceneSpec&)> change) {
    cases.push_back({std::move(name), std::move(description), overrides.first, overrides.second, false, true,
                     std::move(change)});
  };
  add("baseline", "the scene as it is", both({}), nullptr);
  for (const double alpha : {0.1, 100.0})
    add(fmt::format("alpha-{:g}", alpha), fmt::format("similarity scale alpha = {:g}", alpha),
        both({fmt::format("/scale/alpha={:g}", alpha)}),
        [alpha](protocol::ElementaryParameters& p, scene::SceneSpec&) { p.alpha = alpha; });
  const double area = scene.shear_box->length * scene.shear_box->width;
  for (const double kilopascal : {5.0, 5000.0}) {
    add(fmt::format("sigma-{:g}kPa", kilopascal), fmt::format("normal stress {:g} kPa (P = {:g} N)", kilopascal, kilopascal * 1e3 * area),
        both({fmt::format("/protocol/normal_load={:g}", kilopascal * 1e3 * area)}), nullptr);
    cases.back().elementary = false;
  }
  auto every_interaction = [&scene](const char* key, double value) {
    std::vector<std::string> overrides;
    for (std::size_t i = 0; i < scene.interactions.size(); ++i)
      overrides.push_back(fmt::format("/interactions/{}/{}={:g}", i, key, value));
    return overrides;
  };
  for (const double e : {0.05, 1.0})
    add(fmt::format("restitution-{:g}", e), fmt::format("every restitution {:g}", e),
        both(every_interaction("restitution", e)), [e](protocol::ElementaryParameters& p, scene::SceneSpec&) {
          p.drop_restitutions = {e};
          p.impact_restitution = p.column_restitution = e;
        });
  for (const double mu : {0.0, 10.0})
    add(fmt::format("friction-{:g}", mu), fmt::format("every friction {:g}", mu), both(every_interaction("friction", mu)),
        [mu](protocol::ElementaryParameters& p, scene::SceneSpec&) {
          p.impact_friction = p.incline_friction = p.column_friction = mu;
        });
  for (const double factor : {0.01, 100.0}) {
    std::vector<std::string> overrides;
    for (const scene::Material& m : scene.materials)
      if (!m.rigid) overrides.push_back(fmt::format("/materials/{}/youngs_modulus={:g}", m.name, m.youngs_modulus * factor));
    add(fmt::format("E-x{:g}", factor), fmt::format("Young's modulus x {:g}", factor), both(overrides),
        [factor](protocol::ElementaryParameters& p, scene::SceneSpec&) { p.youngs_modulus *= factor; });
  }
  for (const double fraction : {0.5, 0.9, 1.1}) {
    const double step = fraction * limit;
    std::string dem = fraction <= 1.0
                          ? fmt::format("/numerics/dem/time_step_fraction={:g}", fraction)
                          : fmt::format("/numerics/dem={{\"time_step\": {:.6g}, \"force_time_step\": true}}", step);
    add(fmt::format("dt-{:g}", fraction),
        fmt::format("time step {:g} x dt_crit = {:.3g} s{}", fraction, step, fraction > 1.0 ? " (forced)" : ""),
        {{dem}, {fmt::format("/numerics/bullet/time_step={:.6g}", step)}},
        [fraction, step](protocol::ElementaryParameters&, scene::SceneSpec& s) {
          s.numerics.dem.time_step.reset();
          s.numerics.dem.time_step_fraction = fraction;
          s.numerics.dem.force_time_step = fraction > 1.0;
          s.numerics.bullet.time_step = step;
        });
  }
  cases.push_back({"dt-1.1-unforced", fmt::format("time step 1.1 x dt_crit = {:.3g} s, not forced: refused", 1.1 * limit),
                   {fmt::format("/numerics/dem={{\"time_step\": {:.6g}}}", 1.1 * limit)}, {}, true, false, nullptr});
  return cases;
}

std::string command_line(const StressRequest& options) {
  std::vector<std::string> argv{"shearbox", "stress", "--scene", options.scene_path, "--backends", fmt::format("{}", fmt::join(options.backends, ",")),
                                "--out", options.out_directory};
  if (!options.only.empty()) argv.insert(argv.end(), {"--cases", fmt::format("{}", fmt::join(options.only, ","))});
  if (options.skip_elementary) argv.push_back("--skip-elementary");
  append_run_options(argv, options.threads, options.overrides);
  return report::shell_command(argv);
}

}  // namespace

int run_stress(const StressRequest& options) {
  const scene::SceneSpec scene = load_direct_shear_scene("stress", options.scene_path, options.overrides);
  const std::vector<std::string>& backends = options.backends;
  const double limit = dem_time_step_limit(scene);
  const std::vector<StressCase> cases = stress_cases(scene, limit);
  for (const std::string& name : options.only)
    if (std::none_of(cases.begin(), cases.end(), [&](const StressCase& c) { return c.name == name; }))
      throw std::invalid_argument("--cases: unknown case '" + name + "'");

  report::StressInputs inputs;
  inputs.scene_path = options.scene_path;
  inputs.command_line = command_line(options);
  inputs.time_step_note = fmt::format(
      "Time step cases: the DEM's stability limit of this scene is dt_crit = {:.4g} s (README \"Time step\"). 0.5 and "
      "0.9 are `time_step_fraction`; 1.1 is above what validation accepts as a fraction (at most 1), so `dt-1.1` "
      "sets `time_step` = 1.1 dt_crit with `force_time_step: true`, and `dt-1.1-unforced` the same step without it, "
      "which the engine must refuse (exit 2). Bullet has no such limit: its cases run at the same absolute steps. "
      "The elementary cases at 1.1 use time_step_fraction 1.1 of their own worlds' limits (forced).",
      limit);
  const std::filesystem::path out = options.out_directory;
  for (const std::string& backend : backends) {
    for (const StressCase& c : cases) {
      if (!options.only.empty() && std::find(options.only.begin(), options.only.end(), c.name) == options.only.end())
        continue;
      if (c.dem_only && backend != "dem") continue;
      report::StressCaseResult result;
      result.name = c.name;
      result.description = c.description;
      result.backend = backend;
      RunRequest request;
      request.executable = report::current_executable();
      request.scene = options.scene_path;
      request.backend = backend;
      request.out = out / "runs" / (c.name + "-" + backend);
      request.overrides = options.overrides;
      const auto& own = backend == "dem" ? c.dem_overrides : c.bullet_overrides;
      request.overrides.insert(request.overrides.end(), own.begin(), own.end());
      request.arguments = threads_arguments(options.threads);
      request.time_limit_s = options.time_limit_s;
      std::fprintf(stderr, "stress: %s on %s\n", c.name.c_str(), backend.c_str());
      result.run = run_shearbox(request);
      if (options.skip_elementary) {
        result.elementary_note = "";
      } else if (!c.elementary) {
        result.elementary_note = c.dem_only ? "" : "elementary cases not run: the change has no counterpart there";
      } else {
        protocol::ElementaryParameters parameters;
        scene::SceneSpec elementary_scene = scene;
        if (c.change_elementary) c.change_elementary(parameters, elementary_scene);
        // The energy check: an elastic impact (e = 1) in every case.
        if (std::find(parameters.drop_restitutions.begin(), parameters.drop_restitutions.end(), 1.0) ==
            parameters.drop_restitutions.end())
          parameters.drop_restitutions.push_back(1.0);
        result.elementary = options.elementary(backend, elementary_scene, parameters);
      }
      inputs.cases.push_back(std::move(result));
    }
  }
  std::filesystem::create_directories(out);
  report::write_stress_report(out, inputs);
  std::fprintf(stderr, "stress: %s written\n", (out / "report.md").c_str());
  return kExitOk;
}

}  // namespace shearbox::study
