// Render speed of the simulated world: a random pose (new room, clutter, light and effects each
// time), a frame of a drive (fixed world), the bare rasteriser on the leader alone.
#include <benchmark/benchmark.h>

#include "sim/simworld.h"

using namespace tandem;

namespace {

void randomPose(benchmark::State& state)
{
    SimWorld world(3);
    for (auto _ : state) {
        benchmark::DoNotOptimize(world.renderRandom(0.1));
    }
    state.counters["fps"]
        = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

void sequenceFrame(benchmark::State& state)
{
    SimWorld world(3);
    const Pose2D follower{0, 0, 0};
    Pose2D leader{1.7, 0, 0};
    int i = 0;
    for (auto _ : state) {
        leader.theta += 0.05;
        benchmark::DoNotOptimize(world.renderPoses(follower, &leader, i++));
    }
    state.counters["fps"]
        = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

void leaderOnly(benchmark::State& state)
{
    SoftwareRenderer renderer;
    const SceneStyle style;
    const Mesh mesh = wifibotMesh({1.7, 0, 0.5});
    for (auto _ : state) {
        benchmark::DoNotOptimize(renderer.render({0, 0, 0}, mesh.triangles(), style));
    }
    state.counters["fps"]
        = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

} // namespace

BENCHMARK(randomPose)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(sequenceFrame)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(leaderOnly)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_MAIN();
