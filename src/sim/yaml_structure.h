// Structural checks of a scenario or sweep file that yaml-cpp 0.7 lets
// through silently, made on the parser's event stream (with line numbers)
// before the text is loaded into nodes:
//
//   - a key that appears twice in one mapping (yaml-cpp keeps the later),
//   - a mapping key that is not a plain value (a list, a mapping, an alias
//     or nothing),
//   - a quoted string that runs on over lines that look like keys (an
//     unterminated quote swallows the keys after it: yaml-cpp accepts a
//     quoted string that is still open at the end of the file),
//   - nesting deeper than kMaxYamlDepth levels (no scenario key is deeper
//     than four).
//
// Each failure is a ScenarioError "<source>: line N: ..." naming the line(s).
#pragma once

#include <string>

namespace auvdive {

constexpr int kMaxYamlDepth = 64;

// Throws ScenarioError on the first problem above; a text that is not
// valid YAML at all is left to the loader's own message (returns quietly),
// except for too deep nesting, which is reported as soon as it is seen.
void check_yaml_structure(const std::string& text, const std::string& source);

}  // namespace auvdive
