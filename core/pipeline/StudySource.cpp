#include "core/pipeline/StudySource.h"

#include "core/geometry/Error.h"
#include "core/imaging/GridConversion.h"
#include "core/phantom/Phantom.h"

#include <filesystem>

namespace fm {

StudySource openStudy(const std::string& input, const LoadOptions& options) {
  StudySource source;
  constexpr std::string_view prefix = "phantom:";
  // A volume file or a phantom holds one series: a series asked of it is a mistake.
  std::error_code ec;
  if (options.seriesUid &&
      (input.starts_with(prefix) ||
       (std::filesystem::is_regular_file(input, ec) && lowerExtension(input) != ".dcm")))
    throw InputError("'" + input +
                     "' holds one series (it is not a DICOM folder): --series picks a series of "
                     "a DICOM folder; leave it out");
  if (input.starts_with(prefix)) {
    PhantomOptions phantomOptions;
    phantomOptions.kind = parsePhantomKind(std::string_view(input).substr(prefix.size()));
    phantomOptions.threads = 0;
    const Phantom phantom = makePhantom(phantomOptions);
    source.study.ct = toItkImage(phantom.ct);
    source.study.source = input;
    source.study.note = "synthetic " + std::string(toString(phantomOptions.kind)) + " phantom";
    source.truth = toItkImage(phantom.truth);
    return source;
  }
  source.study = loadStudy(input, options);
  return source;
}

}  // namespace fm
