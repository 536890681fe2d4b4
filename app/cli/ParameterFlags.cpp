#include "ParameterFlags.h"

#include "core/geometry/Error.h"

#include <algorithm>
#include <sstream>

namespace fm::cli {

void ParameterFlags::add(CLI::App& cmd, std::initializer_list<Stage> stages) {
  const PipelineOptions defaults;
  for (const Parameter& p : parameters()) {
    if (stages.size() && std::find(stages.begin(), stages.end(), p.stage) == stages.end()) continue;
    std::ostringstream help;
    help << p.help;
    if (!p.unit.empty() && p.kind != ParameterKind::Flag) help << " (" << p.unit << ")";
    help << " [default: ";
    if (p.kind == ParameterKind::Flag)
      help << (p.get(defaults) != 0 ? "true" : "false");
    else
      help << p.get(defaults);
    help << "]";
    const std::string key(p.key);
    auto given = given_;
    cmd.add_option_function<std::string>(
           "--" + std::string(p.flag), [given, key](const std::string& v) { (*given)[key] = v; },
           help.str())
        ->type_name(p.kind == ParameterKind::Flag
                        ? "BOOL"
                        : (p.kind == ParameterKind::Integer ? "INT" : "NUMBER"));
  }
}

PipelineOptions ParameterFlags::options() const {
  PipelineOptions options;
  for (const auto& [key, text] : *given_) {
    const Parameter& p = *findParameter(key);
    double value = 0;
    if (p.kind == ParameterKind::Flag) {
      if (text == "true" || text == "1" || text == "on" || text == "yes")
        value = 1;
      else if (text == "false" || text == "0" || text == "off" || text == "no")
        value = 0;
      else
        throw InputError("--" + std::string(p.flag) + " takes true or false, not '" + text + "'");
    } else {
      std::size_t used = 0;
      try {
        value = std::stod(text, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != text.size())
        throw InputError("--" + std::string(p.flag) + " takes a number, not '" + text + "'");
    }
    setParameter(options, p, value);
  }
  return options;
}

}  // namespace fm::cli
