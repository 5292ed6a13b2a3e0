#include "study/tradeoff.h"

#include <fmt/format.h>

#include <filesystem>
#include <memory>

#include "study/scene_overrides.h"
#include "report/subprocess.h"
#include "report/tradeoff_report.h"
#include "study/exit_codes.h"
#include "study/run_folder.h"
#include "study/tradeoff_assessment.h"

namespace shearbox::study {
namespace {


std::string fraction_override(double fraction) { return fmt::format("/numerics/dem/time_step_fraction={:g}", fraction); }

// The knobs, each varied alone from the scene's values.
std::vector<report::TradeoffSetting> all_settings(double reference_fraction, const scene::SceneSpec& scene) {
  std::vector<report::TradeoffSetting> settings;
  settings.push_back({fmt::format("dem-f{:g}", reference_fraction), "dem",
                      fmt::format("time_step_fraction {:g} (reference)", reference_fraction),
                      {fraction_override(reference_fraction)}, false});
  for (const double fraction : {0.05, 0.1, 0.2, 0.4})
    if (fraction != reference_fraction)
      settings.push_back({fmt::format("dem-f{:g}", fraction), "dem", fmt::format("time_step_fraction {:g}", fraction),
                          {fraction_override(fraction)}, false});
  // The other knobs at the scene's own time steps, so that each differs from the default in one thing.
  settings.push_back({"dem-linear", "dem", "linear contact law", {"/numerics/dem/contact_law=linear"}, false});
  settings.push_back({"dem-paper-euler", "dem", "paper_euler rotation", {"/numerics/dem/rotation_scheme=paper_euler"},
                      false});
  settings.push_back({"bullet-default", "bullet", "the scene's Bullet numerics", {}, false});
  const double bullet_step = scene.numerics.bullet.time_step;
  for (const double factor : {0.5, 2.0}) {
    const double step = factor * bullet_step;
    settings.push_back({fmt::format("bullet-dt{:g}", step), "bullet", fmt::format("time_step {:g} s", step),
                        {fmt::format("/numerics/bullet/time_step={:g}", step)}, false});
  }
  for (const int iterations : {5, 20, 50, 200})
    if (iterations != scene.numerics.bullet.solver_iterations)
      settings.push_back({fmt::format("bullet-it{}", iterations), "bullet", fmt::format("{} solver iterations", iterations),
                          {fmt::format("/numerics/bullet/solver_iterations={}", iterations)}, false});
  // The other contact model than the scene's.
  if (scene.numerics.bullet.contact == scene::BulletContact::soft)
    settings.push_back({"bullet-rigid", "bullet", "rigid contacts", {"/numerics/bullet/contact=rigid"}, false});
  else
    settings.push_back({"bullet-soft", "bullet", "soft contacts", {"/numerics/bullet/contact=soft"}, false});
  settings.push_back({"bullet-float32", "bullet", "single precision (shearbox-float32)", {}, true});
  return settings;
}

std::string command_line(const TradeoffRequest& options) {
  std::vector<std::string> argv{"shearbox", "tradeoff", options.scene_path, "--backends", fmt::format("{}", fmt::join(options.backends, ",")), "--out",
                                options.out_directory, "--seeds", std::to_string(options.seeds)};
  if (options.reference_fraction != 0.02)
    argv.insert(argv.end(), {"--reference-fraction", fmt::format("{:g}", options.reference_fraction)});
  if (!options.only.empty()) argv.insert(argv.end(), {"--settings", fmt::format("{}", fmt::join(options.only, ","))});
  append_run_options(argv, options.threads, options.overrides);
  return report::shell_command(argv);
}

}  // namespace

int run_tradeoff(const TradeoffRequest& options) {
  const scene::SceneSpec scene = load_direct_shear_scene("tradeoff", options.scene_path, options.overrides);
  if (scene.numerics.dem.time_step)
    throw std::invalid_argument("tradeoff: " + options.scene_path +
                                ": /numerics/dem/time_step is set; the sweep sets time_step_fraction instead");
  const std::vector<report::TradeoffSetting> settings = all_settings(options.reference_fraction, scene);
  for (const std::string& name : options.only)
    if (std::none_of(settings.begin(), settings.end(), [&](const auto& s) { return s.name == name; }))
      throw std::invalid_argument("--settings: unknown setting '" + name + "'");

  const std::filesystem::path executable = report::current_executable();
  const std::filesystem::path float32 = executable.parent_path() / "shearbox-float32";
  const bool has_float32 = std::filesystem::exists(float32);
  report::TradeoffInputs inputs;
  inputs.scene_path = options.scene_path;
  inputs.command_line = command_line(options);
  inputs.float32_note = has_float32 ? "Single precision: `" + float32.filename().string() +
                                          "` found beside the executable; `bullet-float32` ran it."
                                    : "Single precision: no `shearbox-float32` beside " + executable.string() +
                                          "; `bullet-float32` was not run.";
  for (int k = 1; k <= options.seeds; ++k) inputs.seeds.push_back(static_cast<std::uint64_t>(k));
  const std::filesystem::path out = options.out_directory;
  for (std::size_t i = 0; i < settings.size(); ++i) {
    const report::TradeoffSetting& setting = settings[i];
    const bool is_reference = i == 0;
    if (!is_reference && std::find(options.backends.begin(), options.backends.end(), setting.backend) == options.backends.end()) continue;
    if (!is_reference && !options.only.empty() &&
        std::find(options.only.begin(), options.only.end(), setting.name) == options.only.end())
      continue;
    if (setting.float32 && !has_float32) continue;
    report::TradeoffSettingRuns runs{setting, {}};
    for (const std::uint64_t seed : inputs.seeds) {
      RunRequest request;
      request.executable = setting.float32 ? float32 : executable;
      request.scene = options.scene_path;
      request.backend = setting.backend;
      request.out = out / "runs" / setting.name / fmt::format("seed-{}", seed);
      request.overrides = options.overrides;
      request.overrides.push_back(fmt::format("/seed={}", seed));
      request.overrides.insert(request.overrides.end(), setting.overrides.begin(), setting.overrides.end());
      request.arguments = threads_arguments(options.threads);
      request.time_limit_s = options.time_limit_s;
      std::fprintf(stderr, "tradeoff: %s seed %llu\n", setting.name.c_str(), static_cast<unsigned long long>(seed));
      runs.runs.push_back(run_shearbox(request));
      if (runs.runs.back().exit_code != 0)
        std::fprintf(stderr, "tradeoff: %s seed %llu failed (exit %d): see %s/stderr.txt\n", setting.name.c_str(),
                     static_cast<unsigned long long>(seed), runs.runs.back().exit_code, request.out.c_str());
    }
    inputs.settings.push_back(std::move(runs));
  }
  inputs.assessments = assess_tradeoff(inputs.settings, inputs.reference);
  report::write_tradeoff_report(out, inputs);
  std::fprintf(stderr, "tradeoff: %s written\n", (out / "report.md").c_str());
  return kExitOk;
}

}  // namespace shearbox::study
