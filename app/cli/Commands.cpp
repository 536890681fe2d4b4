#include "Commands.h"

#include "ParameterFlags.h"
#include "core/geometry/AtomicFile.h"
#include "core/geometry/Error.h"
#include "core/imaging/ContourExtraction.h"
#include "core/imaging/GridConversion.h"
#include "core/imaging/ImageWrite.h"
#include "core/imaging/MemoryGuard.h"
#include "core/imaging/Segmentation.h"
#include "core/phantom/Phantom.h"
#include "core/pipeline/StudySource.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <memory>

namespace fm::cli {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json gridJson(const HuImage& ct) {
  const auto size = ct.GetLargestPossibleRegion().GetSize();
  const GridFrame f = gridFrameOf(ct);
  json dir = json::array();
  for (int r = 0; r < 3; ++r)
    dir.push_back({f.direction(r, 0), f.direction(r, 1), f.direction(r, 2)});
  return {{"size", {size[0], size[1], size[2]}},
          {"spacing_mm", {f.spacing[0], f.spacing[1], f.spacing[2]}},
          {"origin_mm", {f.origin[0], f.origin[1], f.origin[2]}},
          {"direction", dir},
          {"frame", "LPS"}};
}

/// Refuses two output options that name one file (the second write would replace the first).
void refuseSameOutput(const std::string& a, const std::string& b, const char* flagA,
                      const char* flagB) {
  if (!a.empty() && !b.empty() && sameFile(a, b))
    throw InputError(std::string(flagA) + " and " + flagB + " both name '" + a +
                     "'; give them different files");
}

void writeJson(const fs::path& path, const json& j, const std::vector<fs::path>& inputs) {
  writeFileAtomically(
      path, [&](std::ostream& out) { out << j.dump(1) << "\n"; }, inputs);
}

struct Labelled {
  StudySource source;
  LabelImage::Pointer labels;
  std::vector<FragmentInfo> fragments;
  bool segmented = false;
};

Labelled labelStudy(const std::string& input, const std::string& labelsPath,
                    const std::string& series, const SegmentationOptions& options) {
  LoadOptions load;
  if (!series.empty()) load.seriesUid = series;
  Labelled out;
  out.source = openStudy(input, load);
  if (!labelsPath.empty()) {
    out.labels = loadLabelMap(labelsPath, out.source.study.ct.GetPointer());
    out.fragments = labelSizes(*out.labels);
    if (out.fragments.empty())
      throw InputError("label map '" + labelsPath + "' holds no label (every voxel is 0)");
  } else {
    Segmentation seg = segmentFragments(*out.source.study.ct, options);
    out.labels = seg.labels;
    out.fragments = seg.fragments;
    out.segmented = true;
  }
  return out;
}

void printFragments(const std::vector<FragmentInfo>& fragments) {
  std::printf("%6s %12s %14s\n", "label", "voxels", "volume (cm³)");
  for (const auto& f : fragments)
    std::printf("%6d %12lld %14.2f\n", f.label, static_cast<long long>(f.voxels),
                f.volumeMm3 / 1000);
}

}  // namespace

void addInfoCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("info", "Describe a study: series, grid, spacing, HU range");
  struct Flags {
    std::string input, series;
    bool json = false;
  };
  auto flags = std::make_shared<Flags>();
  cmd->add_option("INPUT", flags->input,
                  "DICOM folder, volume file (.nii, .nii.gz, .nrrd, .mha) or phantom:KIND")
      ->required();
  cmd->add_option("--series", flags->series, "DICOM series UID (default: the largest series)");
  cmd->add_flag("--json", flags->json, "print JSON instead of text");
  cmd->callback([flags] {
    LoadOptions load;
    if (!flags->series.empty()) load.seriesUid = flags->series;
    const StudySource src = openStudy(flags->input, load);
    const Study& s = src.study;
    const auto [lo, hi] = valueRange(*s.ct);
    json j = {{"source", s.source.string()},
              {"grid", gridJson(*s.ct)},
              {"values", {{"unit", "HU"}, {"min", lo}, {"max", hi}}}};
    if (!s.seriesUid.empty()) {
      j["series_uid"] = s.seriesUid;
      j["series_description"] = s.seriesDescription;
      for (const DicomSeries& d : s.allSeries)
        j["all_series"].push_back({{"uid", d.uid},
                                   {"description", d.description},
                                   {"modality", d.modality},
                                   {"slices", d.files.size()}});
    }
    if (!s.note.empty()) j["note"] = s.note;
    if (flags->json) {
      std::cout << j.dump(2) << "\n";
      return;
    }
    const auto size = s.ct->GetLargestPossibleRegion().GetSize();
    const GridFrame f = gridFrameOf(*s.ct);
    std::printf("source:   %s\n", s.source.string().c_str());
    for (const DicomSeries& d : s.allSeries)
      std::printf("series:   %s %s (%s, %zu slices)%s\n", d.uid == s.seriesUid ? "*" : " ",
                  d.uid.c_str(), d.description.empty() ? "no description" : d.description.c_str(),
                  d.files.size(), d.uid == s.seriesUid ? "  <- loaded" : "");
    std::printf("grid:     %zu x %zu x %zu voxels\n", size[0], size[1], size[2]);
    std::printf("spacing:  %.4g x %.4g x %.4g mm\n", f.spacing[0], f.spacing[1], f.spacing[2]);
    std::printf("origin:   (%.2f, %.2f, %.2f) mm, LPS\n", f.origin[0], f.origin[1], f.origin[2]);
    std::printf("values:   %.0f .. %.0f HU\n", lo, hi);
    if (!s.note.empty()) std::printf("note:     %s\n", s.note.c_str());
  });
}

void addPhantomCommand(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("phantom", "Write a synthetic CT phantom (and its true fragment labels)");
  struct Flags {
    PhantomOptions options;
    std::string kind = "patella", out, labelsOut;
    std::vector<int> size;
    std::vector<double> spacing;
  };
  auto flags = std::make_shared<Flags>();
  cmd->add_option("--kind", flags->kind, "one of: " + phantomKindNames())->capture_default_str();
  cmd->add_option("--out", flags->out, "CT volume to write (.nii.gz, .nii, .nrrd, .mha)")
      ->required();
  cmd->add_option("--labels-out", flags->labelsOut, "true fragment labels to write");
  cmd->add_option("--size", flags->size, "grid size in voxels: X Y Z")->expected(3);
  cmd->add_option("--spacing", flags->spacing, "voxel spacing in mm: X Y Z")->expected(3);
  cmd->add_option("--seed", flags->options.seed, "random seed")->capture_default_str();
  cmd->add_option("--noise", flags->options.noiseHu, "noise standard deviation (HU)")
      ->capture_default_str();
  cmd->callback([flags] {
    PhantomOptions o = flags->options;
    o.kind = parsePhantomKind(flags->kind);
    o.threads = 0;
    if (!flags->size.empty()) o.size = {flags->size[0], flags->size[1], flags->size[2]};
    if (!flags->spacing.empty())
      o.spacingMm = Vec3(flags->spacing[0], flags->spacing[1], flags->spacing[2]);
    refuseSameOutput(flags->out, flags->labelsOut, "--out", "--labels-out");
    checkImageTarget(flags->out);
    if (!flags->labelsOut.empty()) checkImageTarget(flags->labelsOut);
    // The CT (float), its true labels and the CT's copy for the writer, before any is made: a
    // grid past the machine's memory is refused instead of ending in the kernel's OOM killer.
    const std::uint64_t voxels = std::uint64_t(std::max(o.size[0], 0)) *
                                 std::uint64_t(std::max(o.size[1], 0)) *
                                 std::uint64_t(std::max(o.size[2], 0));
    checkMemory(voxels * (2 * sizeof(float) + sizeof(std::uint16_t)), 0,
                "phantom of " + std::to_string(o.size[0]) + " x " + std::to_string(o.size[1]) +
                    " x " + std::to_string(o.size[2]) + " voxels (choose a smaller --size)");
    const Phantom phantom = makePhantom(o);
    writeImage(*toItkImage(phantom.ct), flags->out);
    if (!flags->labelsOut.empty()) writeImage(*toItkImage(phantom.truth), flags->labelsOut);
    std::cout << describe(phantom);
  });
}

void addSegmentCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("segment", "Segment bone and separate it into fragments");
  struct Flags {
    std::string input, series, out, truth, report;
    ParameterFlags params;
  };
  auto flags = std::make_shared<Flags>();
  cmd->add_option("INPUT", flags->input, "DICOM folder, volume file or phantom:KIND")->required();
  cmd->add_option("--series", flags->series, "DICOM series UID");
  cmd->add_option("--out", flags->out, "label map to write (.nii.gz, .nrrd, .mha)");
  cmd->add_option("--truth", flags->truth,
                  "ground-truth label map: report the Dice overlap per label");
  cmd->add_option("--report", flags->report, "JSON report to write");
  flags->params.add(*cmd, {Stage::Segmentation});
  cmd->callback([flags] {
    const PipelineOptions options = flags->params.options();
    refuseSameOutput(flags->out, flags->report, "--out", "--report");
    if (!flags->out.empty()) checkImageTarget(flags->out);
    Labelled l = labelStudy(flags->input, "", flags->series, options.segmentation);
    printFragments(l.fragments);
    json report = {{"source", flags->input},
                   {"threshold_hu", options.segmentation.thresholdHu},
                   {"separation_contact", options.segmentation.separationContact}};
    for (const auto& f : l.fragments)
      report["fragments"].push_back(
          {{"label", f.label}, {"voxels", f.voxels}, {"volume_mm3", f.volumeMm3}});
    LabelImage::Pointer truth = l.source.truth;
    if (!flags->truth.empty()) truth = loadLabelMap(flags->truth, l.source.study.ct.GetPointer());
    if (truth) {
      std::printf("\n%6s %8s %14s %8s\n", "truth", "matched", "volume (cm³)", "Dice");
      for (const DiceMatch& m : compareWithTruth(*l.labels, *truth)) {
        std::printf("%6d %8d %14.2f %8.4f\n", m.truthLabel, m.matchedLabel, m.truthMm3 / 1000,
                    m.dice);
        report["dice"].push_back({{"truth_label", m.truthLabel},
                                  {"matched_label", m.matchedLabel},
                                  {"truth_volume_mm3", m.truthMm3},
                                  {"dice", m.dice}});
      }
    }
    const std::vector<fs::path> inputs = inputFiles(flags->input, &l.source.study, flags->truth);
    if (!flags->out.empty()) {
      refuseProtectedTarget(flags->out, inputs);
      writeImage(*l.labels, flags->out);
    }
    if (!flags->report.empty()) writeJson(flags->report, report, inputs);
  });
}

void addContoursCommand(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("contours", "Extract each fragment's outer contours, slice by slice");
  struct Flags {
    std::string input, series, labels, out;
    ParameterFlags params;
    std::vector<int> labelsWanted;
  };
  auto flags = std::make_shared<Flags>();
  cmd->add_option("INPUT", flags->input, "DICOM folder, volume file or phantom:KIND")->required();
  cmd->add_option("--series", flags->series, "DICOM series UID");
  cmd->add_option("--labels", flags->labels,
                  "label map to use instead of segmenting (one label per fragment)");
  cmd->add_option("--out", flags->out, "contours JSON to write")->required();
  cmd->add_option("--label", flags->labelsWanted, "only these labels (repeatable)");
  flags->params.add(*cmd, {Stage::Segmentation, Stage::Contours});
  cmd->callback([flags] {
    PipelineOptions options = flags->params.options();
    options.contours.labels = flags->labelsWanted;
    std::vector<fs::path> inputs = {flags->input};
    if (!flags->labels.empty()) inputs.emplace_back(flags->labels);
    refuseProtectedTarget(flags->out, inputs);
    Labelled l = labelStudy(flags->input, flags->labels, flags->series, options.segmentation);
    inputs = inputFiles(flags->input, &l.source.study, flags->labels);
    refuseProtectedTarget(flags->out, inputs);  // now with the files the input stands for
    const std::vector<FragmentContours> all = extractContours(*l.labels, options.contours);
    if (all.empty() && !flags->labelsWanted.empty()) {
      std::string present;
      for (const FragmentInfo& f : l.fragments)
        present += (present.empty() ? "" : ", ") + std::to_string(f.label);
      throw InputError(
          "none of the labels asked for (--label) has a piece to contour; the "
          "study's labels are " +
          (present.empty() ? std::string("none") : present));
    }
    json j = {{"source", flags->input},
              {"frame", "LPS"},
              {"unit", "mm"},
              {"grid", gridJson(*l.source.study.ct)}};
    j["fragments"] = json::array();
    std::printf("%6s %6s %10s %8s %10s %8s\n", "label", "piece", "voxels", "slices", "points",
                "inner");
    for (const FragmentContours& f : all) {
      json fj = {{"label", f.label},
                 {"piece", f.piece},
                 {"voxels", f.voxels},
                 {"removed_inner", f.inner.size()}};
      fj["contours"] = json::array();
      std::set<int> slices;
      for (const Contour& c : f.contours) {
        json pts = json::array();
        for (const Vec3& p : c.points) pts.push_back({p.x(), p.y(), p.z()});
        fj["contours"].push_back({{"slice", c.slice}, {"points", std::move(pts)}});
        slices.insert(c.slice);
      }
      fj["slices"] = slices.size();
      fj["points"] = f.pointCount();
      std::printf("%6d %6d %10lld %8zu %10zu %8zu\n", f.label, f.piece,
                  static_cast<long long>(f.voxels), slices.size(), f.pointCount(), f.inner.size());
      j["fragments"].push_back(std::move(fj));
    }
    writeJson(flags->out, j, inputs);
  });
}

}  // namespace fm::cli
