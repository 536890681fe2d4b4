#pragma once
/// @file ParameterFlags.h
/// CLI flags generated from the parameter table (core/pipeline/Parameters.h), so the CLI offers
/// exactly the options the viewer and the workspace file do.
#include "core/pipeline/Parameters.h"

#include <CLI/CLI.hpp>

#include <map>
#include <memory>
#include <string>

namespace fm::cli {

class ParameterFlags {
 public:
  /// Adds one flag per parameter of the given stages (all when @p stages is empty).
  void add(CLI::App& cmd, std::initializer_list<Stage> stages = {});
  /// The defaults with every flag the user gave applied (range-checked).
  PipelineOptions options() const;

 private:
  std::shared_ptr<std::map<std::string, std::string>> given_ =
      std::make_shared<std::map<std::string, std::string>>();
};

}  // namespace fm::cli
