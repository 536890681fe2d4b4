#pragma once
/// @file PhantomKind.h
/// The scenes the phantom generator can build, and their names for the CLI's --kind.
#include <span>
#include <string>
#include <string_view>

namespace fm {

enum class PhantomKind {
  Patella,   ///< one patella: the method paper's example and the README's default input
  LongBone,  ///< a tibia-like long bone broken into 2 or 3 displaced fragments with gaps
  Touching,  ///< a long bone broken into 2 fragments that touch over part of the fracture
  Condyle,   ///< a distal femur: two condyles and a deep intercondylar notch (concave)
  Mixed,     ///< a patella, a 2-fragment long bone and a distal femur, apart from each other
};

/// Every kind, in the order they are listed to users.
std::span<const PhantomKind> allPhantomKinds();

/// CLI name of a kind: "patella", "longbone", "touching", "condyle", "mixed".
std::string_view toString(PhantomKind kind);

/// The valid names, comma separated ("patella, longbone, ..."), for help texts and errors.
std::string phantomKindNames();

/// Parses a CLI name (case-sensitive, as printed by toString).
/// @throws InputError naming the valid kinds when name is not one of them
PhantomKind parsePhantomKind(std::string_view name);

}  // namespace fm
