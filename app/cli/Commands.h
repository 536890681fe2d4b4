#pragma once
/// @file Commands.h
/// The CLI's subcommands. Each registers its flags on the app and runs when selected.
#include <CLI/CLI.hpp>

namespace fm::cli {

void addInfoCommand(CLI::App& app);
void addPhantomCommand(CLI::App& app);
void addSegmentCommand(CLI::App& app);
void addContoursCommand(CLI::App& app);

}  // namespace fm::cli
