// A study: one base scene run at several points (sets of scene overrides), each on several
// packings (seeds). `shearbox sweep` expands it into members, one `shearbox run` each.
//
// The study file (JSON; paths relative to the file):
//   {
//     "scene": "../quick.json",                       base scene, required
//     "overrides": {"/scale/alpha": [0.1, 1, 10]},    cartesian product of JSON-pointer axes, or
//     "overrides": [{"/a": 1, "/b": 2}, {"/a": 3}],   a list of points; default one point, no override
//     "set": {"/numerics/dem/threads": 1},            applied to every member
//     "packings": 3,                                  seeds per point (>= 3), default 3
//     "first_seed": 1,                                seeds first_seed ... first_seed + packings - 1
//     "backend": "dem",                               `shearbox run --backend`, default "dem"
//     "run_arguments": ["--vtk-contacts"],            more `shearbox run` options, default none;
//                                                     in each, {seed} is the member's seed, {dir}
//                                                     the sweep's DIR and {member} its folder
//     "summary_axis": "/scale/alpha",                 x of the summary plot, default the first axis
//     "summary_log_x": true,                          default false
//     "summary_curves": ["/interactions/0/friction"], axes that tell the summary plot's curves
//                                                     apart, default every axis but summary_axis
//     "mohr_coulomb": true                            fit tau = c + sigma tan(phi) in the report
//   }
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "scene/json_reader.h"

namespace shearbox::study {

// One point of the study: a value (JSON) for some of the study's axes.
struct StudyPoint {
  std::vector<std::pair<std::string, scene::Json>> values;  // (JSON pointer, value), axis order
  // "alpha=0.1 friction=0.3": the last token of each pointer with its value.
  std::string label() const;
  // The value of `pointer`, or nullptr when this point leaves it at the base scene's.
  const scene::Json* find(const std::string& pointer) const;
};

struct StudySpec {
  std::filesystem::path study_path;  // as given
  std::filesystem::path scene_path;  // the base scene, resolved against the study's folder
  std::vector<std::string> axes;     // every pointer that some point sets, in order of appearance
  std::vector<StudyPoint> points;    // at least one
  std::vector<std::pair<std::string, scene::Json>> common;  // "set": every member
  int packings = 3;                  // seeds per point
  std::uint64_t first_seed = 1;
  std::string backend = "dem";
  std::vector<std::string> run_arguments;  // appended to each member's `shearbox run`
  std::string summary_axis;          // empty when the study has no axis
  std::vector<std::string> summary_curves;  // axes naming the summary plot's curves
  bool summary_log_x = false;
  bool mohr_coulomb = false;
};

// One run of the sweep: a point on one packing.
struct StudyMember {
  std::string name;    // "p02_seed3": folder DIR/members/NAME
  std::size_t point = 0;
  std::uint64_t seed = 0;
  std::vector<std::string> set_arguments;  // "POINTER=VALUE" for `shearbox run --set`, seed last
};

// Reads and checks the study file; every bad field is reported (SceneError, by JSON pointer).
StudySpec load_study(const std::filesystem::path& study_path);
StudySpec parse_study(const std::string& json_text, const std::filesystem::path& study_path);

// Points x packings, point-major: members[point * packings + k] has seed first_seed + k.
std::vector<StudyMember> expand_members(const StudySpec& study);

}  // namespace shearbox::study
