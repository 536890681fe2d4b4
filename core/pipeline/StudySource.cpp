#include "core/pipeline/StudySource.h"

#include "core/geometry/Error.h"
#include "core/imaging/GridConversion.h"
#include "core/phantom/Phantom.h"

namespace fm {

StudySource openStudy(const std::string& input, const LoadOptions& options) {
  StudySource source;
  constexpr std::string_view prefix = "phantom:";
  if (input.starts_with(prefix)) {
    if (options.seriesUid)
      throw InputError("'" + input +
                       "' is a phantom, which has one series: --series picks a series of a "
                       "DICOM folder; leave it out");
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
