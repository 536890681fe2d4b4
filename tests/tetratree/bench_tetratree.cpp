// Build + classify cost of the tetra-tree (default options) on long-bone-like contour clouds of
// 10k, 100k and 1M points, plus picking and per-leaf clustering. Benchmarks measure; the tests
// assert.
#include "core/tetratree/EuclideanClusters.h"
#include "core/tetratree/TetraTree.h"
#include "tests/tetratree/SyntheticClouds.h"

#include <benchmark/benchmark.h>

#include <map>

namespace fm {
namespace {

const PointCloud& boneOf(std::size_t points) {
  static std::map<std::size_t, PointCloud> cache;
  auto it = cache.find(points);
  if (it == cache.end()) it = cache.emplace(points, test::longBoneWithPoints(points)).first;
  return it->second;
}

void BM_BuildAndClassify(benchmark::State& state) {
  const PointCloud& cloud = boneOf(static_cast<std::size_t>(state.range(0)));
  std::size_t leaves = 0;
  int depth = 0;
  for (auto _ : state) {
    const TetraTree tree = TetraTree::build(cloud);
    leaves = tree.leaves().size();
    depth = tree.depth();
    benchmark::DoNotOptimize(tree.nodes().data());
  }
  state.counters["points"] = static_cast<double>(cloud.size());
  state.counters["leaves"] = static_cast<double>(leaves);
  state.counters["depth"] = depth;
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(cloud.size()));
}
BENCHMARK(BM_BuildAndClassify)
    ->Arg(10'000)
    ->Arg(100'000)
    ->Arg(1'000'000)
    ->Unit(benchmark::kMillisecond);

void BM_PickDirection(benchmark::State& state) {
  const TetraTree tree = TetraTree::build(boneOf(static_cast<std::size_t>(state.range(0))));
  std::mt19937 rng(1);
  std::vector<Vec3> directions(4096);
  for (Vec3& d : directions) d = test::randomDirection(rng);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(tree.leafForDirection(directions[i++ & 4095]));
}
BENCHMARK(BM_PickDirection)->Arg(1'000'000);

void BM_ClustersAllLeaves(benchmark::State& state) {
  const PointCloud& cloud = boneOf(static_cast<std::size_t>(state.range(0)));
  const TetraTree tree = TetraTree::build(cloud);
  const std::vector<NodeId> leaves = tree.leaves();
  const ClusterOptions options = clusterOptionsFor(GridFrame{});
  for (auto _ : state) {
    std::size_t clusters = 0;
    for (const NodeId leaf : leaves)
      clusters += euclideanClusters(cloud, tree.points(leaf), options).size();
    benchmark::DoNotOptimize(clusters);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(cloud.size()));
}
BENCHMARK(BM_ClustersAllLeaves)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace fm

BENCHMARK_MAIN();
