#pragma once
/// @file Parameters.h
/// The one description of every user-facing parameter: the CLI builds its flags from it, the
/// viewer its tuning panel, the workspace file its keys. Adding an option here adds it to all
/// three, so they cannot drift apart.
#include "core/pipeline/PipelineOptions.h"

#include <span>
#include <string_view>

namespace fm {

enum class ParameterKind { Real, Integer, Flag };

struct Parameter {
  std::string_view key;    ///< workspace key, "stage.name_unit", e.g. "sewing.max_gap_mm"
  std::string_view flag;   ///< CLI flag without the dashes, e.g. "sewing-threshold"
  std::string_view label;  ///< viewer label
  std::string_view unit;   ///< "mm", "HU", "mm³", "points", or empty
  std::string_view help;   ///< tooltip and --help text
  Stage stage;             ///< the first stage a change re-runs
  ParameterKind kind;
  double min, max, step;  ///< valid range and the viewer's step
  double (*get)(const PipelineOptions&);
  void (*set)(PipelineOptions&, double);
};

/// Every parameter, in pipeline order.
std::span<const Parameter> parameters();

/// The parameter with this key, or nullptr.
const Parameter* findParameter(std::string_view key);

/// Sets @p p to @p value after checking its range. @throws InputError naming the parameter.
void setParameter(PipelineOptions& options, const Parameter& p, double value);

}  // namespace fm
