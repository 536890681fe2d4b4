// fragmesh-cli bench: measures the pipeline on one study, per stage and per piece, against VTK's
// discrete flying edges on the same piece masks in the same process, and the live latencies the
// viewer depends on. Prints a table and writes JSON. Numbers are measured, never asserted: tests
// do not time anything.
#include "Commands.h"
#include "ParameterFlags.h"
#include "core/compare/MarchingCubes.h"
#include "core/geometry/AtomicFile.h"
#include "core/mesh/Export.h"
#include "core/pipeline/Pipeline.h"
#include "core/pipeline/StudySource.h"

#include <nlohmann/json.hpp>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

namespace fm::cli {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

double peakRssBytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) * 1024.0;  // Linux reports KiB
}

/// Re-runs the pipeline @p repeat times, after @p change and back again in turn (each run re-runs
/// the stages the change affects), and returns the wall time of each run. The options are left
/// changed when @p repeat is odd.
template <typename Change>
std::vector<double> latency(Pipeline& pipeline, Change change, int repeat) {
  const PipelineOptions before = pipeline.options();
  PipelineOptions after = before;
  change(after);
  std::vector<double> runs;
  for (int r = 0; r < repeat; ++r) {
    pipeline.setOptions(r % 2 == 0 ? after : before);
    const auto start = Clock::now();
    pipeline.run();
    runs.push_back(since(start));
  }
  return runs;
}

double median(std::vector<double> runs) {
  std::sort(runs.begin(), runs.end());
  const std::size_t n = runs.size();
  return n == 0 ? 0.0 : n % 2 ? runs[n / 2] : 0.5 * (runs[n / 2 - 1] + runs[n / 2]);
}

struct BenchFlags {
  std::string input, labels, out;
  int threads = 0;
  int repeat = 3;
  std::vector<int> labelsWanted;
  ParameterFlags params;
};

void runBench(const BenchFlags& flags) {
  const auto t0 = Clock::now();
  StudySource source = openStudy(flags.input, {});
  LabelImage::Pointer given;
  if (!flags.labels.empty()) given = loadLabelMap(flags.labels, source.study.ct.GetPointer());
  const double loadSeconds = since(t0);
  const auto size = source.study.ct->GetLargestPossibleRegion().GetSize();
  const double inputBytes = double(size[0]) * double(size[1]) * double(size[2]) * sizeof(float);

  Pipeline pipeline;
  pipeline.setStudy(source.study, given);
  PipelineOptions options = flags.params.options();
  options.contours.labels = flags.labelsWanted;
  pipeline.setOptions(options);
  const auto t1 = Clock::now();
  pipeline.run({}, nullptr, flags.threads);
  const double pipelineSeconds = since(t1);

  json j = {{"source", flags.input},
            {"grid", {size[0], size[1], size[2]}},
            {"input_bytes", inputBytes},
            {"threads", flags.threads},
            {"stages",
             {{"load", loadSeconds},
              {"segmentation", pipeline.seconds(Stage::Segmentation)},
              {"contours", pipeline.seconds(Stage::Contours)}}},
            {"pipeline_wall_seconds", pipelineSeconds}};
  StageSeconds sum{};
  double oursTotal = 0, mcTotal = 0, exportTotal = 0;
  std::size_t points = 0, triangles = 0, mcTriangles = 0;
  const fs::path scratch =
      fs::temp_directory_path() / ("fragmesh-bench-" + std::to_string(::getpid()));
  fs::create_directories(scratch);
  std::printf("%5s %5s %8s %9s %9s %9s %9s %7s\n", "label", "piece", "points", "triangles",
              "MC tris", "ours (s)", "MC (s)", "ratio");
  for (std::size_t i = 0; i < pipeline.pieces().size(); ++i) {
    const FragmentMesher& m = *pipeline.pieces()[i];
    double ours = pipeline.contourSeconds(i);
    for (Stage s : {Stage::Tree, Stage::Clusters, Stage::Patches, Stage::Sewing})
      ours += m.seconds()[index(s)];
    for (std::size_t s = 0; s < kStageCount; ++s) sum[s] += m.seconds()[s];
    // A piece the sewing left empty has no file to write (exportMesh refuses it): 0 s.
    const auto te = Clock::now();
    if (m.sewing().soup.size() > 0)
      exportMesh(m.cloud(), m.sewing().soup, scratch / "piece.stl", {});
    const double exportSeconds = m.sewing().soup.size() > 0 ? since(te) : 0.0;
    const McSurface mc = marchingCubes(pipeline.mask(i), m.cloud().frame);
    oursTotal += ours;
    mcTotal += mc.seconds;
    exportTotal += exportSeconds;
    points += m.cloud().size();
    triangles += m.sewing().soup.size();
    mcTriangles += mc.triangles.size();
    j["pieces"].push_back({{"label", m.contours().label},
                           {"piece", m.contours().piece},
                           {"contour_points", m.cloud().size()},
                           {"triangles", m.sewing().soup.size()},
                           {"mc_triangles", mc.triangles.size()},
                           {"contours_seconds", pipeline.contourSeconds(i)},
                           {"tree_seconds", m.seconds()[index(Stage::Tree)]},
                           {"clusters_seconds", m.seconds()[index(Stage::Clusters)]},
                           {"patches_seconds", m.seconds()[index(Stage::Patches)]},
                           {"sewing_seconds", m.seconds()[index(Stage::Sewing)]},
                           {"validation_seconds", m.seconds()[index(Stage::Validation)]},
                           {"export_seconds", exportSeconds},
                           {"ours_seconds", ours},
                           {"mc_seconds", mc.seconds},
                           {"ratio_to_mc", mc.seconds > 0 ? ours / mc.seconds : 0.0},
                           {"valid", m.report().valid()}});
    std::printf("%5d %5d %8zu %9zu %9zu %9.4f %9.4f %7.2f\n", m.contours().label,
                m.contours().piece, m.cloud().size(), m.sewing().soup.size(), mc.triangles.size(),
                ours, mc.seconds, mc.seconds > 0 ? ours / mc.seconds : 0.0);
  }
  fs::remove_all(scratch);
  for (Stage s : {Stage::Tree, Stage::Clusters, Stage::Patches, Stage::Sewing, Stage::Validation})
    j["stages"][toString(s)] = sum[index(s)];
  j["stages"]["export"] = exportTotal;

  // Live latencies: what a slider move in the viewer costs, the median of --repeat runs (one
  // run of a 100 k-point piece varies by 10-20 % on a busy machine).
  const int repeat = flags.repeat;
  const std::vector<double> resewRuns = latency(
      pipeline, [](PipelineOptions& o) { o.sewing.maxGapMm += 0.5; }, repeat);
  const std::vector<double> repatchRuns = latency(
      pipeline, [](PipelineOptions& o) { o.patches.finishFactor += 0.25; }, repeat);
  const std::vector<double> reclusterRuns = latency(
      pipeline,
      [&](PipelineOptions& o) {
        o.clusterDistanceMm =
            (o.clusterDistanceMm > 0 ? o.clusterDistanceMm
                                     : pipeline.pieces().front()->clusterDistanceMm()) +
            0.5;
      },
      repeat);
  const std::vector<double> retreeRuns = latency(
      pipeline, [](PipelineOptions& o) { o.tree.maxLeafPoints += 100; }, repeat);
  const double resew = median(resewRuns), repatch = median(repatchRuns),
               recluster = median(reclusterRuns), retree = median(retreeRuns);
  j["latency_seconds"] = {{"resew", resew},
                          {"repatch", repatch},
                          {"recluster", recluster},
                          {"remesh_from_contours", retree}};
  j["latency_runs_seconds"] = {{"resew", resewRuns},
                               {"repatch", repatchRuns},
                               {"recluster", reclusterRuns},
                               {"remesh_from_contours", retreeRuns}};
  j["totals"] = {{"contour_points", points},
                 {"triangles", triangles},
                 {"mc_triangles", mcTriangles},
                 {"ours_seconds", oursTotal},
                 {"mc_seconds", mcTotal},
                 {"ratio_to_mc", mcTotal > 0 ? oursTotal / mcTotal : 0.0},
                 {"seconds_per_point", points ? oursTotal / double(points) : 0.0},
                 {"peak_rss_bytes", peakRssBytes()},
                 {"peak_rss_over_input", peakRssBytes() / inputBytes}};
  std::printf(
      "total: %zu points, %zu triangles (MC %zu, %.2fx), ours %.3f s vs MC %.3f s (ratio %.2f), "
      "%.2f us/point\n",
      points, triangles, mcTriangles, mcTriangles ? double(triangles) / double(mcTriangles) : 0.0,
      oursTotal, mcTotal, mcTotal > 0 ? oursTotal / mcTotal : 0.0,
      points ? 1e6 * oursTotal / double(points) : 0.0);
  std::printf(
      "latency (median of %d): re-sew %.1f ms, re-patch %.1f ms, re-cluster %.1f ms, re-mesh from "
      "contours %.1f ms\n",
      repeat, 1e3 * resew, 1e3 * repatch, 1e3 * recluster, 1e3 * retree);
  std::printf("peak memory %.0f MiB = %.2fx the input volume (%.0f MiB as float)\n",
              peakRssBytes() / 1048576, peakRssBytes() / inputBytes, inputBytes / 1048576);
  if (!flags.out.empty()) {
    writeFileAtomically(
        flags.out, [&](std::ostream& out) { out << j.dump(1) << "\n"; },
        inputFiles(flags.input, &source.study, flags.labels));
  }
}

}  // namespace

void addBenchCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "bench", "Measure every stage, the live latencies and marching cubes on one study");
  auto flags = std::make_shared<BenchFlags>();
  cmd->add_option("INPUT", flags->input, "DICOM folder, volume file or phantom:KIND")->required();
  cmd->add_option("--labels", flags->labels, "label map to use instead of segmenting");
  cmd->add_option("--json", flags->out, "JSON file to write the measurements to");
  cmd->add_option("--label", flags->labelsWanted, "only these labels (repeatable)");
  cmd->add_option("--threads", flags->threads,
                  "pieces meshed at once (0 = one per core); the work within a piece uses every "
                  "core either way")
      ->capture_default_str();
  cmd->add_option("--repeat", flags->repeat,
                  "runs per live latency, after the change and back in turn; the median is "
                  "reported")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  flags->params.add(*cmd);
  cmd->callback([flags] { runBench(*flags); });
}

}  // namespace fm::cli
