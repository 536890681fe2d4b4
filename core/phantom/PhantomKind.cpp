#include "core/phantom/PhantomKind.h"

#include "core/geometry/Error.h"

#include <array>

namespace fm {
namespace {
constexpr std::array kKinds{PhantomKind::Patella, PhantomKind::LongBone, PhantomKind::Touching,
                            PhantomKind::Condyle, PhantomKind::Mixed};
}  // namespace

std::span<const PhantomKind> allPhantomKinds() {
  return kKinds;
}

std::string_view toString(PhantomKind kind) {
  switch (kind) {
    case PhantomKind::Patella:
      return "patella";
    case PhantomKind::LongBone:
      return "longbone";
    case PhantomKind::Touching:
      return "touching";
    case PhantomKind::Condyle:
      return "condyle";
    case PhantomKind::Mixed:
      return "mixed";
  }
  return "unknown";
}

std::string phantomKindNames() {
  std::string names;
  for (PhantomKind kind : kKinds) {
    if (!names.empty()) names += ", ";
    names += toString(kind);
  }
  return names;
}

PhantomKind parsePhantomKind(std::string_view name) {
  for (PhantomKind kind : kKinds)
    if (toString(kind) == name) return kind;
  throw InputError("unknown phantom kind '" + std::string(name) +
                   "'; valid kinds are: " + phantomKindNames());
}

}  // namespace fm
