// The files of a sweep: runs.jsonl, summary.csv, summary.json, figures.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "controllers/dive_model/units.h"
#include "src/report/output_file.h"
#include "src/report/plot.h"
#include "src/sim/metrics.h"
#include "src/sim/sweep.h"

namespace auvdive {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

// The metric columns of summary.csv, in the metric table's order: those of
// a plant log column (roll, heading, rudder) only when a record has them,
// so a sweep without a 6-DOF plant keeps its columns.
std::vector<std::string> csv_metrics(const std::vector<const ordered_json*>& recs) {
  std::vector<std::string> c;
  for (const MetricInfo& m : metric_table()) {
    if (!m.csv) continue;
    const bool any =
        m.column == nullptr || std::any_of(recs.begin(), recs.end(), [&](const ordered_json* r) {
          const auto mt = r->find("metrics");
          return mt != r->end() && mt->is_object() && mt->contains(m.key);
        });
    if (any) c.push_back(m.key);
  }
  return c;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string csv_value(const ordered_json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return csv_field(v.get<std::string>());
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number_float()) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.10g", v.get<double>());
    return buf;
  }
  return csv_field(v.dump());
}

// A number of a record's metrics (NaN if absent or null).
double metric(const ordered_json& rec, const std::string& key) {
  const auto m = rec.find("metrics");
  return m == rec.end() ? NAN : sweep_metric(*m, key);
}

// The parameter columns: the sweep's keys in order, then the derived seeds.
std::vector<std::string> parameter_columns(const Sweep& sw) {
  std::vector<std::string> cols;
  for (const SweepParameter& p : sw.parameters) cols.push_back(p.key);
  for (const char* k : {"seed", "waves.seed"}) {
    if (std::find(cols.begin(), cols.end(), k) == cols.end()) cols.push_back(k);
  }
  return cols;
}

// The records of the sweep's index range.
std::vector<const ordered_json*> in_range(const Sweep& sw, const SweepRecords& records) {
  std::vector<const ordered_json*> out;
  for (const auto& [index, rec] : records) {
    if (index >= 0 && index < sw.total_runs()) out.push_back(&rec);
  }
  return out;
}

// Controllers in order of first appearance by index.
std::vector<std::string> controllers_of(const std::vector<const ordered_json*>& recs) {
  std::vector<std::string> out;
  for (const ordered_json* r : recs) {
    const std::string c = r->value("controller", "");
    if (std::find(out.begin(), out.end(), c) == out.end()) out.push_back(c);
  }
  return out;
}

ordered_json rate(long passed, long runs) {
  return runs > 0 ? ordered_json(static_cast<double>(passed) / runs) : ordered_json(nullptr);
}

ordered_json spread(std::vector<double> v, double scale = 1.0) {
  std::vector<double> finite;
  for (double x : v) {
    if (std::isfinite(x)) finite.push_back(x * scale);
  }
  auto num = [](double x) { return std::isfinite(x) ? ordered_json(x) : ordered_json(nullptr); };
  ordered_json j;
  j["median"] = num(quantile(finite, 0.5));
  j["p90"] = num(quantile(finite, 0.9));
  j["max"] = num(finite.empty() ? NAN : *std::max_element(finite.begin(), finite.end()));
  return j;
}

double elevator_travel_deg(const ordered_json& rec) {
  return (metric(rec, "bow_travel") + metric(rec, "stern_travel")) * kRadToDeg;
}

void write_csv(const Sweep& sw, const std::vector<const ordered_json*>& recs,
               const std::string& path) {
  std::ostringstream out;
  const std::vector<std::string> params = parameter_columns(sw);
  const std::vector<std::string> metric_columns = csv_metrics(recs);
  out << "index,draw,point,seed,controller,status,pass,failed";
  for (const auto& p : params) out << "," << csv_field(p);
  for (const auto& m : metric_columns) out << "," << m;
  out << "\n";
  for (const ordered_json* r : recs) {
    std::string failed;
    for (const auto& f : r->value("failed", ordered_json::array())) {
      failed += (failed.empty() ? "" : ";") + f.get<std::string>();
    }
    out << r->value("index", 0L) << "," << r->value("draw", 0L) << "," << r->value("point", 0L)
        << "," << csv_value(r->value("seed", ordered_json())) << ","
        << csv_field(r->value("controller", "")) << "," << csv_field(r->value("status", "")) << ","
        << (r->value("pass", false) ? "true" : "false") << "," << csv_field(failed);
    const ordered_json values = r->value("parameters", ordered_json::object());
    for (const auto& p : params) {
      out << "," << (values.contains(p) ? csv_value(values[p]) : std::string());
    }
    const ordered_json metrics = r->value("metrics", ordered_json::object());
    for (const auto& m : metric_columns) {
      out << "," << (metrics.contains(m) ? csv_value(metrics[m]) : std::string());
    }
    out << "\n";
  }
  write_output_file(path, out.str());
}

// Step-line histograms of one quantity per group, over shared bins from
// the 2nd to the 98th percentile (the outer 2 % on each side, a few lost
// vehicles, fall in the end bins instead of squeezing the rest into one).
std::vector<report::Series> shared_histograms(const std::vector<std::string>& groups,
                                              const std::vector<std::vector<double>>& values) {
  std::vector<double> all;
  for (const auto& v : values) {
    for (double x : v) {
      if (std::isfinite(x)) all.push_back(x);
    }
  }
  const size_t n = all.size();
  if (n == 0) return {};
  double lo = quantile(all, 0.02), hi = quantile(all, 0.98);
  if (!(hi > lo)) {
    lo = *std::min_element(all.begin(), all.end());
    hi = *std::max_element(all.begin(), all.end());
  }
  if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) {
    lo -= 0.5;
    hi += 0.5;
  }
  const int bins = std::clamp(static_cast<int>(std::sqrt(static_cast<double>(n))), 8, 40);
  const double w = (hi - lo) / bins;
  std::vector<report::Series> out;
  for (size_t g = 0; g < groups.size(); ++g) {
    std::vector<double> count(bins, 0.0);
    for (double x : values[g]) {
      if (std::isfinite(x)) count[std::clamp(static_cast<int>((x - lo) / w), 0, bins - 1)] += 1;
    }
    report::Series s;
    s.label = groups[g];
    s.color = static_cast<int>(g);
    s.x.push_back(lo);
    s.y.push_back(0);
    for (int b = 0; b < bins; ++b) {
      s.x.push_back(lo + b * w);
      s.y.push_back(count[b]);
      s.x.push_back(lo + (b + 1) * w);
      s.y.push_back(count[b]);
    }
    s.x.push_back(hi);
    s.y.push_back(0);
    out.push_back(std::move(s));
  }
  return out;
}

bool write_figures(const Sweep& sw, const std::vector<const ordered_json*>& recs,
                   const std::string& dir, std::string* error) {
  using report::Figure;
  using report::Panel;
  using report::Series;
  if (recs.empty()) return true;
  const std::vector<std::string> groups = controllers_of(recs);
  auto group_of = [&](const ordered_json* r) {
    return static_cast<size_t>(std::find(groups.begin(), groups.end(), r->value("controller", "")) -
                               groups.begin());
  };

  // pass rate per controller, as bars
  Figure pass_fig;
  pass_fig.title = sw.name + ": pass rate per controller";
  pass_fig.xlabel = "controller (see legend)";
  pass_fig.height = 450;
  Panel bars{"", "runs passing [%]", {}, {0.0, 100.0}};
  for (size_t g = 0; g < groups.size(); ++g) {
    long runs = 0, passed = 0;
    for (const ordered_json* r : recs) {
      if (group_of(r) != g) continue;
      ++runs;
      passed += r->value("pass", false) ? 1 : 0;
    }
    const double pct = runs > 0 ? 100.0 * passed / runs : 0.0;
    char label[128];
    std::snprintf(label, sizeof label, "%s: %.1f %% of %ld", groups[g].c_str(), pct, runs);
    const double x0 = g + 0.6, x1 = g + 1.4;
    bars.series.push_back(Series{label, {x0, x0, x1, x1}, {0, pct, pct, 0}, static_cast<int>(g)});
  }
  pass_fig.panels.push_back(bars);
  if (!report::write_png(pass_fig, dir + "/figures/pass_rate.png", error)) return false;

  // distributions per controller: depth IAE, max pitch, elevator travel
  Figure dist;
  dist.title = sw.name + ": distributions per controller";
  dist.xlabel = "value (unit in each panel's title); the outer 2 % in the end bins";
  struct Quantity {
    const char* title;
    double (*get)(const ordered_json&);
  };
  const Quantity quantities[] = {
      {"depth IAE [m s]", [](const ordered_json& r) { return metric(r, "depth_iae"); }},
      {"max |pitch| [deg]",
       [](const ordered_json& r) { return metric(r, "max_abs_pitch") * kRadToDeg; }},
      {"elevator travel, bow + stern [deg]", elevator_travel_deg},
  };
  for (const Quantity& q : quantities) {
    std::vector<std::vector<double>> values(groups.size());
    for (const ordered_json* r : recs) values[group_of(r)].push_back(q.get(*r));
    Panel p{q.title, "runs", shared_histograms(groups, values), {}};
    if (!p.series.empty()) dist.panels.push_back(std::move(p));
  }
  if (!dist.panels.empty() && !report::write_png(dist, dir + "/figures/distributions.png", error)) {
    return false;
  }

  // each perturbed key against the settled depth error
  std::vector<double> rmse_guides;
  for (const PassLimit& l : sw.pass.limits) {
    if (l.metric == "depth_rmse_settled" && l.limit > 0) rmse_guides.push_back(l.limit);
  }
  Figure sens;
  sens.title = sw.name + ", depth RMSE settled [m] vs";
  sens.xlabel = "value of the key in the panel's title";
  for (const SweepParameter& p : sw.parameters) {
    if (p.kind == SweepDistribution::kFixed || !p.numeric()) continue;
    if ((p.kind == SweepDistribution::kChoice || p.kind == SweepDistribution::kGrid) &&
        p.values.size() < 2) {
      continue;
    }
    // log scale: the errors span from centimetres to a lost vehicle; the
    // pass bound on the error, if any, as a guide
    Panel panel{p.key, "depth RMSE settled [m]", {}, rmse_guides, true};
    for (size_t g = 0; g < groups.size(); ++g) {
      Series s{groups[g], {}, {}, static_cast<int>(g), false, true};
      for (const ordered_json* r : recs) {
        if (group_of(r) != g) continue;
        const ordered_json values = r->value("parameters", ordered_json::object());
        if (!values.contains(p.key) || !values[p.key].is_number()) continue;
        s.x.push_back(values[p.key].get<double>());
        s.y.push_back(metric(*r, "depth_rmse_settled"));
      }
      panel.series.push_back(std::move(s));
    }
    sens.panels.push_back(std::move(panel));
  }
  if (!sens.panels.empty()) {
    sens.columns = std::min<int>(3, static_cast<int>(sens.panels.size()));
    sens.width = 560 * sens.columns;
    const int rows = static_cast<int>((sens.panels.size() + sens.columns - 1) / sens.columns);
    sens.height = std::max(450, 320 * rows);
    if (!report::write_png(sens, dir + "/figures/sensitivity.png", error)) return false;
  }
  return true;
}

}  // namespace

// ---- runs.jsonl ------------------------------------------------------------------

RunsFile read_runs_jsonl(const std::string& path) {
  RunsFile rf;
  std::error_code ec;
  const auto st = fs::status(path, ec);
  if (!fs::exists(st)) return rf;
  if (!fs::is_regular_file(st)) throw ScenarioError(path + ": not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path + ": cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw ScenarioError(path + ": cannot read");
  const std::string text = ss.str();

  // complete lines end in '\n'; what follows the last one was cut short
  std::vector<std::string> lines;
  size_t start = 0;
  for (size_t nl; (nl = text.find('\n', start)) != std::string::npos; start = nl + 1) {
    lines.push_back(text.substr(start, nl - start));
  }
  if (start < text.size()) rf.dropped_tail = true;

  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    ordered_json rec = ordered_json::parse(line, nullptr, false);
    const bool last = i + 1 == lines.size() && !rf.dropped_tail;
    if (rec.is_discarded() || !rec.is_object()) {
      if (last) {  // a half-written line that still got its newline
        rf.dropped_tail = true;
        break;
      }
      throw ScenarioError(path + ": line " + std::to_string(i + 1) +
                          " is not a JSON object (only the last line may be incomplete)");
    }
    const auto idx = rec.find("index");
    if (idx == rec.end() || !idx->is_number_integer() || idx->get<long>() < 0) {
      throw ScenarioError(path + ": line " + std::to_string(i + 1) + ": no run index");
    }
    const long index = idx->get<long>();
    const auto [it, inserted] = rf.records.emplace(index, rec);
    if (!inserted) {
      if (it->second.dump() != rec.dump()) {
        throw ScenarioError(path + ": line " + std::to_string(i + 1) + ": run " +
                            std::to_string(index) + " appears twice with different content");
      }
      continue;
    }
    rf.lines.push_back(line);
    rf.line_of[index] = static_cast<long>(i + 1);
  }
  return rf;
}

void write_runs_jsonl(const SweepRecords& records, const std::string& path) {
  std::string text;
  for (const auto& [index, rec] : records) text += rec.dump() + "\n";
  replace_output_file(path, text);
}

// ---- summary ------------------------------------------------------------------------

namespace {

std::vector<double> mean_ranks(const std::vector<double>& v) {
  std::vector<size_t> order(v.size());
  for (size_t i = 0; i < v.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return v[a] < v[b]; });
  std::vector<double> r(v.size());
  for (size_t i = 0; i < order.size();) {
    size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
    const double mean_rank = 0.5 * static_cast<double>(i + j);
    for (size_t k = i; k <= j; ++k) r[order[k]] = mean_rank;
    i = j + 1;
  }
  return r;
}

}  // namespace

double spearman(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<double> xs, ys;
  for (size_t i = 0; i < std::min(x.size(), y.size()); ++i) {
    if (std::isnan(x[i]) || std::isnan(y[i])) continue;
    xs.push_back(x[i]);
    ys.push_back(y[i]);
  }
  if (xs.size() < 3) return NAN;
  const std::vector<double> rx = mean_ranks(xs), ry = mean_ranks(ys);
  const double mean = 0.5 * static_cast<double>(xs.size() - 1);
  double sxy = 0, sxx = 0, syy = 0;
  for (size_t i = 0; i < rx.size(); ++i) {
    sxy += (rx[i] - mean) * (ry[i] - mean);
    sxx += (rx[i] - mean) * (rx[i] - mean);
    syy += (ry[i] - mean) * (ry[i] - mean);
  }
  if (sxx <= 0 || syy <= 0) return NAN;
  return sxy / std::sqrt(sxx * syy);
}

nlohmann::ordered_json sweep_summary(const Sweep& sw, const SweepRecords& records,
                                     const SweepInvocation& inv) {
  const std::vector<const ordered_json*> recs = in_range(sw, records);
  long passed = 0, stopped = 0, errors = 0;
  std::map<std::string, long> failed_counts;
  for (const ordered_json* r : recs) {
    passed += r->value("pass", false) ? 1 : 0;
    const std::string status = r->value("status", "");
    stopped += status != "ok" ? 1 : 0;
    errors += status.compare(0, 6, "error:") == 0 ? 1 : 0;
    for (const auto& f : r->value("failed", ordered_json::array())) {
      ++failed_counts[f.get<std::string>()];
    }
  }
  const long n = static_cast<long>(recs.size());

  ordered_json j;
  j["sweep"] = sw.name;
  j["fingerprint"] = sw.fingerprint();
  j["seed"] = sw.seed;
  j["runs_per_point"] = sw.runs;
  j["grid_points"] = sw.grid_points();
  j["total_runs"] = sw.total_runs();
  j["completed"] = n;
  j["missing"] = sw.total_runs() - n;
  j["passed"] = passed;
  j["pass_rate"] = rate(passed, n);
  j["stopped"] = stopped;
  j["errors"] = errors;

  // per controller: pass rate and the spread of the main metrics
  ordered_json by = ordered_json::object();
  for (const std::string& c : controllers_of(recs)) {
    long runs = 0, ok = 0;
    std::vector<double> rmse, iae, pitch, travel;
    for (const ordered_json* r : recs) {
      if (r->value("controller", "") != c) continue;
      ++runs;
      ok += r->value("pass", false) ? 1 : 0;
      rmse.push_back(metric(*r, "depth_rmse_settled"));
      iae.push_back(metric(*r, "depth_iae"));
      pitch.push_back(metric(*r, "max_abs_pitch"));
      travel.push_back(elevator_travel_deg(*r));
    }
    ordered_json e;
    e["runs"] = runs;
    e["passed"] = ok;
    e["pass_rate"] = rate(ok, runs);
    e["depth_rmse_settled"] = spread(rmse);
    e["depth_iae"] = spread(iae);
    e["max_abs_pitch_deg"] = spread(pitch, kRadToDeg);
    e["elevator_travel_deg"] = spread(travel);
    // Spearman of each drawn numeric key against the settled depth RMSE
    std::vector<double> outcome;
    for (double v : rmse) outcome.push_back(std::isfinite(v) ? v : INFINITY);
    std::vector<std::pair<double, std::string>> sens;
    for (const SweepParameter& p : sw.parameters) {
      if (p.kind == SweepDistribution::kFixed || p.kind == SweepDistribution::kGrid ||
          !p.numeric()) {
        continue;
      }
      std::vector<double> x;
      for (const ordered_json* r : recs) {
        if (r->value("controller", "") != c) continue;
        const ordered_json params = r->value("parameters", ordered_json::object());
        const auto it = params.find(p.key);
        x.push_back(it != params.end() && it->is_number() ? it->get<double>() : NAN);
      }
      const double rho = spearman(x, outcome);
      if (std::isfinite(rho)) sens.emplace_back(rho, p.key);
    }
    std::stable_sort(sens.begin(), sens.end(), [](const auto& a, const auto& b) {
      return std::abs(a.first) > std::abs(b.first);
    });
    ordered_json sj = ordered_json::object();
    for (const auto& [rho, key] : sens) sj[key] = rho;
    e["sensitivity"] = sj;
    by[c] = e;
  }
  j["by_controller"] = by;

  // per grid point
  if (sw.grid_points() > 1) {
    ordered_json points = ordered_json::array();
    for (long g = 0; g < sw.grid_points(); ++g) {
      long runs = 0, ok = 0;
      ordered_json values = ordered_json::object();
      for (const ordered_json* r : recs) {
        if (r->value("point", -1L) != g) continue;
        if (runs == 0) {
          const ordered_json params = r->value("parameters", ordered_json::object());
          for (const SweepParameter& p : sw.parameters) {
            if (p.kind == SweepDistribution::kGrid && params.contains(p.key)) {
              values[p.key] = params[p.key];
            }
          }
        }
        ++runs;
        ok += r->value("pass", false) ? 1 : 0;
      }
      ordered_json e;
      e["point"] = g;
      e["values"] = values;
      e["runs"] = runs;
      e["passed"] = ok;
      e["pass_rate"] = rate(ok, runs);
      points.push_back(e);
    }
    j["by_grid_point"] = points;
  }
  ordered_json fails = ordered_json::object();
  for (const auto& [k, v] : failed_counts) fails[k] = v;
  j["failed_criteria"] = fails;
  j["wall_time_s"] = inv.wall_time_s;
  j["executed"] = inv.executed;
  j["jobs"] = inv.jobs;
  j["shard"] = inv.shard;
  return j;
}

bool write_sweep_results(const Sweep& sw, const SweepRecords& records, const std::string& dir,
                         const SweepInvocation& inv, std::string* error) {
  create_output_directory(dir);
  const std::vector<const ordered_json*> recs = in_range(sw, records);
  // the tables and the figures are each attempted; a table that cannot be
  // written is thrown after the figures were tried
  OutputFailures failures;
  failures.attempt([&] { write_csv(sw, recs, dir + "/summary.csv"); });
  failures.attempt([&] {
    write_output_file(dir + "/summary.json", sweep_summary(sw, records, inv).dump(2) + "\n");
  });
  std::string err;
  const bool figures_ok = write_figures(sw, recs, dir, &err);
  if (!figures_ok && error) *error = err;
  failures.throw_if_any();
  return figures_ok;
}

}  // namespace auvdive
