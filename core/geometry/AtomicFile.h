#pragma once
/// @file AtomicFile.h
/// Writing a file so that readers see either the old file or the complete new one, never a
/// half-written one: the content goes to a temporary in the same folder, is flushed to disk, and
/// is renamed over the target. On any failure the temporary is removed and IoError names the cause.
#include <filesystem>
#include <functional>
#include <ostream>
#include <vector>

namespace fm {

/// Writes through @p write into @p path atomically.
/// @param protectedPaths  files that must never be overwritten (the user's inputs); naming one of
///                        them as @p path throws InputError before anything is written.
/// @throws IoError (folder missing or unwritable, disk full) / InputError (protected target)
void writeFileAtomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write,
                         const std::vector<std::filesystem::path>& protectedPaths = {});

/// Throws InputError when @p target is (after resolving links) one of @p protectedPaths.
void refuseToOverwrite(const std::filesystem::path& target,
                       const std::vector<std::filesystem::path>& protectedPaths);

}  // namespace fm
