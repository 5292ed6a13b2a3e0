// Mass properties of Table 1's clumps by voxels: the time for the 993 pairs an engine computes one
// per clump at insertion (25 % overlap, D uniform in [0.8, 1.2] x 7.31 mm, N = 20 voxels per D).
// Moved here from the unit suite, which asserts no wall time.
#include <benchmark/benchmark.h>

#include "clump/clump_template.h"

namespace {

void TableOneVoxelMassProperties(benchmark::State& state) {
  namespace scene = shearbox::scene;
  const scene::SizeDistribution sizes{7.31e-3, 0.8, 1.2, scene::SizeDistributionKind::uniform};
  const scene::ClumpTemplate pair = shearbox::clump::pair_template(0.25);
  double total_mass = 0.0;
  for (auto _ : state) {
    shearbox::clump::Random random(7);
    total_mass = 0.0;
    for (int clump = 0; clump < 993; ++clump) {
      const double diameter = shearbox::clump::draw_diameter(sizes, random);
      total_mass += shearbox::clump::make_clump_shape(pair, diameter, 2545.0, scene::MassPropertiesMethod::voxel,
                                                      diameter / 20.0)
                        .mass_properties.mass;
    }
  }
  state.counters["clumps_per_s"] = benchmark::Counter(993.0 * static_cast<double>(state.iterations()),
                                                      benchmark::Counter::kIsRate);
  state.counters["total_mass_kg"] = total_mass;
}
BENCHMARK(TableOneVoxelMassProperties)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace
