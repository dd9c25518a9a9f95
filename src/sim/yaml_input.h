// YAML input shared by scenario and sweep files: reading the file, the
// top-level mapping, --set values and setting a dotted path in a tree.
// Every failure is a ScenarioError naming the file or the --set text.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "src/sim/scenario.h"

namespace auvdive {

// The whole file; "<path>: cannot open the <what>" if it cannot be read.
std::string read_input_file(const std::string& path, const std::string& what);

// The text as a YAML mapping (empty text: an empty mapping);
// "<source>: not valid YAML: ..." or "<source>: expected a mapping of <what>",
// or one of check_yaml_structure's failures (duplicate keys, non-scalar
// keys, an unterminated quoted string, too deep nesting; yaml_structure.h).
YAML::Node parse_yaml_mapping(const std::string& text, const std::string& source,
                              const std::string& what);

// What a node is, for messages: 'text', a list, a mapping, nothing.
std::string describe_yaml(const YAML::Node& n);

// Throws "<source>: <key>: expected <what>, got <describe_yaml(got)>
// (line N)"; without the line when source is a --set text ("--set k=v").
[[noreturn]] void fail_expected(const std::string& source, const std::string& key,
                                const std::string& what, const YAML::Node& got);

// Throws "<source>: <key>: unknown <what> (line N); expected one of:
// <expected>", the line that of key_node when it has one.
[[noreturn]] void fail_unknown(const std::string& source, const std::string& key,
                               const YAML::Node& key_node, const std::string& expected,
                               const std::string& what = "key");

// A scalar that reads whole as a number (strtod: inf and nan too) into *out.
bool read_number(const YAML::Node& n, double* out);
// true/yes/on or false/no/off into *out.
bool read_bool(const YAML::Node& n, bool* out);

// The dot-separated names of a key path, as std::getline splits it.
std::vector<std::string> split_key_path(const std::string& path);

// The value of a --set override as YAML.
YAML::Node parse_override_value(const Override& o);

// Sets root[parts[0]][parts[1]]... = value, creating mappings on the way
// where a key is missing or null (or a scalar, if replace_scalars). Throws
// ScenarioError(error) where a non-mapping value is in the way.
void set_yaml_path(YAML::Node root, const std::vector<std::string>& parts, const YAML::Node& value,
                   bool replace_scalars, const std::string& error);

}  // namespace auvdive
