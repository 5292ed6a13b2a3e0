// shearbox_speed: the DEM engine's speed figures of issue 17, printed (never a timed test).
//
//   shearbox_speed [--liggghts PATH|none] [--runs 3] [--sizes 2000,20000,200000] [--million]
//                  [--large 20000] [--threads 2] [--parts 123]
//
// 1. Settled pour, one core: scenes/pour.json (993 pair clumps, Hertz-Mindlin with history,
//    dt = 1e-5 s) poured and settled for 0.5 s, then `runs` timed runs of 10,000 steps; Debian's
//    LIGGGHTS runs the equivalent deck bench/liggghts/settled_pour.in (same pour, settled, three
//    timed runs of 10,000 steps) as a subprocess in the same sitting; the medians and their ratio.
// 2. Cost per sphere-step at each size (`--million` adds 1e6), dense and dilute, one thread, its
//    spread over the sizes, and the bytes per sphere (peak resident set of a process that builds
//    and runs only that scene / spheres).
// 3. The speed-up on `threads` threads against one on the dense scene of `large` spheres, with
//    the team size the engine actually used.
// Every measurement runs in its own child process (this program with --case), so that peak
// memory is per scene. `--case pour|dense|dilute [--spheres N] [--case-threads T] [--steps S]
// [--runs R] [--memory]` runs one child alone (for a profiler: callgrind, massif, bench/README.md;
// `--memory` prints what the engine's arrays hold, group by group). Figures are
// medians of `runs` runs; on a machine others are using they are noisy, ratios taken in one
// sitting less so (bench/README.md).
//
// Scenes of size N (`--case dense|dilute --spheres N`): N/2 pair clumps of D = 7.31 mm (the pour's
// material and walls) on a simple lattice, the pair axes along x, bodies numbered in a random
// order (a pour's insertion order says nothing of where a body ends up). Dense: neighbours
// overlap by 0.2 % of D, about five contacts a sphere; dilute: 1.5 times the clump's extent apart,
// at rest without gravity, so that every size does the same work a step (no contacts, no
// rebuilds: a falling lattice reached the floor and rebuilt its lists only in the small case,
// which runs the most steps).
#include <omp.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <numeric>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "dem/dem_engine.h"
#include "pour_world.h"
#include "protocol/world_builder.h"
#include "scene/scene_parser.h"

namespace {

using shearbox::bench::pour_world;
using shearbox::dem::DemEngine;

constexpr std::int64_t kPourSteps = 10'000;
constexpr double kDiameter = 7.31e-3;         // m, the pour's mean D
constexpr double kPairLength = 1.75;          // clump extent along its axis, in D (overlap 0.25)
constexpr double kDenseSpacing = 0.998;       // lattice pitch / extent: overlap 0.2 % of D
constexpr double kDiluteSpacing = 1.5;
constexpr double kSphereStepBudget = 4e7;     // sphere-steps of one timed run (scaling scenes)

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// N/2 pair clumps on a lattice of pitch `spacing` x extent, in a box of the pour's walls moved to
// enclose it, bodies in a shuffled order.
shearbox::protocol::WorldDefinition lattice_world(const shearbox::scene::SceneSpec& scene, std::int64_t spheres,
                                             double spacing) {
  shearbox::protocol::WorldDefinition built = shearbox::protocol::build_world(scene);
  const std::int64_t clumps = spheres / 2;
  const double pitch_x = kPairLength * kDiameter * spacing;
  const double pitch_yz = kDiameter * spacing;
  // A square footprint: nx pitch_x ~ ny pitch_yz, layers as needed.
  const auto per_side = static_cast<std::int64_t>(std::ceil(std::cbrt(static_cast<double>(clumps))));
  const std::int64_t nx = per_side;
  const auto ny = static_cast<std::int64_t>(std::ceil(static_cast<double>(per_side) * kPairLength));
  std::vector<shearbox::scene::Body> bodies;
  bodies.reserve(static_cast<std::size_t>(clumps));
  for (std::int64_t i = 0; i < clumps; ++i) {
    const std::int64_t x = i % nx, y = (i / nx) % ny, z = i / (nx * ny);
    shearbox::scene::Body clump;
    clump.shape = shearbox::scene::BodyShape::clump;
    clump.template_name = "pair25";
    clump.diameter = kDiameter;
    clump.material = "particle";
    clump.position = {(static_cast<double>(x) + 0.5) * pitch_x, (static_cast<double>(y) + 0.5) * pitch_yz,
                      (static_cast<double>(z) + 0.5) * pitch_yz};
    bodies.push_back(clump);
  }
  std::mt19937_64 shuffle_random(12345);  // the order only: any fixed permutation does
  std::shuffle(bodies.begin(), bodies.end(), shuffle_random);
  shearbox::protocol::add_bodies(scene, bodies, built);
  const double length_x = static_cast<double>(nx) * pitch_x, length_y = static_cast<double>(ny) * pitch_yz;
  for (auto& wall : built.walls) {  // floor, x_minus, x_plus, y_minus, y_plus of pour.json
    if (wall.name == "x_minus") wall.point = {0.0, 0.0, 0.0};
    if (wall.name == "x_plus") wall.point = {length_x, 0.0, 0.0};
    if (wall.name == "y_minus") wall.point = {0.0, 0.0, 0.0};
    if (wall.name == "y_plus") wall.point = {0.0, length_y, 0.0};
  }
  return built;
}

// The load average of the last minute (others' work on the machine skews wall-clock figures).
double load_average() {
  double load = -1.0;
  if (FILE* file = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(file, "%lf", &load) != 1) load = -1.0;
    std::fclose(file);
  }
  return load;
}

long peak_resident_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss * 1024L;  // Linux: kilobytes
}

// The bytes of a DemModel's per-body and per-sphere arrays (capacity x element size).
template <class T>
std::size_t held_bytes(const std::vector<T>& values) {
  return values.capacity() * sizeof(T);
}
std::size_t model_bytes(const shearbox::dem::DemModel& m) {
  return held_bytes(m.sphere_body) + held_bytes(m.sphere_offset) + held_bytes(m.sphere_radius) +
         held_bytes(m.sphere_material) + held_bytes(m.body_mass) + held_bytes(m.body_inverse_mass) +
         held_bytes(m.body_inertia) + held_bytes(m.body_inverse_inertia) + held_bytes(m.body_first_sphere) +
         held_bytes(m.body_sphere_count) + held_bytes(m.body_smallest_sphere);
}

// The pair records: their blocks' books, and the pages of the record arrays written so far.
std::size_t record_bytes(const shearbox::dem::DemData& d) {
  std::size_t bytes = held_bytes(d.pair_blocks) + d.pair_outputs.resident_bytes() + d.pair_springs.resident_bytes();
  for (const auto& block : d.pair_blocks) bytes += held_bytes(block.closed);
  return bytes;
}

// `--memory`: what the engine holds after the run, array group by array group, in bytes per
// sphere (capacities, so a vector's slack counts); the peak resident set adds the rebuild's
// transients, the world definition and the program.
void print_memory_breakdown(const DemEngine& engine) {
  const shearbox::dem::DemData& d = engine.data();
  const auto per_sphere = [&](std::size_t bytes) {
    return static_cast<double>(bytes) / static_cast<double>(engine.sphere_count());
  };
  const std::vector<std::pair<const char*, std::size_t>> groups = {
      {"model (laid out)", model_bytes(engine.laid_out_model())},
      {"body state", held_bytes(d.position) + held_bytes(d.orientation) + held_bytes(d.velocity) +
                         held_bytes(d.angular_velocity) + held_bytes(d.body_angular_velocity) + held_bytes(d.rotation) +
                         held_bytes(d.force) + held_bytes(d.torque) + held_bytes(d.external_force)},
      {"sphere state", held_bytes(d.sphere_position) + held_bytes(d.sphere_position_at_build)},
      {"layout maps",
       held_bytes(d.body_id) + held_bytes(d.body_slot) + held_bytes(d.sphere_id) + held_bytes(d.sphere_slot)},
      {"pair slots", held_bytes(d.pairs) + held_bytes(d.pair_record)},
      {"pair records", record_bytes(d)},
      {"pair CSR", held_bytes(d.sphere_pair_start) + held_bytes(d.sphere_pair_entries) +
                       held_bytes(d.sphere_pair_touching)},
      {"wall contacts", held_bytes(d.wall_contacts) + held_bytes(d.wall_contact_force) +
                            held_bytes(d.wall_contact_point) + held_bytes(d.wall_contact_spring) +
                            held_bytes(d.wall_contact_touching) + held_bytes(d.sphere_wall_start) +
                            held_bytes(d.wall_sum_order)}};
  std::size_t total = 0;
  for (const auto& [name, bytes] : groups) {
    std::printf("memory %-20s %9.1f bytes/sphere\n", name, per_sphere(bytes));
    total += bytes;
  }
  std::printf("memory %-20s %9.1f bytes/sphere (pairs %zu, capacity %zu; wall contacts %zu)\n", "engine total",
              per_sphere(total), d.pairs.size(), d.pairs.capacity(), d.wall_contacts.size());
}

struct Options {
  std::string liggghts = "/usr/bin/liggghts";
  int runs = 3;
  std::vector<std::int64_t> sizes = {2'000, 20'000, 200'000};
  std::int64_t large = 20'000;
  int threads = 2;
  std::string parts = "123";  // which of the three parts to run
  // child mode
  std::string scene_case;
  std::int64_t spheres = 0;
  int case_threads = 1;
  std::int64_t steps = 0;  // of a timed run; 0: the case's own (10,000 for the pour, else a budget)
  bool memory = false;     // print the engine's arrays by group after the run
};

// Child: builds one scene, runs it `runs` times and prints one line:
// "result spheres S team T steps N seconds t1,t2,... peak_rss B contacts C rebuilds K" (K: the
// engine's neighbour builds since it was made, its first included).
int run_case(const Options& options) {
  const auto pour = shearbox::scene::load_scene(SHEARBOX_SOURCE_DIR "/scenes/pour.json");
  std::unique_ptr<DemEngine> engine;
  std::int64_t steps = 0;
  if (options.scene_case == "pour") {
    const auto built = pour_world(pour);
    engine = std::make_unique<DemEngine>(built, pour.numerics.dem);
    // One thread: the settling is the same on any team, and a team on a loaded machine waits at
    // every barrier for a thread the kernel has put aside.
    engine->set_threads(1);
    engine->step(std::llround(pour.protocol.duration / engine->time_step()));
    steps = kPourSteps;
  } else if (options.scene_case == "dense" || options.scene_case == "dilute") {
    const double spacing = options.scene_case == "dense" ? kDenseSpacing : kDiluteSpacing;
    auto built = lattice_world(pour, options.spheres, spacing);
    if (options.scene_case == "dilute") built.gravity.setZero();
    engine = std::make_unique<DemEngine>(built, pour.numerics.dem);
    steps = std::clamp<std::int64_t>(std::llround(kSphereStepBudget / static_cast<double>(engine->sphere_count())),
                                     100, 10'000);
    engine->set_threads(options.case_threads);
    engine->step(20);  // first rebuilds and page faults out of the timing
  } else {
    std::fprintf(stderr, "--case: '%s' is not pour, dense or dilute\n", options.scene_case.c_str());
    return 2;
  }
  engine->set_threads(options.case_threads);
  if (options.steps > 0) steps = options.steps;
  std::ostringstream seconds;
  for (int r = 0; r < options.runs; ++r) {
    const auto start = std::chrono::steady_clock::now();
    engine->step(steps);
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
    seconds << (r ? "," : "") << elapsed.count();
  }
  std::printf("result spheres %lld team %d steps %lld seconds %s peak_rss %ld contacts %lld rebuilds %lld\n",
              static_cast<long long>(engine->sphere_count()), engine->team_size(), static_cast<long long>(steps),
              seconds.str().c_str(), peak_resident_bytes(),
              static_cast<long long>(engine->contact_statistics().contact_count),
              static_cast<long long>(engine->info().neighbour_rebuilds));
  if (options.memory) print_memory_breakdown(*engine);
  return 0;
}

struct CaseResult {
  std::int64_t spheres = 0;
  int team = 0;
  std::int64_t steps = 0;
  std::vector<double> seconds;
  long peak_rss = 0;
  std::int64_t contacts = 0;
  double median_rate() const {  // sphere-steps/s
    return static_cast<double>(spheres * steps) / median(seconds);
  }
};

std::string self_path() {
  std::vector<char> buffer(4096);
  const ssize_t n = readlink("/proc/self/exe", buffer.data(), buffer.size() - 1);
  if (n <= 0) throw std::runtime_error("cannot read /proc/self/exe");
  return std::string(buffer.data(), static_cast<std::size_t>(n));
}

std::string run_command(const std::string& command) {
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run: " + command);
  std::string output;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
  if (pclose(pipe) != 0) throw std::runtime_error("failed: " + command + "\n" + output);
  return output;
}

CaseResult child_case(const Options& options, const std::string& scene_case, std::int64_t spheres, int threads) {
  std::ostringstream command;
  command << "'" << self_path() << "' --case " << scene_case << " --spheres " << spheres << " --case-threads "
          << threads << " --runs " << options.runs;
  const std::string output = run_command(command.str());
  const auto at = output.find("result ");
  if (at == std::string::npos) throw std::runtime_error("no result line from: " + command.str() + "\n" + output);
  std::istringstream line(output.substr(at));
  std::string word, seconds;
  CaseResult result;
  long long s = 0, n = 0, c = 0;
  line >> word >> word >> s >> word >> result.team >> word >> n >> word >> seconds >> word >> result.peak_rss >>
      word >> c;
  result.spheres = s;
  result.steps = n;
  result.contacts = c;
  std::istringstream list(seconds);
  for (std::string t; std::getline(list, t, ',');) result.seconds.push_back(std::stod(t));
  return result;
}

// LIGGGHTS on the equivalent deck: the sphere-steps/s of each timed run (every "Loop time" line
// after the settling one).
std::vector<double> liggghts_rates(const std::string& liggghts) {
  char folder[] = "/tmp/shearbox_speed_liggghtsXXXXXX";
  if (!mkdtemp(folder)) throw std::runtime_error("cannot make a temporary folder");
  const std::string output = run_command("cd '" + std::string(folder) + "' && OMP_NUM_THREADS=1 '" + liggghts +
                                         "' -in '" SHEARBOX_SOURCE_DIR "/bench/liggghts/settled_pour.in' -log none");
  std::system(("rm -rf '" + std::string(folder) + "'").c_str());
  std::vector<double> rates;
  std::istringstream lines(output);
  bool settling = true;
  for (std::string l; std::getline(lines, l);) {
    double seconds = 0;
    long long steps = 0, atoms = 0;
    if (std::sscanf(l.c_str(), "Loop time of %lf on %*d procs for %lld steps with %lld atoms", &seconds, &steps,
                    &atoms) != 3)
      continue;
    if (settling) {
      settling = false;
      continue;
    }
    rates.push_back(static_cast<double>(steps * atoms) / seconds);
  }
  if (rates.empty()) throw std::runtime_error("LIGGGHTS printed no timed Loop time line:\n" + output);
  return rates;
}

std::string join(const std::vector<double>& values, const char* format) {
  std::string s;
  char buffer[64];
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::snprintf(buffer, sizeof buffer, format, values[i]);
    s += (i ? ", " : "") + std::string(buffer);
  }
  return s;
}

std::vector<double> rates_of(const CaseResult& result) {
  std::vector<double> rates;
  for (const double t : result.seconds) rates.push_back(static_cast<double>(result.spheres * result.steps) / t);
  return rates;
}

int run_all(const Options& options) {
  std::printf("# shearbox_speed: %d runs each, medians; %d hardware threads; load average %.2f at the start\n",
              options.runs, omp_get_num_procs(), load_average());
  if (options.parts.find('1') != std::string::npos) {
    std::printf("\n## 1. Settled pour (993 pairs), one core\n");
    const CaseResult pour = child_case(options, "pour", 0, 1);
    std::printf("shearbox : %lld spheres, %lld contacts, %lld steps a run; sphere-steps/s %s; median %.3e\n",
                static_cast<long long>(pour.spheres), static_cast<long long>(pour.contacts),
                static_cast<long long>(pour.steps), join(rates_of(pour), "%.3e").c_str(), pour.median_rate());
    if (options.liggghts != "none") {
      const std::vector<double> liggghts = liggghts_rates(options.liggghts);
      std::printf("LIGGGHTS : bench/liggghts/settled_pour.in, %s; sphere-steps/s %s; median %.3e\n",
                  options.liggghts.c_str(), join(liggghts, "%.3e").c_str(), median(liggghts));
      std::printf("ratio    : shearbox / LIGGGHTS = %.2f (target >= 3)\n", pour.median_rate() / median(liggghts));
    }
  }
  if (options.parts.find('2') != std::string::npos) {
    std::printf("\n## 2. Cost per sphere-step, one thread (ns), and memory\n");
    std::printf("%-7s %10s %8s %10s %14s %12s %14s\n", "case", "spheres", "steps", "contacts", "sphere-steps/s",
                "ns/sph-step", "bytes/sphere");
    std::vector<std::string> spreads;
    for (const char* scene_case : {"dense", "dilute"}) {
      double smallest_cost = 0.0;
      double lowest = 0.0, highest = 0.0;
      for (const std::int64_t size : options.sizes) {
        const CaseResult r = child_case(options, scene_case, size, 1);
        const double cost = 1e9 / r.median_rate();
        if (smallest_cost == 0.0) smallest_cost = lowest = highest = cost;
        lowest = std::min(lowest, cost);
        highest = std::max(highest, cost);
        std::printf("%-7s %10lld %8lld %10lld %14.3e %12.1f %14.0f   (x%.2f of the smallest)\n", scene_case,
                    static_cast<long long>(r.spheres), static_cast<long long>(r.steps),
                    static_cast<long long>(r.contacts), r.median_rate(), cost,
                    static_cast<double>(r.peak_rss) / static_cast<double>(r.spheres), cost / smallest_cost);
      }
      char line[160];
      std::snprintf(line, sizeof line, "%s: the dearest size costs %.2f times the cheapest", scene_case,
                    highest / lowest);
      spreads.push_back(line);
    }
    for (const std::string& line : spreads) std::printf("spread   : %s (target <= 1.20)\n", line.c_str());
    std::printf("memory   : bytes/sphere is the peak resident set of the case's process / spheres (target <= 400 at 2e5)\n");
  }
  if (options.parts.find('3') != std::string::npos) {
    std::printf("\n## 3. Speed-up on the dense scene of %lld spheres\n", static_cast<long long>(options.large));
    const CaseResult one = child_case(options, "dense", options.large, 1);
    const CaseResult many = child_case(options, "dense", options.large, options.threads);
    std::printf("1 thread : team %d, sphere-steps/s %s; median %.3e\n", one.team, join(rates_of(one), "%.3e").c_str(),
                one.median_rate());
    std::printf("%d threads: team %d, sphere-steps/s %s; median %.3e\n", options.threads, many.team,
                join(rates_of(many), "%.3e").c_str(), many.median_rate());
    std::printf("speed-up : %.2f on a team of %d (target >= 1.8 on 2)\n", many.median_rate() / one.median_rate(),
                many.team);
  }
  std::printf("\n# load average %.2f at the end\n", load_average());
  return 0;
}

std::vector<std::int64_t> parse_sizes(const std::string& text) {
  std::vector<std::int64_t> sizes;
  std::istringstream list(text);
  for (std::string s; std::getline(list, s, ',');) sizes.push_back(std::stoll(s));
  return sizes;
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // line by line: a long sitting shows its progress
  Options options;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw std::invalid_argument(arg + ": needs a value");
        return argv[++i];
      };
      if (arg == "--liggghts") options.liggghts = value();
      else if (arg == "--runs") options.runs = std::stoi(value());
      else if (arg == "--sizes") options.sizes = parse_sizes(value());
      else if (arg == "--million") options.sizes.push_back(1'000'000);
      else if (arg == "--large") options.large = std::stoll(value());
      else if (arg == "--threads") options.threads = std::stoi(value());
      else if (arg == "--parts") options.parts = value();
      else if (arg == "--case") options.scene_case = value();
      else if (arg == "--spheres") options.spheres = std::stoll(value());
      else if (arg == "--case-threads") options.case_threads = std::stoi(value());
      else if (arg == "--steps") options.steps = std::stoll(value());
      else if (arg == "--memory") options.memory = true;
      else throw std::invalid_argument(arg + ": unknown option (see the comment atop bench/speed/speed_bench.cpp)");
    }
    if (options.runs < 1) throw std::invalid_argument("--runs: must be at least 1");
    return options.scene_case.empty() ? run_all(options) : run_case(options);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shearbox_speed: %s\n", e.what());
    return 1;
  }
}
