// The sweep file, the seeds, the draws of each run and the per-run record.
#include "src/sim/sweep.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "controllers/dive_model/units.h"
#include "src/sim/yaml_input.h"

namespace auvdive {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

constexpr double kMaxSeed = 9.0e15;  // scenario seeds are integers below this
constexpr long kMaxRuns = 100000000;

// ---- messages --------------------------------------------------------------

// The shortest decimal text that reads back as exactly v.
std::string exact_text(double v) {
  char buf[64];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

// A number that is finite (every number of a sweep file is).
bool read_finite(const YAML::Node& n, double* out) {
  return read_number(n, out) && std::isfinite(*out);
}

double need_number(const YAML::Node& n, const std::string& source, const std::string& key) {
  double v = 0;
  if (!read_finite(n, &v)) fail_expected(source, key, "a number", n);
  return v;
}

// A YAML value as one line of flow-style YAML (for --set and the record).
std::string flow_text(const YAML::Node& n) {
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

// ---- scenario keys -----------------------------------------------------------

const std::set<std::string>& scenario_key_set() {
  static const std::set<std::string> keys = [] {
    const std::vector<std::string> v = scenario_keys();
    return std::set<std::string>(v.begin(), v.end());
  }();
  return keys;
}

// The scenario keys sharing the first part of `key` (or all of them).
std::string similar_keys(const std::string& key) {
  const std::string head = key.substr(0, key.find('.'));
  std::string same, all;
  for (const std::string& k : scenario_keys()) {
    all += (all.empty() ? "" : ", ") + k;
    if (k.compare(0, head.size() + 1, head + ".") == 0 || k == head) {
      same += (same.empty() ? "" : ", ") + k;
    }
  }
  return same.empty() ? all : same;
}

// ---- --set on the sweep's YAML tree ---------------------------------------------

// Applies one --set that is not base.*: the path names sweep keys;
// under `parameters.` the longest prefix that is a scenario key is one
// parameter (its dots are part of the key).
void apply_sweep_set(YAML::Node& root, const Override& o) {
  const YAML::Node value = parse_override_value(o);
  std::vector<std::string> parts;
  const std::string params = "parameters.";
  if (o.path.compare(0, params.size(), params) == 0) {
    const std::string rest = o.path.substr(params.size());
    std::string key = rest, inner;
    for (size_t dot = rest.size(); dot != std::string::npos && dot > 0;
         dot = rest.rfind('.', dot - 1)) {
      if (scenario_key_set().count(rest.substr(0, dot))) {
        key = rest.substr(0, dot);
        inner = dot < rest.size() ? rest.substr(dot + 1) : "";
        break;
      }
    }
    parts = {"parameters", key};
    for (const std::string& p : split_key_path(inner)) parts.push_back(p);
  } else {
    parts = split_key_path(o.path);
  }
  set_yaml_path(root, parts, value, true, "--set " + o.path + ": cannot set inside a list");
}

// ---- parameters ----------------------------------------------------------------

SweepParameter parse_parameter(const std::string& key, const YAML::Node& n,
                               const std::string& source) {
  const std::string where = "parameters." + key;
  SweepParameter p;
  p.key = key;
  if (n.IsScalar()) {
    p.kind = SweepDistribution::kFixed;
    p.values = {flow_text(n)};
    return p;
  }
  const std::string kinds = "a plain value or a mapping with one of uniform, normal, choice, grid";
  if (!n.IsMap() || n.size() != 1) fail_expected(source, where, kinds, n);
  const std::string kind = n.begin()->first.as<std::string>();
  const YAML::Node body = n.begin()->second;
  const std::string at = where + "." + kind;

  // the keys allowed in a mapping body
  auto only_keys = [&](const std::vector<std::string>& allowed) {
    if (!body.IsMap()) {
      std::string what = "a mapping of";
      for (const auto& k : allowed) what += " " + k;
      fail_expected(source, at, what, body);
    }
    for (auto it = body.begin(); it != body.end(); ++it) {
      const std::string k = it->first.as<std::string>();
      if (std::find(allowed.begin(), allowed.end(), k) == allowed.end()) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail_unknown(source, at + "." + k, it->first, list);
      }
    }
  };

  if (kind == "uniform") {
    only_keys({"min", "max"});
    p.kind = SweepDistribution::kUniform;
    p.min = need_number(body["min"], source, at + ".min");
    p.max = need_number(body["max"], source, at + ".max");
    if (!(p.min < p.max)) fail_expected(source, at + ".max", "a number above min", body["max"]);
  } else if (kind == "normal") {
    only_keys({"mean", "std", "clip"});
    p.kind = SweepDistribution::kNormal;
    p.mean = need_number(body["mean"], source, at + ".mean");
    p.std = need_number(body["std"], source, at + ".std");
    if (!(p.std > 0)) fail_expected(source, at + ".std", "a number > 0", body["std"]);
    if (body["clip"].IsDefined()) {
      const YAML::Node c = body["clip"];
      if (!c.IsSequence() || c.size() != 2 || !read_finite(c[0], &p.clip_min) ||
          !read_finite(c[1], &p.clip_max) || !(p.clip_min < p.clip_max)) {
        fail_expected(source, at + ".clip", "[min, max] with min < max", c);
      }
      p.clipped = true;
      // the truncated normal is drawn by rejection: the interval must hold
      // a reasonable share of the distribution
      const double share = 0.5 * (std::erfc((p.clip_min - p.mean) / (p.std * M_SQRT2)) -
                                  std::erfc((p.clip_max - p.mean) / (p.std * M_SQRT2)));
      if (share < 0.01) {
        fail_expected(source, at + ".clip", "an interval holding at least 1 % of the distribution",
                      c);
      }
    }
  } else if (kind == "choice" || kind == "grid") {
    if (!body.IsSequence() || body.size() == 0)
      fail_expected(source, at, "a non-empty list of values", body);
    p.kind = kind == "choice" ? SweepDistribution::kChoice : SweepDistribution::kGrid;
    for (size_t i = 0; i < body.size(); ++i) {
      if (!body[i].IsDefined() || body[i].IsNull()) {
        fail_expected(source, at + "[" + std::to_string(i) + "]", "a value", body[i]);
      }
      p.values.push_back(flow_text(body[i]));
    }
  } else {
    fail_unknown(source, where + "." + kind, n.begin()->first, "uniform, normal, choice, grid");
  }
  return p;
}

void parse_pass(const YAML::Node& n, const std::string& source, SweepPass* pass) {
  std::string known = "require_status_ok";
  for (const auto& c : pass_criteria_table()) known += std::string(", ") + c.criterion;
  if (!n.IsMap()) fail_expected(source, "pass", "a mapping of " + known, n);
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string k = it->first.as<std::string>();
    const std::string at = "pass." + k;
    if (k == "require_status_ok") {
      if (!read_bool(it->second, &pass->require_status_ok))
        fail_expected(source, at, "true or false", it->second);
      continue;
    }
    const auto& table = pass_criteria_table();
    auto c = std::find_if(table.begin(), table.end(),
                          [&](const PassCriterionInfo& i) { return k == i.criterion; });
    if (c == table.end()) fail_unknown(source, at, it->first, known);
    double v = 0;
    if (!read_finite(it->second, &v) || v < 0)
      fail_expected(source, at, "a number >= 0", it->second);
    pass->limits.push_back(PassLimit{c->criterion, c->metric, v * c->scale, v});
  }
}

// ---- canonical form ----------------------------------------------------------------

void emit_parameter(YAML::Emitter& e, const SweepParameter& p) {
  auto values = [&] {
    e << YAML::Flow << YAML::BeginSeq;
    for (const auto& v : p.values) e << YAML::Load(v);
    e << YAML::EndSeq;
  };
  switch (p.kind) {
    case SweepDistribution::kFixed:
      e << YAML::Load(p.values[0]);
      break;
    case SweepDistribution::kUniform:
      e << YAML::Flow << YAML::BeginMap << YAML::Key << "uniform" << YAML::Value << YAML::BeginMap
        << YAML::Key << "min" << YAML::Value << exact_text(p.min) << YAML::Key << "max"
        << YAML::Value << exact_text(p.max) << YAML::EndMap << YAML::EndMap;
      break;
    case SweepDistribution::kNormal:
      e << YAML::Flow << YAML::BeginMap << YAML::Key << "normal" << YAML::Value << YAML::BeginMap
        << YAML::Key << "mean" << YAML::Value << exact_text(p.mean) << YAML::Key << "std"
        << YAML::Value << exact_text(p.std);
      if (p.clipped) {
        e << YAML::Key << "clip" << YAML::Value << YAML::Flow << YAML::BeginSeq
          << exact_text(p.clip_min) << exact_text(p.clip_max) << YAML::EndSeq;
      }
      e << YAML::EndMap << YAML::EndMap;
      break;
    case SweepDistribution::kChoice:
    case SweepDistribution::kGrid:
      e << YAML::Flow << YAML::BeginMap << YAML::Key
        << (p.kind == SweepDistribution::kChoice ? "choice" : "grid") << YAML::Value;
      values();
      e << YAML::EndMap;
      break;
  }
}

std::string emit_sweep(const Sweep& sw, bool with_runs) {
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << sw.name;
  if (with_runs) e << YAML::Key << "runs" << YAML::Value << sw.runs;
  e << YAML::Key << "seed" << YAML::Value << std::to_string(sw.seed);
  e << YAML::Key << "base" << YAML::Value << YAML::Load(sw.base_yaml);
  e << YAML::Key << "parameters" << YAML::Value << YAML::BeginMap;
  for (const SweepParameter& p : sw.parameters) {
    e << YAML::Key << p.key << YAML::Value;
    emit_parameter(e, p);
  }
  e << YAML::EndMap;
  e << YAML::Key << "pass" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "require_status_ok" << YAML::Value
    << (sw.pass.require_status_ok ? "true" : "false");
  for (const PassLimit& l : sw.pass.limits) {
    e << YAML::Key << l.criterion << YAML::Value << exact_text(l.written);
  }
  e << YAML::EndMap;
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

// ---- inputs ---------------------------------------------------------------------

constexpr const char* kInputLine = "# input ";

std::string input_lines(const Sweep& sw) {
  std::string text;
  for (const auto& [name, hash] : sw.inputs) text += kInputLine + name + " " + hash + "\n";
  return text;
}

// The "# input NAME HASH" lines of a sweep.yaml written by a sweep.
bool recorded_inputs(const std::string& text, std::map<std::string, std::string>* out) {
  std::istringstream in(text);
  bool any = false;
  for (std::string line; std::getline(in, line);) {
    if (line.compare(0, std::strlen(kInputLine), kInputLine) != 0) continue;
    const std::string rest = line.substr(std::strlen(kInputLine));
    const auto space = rest.rfind(' ');
    if (space == std::string::npos) continue;
    (*out)[rest.substr(0, space)] = rest.substr(space + 1);
    any = true;
  }
  return any;
}

std::string content_hash(const std::string& path, std::string* text) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return "missing";
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  if (!in) return "missing";
  *text = ss.str();
  char buf[32];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(fnv1a64(*text)));
  return buf;
}

// A model file and the files it names (file="..."), relative to its
// directory, included XML files followed to a few levels.
void add_model_inputs(const std::string& name, const fs::path& path, int depth, Sweep* sw) {
  if (sw->inputs.count(name)) return;
  std::string text;
  sw->inputs[name] = content_hash(path.string(), &text);
  sw->input_paths[name] = path.string();
  if (depth >= 4) return;
  static const std::regex kFile("\\bfile\\s*=\\s*\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), kFile);
       it != std::sregex_iterator(); ++it) {
    const std::string ref = (*it)[1];
    const fs::path p = fs::path(ref).is_absolute() ? fs::path(ref) : path.parent_path() / ref;
    add_model_inputs(name + ":" + ref, p, depth + 1, sw);
  }
}

// The model files the runs of the sweep can read: the base's (when MuJoCo
// runs are possible) and every value of a swept plant.model.
void find_inputs(const Scenario& base, Sweep* sw) {
  bool mujoco = base.plant.type == PlantType::kMujoco;
  for (const SweepParameter& p : sw->parameters) mujoco = mujoco || p.key == "plant.type";
  if (mujoco) add_model_inputs(base.plant.model, base.model_path(), 0, sw);
  for (const SweepParameter& p : sw->parameters) {
    if (p.key != "plant.model") continue;
    if (p.kind == SweepDistribution::kUniform || p.kind == SweepDistribution::kNormal) {
      throw ScenarioError(sw->source +
                          ": parameters.plant.model: expected an MJCF file or a "
                          "{choice: [...]} or {grid: [...]} of MJCF files, got a " +
                          (p.kind == SweepDistribution::kUniform ? "uniform" : "normal") +
                          " distribution");
    }
    for (size_t i = 0; i < p.values.size(); ++i) {
      const std::string& v = p.values[i];
      const Scenario s = parse_scenario(sw->base_yaml, sw->base_source, {{"plant.model", v}});
      // every model of the list is checked here, also those no run draws
      std::error_code ec;
      if (!fs::is_regular_file(s.model_path(), ec)) {
        std::string at = "parameters.plant.model";
        if (p.kind == SweepDistribution::kChoice || p.kind == SweepDistribution::kGrid) {
          at += std::string(p.kind == SweepDistribution::kChoice ? ".choice[" : ".grid[") +
                std::to_string(i) + "]";
        }
        // a relative path is looked for as resolve_input_path does
        std::string looked;
        if (!fs::path(s.plant.model).is_absolute()) {
          looked = s.source_dir.empty() ? " (looked for in the working directory)"
                                        : " (looked for in " + s.source_dir +
                                              ", the directory above it and the working "
                                              "directory)";
        }
        throw ScenarioError(sw->source + ": " + at + ": " + v + ": no such MJCF file" + looked);
      }
      add_model_inputs(s.plant.model, s.model_path(), 0, sw);
    }
  }
}

// ---- draws ----------------------------------------------------------------------

double uniform01(std::uint64_t& state) {
  return static_cast<double>(splitmix64_next(state) >> 11) * 0x1.0p-53;
}

// The value of parameter p for a draw (seeded) at grid coordinate `coord`.
std::string draw_value(const SweepParameter& p, std::uint64_t draw_seed, long coord) {
  std::uint64_t state = draw_seed ^ fnv1a64(p.key);
  switch (p.kind) {
    case SweepDistribution::kFixed:
      return p.values[0];
    case SweepDistribution::kGrid:
      return p.values[static_cast<size_t>(coord)];
    case SweepDistribution::kChoice:
      return p.values[splitmix64_next(state) % p.values.size()];
    case SweepDistribution::kUniform:
      return exact_text(p.min + (p.max - p.min) * uniform01(state));
    case SweepDistribution::kNormal: {
      // Box-Muller, redrawn while outside the clip interval
      double v = p.mean;
      for (int attempt = 0; attempt < 100000; ++attempt) {
        const double u1 = 1.0 - uniform01(state);  // (0, 1]
        const double u2 = uniform01(state);
        v = p.mean + p.std * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
        if (!p.clipped || (v >= p.clip_min && v <= p.clip_max)) break;
      }
      if (p.clipped) v = std::clamp(v, p.clip_min, p.clip_max);
      return exact_text(v);
    }
  }
  return p.values.empty() ? "" : p.values[0];
}

bool listed(const Sweep& sw, const std::string& key) {
  return std::any_of(sw.parameters.begin(), sw.parameters.end(),
                     [&](const SweepParameter& p) { return p.key == key; });
}

// A scalar or list of YAML as JSON: integers, numbers, booleans, strings.
ordered_json yaml_to_json(const YAML::Node& n) {
  if (n.IsSequence()) {
    ordered_json a = ordered_json::array();
    for (size_t i = 0; i < n.size(); ++i) a.push_back(yaml_to_json(n[i]));
    return a;
  }
  if (n.IsMap()) {
    ordered_json o = ordered_json::object();
    for (auto it = n.begin(); it != n.end(); ++it) {
      o[it->first.as<std::string>()] = yaml_to_json(it->second);
    }
    return o;
  }
  if (!n.IsDefined() || n.IsNull()) return nullptr;
  const std::string& s = n.Scalar();
  if (n.Tag() != "!") {  // plain scalar, not quoted
    char* end = nullptr;
    errno = 0;
    const long long i = std::strtoll(s.c_str(), &end, 10);
    if (!s.empty() && *end == '\0' && errno == 0) return static_cast<std::int64_t>(i);
    const double d = std::strtod(s.c_str(), &end);
    if (!s.empty() && *end == '\0' && std::isfinite(d)) return d;
    bool b = false;
    if (read_bool(n, &b)) return b;
  }
  return s;
}

std::string shell_quote(const std::string& s) {
  const bool plain = std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || std::strchr("._-+=/:,@%", c);
  });
  if (plain && !s.empty()) return s;
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// Summary keys that are not part of a run's reproducible record: the
// run's identity (in the record already) and the wall-clock metrics.
bool excluded_metric(const std::string& key) {
  static const std::set<std::string> keys = [] {
    std::set<std::string> k = {"status", "controller", "seed", "scenario"};
    for (const MetricInfo& m : metric_table()) {
      if (!m.reproducible) k.insert(m.key);
    }
    return k;
  }();
  return keys.count(key) > 0;
}

}  // namespace

// ---- public: criteria, parameters --------------------------------------------------

const std::vector<PassCriterionInfo>& pass_criteria_table() {
  // the metrics that are reproducible and have a criterion; _deg criteria
  // (angles in rad, rates in rad/s) are written in degrees
  static const std::vector<PassCriterionInfo> table = [] {
    std::vector<PassCriterionInfo> t;
    for (const MetricInfo& m : metric_table()) {
      if (!m.reproducible || !m.criterion[0]) continue;
      const bool angle = std::string(m.unit) == "rad" || std::string(m.unit) == "rad/s";
      t.push_back({m.criterion, m.key, angle ? kDegToRad : 1.0});
    }
    return t;
  }();
  return table;
}

bool SweepParameter::numeric() const {
  if (kind == SweepDistribution::kUniform || kind == SweepDistribution::kNormal) return true;
  return !values.empty() && std::all_of(values.begin(), values.end(), [](const std::string& v) {
    char* end = nullptr;
    std::strtod(v.c_str(), &end);
    return !v.empty() && *end == '\0';
  });
}

long Sweep::grid_points() const {
  long g = 1;
  for (const SweepParameter& p : parameters) {
    if (p.kind == SweepDistribution::kGrid) g *= static_cast<long>(p.values.size());
  }
  return g;
}

std::string Sweep::canonical_yaml() const {
  return input_lines(*this) + emit_sweep(*this, true);
}

std::string Sweep::fingerprint() const {
  char buf[32];
  std::snprintf(
      buf, sizeof buf, "%016llx",
      static_cast<unsigned long long>(fnv1a64(input_lines(*this) + emit_sweep(*this, false))));
  return buf;
}

// ---- public: parsing -------------------------------------------------------------

Sweep parse_sweep(const std::string& yaml_text, const std::string& source,
                  const std::vector<std::string>& sets) {
  YAML::Node root = parse_yaml_mapping(yaml_text, source, "sweep keys");

  Sweep sw;
  sw.source = source;
  sw.sets = sets;
  for (const std::string& text : sets) {
    const Override o = parse_override(text);
    if (o.path.compare(0, 5, "base.") == 0) {
      sw.base_overrides.push_back(Override{o.path.substr(5), o.value});
    } else {
      apply_sweep_set(root, o);
    }
  }

  // every key known, each of the right type
  const std::string known = "name, description, base, runs, seed, parameters, pass";
  for (auto it = root.begin(); it != root.end(); ++it) {
    const std::string k = it->first.as<std::string>();
    static const std::set<std::string> keys = {"name", "description", "base", "runs",
                                               "seed", "parameters",  "pass"};
    if (!keys.count(k)) fail_unknown(source, k, it->first, known);
    if ((k == "name" || k == "description") && !it->second.IsScalar()) {
      fail_expected(source, k, "a string", it->second);
    }
  }
  sw.name = root["name"].IsDefined()
                ? root["name"].Scalar()
                : (source.empty() ? "sweep" : fs::path(source).stem().string());
  if (sw.name.empty()) fail_expected(source, "name", "a non-empty string", root["name"]);

  double v = 0;
  const YAML::Node runs = root["runs"];
  if (!read_finite(runs, &v) || v != std::floor(v) || v < 1 || v > kMaxRuns) {
    fail_expected(source, "runs", "an integer in [1, 100000000] (draws per grid point)", runs);
  }
  sw.runs = static_cast<long>(v);
  if (root["seed"].IsDefined()) {
    const YAML::Node s = root["seed"];
    if (!read_finite(s, &v) || v != std::floor(v) || v < 0 || v > kMaxSeed) {
      fail_expected(source, "seed", "an integer in [0, 9e15]", s);
    }
    sw.seed = static_cast<std::uint64_t>(v);
  }

  // the base scenario: a file relative to the sweep file, or inline
  const YAML::Node base = root["base"];
  std::string base_text;
  if (base.IsDefined() && base.IsScalar() && !base.Scalar().empty()) {
    fs::path p(base.Scalar());
    if (p.is_relative() && !source.empty()) p = fs::path(source).parent_path() / p;
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      throw ScenarioError(source + ": base: " + p.string() +
                          " is a directory, not a scenario file");
    }
    try {
      base_text = read_input_file(p.string(), "scenario file");
    } catch (const ScenarioError&) {
      throw ScenarioError(source + ": base: cannot open the scenario file " + p.string());
    }
    sw.base_source = p.string();
  } else if (base.IsDefined() && base.IsMap()) {
    base_text = YAML::Dump(base);
    sw.base_source = source;
    sw.base_inline = true;
  } else {
    fail_expected(source, "base",
                  "a scenario file (relative to the sweep file) or a mapping of scenario keys",
                  base);
  }
  Scenario base_scenario;
  try {
    base_scenario = parse_scenario(base_text, sw.base_source, sw.base_overrides);
    sw.base_yaml = scenario_to_yaml(base_scenario);
    sw.base = parse_scenario(sw.base_yaml, sw.base_source);
  } catch (const ScenarioError& e) {
    // name the key as the user wrote it: --set base.KEY, or base.KEY inline
    std::string m = e.what();
    const std::string head = source + ": ";
    if (m.compare(0, 6, "--set ") == 0) {
      m.insert(6, "base.");
    } else if (sw.base_inline && m.compare(0, head.size(), head) == 0) {
      m.insert(head.size(), "base.");
    }
    throw ScenarioError(m);
  }

  // parameters
  const YAML::Node params = root["parameters"];
  if (params.IsDefined() && !params.IsNull()) {
    if (!params.IsMap()) fail_expected(source, "parameters", "a mapping of scenario keys", params);
    std::set<std::string> seen;
    for (auto it = params.begin(); it != params.end(); ++it) {
      const std::string key = it->first.as<std::string>();
      if (!scenario_key_set().count(key)) {
        fail_unknown(source, "parameters." + key, it->first, similar_keys(key), "scenario key");
      }
      if (!seen.insert(key).second) {
        throw ScenarioError(source + ": parameters." + key + ": listed twice");
      }
      sw.parameters.push_back(parse_parameter(key, it->second, source));
    }
  }
  if (sw.grid_points() > kMaxRuns || sw.total_runs() > kMaxRuns) {
    throw ScenarioError(source + ": runs x grid points = " +
                        std::to_string(static_cast<double>(sw.runs) * sw.grid_points()) +
                        " is more than 100000000 runs");
  }

  // pass criteria
  if (root["pass"].IsDefined() && !root["pass"].IsNull())
    parse_pass(root["pass"], source, &sw.pass);

  // the content of the model files: as recorded, or as the files are now
  if (!recorded_inputs(yaml_text, &sw.inputs)) find_inputs(base_scenario, &sw);
  return sw;
}

Sweep load_sweep(const std::string& path, const std::vector<std::string>& sets) {
  return parse_sweep(read_input_file(path, "sweep file"), path, sets);
}

// ---- public: seeds ------------------------------------------------------------------

std::uint64_t splitmix64_next(std::uint64_t& state) {
  state += 0x9E3779B97F4A7C15ULL;
  std::uint64_t z = state;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

std::uint64_t fnv1a64(const std::string& text) {
  std::uint64_t h = 0xCBF29CE484222325ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001B3ULL;
  }
  return h;
}

std::uint64_t sweep_draw_seed(std::uint64_t sweep_seed, long draw) {
  std::uint64_t state = sweep_seed + static_cast<std::uint64_t>(draw) * 0x9E3779B97F4A7C15ULL;
  return splitmix64_next(state) >> 12;
}

// ---- public: runs ----------------------------------------------------------------------

SweepRun make_sweep_run(const Sweep& sw, long index) {
  if (index < 0 || index >= sw.total_runs()) {
    throw ScenarioError(sw.source + ": run " + std::to_string(index) + " is outside 0.." +
                        std::to_string(sw.total_runs() - 1));
  }
  SweepRun r;
  r.index = index;
  const long g = sw.grid_points();
  r.draw = index / g;
  r.point = index % g;
  r.seed = sweep_draw_seed(sw.seed, r.draw);

  // grid coordinates: the first grid parameter varies slowest
  std::vector<long> coord(sw.parameters.size(), 0);
  long rest = r.point;
  for (size_t i = sw.parameters.size(); i-- > 0;) {
    const SweepParameter& p = sw.parameters[i];
    if (p.kind != SweepDistribution::kGrid) continue;
    const long n = static_cast<long>(p.values.size());
    coord[i] = rest % n;
    rest /= n;
  }
  for (size_t i = 0; i < sw.parameters.size(); ++i) {
    const SweepParameter& p = sw.parameters[i];
    r.overrides.push_back(Override{p.key, draw_value(p, r.seed, coord[i])});
  }
  // the scenario's seeds from the draw seed, unless the sweep sets them
  std::uint64_t state = r.seed;
  const std::uint64_t scenario_seed = splitmix64_next(state) >> 12;
  const std::uint64_t wave_seed = splitmix64_next(state) >> 12;
  if (!listed(sw, "seed")) r.overrides.push_back(Override{"seed", std::to_string(scenario_seed)});
  if (!listed(sw, "waves.seed")) {
    r.overrides.push_back(Override{"waves.seed", std::to_string(wave_seed)});
  }
  try {
    r.scenario = with_overrides(sw.base, r.overrides, sw.base_source);
  } catch (const ScenarioError& e) {
    std::string drawn;
    for (const Override& o : r.overrides) drawn += " " + o.path + "=" + o.value;
    throw ScenarioError((sw.source.empty() ? sw.name : sw.source) + ": run " +
                        std::to_string(index) + " (" + drawn.substr(1) + "): " + e.what());
  }
  return r;
}

std::vector<SweepRun> validate_sweep_runs(const Sweep& sw, const std::vector<long>& indices) {
  std::vector<SweepRun> runs;
  runs.reserve(indices.size());
  for (long i : indices) runs.push_back(make_sweep_run(sw, i));
  return runs;
}

std::string reproduce_command(const Sweep& sw, const SweepRun& run) {
  std::string cmd;
  if (sw.base_inline) {
    // the base lives in the sweep file: the sweep repeats the run alone
    cmd = "auvdive sweep " + shell_quote(sw.source) + " --only " + std::to_string(run.index);
    for (const std::string& s : sw.sets) cmd += " --set " + shell_quote(s);
    return cmd;
  }
  cmd = "auvdive run " + shell_quote(sw.base_source);
  for (const Override& o : sw.base_overrides)
    cmd += " --set " + shell_quote(o.path + "=" + o.value);
  for (const Override& o : run.overrides) cmd += " --set " + shell_quote(o.path + "=" + o.value);
  return cmd;
}

double sweep_metric(const nlohmann::ordered_json& metrics, const std::string& path) {
  const nlohmann::ordered_json* node = &metrics;
  for (const std::string& part : split_key_path(path)) {
    if (!node->is_object()) return NAN;
    const auto it = node->find(part);
    if (it == node->end()) return NAN;
    node = &*it;
  }
  return node->is_number() ? node->get<double>() : NAN;
}

namespace {

bool plant_column_metric(const std::string& key) {
  for (const MetricInfo& m : metric_table()) {
    if (key == m.key) return m.column != nullptr;
  }
  return false;
}

bool has_metric(const nlohmann::ordered_json& metrics, const std::string& path) {
  const nlohmann::ordered_json* node = &metrics;
  for (const std::string& part : split_key_path(path)) {
    if (!node->is_object()) return false;
    const auto it = node->find(part);
    if (it == node->end()) return false;
    node = &*it;
  }
  return true;
}

}  // namespace

PassVerdict judge_run(const SweepPass& pass, const std::string& status,
                      const nlohmann::ordered_json& metrics) {
  PassVerdict v;
  if (pass.require_status_ok && status != "ok") v.failed.push_back("require_status_ok");
  for (const PassLimit& l : pass.limits) {
    // a metric of a plant column the run's plant does not log (roll of the
    // vertical-plane model) is absent, and its criterion holds: that plant
    // has no such motion; present but null fails like any other
    if (plant_column_metric(l.metric) && !has_metric(metrics, l.metric)) continue;
    const double value = sweep_metric(metrics, l.metric);
    if (!(std::isfinite(value) && value <= l.limit)) v.failed.push_back(l.criterion);
  }
  v.pass = v.failed.empty();
  return v;
}

namespace {

ordered_json record_head(const SweepRun& run);

}  // namespace

std::string check_sweep_record(const Sweep& sw, const nlohmann::ordered_json& record) {
  const long index = record.value("index", -1L);
  if (index < 0 || index >= sw.total_runs()) return "";
  SweepRun run;
  try {
    run = make_sweep_run(sw, index);
  } catch (const ScenarioError& e) {
    return std::string("the sweep cannot draw it: ") + e.what();
  }
  const ordered_json head = record_head(run);
  for (const char* key : {"draw", "point", "seed", "controller", "parameters"}) {
    const auto it = record.find(key);
    if (it == record.end()) return std::string("no '") + key + "'";
    if (*it != head[key]) {
      return std::string("'") + key + "' is " + it->dump() + ", the sweep draws " +
             head[key].dump() + " for run " + std::to_string(index);
    }
  }
  const auto status = record.find("status");
  const auto metrics = record.find("metrics");
  if (status == record.end() || !status->is_string()) return "no 'status' string";
  if (metrics == record.end() || !metrics->is_object()) return "no 'metrics' object";
  const PassVerdict v = judge_run(sw.pass, status->get<std::string>(), *metrics);
  const bool error = status->get<std::string>().compare(0, 6, "error:") == 0;
  if (!error) {
    if (record.value("pass", !v.pass) != v.pass) {
      return "'pass' is " + record["pass"].dump() + ", its status and metrics give " +
             (v.pass ? "true" : "false");
    }
    if (record.value("failed", ordered_json()) != ordered_json(v.failed)) {
      return "'failed' is " + record.value("failed", ordered_json()).dump() +
             ", its status and metrics give " + ordered_json(v.failed).dump();
    }
  } else if (record.value("pass", true) != false) {
    return "'pass' is not false for a run that could not be run";
  }
  return "";
}

void check_sweep_inputs(const Sweep& recorded, const Sweep& current, const std::string& dir) {
  for (const auto& [name, hash] : current.inputs) {
    const auto it = recorded.inputs.find(name);
    const std::string path = current.input_paths.count(name) ? current.input_paths.at(name) : name;
    if (it == recorded.inputs.end()) {
      throw ScenarioError(dir + " was started without the model file " + path +
                          " (the sweep's models differ); choose another --out");
    }
    if (it->second != hash) {
      throw ScenarioError(path + " (" + name + ") changed since " + dir +
                          " was started (content fnv1a64 " + it->second + ", now " + hash +
                          "): resuming would mix two vehicles; restore the file or choose "
                          "another --out");
    }
  }
  for (const auto& [name, hash] : recorded.inputs) {
    if (!current.inputs.count(name)) {
      throw ScenarioError(dir + " was started with the model file " + name +
                          ", which this sweep does not read; choose another --out");
    }
  }
}

namespace {

ordered_json record_head(const SweepRun& run) {
  ordered_json r;
  r["index"] = run.index;
  r["draw"] = run.draw;
  r["point"] = run.point;
  r["seed"] = run.seed;
  r["controller"] = choice_name("controller.type", run.scenario.controller.type);
  ordered_json params = ordered_json::object();
  for (const Override& o : run.overrides) params[o.path] = yaml_to_json(YAML::Load(o.value));
  r["parameters"] = params;
  return r;
}

}  // namespace

nlohmann::ordered_json sweep_record(const Sweep& sw, const SweepRun& run,
                                    const RunOutcome& outcome) {
  ordered_json r = record_head(run);
  ordered_json metrics = ordered_json::object();
  const ordered_json summary = ordered_json::parse(outcome.summary.dump());
  for (auto it = summary.begin(); it != summary.end(); ++it) {
    if (!excluded_metric(it.key())) metrics[it.key()] = it.value();
  }
  const PassVerdict v = judge_run(sw.pass, outcome.status, metrics);
  r["status"] = outcome.status;
  r["pass"] = v.pass;
  r["failed"] = v.failed;
  r["metrics"] = metrics;
  return r;
}

nlohmann::ordered_json sweep_error_record(const Sweep& sw, const SweepRun& run,
                                          const std::string& error) {
  ordered_json r = record_head(run);
  const std::string status = "error: " + error;
  PassVerdict v = judge_run(sw.pass, status, ordered_json::object());
  if (v.failed.empty() || v.failed.front() != "require_status_ok") {
    v.failed.insert(v.failed.begin(), "require_status_ok");
  }
  r["status"] = status;
  r["pass"] = false;
  r["failed"] = v.failed;
  r["metrics"] = ordered_json::object();
  return r;
}

}  // namespace auvdive
