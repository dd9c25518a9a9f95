#include "src/sim/yaml_structure.h"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <cctype>
#include <map>
#include <sstream>
#include <vector>

#include "src/sim/scenario.h"

namespace auvdive {
namespace {

// One open mapping or list of the event stream.
struct Level {
  bool is_map = false;
  bool expect_key = true;           // maps: the next node is a key
  std::map<std::string, int> keys;  // maps: key -> 1-based line
};

// A quoted scalar: where it starts in the text.
struct Quoted {
  size_t pos;
  int line;  // 1-based
};

class StructureScan final : public YAML::EventHandler {
 public:
  explicit StructureScan(const std::string& source) : source_(source) {}

  // The first key problem seen (reported only if the whole text parses:
  // a text that is not YAML at all confuses the event stream).
  const std::string& problem() const { return problem_; }
  const std::vector<size_t>& node_starts() const { return node_starts_; }
  const std::vector<Quoted>& quoted() const { return quoted_; }
  void set_text(const std::string* text) { text_ = text; }

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override {
    start_node(mark, "nothing");
    end_node();
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override {
    start_node(mark, "an alias");
    end_node();
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string& value) override {
    node_starts_.push_back(static_cast<size_t>(mark.pos));
    if (text_ != nullptr && mark.pos >= 0 && static_cast<size_t>(mark.pos) < text_->size()) {
      const char c = (*text_)[static_cast<size_t>(mark.pos)];
      if (c == '"' || c == '\'') quoted_.push_back({static_cast<size_t>(mark.pos), mark.line + 1});
    }
    if (!levels_.empty() && levels_.back().is_map && levels_.back().expect_key) {
      auto [it, inserted] = levels_.back().keys.emplace(value, mark.line + 1);
      if (!inserted) {
        std::ostringstream os;
        os << source_ << ": line " << mark.line + 1 << ": duplicate key '" << value
           << "' (first on line " << it->second << "); each key may appear once per mapping";
        note_problem(os.str());
      }
    }
    end_node();
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    start_node(mark, "a list");
    open(mark, false);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    start_node(mark, "a mapping");
    open(mark, true);
  }
  void OnMapEnd() override { close(); }

 private:
  // A node that is not a plain value may not be a key.
  void start_node(const YAML::Mark& mark, const char* what) {
    node_starts_.push_back(static_cast<size_t>(std::max(mark.pos, 0)));
    if (!levels_.empty() && levels_.back().is_map && levels_.back().expect_key) {
      std::ostringstream os;
      os << source_ << ": line " << mark.line + 1 << ": a key must be a plain name, got " << what;
      note_problem(os.str());
    }
  }
  // After a whole node: in a mapping, keys and values alternate.
  void end_node() {
    if (!levels_.empty() && levels_.back().is_map) {
      levels_.back().expect_key = !levels_.back().expect_key;
    }
  }
  void note_problem(const std::string& text) {
    if (problem_.empty()) problem_ = text;
  }
  void open(const YAML::Mark& mark, bool is_map) {
    if (static_cast<int>(levels_.size()) >= kMaxYamlDepth) {
      std::ostringstream os;
      os << source_ << ": line " << mark.line + 1 << ": nested deeper than " << kMaxYamlDepth
         << " levels";
      throw ScenarioError(os.str());
    }
    Level l;
    l.is_map = is_map;
    levels_.push_back(std::move(l));
  }
  void close() {
    if (!levels_.empty()) levels_.pop_back();
    end_node();
  }

  std::string source_;
  std::string problem_;
  const std::string* text_ = nullptr;
  std::vector<Level> levels_;
  std::vector<size_t> node_starts_;
  std::vector<Quoted> quoted_;
};

// Whether the line looks like "name:" or "name: value" (a key line).
bool looks_like_key_line(const std::string& line) {
  size_t i = 0;
  while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
  const size_t begin = i;
  while (i < line.size() && (std::isalnum(static_cast<unsigned char>(line[i])) || line[i] == '_' ||
                             line[i] == '.' || line[i] == '-')) {
    ++i;
  }
  if (i == begin || i >= line.size() || line[i] != ':') return false;
  return i + 1 == line.size() || line[i + 1] == ' ' || line[i + 1] == '\t' || line[i + 1] == '\r';
}

}  // namespace

void check_yaml_structure(const std::string& text, const std::string& source) {
  StructureScan scan(source);
  scan.set_text(&text);
  std::istringstream in(text);
  try {
    YAML::Parser parser(in);
    while (parser.HandleNextDocument(scan)) {
    }
  } catch (const YAML::DeepRecursion& e) {
    std::ostringstream os;
    os << source << ": line " << e.mark.line + 1 << ": nested too deeply (more than "
       << kMaxYamlDepth << " levels)";
    throw ScenarioError(os.str());
  } catch (const YAML::Exception&) {
    return;  // not valid YAML: the loader says why
  }
  if (!scan.problem().empty()) throw ScenarioError(scan.problem());

  // A quoted string spans the text from its opening quote to the next
  // node; a line in it (after its first) that reads like a key was meant
  // as one: the string's closing quote is missing.
  const std::vector<size_t>& starts = scan.node_starts();
  for (const Quoted& q : scan.quoted()) {
    size_t end = text.size();
    for (size_t s : starts) {
      if (s > q.pos) end = std::min(end, s);
    }
    size_t line_begin = text.find('\n', q.pos);
    int line = q.line + 1;
    while (line_begin != std::string::npos && line_begin + 1 < end) {
      const size_t b = line_begin + 1;
      const size_t nl = text.find('\n', b);
      const size_t e = std::min(nl == std::string::npos ? text.size() : nl, end);
      const std::string content = text.substr(b, e - b);
      if (looks_like_key_line(content)) {
        std::ostringstream os;
        os << source << ": line " << q.line << ": the quoted string opened here runs on over line "
           << line << " ('" << content << "'): is its closing quote missing?";
        throw ScenarioError(os.str());
      }
      line_begin = nl;
      ++line;
    }
  }
}

}  // namespace auvdive
