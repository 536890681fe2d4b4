// fragmesh-cli mesh: the headless main job. CT (or labels) → one closed mesh per fragment piece,
// exported, with a JSON report whose keys are stable (later tools read them).
#include "Commands.h"
#include "ParameterFlags.h"
#include "core/compare/MarchingCubes.h"
#include "core/geometry/AtomicFile.h"
#include "core/geometry/Error.h"
#include "core/mesh/Export.h"
#include "core/pipeline/Pipeline.h"
#include "core/pipeline/StudySource.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <iostream>

namespace fm::cli {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct MeshFlags {
  std::string input, series, labels, out, format = "stl", report, frame = "lps";
  bool compareMc = false, quiet = false;
  ParameterFlags params;
};

json sewingJson(const SewingResult& s) {
  json kinds = json::object();
  for (std::size_t k = 0; k < kSewKindCount; ++k)
    kinds[toString(static_cast<SewKind>(k))] = {{"steps", s.counts.stepsByKind[k]},
                                                {"triangles", s.counts.trianglesByKind[k]}};
  return {{"steps", s.steps.size()},
          {"by_kind", kinds},
          {"fallback_loops", s.counts.fallbackLoops},
          {"open_loops", s.counts.openLoops},
          {"rejected_fills", s.counts.rejectedFills},
          {"deferred_gaps", s.counts.deferredGaps},
          {"pruned_patch_triangles", s.counts.prunedPatchTriangles},
          {"crossing_fills", s.counts.crossingFills},
          {"repair_rounds", s.counts.repairRounds},
          {"repaired_triangles", s.counts.repairedTriangles},
          {"unrepaired", s.counts.unrepaired},
          {"flat_contours", s.counts.flatContours},
          {"dropped_flat_pieces", s.counts.flatPiecesDropped},
          {"polished_fans", s.counts.polishedFans},
          {"strategy", s.counts.strategy},
          {"seam_fallback", s.counts.seamFallback},
          {"strategies_run", s.counts.strategiesRun},
          {"crossing_tests", s.counts.crossingTests},
          {"work_limit_reached", s.counts.workLimitReached}};
}

json patchJson(const FragmentMesher& m) {
  const PatchStats& p = m.patchStats();
  return {{"clusters", m.clusters().size()},
          {"slice_pairs", p.slicePairs},
          {"one_to_one", p.oneToOne},
          {"one_to_two", p.oneToTwo},
          {"two_to_two", p.twoToTwo},
          {"n_to_m", p.nToM},
          {"branch_ends", p.branchEnds},
          {"isolated_runs_absorbed", m.absorbedRuns()},
          {"uncovered_points", p.uncoveredPoints},
          {"non_manifold_edges", p.nonManifoldEdges},
          {"overused_dropped", p.overusedDropped},
          {"triangles", p.triangles}};
}

// How far apart the two surfaces are, each way, and where: a planner looks there first.
// None when either surface has no triangle (ours, for a piece the sewing left empty): the keys
// stay, null.
json distanceJson(const std::optional<DistanceReport>& measured, Frame frame) {
  if (!measured)
    return {{"hausdorff_mm", nullptr},        {"mean_distance_mm", nullptr},
            {"mesh_to_mc_mm", nullptr},       {"mc_to_mesh_mm", nullptr},
            {"farthest_on_mesh_mm", nullptr}, {"farthest_on_mc_mm", nullptr}};
  const DistanceReport& d = *measured;
  const auto point = [frame](const Vec3& p) {
    const Vec3 q = inFrame(p, frame);
    return json::array({q.x(), q.y(), q.z()});
  };
  return {{"hausdorff_mm", d.hausdorffMm},
          {"mean_distance_mm", d.meanMm},
          {"mesh_to_mc_mm", d.maxAToBMm},
          {"mc_to_mesh_mm", d.maxBToAMm},
          {"farthest_on_mesh_mm", point(d.farthestOnA)},
          {"farthest_on_mc_mm", point(d.farthestOnB)}};
}

void runMesh(const MeshFlags& flags) {
  const auto start = std::chrono::steady_clock::now();
  PipelineOptions options = flags.params.options();
  const auto format = formatFromExtension("x." + flags.format);
  if (!format)
    throw InputError("--format must be stl, ply, obj or vtp, not '" + flags.format + "'");
  if (flags.frame != "lps" && flags.frame != "ras") throw InputError("--frame must be lps or ras");
  std::error_code ec;
  const bool created = !fs::exists(flags.out, ec);
  fs::create_directories(flags.out, ec);
  if (ec || !fs::is_directory(flags.out))
    throw IoError("cannot create the output folder '" + flags.out +
                  "': " + (ec ? ec.message() : "a file is in the way"));
  // A run that fails before exporting anything leaves no empty folder it made behind.
  struct RemoveIfEmpty {
    fs::path folder;
    bool armed;
    ~RemoveIfEmpty() {
      std::error_code ignored;
      if (armed && fs::is_empty(folder, ignored)) fs::remove(folder, ignored);
    }
  } cleanup{flags.out, created};
  // The report must not land on an export of this run (fragment-LLL-P.FORMAT in --out).
  if (!flags.report.empty()) {
    const fs::path report(flags.report);
    const std::string name = report.filename().string();
    std::error_code same;
    const fs::path folder = report.has_parent_path() ? report.parent_path() : fs::path(".");
    if (!fs::is_directory(folder, same))
      throw IoError("cannot write the report '" + flags.report + "': folder '" + folder.string() +
                    "' does not exist");
    if (fs::is_directory(report, same))
      throw IoError("cannot write the report '" + flags.report + "': it is a folder");
    if (name.starts_with("fragment-") && name.ends_with("." + flags.format) &&
        sameFile(folder, flags.out))
      throw InputError("--report '" + flags.report +
                       "' has the name of a mesh this run exports to --out; choose another "
                       "report name");
  }

  LoadOptions load;
  if (!flags.series.empty()) load.seriesUid = flags.series;
  StudySource source = openStudy(flags.input, load);
  LabelImage::Pointer given;
  if (!flags.labels.empty()) given = loadLabelMap(flags.labels, source.study.ct.GetPointer());
  const std::vector<fs::path> inputs = inputFiles(flags.input, &source.study, flags.labels);
  if (!flags.report.empty()) refuseProtectedTarget(flags.report, inputs);
  Pipeline pipeline;
  pipeline.setStudy(source.study, given);
  pipeline.setOptions(options);
  pipeline.run([&](const ProgressReport& r) {
    if (!flags.quiet && r.stage != Stage::Sewing)
      std::fprintf(stderr, "fragmesh-cli: %s...\n", toString(r.stage));
  });

  json report = {{"source", flags.input},
                 {"frame", flags.frame == "ras" ? "RAS" : "LPS"},
                 {"unit", "mm"},
                 {"segmentation_seconds", pipeline.seconds(Stage::Segmentation)},
                 {"labels_given", pipeline.labelsGiven()}};
  for (const Parameter& p : parameters()) report["options"][std::string(p.key)] = p.get(options);
  json pieces = json::array();
  json totals = {{"pieces", 0},   {"valid", 0},     {"contour_points", 0},
                 {"vertices", 0}, {"triangles", 0}, {"seconds", 0.0}};
  if (flags.compareMc) totals["mc_triangles"] = 0, totals["mc_seconds"] = 0.0;
  bool allValid = true;
  AtomicFileSet meshes;  // renamed into place together once every piece is written
  std::printf("%5s %5s %9s %8s %8s %9s %6s %8s %5s %10s%s\n", "label", "piece", "voxels", "points",
              "verts", "triangles", "closed", "manifold", "self", "volume cm3",
              flags.compareMc ? "   MC tris  MC cm3  Hausdorff  outer cm3  Hausdorff" : "");
  for (std::size_t i = 0; i < pipeline.pieces().size(); ++i) {
    const FragmentMesher& m = *pipeline.pieces()[i];
    const MeshReport& r = m.report();
    double seconds = pipeline.contourSeconds(i);
    for (Stage s : {Stage::Tree, Stage::Clusters, Stage::Patches, Stage::Sewing})
      seconds += m.seconds()[index(s)];
    json pj = {{"label", m.contours().label},
               {"piece", m.contours().piece},
               {"voxels", m.contours().voxels},
               {"slot_voxels_filled", m.contours().slotVoxelsFilled},
               {"contour_points", m.cloud().size()},
               {"vertices", r.vertices},
               {"triangles", r.triangles},
               {"closed", r.closed},
               {"manifold", r.manifold},
               {"outward", r.outward},
               {"boundary_edges", r.boundaryEdges},
               {"non_manifold_edges", r.nonManifoldEdges},
               {"non_manifold_vertices", r.nonManifoldVertices},
               {"self_intersections", r.selfIntersections},
               {"components", r.components},
               {"vertices_off_contours", r.verticesOffContours},
               {"volume_mm3", r.volumeMm3},
               {"area_mm2", r.areaMm2},
               {"seconds", seconds},
               {"validation_seconds", m.seconds()[index(Stage::Validation)]},
               {"patches", patchJson(m)},
               {"sewing", sewingJson(m.sewing())}};
    // Only a mesh that passes every check is exported: a broken surface must not reach a planner.
    if (r.valid()) {
      char name[64];
      std::snprintf(name, sizeof name, "fragment-%03d-%d.%s", m.contours().label,
                    m.contours().piece, flags.format.c_str());
      const fs::path file = fs::path(flags.out) / name;
      ExportOptions eo;
      eo.format = format;
      eo.frame = flags.frame == "ras" ? Frame::Ras : Frame::Lps;
      eo.protectedPaths = inputs;
      eo.stage = &meshes;
      exportMesh(m.cloud(), m.sewing().soup, file, eo);
      pj["mesh_file"] = file.string();
      totals["valid"] = totals["valid"].get<int>() + 1;
    } else {
      pj["mesh_file"] = nullptr;
      pj["error"] = r.triangles == 0 ? m.emptyMeshReason(options.contours.simplifyToleranceMm)
                                     : std::string(
                                           "the mesh failed validation (see "
                                           "closed/manifold/self_intersections); not exported") +
                                           (m.sewing().counts.workLimitReached
                                                ? "; its sewing stopped at its work limit (raise "
                                                  "--sewing-effort)"
                                                : "");
      if (r.triangles == 0)
        std::fprintf(stderr, "fragmesh-cli: label %d piece %d not meshed: %s\n", m.contours().label,
                     m.contours().piece, pj["error"].get<std::string>().c_str());
      allValid = false;
    }
    char mcText[96] = "";
    if (flags.compareMc) {
      std::vector<Vec3> positions = positionsOf(m.cloud());
      const McComparison mc = compareWithMarchingCubes(
          pipeline.mask(i), m.cloud().frame, SurfaceView{positions, m.sewing().soup.triangles});
      const Frame frame = flags.frame == "ras" ? Frame::Ras : Frame::Lps;
      json outer = {{"triangles", mc.outer.triangles},
                    {"volume_mm3", mc.outer.volumeMm3},
                    {"voxel_volume_mm3", mc.outer.voxelVolumeMm3}};
      outer.update(distanceJson(mc.outer.distance, frame));
      pj["mc"] = {{"triangles", mc.triangles},
                  {"vertices", mc.vertices},
                  {"seconds", mc.seconds},
                  {"volume_mm3", mc.volumeMm3},
                  {"outer", std::move(outer)}};
      pj["mc"].update(distanceJson(mc.distance, frame));
      totals["mc_triangles"] = totals["mc_triangles"].get<std::size_t>() + mc.triangles;
      totals["mc_seconds"] = totals["mc_seconds"].get<double>() + mc.seconds;
      const auto hausdorff = [](const std::optional<DistanceReport>& d) {
        return d ? d->hausdorffMm : std::nan("");
      };
      std::snprintf(mcText, sizeof mcText, " %9zu %7.2f %9.3f %10.2f %9.3f", mc.triangles,
                    mc.volumeMm3 / 1000, hausdorff(mc.distance), mc.outer.volumeMm3 / 1000,
                    hausdorff(mc.outer.distance));
    }
    std::printf("%5d %5d %9lld %8zu %8zu %9zu %6s %8s %5zu %10.2f%s\n", m.contours().label,
                m.contours().piece, static_cast<long long>(m.contours().voxels), m.cloud().size(),
                r.vertices, r.triangles, r.closed ? "yes" : "NO", r.manifold ? "yes" : "NO",
                r.selfIntersections, r.volumeMm3 / 1000, mcText);
    if (m.sewing().counts.workLimitReached)
      std::fprintf(stderr,
                   "fragmesh-cli: label %d piece %d: the sewing stopped at its work limit "
                   "(--sewing-effort %g per contour point, %zu points, at least 1000 counted: "
                   "%zu exact crossing tests); %s\n",
                   m.contours().label, m.contours().piece, options.sewing.workPerPoint,
                   m.cloud().size(), m.sewing().counts.crossingTests,
                   r.valid() ? "its mesh passed every check all the same"
                             : "a longer search may mend what failed: raise --sewing-effort, "
                               "or 0 for no limit");
    totals["pieces"] = totals["pieces"].get<int>() + 1;
    totals["contour_points"] = totals["contour_points"].get<std::size_t>() + m.cloud().size();
    totals["vertices"] = totals["vertices"].get<std::size_t>() + r.vertices;
    totals["triangles"] = totals["triangles"].get<std::size_t>() + r.triangles;
    totals["seconds"] = totals["seconds"].get<double>() + seconds;
    pieces.push_back(std::move(pj));
  }
  json problems = json::array();
  for (const PieceProblem& p : pipeline.problems()) {
    problems.push_back({{"label", p.label}, {"piece", p.piece}, {"message", p.message}});
    std::fprintf(stderr, "fragmesh-cli: label %d piece %d not meshed: %s\n", p.label, p.piece,
                 p.message.c_str());
  }
  meshes.commit();
  cleanup.armed = false;  // the run went through: its folder stays, even with nothing valid
  report["pieces"] = std::move(pieces);
  report["skipped"] = std::move(problems);
  report["totals"] = totals;
  report["wall_seconds"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!flags.report.empty())
    writeFileAtomically(
        flags.report, [&](std::ostream& out) { out << report.dump(1) << "\n"; }, inputs);
  if (!allValid)
    throw PartialResult(
        std::string("some pieces failed validation and were not exported") +
        (flags.report.empty() ? " (give --report FILE.json to see why)" : " (see the report)"));
}

}  // namespace

void addMeshCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "mesh", "Build one closed mesh per fragment piece, export it, report on it");
  auto flags = std::make_shared<MeshFlags>();
  cmd->add_option("INPUT", flags->input,
                  "DICOM folder, volume file (.nii, .nii.gz, .nrrd, .mha) or phantom:KIND")
      ->required();
  cmd->add_option("--series", flags->series, "DICOM series UID (default: the largest series)");
  cmd->add_option("--labels", flags->labels,
                  "label map to use instead of segmenting (one label per fragment)");
  cmd->add_option("--out", flags->out, "folder for the meshes")->required();
  cmd->add_option("--format", flags->format, "stl, ply, obj or vtp")->capture_default_str();
  cmd->add_option("--frame", flags->frame,
                  "coordinate frame of the exported meshes: lps (ITK, DICOM) or ras (3D Slicer)")
      ->capture_default_str();
  cmd->add_option("--report", flags->report, "JSON report to write");
  cmd->add_flag("--compare-mc", flags->compareMc,
                "compare each piece with VTK's discrete flying edges on its mask");
  cmd->add_flag("--quiet", flags->quiet, "no progress messages");
  flags->params.add(*cmd);
  cmd->callback([flags] { runMesh(*flags); });
}

}  // namespace fm::cli
