#include "src/sim/yaml_input.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "src/sim/yaml_structure.h"

namespace auvdive {

std::string read_input_file(const std::string& path, const std::string& what) {
  // a directory opens as a stream that reads nothing: it would pass for an
  // empty file (all defaults)
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw ScenarioError(path + ": is a directory, not the " + what);
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path + ": cannot open the " + what);
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw ScenarioError(path + ": cannot read the " + what);
  return ss.str();
}

YAML::Node parse_yaml_mapping(const std::string& text, const std::string& source,
                              const std::string& what) {
  check_yaml_structure(text, source);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    // yaml-cpp says "bad file" when the text ends inside an open flow list
    // or mapping.
    if (e.msg == YAML::ErrorMsg::BAD_FILE) {
      throw ScenarioError(source + ": not valid YAML: line " + std::to_string(e.mark.line + 1) +
                          ": the text ends inside an unclosed '[' or '{'");
    }
    throw ScenarioError(source + ": not valid YAML: " + e.what());
  }
  if (!root.IsDefined() || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) throw ScenarioError(source + ": expected a mapping of " + what);
  return root;
}

std::string describe_yaml(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  return "a mapping";
}

void fail_expected(const std::string& source, const std::string& key, const std::string& what,
                   const YAML::Node& got) {
  std::ostringstream os;
  os << source << ": " << key << ": expected " << what << ", got " << describe_yaml(got);
  // A --set value has no line (its node's mark is line 1 of the option's text).
  const bool from_option = source.rfind("--set ", 0) == 0;
  if (!from_option && got.IsDefined() && got.Mark().line >= 0) {
    os << " (line " << got.Mark().line + 1 << ")";
  }
  throw ScenarioError(os.str());
}

void fail_unknown(const std::string& source, const std::string& key, const YAML::Node& key_node,
                  const std::string& expected, const std::string& what) {
  std::ostringstream os;
  os << source << ": " << key << ": unknown " << what;
  if (key_node.IsDefined() && key_node.Mark().line >= 0) {
    os << " (line " << key_node.Mark().line + 1 << ")";
  }
  os << "; expected one of: " << expected;
  throw ScenarioError(os.str());
}

bool read_number(const YAML::Node& n, double* out) {
  if (!n.IsDefined() || !n.IsScalar()) return false;
  const std::string& s = n.Scalar();
  if (s.empty()) return false;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0') return false;
  *out = v;
  return true;
}

bool read_bool(const YAML::Node& n, bool* out) {
  if (!n.IsDefined() || !n.IsScalar()) return false;
  const std::string& v = n.Scalar();
  if (v == "true" || v == "yes" || v == "on") {
    *out = true;
  } else if (v == "false" || v == "no" || v == "off") {
    *out = false;
  } else {
    return false;
  }
  return true;
}

std::vector<std::string> split_key_path(const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
  return parts;
}

YAML::Node parse_override_value(const Override& o) {
  try {
    return YAML::Load(o.value);
  } catch (const YAML::Exception& e) {
    throw ScenarioError("--set " + o.path + "=" + o.value + ": not a YAML value: " + e.what());
  }
}

void set_yaml_path(YAML::Node root, const std::vector<std::string>& parts, const YAML::Node& value,
                   bool replace_scalars, const std::string& error) {
  // Rebuild the chain of maps (yaml-cpp nodes are references).
  std::vector<YAML::Node> chain{root};
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node next = chain.back()[parts[i]];
    if (!next.IsDefined() || next.IsNull() || (replace_scalars && next.IsScalar())) {
      chain.back()[parts[i]] = YAML::Node(YAML::NodeType::Map);
      next = chain.back()[parts[i]];
    }
    if (!next.IsMap()) throw ScenarioError(error);
    chain.push_back(next);
  }
  chain.back()[parts.back()] = value;
}

}  // namespace auvdive
