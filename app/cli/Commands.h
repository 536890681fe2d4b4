#pragma once
/// @file Commands.h
/// The CLI's subcommands. Each registers its flags on the app and runs when selected.
#include <CLI/CLI.hpp>

#include <stdexcept>

namespace fm::cli {

void addInfoCommand(CLI::App& app);
void addPhantomCommand(CLI::App& app);
void addSegmentCommand(CLI::App& app);
void addContoursCommand(CLI::App& app);
void addMeshCommand(CLI::App& app);
void addBenchCommand(CLI::App& app);

/// Some pieces were meshed and exported, others not: exit code 3, documented in the README.
class PartialResult : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace fm::cli
