// Scenario files (TOML, toml++): the built-ins, the reader with `key=value` overrides, and the
// resolved writer. Unknown keys, wrong types, out-of-range values and a missing file throw
// InputError naming the file, the key, the value and what was expected.
#pragma once

#include <string>
#include <vector>

#include "app/sim/scenario.h"

namespace qs::app {

// The built-in names in assets/scenarios/.
std::vector<std::string> builtinScenarios();
// Path of a built-in's file, or "" if there is none by that name.
std::string builtinScenarioPath(const std::string& name);
// First line of a built-in's `scenario.description`.
std::string builtinDescription(const std::string& name);

// Reads a scenario file (built-in name or path) and applies `key=value` overrides in order.
Scenario readScenario(const std::string& name_or_path, const std::vector<std::string>& sets);
// Parses scenario text (for tests); `source` names it in messages.
Scenario parseScenario(const std::string& text, const std::string& source,
                       const std::vector<std::string>& sets = {});
// Every key with its value, as TOML that parseScenario reads back to the same Scenario.
std::string resolvedToml(const Scenario& s);
// A file under the program's assets/ (QS_ASSETS_DIR overrides where they are).
std::string assetPath(const std::string& relative);
// Every documented key, "section.key", in file order.
std::vector<std::string> scenarioKeys();
// The range the reader enforces on a numeric key (per component for arrays), as the range column
// of docs/scenario.md begins: "> 0, ≤ 1e12" or "0–0.49"; "" for keys without one (strings,
// booleans, cells, faces, sources), whose checks the docs describe in words.
std::string keyRange(const std::string& key);

}  // namespace qs::app
