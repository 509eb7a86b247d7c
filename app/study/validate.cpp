#include "app/study/validate.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <thread>

#include <unistd.h>

#include "app/io/atomic_file.h"
#include "app/io/csv_table.h"
#include "app/io/scenario_file.h"
#include "app/sim/error.h"
#include "app/sim/report.h"
#include "app/study/ensemble.h"
#include "app/study/figures.h"
#include "app/study/physics_checks.h"

namespace qs::app {

namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string num(double v, const char* f = "%.3g") {
  if (!std::isfinite(v)) return "–";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// A history column, empty if the file or the column is missing.
struct History {
  CsvTable t;
  bool ok = false;
  std::vector<double> col(const std::string& name) const {
    return ok && t.col(name) >= 0 ? t.column(name) : std::vector<double>{};
  }
};

History readHistory(const std::string& path) {
  History h;
  try {
    h.t = readCsvTable(path);
    h.ok = true;
  } catch (const std::exception&) {
    h.ok = false;
  }
  return h;
}

// ---- the runs ----------------------------------------------------------------------------

// One setting run over a set of specimen seeds (an ensemble of one for the single runs).
struct Group {
  std::string key;  // its folder under the work folder
  EnsembleRequest request;
  bool first = false;  // runs before the others: packs the specimens they reuse
  Ensemble result;
  std::size_t job0 = 0;  // its first job in the list

  // Per realisation, the metric's value (NaN where the run failed or did not report it).
  std::vector<double> values(const std::string& metric) const {
    for (const Ensemble::Row& row : result.rows) {
      if (row.metric.name == metric) return row.values;
    }
    return std::vector<double>(result.runs.size(), kNaN);
  }
  Statistics stats(const std::string& metric) const { return statistics(values(metric)); }
  double value(std::size_t k, const std::string& metric) const { return values(metric)[k]; }
  bool finished(std::size_t k) const { return result.runs[k].exit_code == 0; }
  int finishedCount() const {
    int n = 0;
    for (std::size_t k = 0; k < result.runs.size(); ++k) n += finished(k);
    return n;
  }
  const std::string& dir(std::size_t k) const { return result.dirs[k]; }
  // Realisation k's history.csv, read once.
  const History& history(std::size_t k) const {
    auto it = histories.find(k);
    if (it == histories.end()) it = histories.emplace(k, readHistory(dir(k) + "/history.csv")).first;
    return it->second;
  }
  mutable std::map<std::size_t, History> histories;
  std::size_t size() const { return result.runs.size(); }
};

class Plan {
 public:
  Plan(const ValidateOptions& o, std::string work) : o_(o), work_(std::move(work)) {}

  Group& add(const std::string& key, const std::string& scenario, std::vector<std::string> sets,
             int realisations, bool first = false, std::vector<std::string> extra = {}) {
    Group g;
    g.key = key;
    g.first = first;
    g.request.scenario = scenario;
    g.request.sets = std::move(sets);
    g.request.sets.push_back("specimen.cache_dir=" + o_.cache);
    g.request.extra = std::move(extra);
    g.request.realisations = realisations;
    g.request.out = work_ + "/" + key;
    g.request.name = key;
    groups_[key] = g;
    order_.push_back(key);
    return groups_[key];
  }
  bool has(const std::string& key) const { return groups_.count(key) != 0; }
  const Group& operator[](const std::string& key) const { return groups_.at(key); }

  // Runs the first groups, then the rest, all `jobs` at a time.
  void run(int workers, std::ostream& log) {
    for (bool first : {true, false}) {
      std::vector<RunJob> jobs;
      std::vector<std::string> keys;
      for (const std::string& key : order_) {
        Group& g = groups_[key];
        if (g.first != first) continue;
        g.job0 = jobs.size();
        for (RunJob& j : ensembleJobs(g.request)) jobs.push_back(std::move(j));
        keys.push_back(key);
      }
      if (jobs.empty()) continue;
      std::vector<RunOutcome> outcomes;
      if (o_.report_only) {
        // What the runs left: a finished run wrote its summary.csv.
        for (const RunJob& j : jobs) {
          RunOutcome r;
          r.metrics = readRunSummary(j.out);
          r.exit_code = r.metrics.empty() ? -1 : 0;
          outcomes.push_back(r);
        }
      } else {
        log << (first ? "  packing the specimens: " : "  the cases: ") << jobs.size() << " runs\n";
        outcomes = runJobs(jobs, workers, log);
      }
      for (const std::string& key : keys) {
        Group& g = groups_[key];
        std::vector<RunOutcome> mine(outcomes.begin() + static_cast<long>(g.job0),
                                     outcomes.begin() + static_cast<long>(g.job0) + g.request.realisations);
        g.result = summariseEnsemble(g.request, std::move(mine), !o_.report_only);
      }
    }
  }

  std::vector<std::string> failures() const {
    std::vector<std::string> out;
    for (const std::string& key : order_) {
      const Group& g = groups_.at(key);
      for (std::size_t k = 0; k < g.size(); ++k) {
        if (!g.finished(k)) {
          out.push_back(g.dir(k) + " (exit " + std::to_string(g.result.runs[k].exit_code) + ")");
        }
      }
    }
    return out;
  }
  double wallSeconds() const {
    double t = 0.0;
    for (const auto& [key, g] : groups_) {
      for (const RunOutcome& r : g.result.runs) t += r.wall_seconds;
    }
    return t;
  }
  int runCount() const {
    int n = 0;
    for (const auto& [key, g] : groups_) n += g.request.realisations;
    return n;
  }

 private:
  const ValidateOptions& o_;
  std::string work_;
  std::map<std::string, Group> groups_;
  std::vector<std::string> order_;
};

// ---- the report --------------------------------------------------------------------------

struct Check {
  std::string what, theory, measured, tolerance;
  bool pass = false;
  std::string result;
};

class Report {
 public:
  Report(std::string out, std::string manifest)
      : out_(std::move(out)), figdir_(out_ + "/validation"), manifest_(std::move(manifest)) {}

  void text(const std::string& s) { md_ += s; }
  // held = false: shown beside its theory but not counted (the quick report's small specimens
  // cannot decide it; the full report holds it).
  void check(const std::string& what, const std::string& theory, const std::string& measured,
             const std::string& tolerance, bool pass, bool held = true) {
    checks_.push_back({what, theory, measured, tolerance, pass || !held, held ? (pass ? "pass" : "**FAIL**") : (pass ? "within (shown)" : "outside (shown)")});
    const std::string& r = checks_.back().result;
    md_ += "- " + (r.rfind("**", 0) == 0 ? r : "**" + r + "**") + " " + what + ": " + measured + " (theory " + theory +
           ", tolerance " + tolerance + ")\n";
  }
  // A figure to draw; its image is put in the text here.
  void figure(Figure f, const std::string& caption) {
    const std::string name = f.file;
    f.file = figdir_ + "/" + name;
    figures_.push_back(std::move(f));
    md_ += "\n![" + caption + "](validation/" + name + ")\n\n*" + caption + "*\n\n";
  }
  // An image the program made (a frame), copied beside the figures.
  void image(const std::string& from, const std::string& name, const std::string& caption) {
    fs::create_directories(figdir_);
    std::error_code ec;
    fs::copy_file(from, figdir_ + "/" + name, fs::copy_options::overwrite_existing, ec);
    if (ec) {
      md_ += "\n(missing image " + from + ": " + ec.message() + ")\n\n";
      return;
    }
    md_ += "\n![" + caption + "](validation/" + name + ")\n\n*" + caption + "*\n\n";
  }

  bool allPassed() const {
    return std::all_of(checks_.begin(), checks_.end(), [](const Check& c) { return c.pass; });
  }
  int failedCount() const {
    return static_cast<int>(std::count_if(checks_.begin(), checks_.end(), [](const Check& c) { return !c.pass; }));
  }

  void write(const std::string& head, const std::string& script) {
    fs::create_directories(figdir_);
    std::string table = "| check | theory | measured | tolerance | result |\n|---|---|---|---|---|\n";
    for (const Check& c : checks_) {
      table += "| " + c.what + " | " + c.theory + " | " + c.measured + " | " + c.tolerance + " | " + c.result + " |\n";
    }
    writeFileAtomically(out_ + "/validation.md", head + "\n## Summary\n\n" + table + "\n" + md_);
    drawFigures(figures_, manifest_, script);
  }

 private:
  std::string out_, figdir_, manifest_, md_;
  std::vector<Check> checks_;
  std::vector<Figure> figures_;
};

Series line(std::vector<double> x, std::vector<double> y, const std::string& label,
            const std::string& style = "-", const std::string& color = "") {
  Series s;
  s.kind = "line";
  s.x = std::move(x);
  s.y = std::move(y);
  s.label = label;
  s.style = style;
  s.color = color;
  return s;
}

Series points(std::vector<double> x, std::vector<double> y, const std::string& label,
              const std::string& color = "", double size = 3.0, double alpha = 1.0) {
  Series s = line(std::move(x), std::move(y), label, "o", color);
  s.kind = "points";
  s.size = size;
  s.alpha = alpha;
  return s;
}


// "cell (3,3,2)" for the probe column's suffix "3_3_2".
std::string cellLabel(std::string c) {
  std::replace(c.begin(), c.end(), '_', ',');
  return "cell (" + c + ")";
}

std::size_t firstAtOrAfter(const std::vector<double>& time, double t0) {
  std::size_t k = 0;
  while (k < time.size() && time[k] < t0 - 1e-12) ++k;
  return k;
}

std::string meanSd(const Statistics& s, const char* f = "%.3g") {
  return num(s.mean, f) + " ± " + num(s.sd, f) + " (n = " + std::to_string(s.n) + ")";
}

bool allFinite(const std::vector<double>& v) {
  return !v.empty() && std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}
double maxOf(const std::vector<double>& v) { return statistics(v).max; }
double minOf(const std::vector<double>& v) { return statistics(v).min; }

// ---- the cases ---------------------------------------------------------------------------

void closedForms(Report& rep) {
  rep.text("## The engine against closed forms\n\n"
           "Small scenes through `core/` in-process: a thrown sphere under gravity (velocity Verlet "
           "integrates a constant force exactly, up to rounding), two grains colliding head on with "
           "the linear spring-dashpot (the restitution of the no-tension contact, Schwager & Pöschel "
           "2007), and a grain on an incline (rolling: a = 5/7 g sin θ while tan θ ≤ 3.5 μ; "
           "sliding: a = g (sin θ − μ cos θ)).\n\n");
  const ClosedFormCheck ff = freeFall();
  rep.check("free fall: largest position error over 0.5 s (a 1.23 m fall)", "0 (exact up to rounding)",
            num(ff.measured, "%.2e") + " m", "≤ 1e-9 m", ff.measured <= 1e-9);
  for (double zeta : {0.05, 0.2, 0.5}) {
    const ClosedFormCheck r = restitution(zeta);
    rep.check("restitution, damping fraction " + num(zeta, "%.2f"), num(r.theory, "%.4f"), num(r.measured, "%.4f"),
              "1 %", std::abs(r.measured - r.theory) <= 0.01 * r.theory);
  }
  const double deg = std::numbers::pi / 180.0;
  struct Slope { double theta, mu; const char* what; };
  for (const Slope& sl : {Slope{10.0, 0.5, "rolling"}, Slope{30.0, 0.1, "sliding"}}) {
    const ClosedFormCheck c = incline(sl.theta * deg, sl.mu);
    rep.check(std::string("incline ") + num(sl.theta, "%.0f") + "°, μ = " + num(sl.mu, "%.1f") + " (" + sl.what +
                  "): acceleration",
              num(c.theory, "%.4f") + " m/s²", num(c.measured, "%.4f") + " m/s²", "2 %",
              std::abs(c.measured - c.theory) <= 0.02 * std::abs(c.theory));
  }
  rep.text("\n");
}

void diffusionCase(Report& rep) {
  rep.text("## One-dimensional pressure diffusion\n\n"
           "The pore water alone over a frozen skeleton: a column of 40 cells, drained at its top, "
           "closed at its base, from a uniform excess pressure u0. Terzaghi's series: "
           "u/u0 = Σ 2/M sin(M z/H) exp(−M² T_v), M = π(2m+1)/2, and U = 1 − Σ 2/M² exp(−M² T_v).\n\n");
  const std::vector<double> times = {0.05, 0.1, 0.2, 0.5, 1.0};
  const DiffusionCheck d = diffusion(times);
  double worst_profile = 0.0, worst_u = 0.0;
  Panel prof{"pressure profiles", "u / u0", "height above the closed base / H", "", {0.0, 1.05}, {0.0, 1.0}, {}};
  for (std::size_t k = 0; k < d.tv.size(); ++k) {
    worst_profile = std::max(worst_profile, d.profile_error[k]);
    worst_u = std::max(worst_u, std::abs(d.degree[k] - d.degree_series[k]));
    std::vector<double> h;
    for (double z : d.depth[k]) h.push_back(1.0 - z);
    prof.series.push_back(points(d.u[k], h, "model, T_v = " + num(d.tv[k], "%.2g"), "C" + std::to_string(k)));
    prof.series.push_back(line(d.u_series[k], h, "", "-", "C" + std::to_string(k)));
  }
  Panel deg{"degree of dissipation", "T_v", "U", "log", {NAN, NAN}, {0.0, 1.0}, {}};
  std::vector<double> tv, us;
  for (double t = 0.002; t <= 2.0; t *= 1.1) {
    tv.push_back(t);
    us.push_back(terzaghiU(t));
  }
  deg.series.push_back(line(tv, us, "Terzaghi's series"));
  deg.series.push_back(points(d.tv, d.degree, "model (40 cells)", "C3", 6.0));
  rep.check("diffusion: largest deviation of u/u0 from the series over the cells, T_v 0.05–1", "0", num(worst_profile, "%.4f"), "0.03",
            worst_profile <= 0.03);
  rep.check("diffusion: largest deviation of U from the series, T_v 0.05–1", "0", num(worst_u, "%.4f"), "0.01", worst_u <= 0.01);
  Figure f;
  f.file = "diffusion.png";
  f.panels = {prof, deg};
  rep.figure(f, "The pore water's 1-D diffusion: profiles (points) against the series (lines), and U(T_v).");
}

void quickCondition(Report& rep, const Plan& plan) {
  const Group& g = plan["quick-condition"];
  rep.text("## Upward seepage: the quick condition\n\n"
           "A settled bed, laterally periodic, top drained; the base excess pressure is ramped slowly "
           "(against the diffusion time) to a gradient of 1.5, about 1.75 i_c. The critical gradient i_c = (G_s − 1)/(1 + e), e the void ratio of the grains over the "
           "grid's height measured when the ramp began. Theory: the grains' force on the base "
           "falls as W′ (1 − i/i_c) (W′ their weight in water) and vanishes at i = i_c, where the bed "
           "begins to expand (the onset is read off the rise, which grows as (i − i_c)² once the bed is fed by the extra inflow k (i − i_c), extrapolated back to zero); no grain at the free surface lifts before that; the base force and the "
           "water's seepage force on the grains together carry W′ (the seepage-force balance). The "
           "permeability follows Kozeny–Carman (the default where cells can empty, `docs/pore_water.md`). "
           + std::to_string(g.size()) + " specimen seeds.\n\n");
  const Statistics onset = g.stats("onset_ratio"), expansion = g.stats("expansion_ratio");
  const std::vector<double> on = g.values("onset_ratio"), ex = g.values("expansion_ratio");
  const std::vector<double> lift = g.values("surface_lift_ratio"), bal = g.values("balance_error");
  const auto within = [](const std::vector<double>& v, double lo, double hi) {
    return allFinite(v) && std::all_of(v.begin(), v.end(), [&](double x) { return x >= lo && x <= hi; });
  };
  rep.check("quick condition: base force → 0 at i/i_c (every seed)", "1", meanSd(onset) + ", range " +
            num(minOf(on)) + "–" + num(maxOf(on)), "± 0.1", within(on, 0.9, 1.1));
  rep.check("quick condition: bed begins to expand at i/i_c (every seed)", "1", meanSd(expansion) + ", range " +
            num(minOf(ex)) + "–" + num(maxOf(ex)), "± 0.1", within(ex, 0.9, 1.1));
  rep.check("quick condition: first surface grain lifted by r̄/2 at i/i_c (every seed)", "≥ 1 (not before the bed)",
            "lowest " + num(minOf(lift)), "≥ 0.9", within(lift, 0.9, 1e9));
  rep.check("quick condition: seepage-force balance while i < 0.9 i_c, means over 0.1 i_c (every seed)", "0",
            "largest " + num(maxOf(bal), "%.2e"), "1 %", within(bal, 0.0, 0.01));
  rep.text("\nThe balance is that of the bed at rest. While the bed rearranges (stick-slip as the "
           "effective stress falls) the difference is the rate of change of the grains' momentum; the "
           "largest single output row is off by " + num(maxOf(g.values("balance_error_row")), "%.2e") +
           ", and the means over 0.1 i_c of the ramp (which begin and end at rest) hold it.\n");
  const Statistics ml = g.stats("max_lift_below_0.9"), sl = g.stats("surface_lift_below_0.9");
  rep.text("\nThe largest rise of a surface grain while i < 0.9 i_c: " + meanSd(sl, "%.2e") +
           " m; of any grain: " + meanSd(ml, "%.2e") +
           " m. The latter are small interior rattlers in the cage of their neighbours: a grain that "
           "straddles a cell face takes the whole pressure jump across it (the cell model's cut-face "
           "force concentrates about 3Δx/4r ≈ 4× on it), so it is pushed up within its cage before "
           "the bed moves; it is the cell model's resolution, not a lifted bed.\n\n");
  if (plan.has("quick-condition-constant-k")) {
    const Group& c = plan["quick-condition-constant-k"];
    rep.text("With the constant permeability instead (`water.kozeny_carman = false`, seed " +
             std::to_string(c.request.first_seed) + "): onset at i/i_c = " + num(c.value(0, "onset_ratio")) +
             ", first surface grain lifted at " + num(c.value(0, "surface_lift_ratio")) +
             " i_c: an emptied top cell keeps a sand's permeability and hands its whole gradient to "
             "the few grains left in it.\n\n");
  }
  // The figure: seed 1's histories against i/i_c.
  Figure f;
  f.file = "quick_condition.png";
  f.columns = 2;
  Panel base{"the grains' force on the base", "i / i_c", "base force / W′", "", {0.0, 1.5}, {-0.05, 1.1}, {}};
  Panel bed{"bed and surface", "i / i_c", "rise / mean radius", "", {0.0, 1.5}, {NAN, NAN}, {}};
  Panel balance{"seepage-force balance", "i / i_c", "(base + seepage force) / W′ − 1", "", {0.0, 1.5}, {NAN, NAN}, {}};
  const double rb = 1.0e-3;
  for (std::size_t k = 0; k < g.size() && k < 3; ++k) {
    if (!g.finished(k)) continue;
    const History& h = g.history(k);
    const std::vector<double> grad = h.col("gradient"), ic = h.col("critical_gradient"), b = h.col("base_stress"),
                              w = h.col("buoyant_weight"), sf = h.col("seepage_force"), hb = h.col("bed_height"),
                              su = h.col("surface_lift"), mx = h.col("max_lift");
    std::vector<double> x, yb, yh, ys, ym, yr;
    double h0 = kNaN;
    for (std::size_t r = 0; r < grad.size(); ++r) {
      if (!(ic[r] > 0.0)) continue;
      if (std::isnan(h0)) h0 = hb[r];
      x.push_back(grad[r] / ic[r]);
      yb.push_back(b[r] / w[r]);
      yh.push_back((hb[r] - h0) / rb);
      ys.push_back(su[r] / rb);
      ym.push_back(mx[r] / rb);
      yr.push_back((b[r] + sf[r]) / w[r] - 1.0);
    }
    const std::string c = "C" + std::to_string(k);
    const std::string seed = "seed " + std::to_string(g.result.seeds[k]);
    base.series.push_back(line(x, yb, seed, "-", c));
    bed.series.push_back(line(x, yh, seed + ": bed height", "-", c));
    bed.series.push_back(line(x, ys, k == 0 ? "surface grain's largest rise" : "", "--", c));
    if (k == 0) bed.series.push_back(line(x, ym, "any grain's largest rise", ":", c));
    balance.series.push_back(line(x, yr, seed, "-", c));
  }
  base.series.push_back(line({0.0, 1.0, 1.5}, {1.0, 0.0, 0.0}, "theory: 1 − i/i_c", "--", "k"));
  bed.series.push_back(line({1.0, 1.0}, {0.0, 2.0}, "i = i_c", ":", "k"));
  f.panels = {base, bed, balance};
  rep.figure(f, "The quick condition against i/i_c: the base force falls along W′(1 − i/i_c) and vanishes "
                "at i_c, where the bed expands; the surface grains stay until then.");
}

void consolidationCase(Report& rep, const Plan& plan, bool quick) {
  const Group& g = plan["consolidation"];
  rep.text("## Terzaghi's consolidation\n\n"
           "A step of vertical stress on the raft (after a seating stress), drained top, closed base, "
           "rigid side walls: one-dimensional consolidation. Terzaghi: U(T_v) = 1 − Σ 2/M² exp(−M² T_v), "
           "T_v = c_v t / H², c_v = k M / γ_w, H the soil below the raft. The constrained modulus M is "
           "measured in the run itself from the interior's strain between 0.2 H and 0.8 H (a gauge clear "
           "of the raft and the base, where a rigid platen's bedding can add compression); the plate's "
           "modulus (its settlement over H) is shown beside it. U is read from the mean excess pressure (U_p = 1 − ū/Δσ) and from the "
           "plate's settlement (U_s). " +
           std::to_string(g.size()) + " specimen seeds.\n\n");
  const Statistics u2 = g.stats("U_p_0.2"), u5 = g.stats("U_p_0.5");
  const double t2 = terzaghiU(0.2), t5 = terzaghiU(0.5);
  rep.check("Terzaghi: mean U_p at T_v = 0.2", num(t2, "%.3f"), meanSd(u2), "10 %",
            std::abs(u2.mean - t2) <= 0.1 * t2, !quick);
  rep.check("Terzaghi: mean U_p at T_v = 0.5", num(t5, "%.3f"), meanSd(u5), "10 %",
            std::abs(u5.mean - t5) <= 0.1 * t5, !quick);
  if (quick) {
    rep.text("\nShown, not held: in the quick report's small specimens (3 × 3 × 8 lattice) the gauge's "
             "modulus spreads by ±50 % between seeds, too much for five realisations to decide a 10 % "
             "check; the full report holds it over five of the default specimens.\n");
  }
  std::string table = "\n| quantity | " + g.key + (plan.has("consolidation-permeable") ? " | 3.3× the permeability" : "") +
                      " | meaning |\n|---|---|" + (plan.has("consolidation-permeable") ? "---|" : "") + "---|\n";
  for (const char* m : {"modulus", "modulus_plate", "bedding", "c_v", "initial_u_ratio", "U_p_0.05", "U_p_0.2",
                        "U_p_0.5", "U_s_0.05", "U_s_0.2", "U_s_0.5", "T_v_end"}) {
    std::string meaning;
    for (const Ensemble::Row& row : g.result.rows) {
      if (row.metric.name == m) meaning = row.metric.meaning;
    }
    table += std::string("| `") + m + "` | " + meanSd(g.stats(m));
    if (plan.has("consolidation-permeable")) table += " | " + meanSd(plan["consolidation-permeable"].stats(m));
    table += " | " + meaning + " |\n";
  }
  // U_p at T_v with c_v from the plate's modulus instead of the gauge's, per realisation.
  const auto plateU = [](const Group& grp, double tv) {
    std::vector<double> out;
    for (std::size_t k = 0; k < grp.size(); ++k) {
      const double t0 = grp.value(k, "load_start"), H = grp.value(k, "drainage_height");
      const double cv = grp.value(k, "c_v") * grp.value(k, "modulus_plate") / grp.value(k, "modulus");
      double u = kNaN;
      if (grp.finished(k) && std::isfinite(cv) && cv > 0.0) {
        const History& h = grp.history(k);
        const std::vector<double> time = h.col("time"), ru = h.col("r_u");
        const double t = t0 + tv * H * H / cv;
        for (std::size_t r = 1; r < time.size(); ++r) {
          if (time[r] < t) continue;
          const double w = (t - time[r - 1]) / (time[r] - time[r - 1]);
          u = 1.0 - ((1.0 - w) * ru[r - 1] + w * ru[r]);
          break;
        }
      }
      out.push_back(u);
    }
    return out;
  };
  for (double tv : {0.2, 0.5}) {
    const std::string name = "U_p_" + num(tv, "%.1f");
    table += "| `" + name + "`, c_v from `modulus_plate` | " + meanSd(statistics(plateU(g, tv)));
    if (plan.has("consolidation-permeable")) table += " | " + meanSd(statistics(plateU(plan["consolidation-permeable"], tv)));
    table += " | the same with T_v from the plate's modulus (Terzaghi: " + num(terzaghiU(tv), "%.3f") + ") |\n";
  }
  rep.text(table + "\n");
  const Statistics p2 = statistics(plateU(g, 0.2)), p5 = statistics(plateU(g, 0.5));
  const bool bracket2 = (u2.mean - t2) * (p2.mean - t2) <= 0.0, bracket5 = (u5.mean - t5) * (p5.mean - t5) <= 0.0;
  rep.text(std::string("The modulus decides where the curve falls: with c_v from the plate's modulus "
           "(the raft's settlement over H, bedding included) U_p is ") + num(p2.mean) + " at T_v = 0.2 and " +
           num(p5.mean) + " at 0.5; with the gauge's, " + num(u2.mean) + " and " + num(u5.mean) + ". " +
           (bracket2 && bracket5 ? "The two bracket Terzaghi's curve at both: the layer is stiffer inside than "
                                   "next to the raft, and no single modulus describes it exactly."
                                 : "They do not bracket Terzaghi's curve at both times.") +
           " The water model alone follows the series within 1 % (the diffusion case above).\n\n");
  // The curve's shape against a single c_v: early on U = 2 sqrt(T_v/pi) (the half-space), late
  // 1 - U = 8/pi^2 exp(-pi^2 T_v/4). The c_v each stage implies, over that measured from the
  // modulus: one number for both when the soil has one c_v.
  struct Shape {
    Statistics early, late, m_early, m_late;  // implied c_v ratios; tangent moduli, Pa
  };
  const auto shape = [](const Group& grp) {
    std::vector<double> early, late, m_early, m_late;
    for (std::size_t k = 0; k < grp.size(); ++k) {
      if (!grp.finished(k)) continue;
      const double t0 = grp.value(k, "load_start"), H = grp.value(k, "drainage_height"), cv = grp.value(k, "c_v");
      const double load = readScenario(grp.dir(k) + "/scenario.toml", {}).load_stress;
      const History& h = grp.history(k);
      const std::vector<double> time = h.col("time"), ru = h.col("r_u"), st = h.col("settlement");
      const std::size_t k0 = firstAtOrAfter(time, t0);
      if (k0 >= time.size()) continue;
      // Per stage: the plate's strain and the effective stress load U_p (the tangent modulus is
      // the slope), and early the c_v each row implies, late ln(1 - U) against t.
      std::vector<double> eps_e, sig_e, eps_l, sig_l, t_l, log_l, ce;
      for (std::size_t r = k0 + 1; r < time.size(); ++r) {
        const double u = 1.0 - ru[r], t = time[r] - t0, eps = (st[r] - st[k0]) / H;
        if (u >= 0.15 && u <= 0.35) {
          eps_e.push_back(eps);
          sig_e.push_back(load * u);
          if (t > 0.0) ce.push_back(std::numbers::pi * u * u * H * H / (4.0 * t) / cv);
        }
        if (u >= 0.6 && u <= 0.9) {
          eps_l.push_back(eps);
          sig_l.push_back(load * u);
          t_l.push_back(t);
          log_l.push_back(std::log(1.0 - u));
        }
      }
      m_early.push_back(eps_e.size() >= 3 ? fitLine(eps_e, sig_e).slope : kNaN);
      m_late.push_back(eps_l.size() >= 3 ? fitLine(eps_l, sig_l).slope : kNaN);
      if (!ce.empty()) {
        std::sort(ce.begin(), ce.end());
        early.push_back(ce[ce.size() / 2]);
      }
      const double slope = t_l.size() >= 3 ? fitLine(t_l, log_l).slope : kNaN;
      if (std::isfinite(slope)) late.push_back(-4.0 * slope * H * H / (std::numbers::pi * std::numbers::pi) / cv);
    }
    return Shape{statistics(early), statistics(late), statistics(m_early), statistics(m_late)};
  };
  const Shape sh = shape(g);
  const Statistics &se = sh.early, &sl = sh.late, &me = sh.m_early, &ml = sh.m_late;
  const bool one_cv = std::abs(se.mean - 1.0) <= 0.1 && std::abs(sl.mean - 1.0) <= 0.1;
  const bool stiffens = ml.mean > 1.05 * me.mean;
  rep.text("The shape: the c_v the early curve implies (U = 2 √(T_v/π) over U = 0.15–0.35) is " + meanSd(se) +
           " times the modulus's, the c_v of the late decay (1 − U ∝ exp(−π² T_v/4) over U = 0.6–0.9) " +
           meanSd(sl) + " times. " +
           (one_cv ? std::string("One c_v describes both stages.")
                   : "No single c_v describes both. The skeleton's tangent modulus (the effective stress "
                     "Δσ U_p against the plate's strain) is " + meanSd(me, "%.3g") + " Pa early and " +
                     meanSd(ml, "%.3g") + " Pa late" +
                     (stiffens ? std::string(": the skeleton stiffens as the step's effective stress reaches "
                                             "it, by " + num(ml.mean / me.mean, "%.2f") + " times, and speeds "
                                             "the late decay by about as much. Terzaghi's series assumes one "
                                             "modulus; a sand's grows with its effective stress.")
                               : std::string(", a change far smaller than that of the implied c_v."))) +
           "\n\n");
  // The isochrone's shape late in the consolidation: the excess pressure near the base and near
  // the top over that at mid-height (the probes at 0.1, 0.5 and 0.9 H of the default grid) when
  // U_p first reaches 0.7, beside Terzaghi's at the same U (T_v = 0.403).
  {
    std::vector<double> low, high;
    for (std::size_t k = 0; k < g.size(); ++k) {
      if (!g.finished(k)) continue;
      const History& h = g.history(k);
      const std::vector<double> time = h.col("time"), ru = h.col("r_u"), ub = h.col("u_3_3_1"),
                                um = h.col("u_3_3_3"), ut = h.col("u_3_3_5");
      if (ub.empty() || um.empty() || ut.empty()) continue;
      for (std::size_t r = firstAtOrAfter(time, g.value(k, "load_start")); r < time.size(); ++r) {
        if (ru[r] > 0.3) continue;
        if (um[r] > 0.0) low.push_back(ub[r] / um[r]), high.push_back(ut[r] / um[r]);
        break;
      }
    }
    const auto isochrone = [](double z) {  // Terzaghi's u(z)/u0 at T_v = 0.403, z over H from the base
      double u = 0.0;
      for (int j = 0; j < 100; ++j) {
        const double mm = std::numbers::pi * (2 * j + 1) / 2.0;
        u += 2.0 / mm * std::sin(mm * (1.0 - z)) * std::exp(-mm * mm * 0.403);
      }
      return u;
    };
    if (!low.empty()) {
      rep.text("The isochrone: when U_p first reaches 0.7 the excess pressure at 0.1 H over that at 0.5 H is " +
               meanSd(statistics(low)) + " (Terzaghi: " + num(isochrone(0.1) / isochrone(0.5)) +
               "), at 0.9 H " + meanSd(statistics(high)) + " (" + num(isochrone(0.9) / isochrone(0.5)) +
               "). " +
               (statistics(low).mean < 0.9 * isochrone(0.1) / isochrone(0.5)
                    ? std::string("The lower half holds less of the excess pressure than a uniform layer "
                                  "would, as if it compressed less than the rest: a layer whose lower part "
                                  "is stiffer consolidates like a thinner compressible one, faster than one "
                                  "modulus predicts. The water model alone follows the series within 1 % "
                                  "(the diffusion case), so the skeleton's uneven stiffness is the likely "
                                  "cause of what remains.")
                    : std::string("The profile has Terzaghi's shape.")) +
               "\n\n");
    }
  }
  if (plan.has("consolidation-seed-flux")) {
    // The water model's part: the same specimens with the flux through the fixed faces alone.
    const Group& sg = plan["consolidation-seed-flux"];
    const Shape ss = shape(sg);
    const double e = g.stats("void_ratio_end").mean;
    rep.text("The water the grains carry: Darcy's law gives the discharge relative to the grains, and "
             "the flow through a fixed cell face adds the water the grains carry through it "
             "(`docs/pore_water.md`). Without it (`water.grain_advection = false`, the seed's eq. 3 "
             "alone) U_p at T_v = 0.2 and 0.5 is " + meanSd(sg.stats("U_p_0.2")) + " and " +
             meanSd(sg.stats("U_p_0.5")) + " on the same specimens, and the early curve implies " +
             meanSd(ss.early) + " times the modulus's c_v: with the base closed the water's flux through "
             "a fixed plane is (1 − n) times Darcy's, so a gradient that drives Darcy's discharge through "
             "the fixed face drains the soil at least 1 + e = " + num(1.0 + e, "%.2f") + " times too fast. "
             "The oedometer's plate is a porous stone that drains freely: the water's grid ends at the soil's "
             "top, and the plate's elements are not in the water (through cells of the plate at the soil's "
             "permeability the water would meet an extra layer as thick as the plate, and the soil would "
             "consolidate as if drained through a quarter more of its height).\n\n");
  }
  if (plan.has("consolidation-permeable")) {
    const Group& pg = plan["consolidation-permeable"];
    const Statistics q2 = pg.stats("U_p_0.2"), q5 = pg.stats("U_p_0.5");
    const bool agree = std::abs(q2.mean - u2.mean) <= std::hypot(q2.ci95, u2.ci95) &&
                       std::abs(q5.mean - u5.mean) <= std::hypot(q5.ci95, u5.ci95);
    rep.text("The raft's inertia: with 3.3× the permeability the same T_v comes 3.3× sooner against the "
             "raft's own oscillation. U_p at T_v = 0.2 and 0.5: " + num(q2.mean) + " and " + num(q5.mean) +
             " against " + num(u2.mean) + " and " + num(u5.mean) + "; " +
             (agree ? "the two agree within their 95 % intervals, so the raft's inertia does not set the curve."
                    : "they differ by more than their 95 % intervals: the raft's inertia matters at the lower permeability.") +
             "\n\n");
  }
  if (plan.has("consolidation-fine")) {
    const Group& fg = plan["consolidation-fine"];
    // With the plate's modulus, whose spread between seeds is a tenth of the gauge's, the
    // comparison of the grids is the sharper one.
    const Statistics f2 = statistics(plateU(fg, 0.2)), f5 = statistics(plateU(fg, 0.5));
    const bool agree = std::abs(f2.mean - p2.mean) <= std::hypot(f2.ci95, p2.ci95) &&
                       std::abs(f5.mean - p5.mean) <= std::hypot(f5.ci95, p5.ci95);
    rep.text("The grid: on 9 × 9 × 7 cells (two thirds of the default width across, 2.9 mm high against "
             "4.1 mm; 9 would be narrower than a grain) U_p at T_v = 0.2 and 0.5 is " +
             meanSd(fg.stats("U_p_0.2")) + " and " + meanSd(fg.stats("U_p_0.5")) + " with the gauge's modulus (" +
             meanSd(fg.stats("modulus"), "%.3g") + " Pa), " + meanSd(f2) + " and " + meanSd(f5) +
             " with the plate's (" + meanSd(fg.stats("modulus_plate"), "%.3g") + " Pa; on the default grid " +
             num(p2.mean) + " and " + num(p5.mean) + "). " +
             (agree ? "The two grids agree within the 95 % intervals, so the cells' size does not set the curve."
                    : "The finer grid moves the curve beyond the 95 % intervals: the cells' size is part of the cause.") +
             "\n\n");
  }
  Figure f;
  f.file = "consolidation.png";
  f.columns = 2;
  Panel pp{"from the mean excess pressure (c_v from the gauge's modulus)", "T_v", "U_p", "log", {0.005, 3.0}, {0.0, 1.05}, {}};
  Panel ps{"from the plate's settlement", "T_v", "U_s", "log", {0.005, 3.0}, {0.0, 1.05}, {}};
  const auto curves = [&](const Group& grp, const std::string& color, const std::string& label) {
    for (std::size_t k = 0; k < grp.size(); ++k) {
      if (!grp.finished(k)) continue;
      const History& h = grp.history(k);
      const double t0 = grp.value(k, "load_start"), cv = grp.value(k, "c_v"), H = grp.value(k, "drainage_height");
      const double ds = grp.value(k, "settlement");
      const std::vector<double> time = h.col("time"), ru = h.col("r_u"), st = h.col("settlement");
      const std::size_t k0 = firstAtOrAfter(time, t0);
      if (time.empty() || k0 >= time.size()) continue;
      std::vector<double> tv, up, us;
      for (std::size_t r = k0 + 1; r < time.size(); ++r) {
        tv.push_back(cv * (time[r] - t0) / (H * H));
        up.push_back(1.0 - ru[r]);
        us.push_back((st[r] - st[k0]) / ds);
      }
      const std::string lab = k == 0 ? label : "";
      Series a = line(tv, up, lab, "-", color);
      a.width = 0.8;
      a.alpha = 0.6;
      Series b = line(tv, us, lab, "-", color);
      b.width = 0.8;
      b.alpha = 0.6;
      pp.series.push_back(a);
      ps.series.push_back(b);
    }
  };
  const auto permeability = [](const Group& grp) {
    for (std::size_t k = 0; k < grp.size(); ++k) {
      if (grp.finished(k)) return "k = " + num(readScenario(grp.dir(k) + "/scenario.toml", {}).permeability[2]) + " m/s";
    }
    return std::string();
  };
  curves(g, "C0", permeability(g));
  if (plan.has("consolidation-permeable")) curves(plan["consolidation-permeable"], "C1", permeability(plan["consolidation-permeable"]));
  std::vector<double> tv, us;
  for (double t = 0.003; t <= 3.0; t *= 1.08) {
    tv.push_back(t);
    us.push_back(terzaghiU(t));
  }
  pp.series.push_back(line(tv, us, "Terzaghi", "--", "k"));
  ps.series.push_back(line(tv, us, "Terzaghi", "--", "k"));
  f.panels = {pp, ps};
  rep.figure(f, "The degree of consolidation against T_v, every realisation, beside Terzaghi's series.");
}

// r_u against N/N_L over the realisations that liquefied, pooled up to N_L; the RMS of the
// difference from Seed's curve.
struct SeedFit {
  std::vector<double> x, y;
  double rms = kNaN;
  int realisations = 0;
};

SeedFit seedFit(const Group& g, double alpha) {
  SeedFit fit;
  double sum = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < g.size(); ++k) {
    const double nl = g.value(k, "N_L"), t0 = g.value(k, "load_start");
    if (!g.finished(k) || !std::isfinite(nl) || !(nl > 0.0)) continue;
    const Scenario s = readScenario(g.dir(k) + "/scenario.toml", {});
    const History& h = g.history(k);
    const std::vector<double> time = h.col("time"), ru = h.col("r_u");
    if (time.empty()) continue;
    ++fit.realisations;
    for (std::size_t r = firstAtOrAfter(time, t0); r < time.size(); ++r) {
      const double x = (time[r] - t0) / s.period / nl;
      if (x > 1.0) break;
      fit.x.push_back(x);
      fit.y.push_back(ru[r]);
      const double d = ru[r] - seedRu(x, alpha);
      sum += d * d;
      ++n;
    }
  }
  if (n > 0) fit.rms = std::sqrt(sum / n);
  return fit;
}

void cyclicCase(Report& rep, const Plan& plan, const std::string& undrained, const std::string& drained) {
  const Group& u = plan[undrained];
  const Group& d = plan[drained];
  rep.text("## Cyclic torsion: undrained against drained, and Seed's curve\n\n"
           "The seed paper's test (`" + u.request.scenario + "`), every face closed (undrained), over " +
           std::to_string(u.size()) + " specimen seeds; the same with the top drained (`faces.test.top = "
           "\"drained\"`) over " + std::to_string(d.size()) +
           ". r_u = Δu/σ′_v0 with σ′_v0 the applied vertical stress. Undrained, the pore pressure builds "
           "until the sand liquefies (r_u → 1); drained, the water leaves through the top, r_u stays low "
           "and the sand densifies. Seed, Martin & Lysmer (1975): r_u = 1/2 + arcsin(2 (N/N_L)^(1/α) − 1)/π "
           "with α = 0.7. The water's flow through the cell faces is Darcy's discharge through the fixed "
           "face alone here (`water.grain_advection` is on for the oedometer only): the membrane of side "
           "elements lets grains out of a liquefied specimen that flows with its water "
           "(`docs/pore_water.md`).\n\n");
  const std::vector<double> peak_u = u.values("peak_r_u"), peak_d = d.values("peak_r_u"), de = d.values("e_change");
  rep.check("undrained: peak r_u (every seed)", "→ 1", "lowest " + num(minOf(peak_u)), "≥ 0.9",
            allFinite(peak_u) && minOf(peak_u) >= 0.9);
  rep.check("drained top: peak r_u (every seed)", "≈ 0", "largest " + num(maxOf(peak_d)), "< 0.2",
            allFinite(peak_d) && maxOf(peak_d) < 0.2);
  rep.check("drained top: void ratio change (every seed)", "< 0 (densifies)",
            "largest " + num(maxOf(de), "%.2e") + ", mean " + num(statistics(de).mean, "%.2e"), "< 0",
            allFinite(de) && maxOf(de) < 0.0);
  const SeedFit fit = seedFit(u, 0.7);
  rep.check("Seed et al. (1975): RMS of r_u − curve for N ≤ N_L, pooled over the ensemble", "0",
            num(fit.rms, "%.3f") + " over " + std::to_string(fit.realisations) + " realisations", "< 0.15, ≥ 5 realisations",
            fit.realisations >= 5 && fit.rms < 0.15);
  const Statistics nl = u.stats("N_L");
  rep.text("\nCycles to liquefaction (r_u ≥ 0.95): " + meanSd(nl) + ", 95 % interval " +
           num(nl.mean - nl.ci95) + "–" + num(nl.mean + nl.ci95) + ". Base shear stress in the first and "
           "last cycle, undrained: " + meanSd(u.stats("tau_first_cycle")) + " → " +
           meanSd(u.stats("tau_last_cycle")) + " Pa; drained: " + meanSd(d.stats("tau_first_cycle")) + " → " +
           meanSd(d.stats("tau_last_cycle")) + " Pa (the drained specimen keeps its strength).\n\n");
  Figure seed;
  seed.file = "seed_curve.png";
  Panel p{"r_u against N/N_L", "N / N_L", "r_u", "", {0.0, 1.0}, {-0.05, 1.1}, {}};
  p.series.push_back(points(fit.x, fit.y, "model, " + std::to_string(fit.realisations) + " realisations", "C0", 2.0, 0.4));
  std::vector<double> x, y;
  for (int k = 0; k <= 200; ++k) {
    x.push_back(k / 200.0);
    y.push_back(seedRu(k / 200.0, 0.7));
  }
  p.series.push_back(line(x, y, "Seed et al. (1975), α = 0.7", "-", "k"));
  seed.panels = {p};
  seed.width = 6.4;
  seed.height = 4.6;
  rep.figure(seed, "The pore-pressure build-up of the ensemble against Seed's curve.");
  Figure f;
  f.file = "drained_undrained.png";
  Panel pr{"pore pressure", "cycles N", "r_u", "", {NAN, NAN}, {NAN, NAN}, {}};
  Panel pe{"void ratio", "cycles N", "e − e_0", "", {NAN, NAN}, {NAN, NAN}, {}};
  const auto curves = [&](const Group& grp, const std::string& color, const std::string& label) {
    for (std::size_t k = 0; k < grp.size(); ++k) {
      if (!grp.finished(k)) continue;
      const Scenario s = readScenario(grp.dir(k) + "/scenario.toml", {});
      const History& h = grp.history(k);
      const double t0 = grp.value(k, "load_start");
      const std::vector<double> time = h.col("time"), ru = h.col("r_u"), e = h.col("void_ratio");
      const std::size_t k0 = firstAtOrAfter(time, t0);
      if (k0 >= time.size()) continue;
      std::vector<double> n, r, de;
      for (std::size_t i = k0; i < time.size(); ++i) {
        n.push_back((time[i] - t0) / s.period);
        r.push_back(ru[i]);
        de.push_back(e[i] - e[k0]);
      }
      Series a = line(n, r, k == 0 ? label : "", "-", color);
      Series b = line(n, de, k == 0 ? label : "", "-", color);
      a.width = b.width = 0.8;
      a.alpha = b.alpha = 0.7;
      pr.series.push_back(a);
      pe.series.push_back(b);
    }
  };
  curves(u, "C3", "undrained");
  curves(d, "C0", "drained top");
  f.panels = {pr, pe};
  rep.figure(f, "Undrained against drained cyclic torsion, every realisation.");
}

void cellSizeCase(Report& rep, const Plan& plan) {
  rep.text("## Cycles to liquefaction for three cell sizes\n\n"
           "The undrained test on the same specimens with the water grid 4³, 6³ (the scenario's) and 9³: "
           "cells 1.5×, 1× and 0.67× the default width (about 4.5 mean radii, the scenario's 6³). One run is "
           "chaotic (a part in 10⁴ of E_w moves N_L by a third), so each is an ensemble. Every grid runs on "
           "the same specimen seeds, so each realisation also gives a paired ratio N_L(grid) / N_L(6³): the "
           "spread between specimens cancels in it.\n\n");
  const Group& base_group = plan["cyclic-torsion"];
  const Statistics base = base_group.stats("N_L");
  const std::vector<double> base_values = base_group.values("N_L");
  Figure f;
  f.file = "cell_size.png";
  Panel p{"cycles to liquefaction", "cell width / mean radius", "N_L", "", {NAN, NAN}, {0.0, NAN}, {}};
  std::vector<double> w, m, e;
  std::string table =
      "| grid | cell width | N_L mean ± sd | 95 % interval | n | paired ratio to 6³ (95 % interval) |\n"
      "|---|---|---|---|---|---|\n";
  std::string why;  // what the report says of a grid whose N_L differs
  for (const auto& [key, cells] : {std::pair<std::string, int>{"cyclic-torsion-4", 4}, {"cyclic-torsion", 6},
                                   {"cyclic-torsion-9", 9}}) {
    const Group& g = plan[key];
    const Statistics s = g.stats("N_L");
    double width = kNaN;  // the cells' x width in mean radii
    for (std::size_t k = 0; k < g.size() && std::isnan(width); ++k) {
      if (!g.finished(k)) continue;
      const Scenario sc = readScenario(g.dir(k) + "/scenario.toml", {});
      width = 2.0 * sc.lattice[0] * sc.spacing / cells / sc.radius_mean;
    }
    // Realisation by realisation against the 6³ grid on the same specimen (NaN where either
    // did not liquefy).
    const std::vector<double> values = g.values("N_L");
    std::vector<double> ratios;
    for (std::size_t k = 0; k < values.size() && k < base_values.size(); ++k) {
      ratios.push_back(values[k] / base_values[k]);
    }
    const Statistics r = statistics(ratios);
    w.push_back(width);
    m.push_back(s.mean);
    e.push_back(s.ci95);
    std::vector<double> xs(g.size(), width);
    p.series.push_back(points(xs, values, "", "C0", 3.0, 0.4));
    table += "| " + std::to_string(cells) + "³ | " + num(width, "%.2f") + " r̄ | " + meanSd(s) + " | " +
             num(s.mean - s.ci95) + "–" + num(s.mean + s.ci95) + " | " + std::to_string(s.n) + " | " +
             (key == "cyclic-torsion" ? std::string("1")
                                      : num(r.mean, "%.2f") + " (" + num(r.mean - r.ci95, "%.2f") + "–" +
                                            num(r.mean + r.ci95, "%.2f") + ")") +
             " |\n";
    if (key != "cyclic-torsion") {
      const bool agree = std::abs(s.mean - base.mean) <= 0.3 * base.mean;
      rep.check("cell size " + std::to_string(cells) + "³: mean N_L against 6³", num(base.mean), num(s.mean), "30 %",
                agree);
      // When the means differ by more than 30 %, whether the grid or the specimens' spread does
      // it: the paired ratio's interval holding 1 means the grid's effect is not resolved.
      if (!agree) {
        const bool resolved = r.n > 1 && std::abs(r.mean - 1.0) > r.ci95;
        why += "The " + std::to_string(cells) + "³ grid's mean differs from the 6³'s by " +
               num(100.0 * std::abs(s.mean - base.mean) / base.mean, "%.0f") + " %; " +
               (resolved ? "the paired ratio's 95 % interval (" + num(r.mean - r.ci95, "%.2f") + "–" +
                               num(r.mean + r.ci95, "%.2f") + ") excludes 1, so on the same specimens this "
                               "grid changes N_L."
                         : "the paired ratio's 95 % interval (" + num(r.mean - r.ci95, "%.2f") + "–" +
                               num(r.mean + r.ci95, "%.2f") + ") holds 1: " + std::to_string(r.n) +
                               " realisations do not resolve an effect of the grid (sd between specimens " +
                               num(s.sd) + " and " + num(base.sd) + " cycles).") +
               " ";
      }
    }
  }
  Series eb;
  eb.kind = "errorbar";
  eb.x = w;
  eb.y = m;
  eb.err = e;
  eb.label = "mean, 95 % interval";
  eb.color = "C3";
  p.series.push_back(eb);
  f.panels = {p};
  f.width = 6.4;
  f.height = 4.2;
  rep.text("\n" + table + "\n" + (why.empty() ? "" : why + "\n\n"));
  rep.figure(f, "N_L against the cell width: each realisation (points) and the ensemble's mean.");
}

// A run's frames (DIR/frames/frame_NNNNN.png), in order.
std::vector<std::string> sortedFrames(const std::string& run_dir) {
  std::vector<std::string> names;
  const std::string frames = run_dir + "/frames";
  if (fs::exists(frames)) {
    for (const auto& e : fs::directory_iterator(frames)) names.push_back(e.path().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

// The probes' pressure and void ratio against time, one line per cell.
void probePanels(const History& h, std::initializer_list<const char*> cells, Panel& pu, Panel& pe) {
  const std::vector<double> t = h.col("time");
  for (const char* c : cells) {
    pu.series.push_back(line(t, h.col(std::string("u_") + c), cellLabel(c)));
    pe.series.push_back(line(t, h.col(std::string("e_") + c), cellLabel(c)));
  }
}

// The seed paper's figures, made by this program.
void paperFigures(Report& rep, const Plan& plan) {
  rep.text("## The seed paper's figures\n\n"
           "Each figure of the seed paper (*3-D modeling of liquefaction phenomenon using Distinct "
           "Element Method*, README's Citing) made with this program, with what the paper shows "
           "beside it. The paper's results are qualitative; so is the comparison here.\n\n");
  // Fig. 4: packing histories.
  const Group& pk = plan["packing"];
  if (pk.finished(0)) {
    const History& h = pk.history(0);
    Figure f;
    f.file = "fig4_packing.png";
    Panel pu{"(a) excess pore pressure during packing", "time (s)", "u (Pa)", "", {NAN, NAN}, {NAN, NAN}, {}};
    Panel pe{"(b) void ratio during packing", "time (s)", "e", "", {NAN, NAN}, {NAN, NAN}, {}};
    probePanels(h, {"3_3_2", "3_3_3", "3_3_4"}, pu, pe);
    f.panels = {pu, pe};
    rep.text("### Fig. 4: pore pressure and void ratio during packing\n\nThe paper: as the elements fall "
             "into the water-filled domain the excess pressure in the cells rises while they pass and "
             "dissipates as they settle; the void ratio of a cell falls from the loose lattice's to a "
             "steady value once the cell is full.\n");
    rep.figure(f, "Fig. 4 with this program (`quicksand run packing`).");
    const std::vector<std::string> names = sortedFrames(pk.dir(0));
    if (names.size() >= 2) {
      rep.text("### Fig. 5: the elements before and after packing\n\nThe paper: the elements on a regular "
               "grid, eight per cell, then packed loosely at the bottom of the domain.\n");
      rep.image(names.front(), "fig5a_before.png", "Fig. 5(a): before packing (seen along y).");
      rep.image(names.back(), "fig5b_after.png", "Fig. 5(b): after packing.");
    }
  }
  // Fig. 8: the cyclic test's histories, seed 1.
  const Group& ct = plan["cyclic-torsion"];
  if (ct.finished(0)) {
    const History& h = ct.history(0);
    const std::vector<double> t = h.col("time");
    Figure f;
    f.file = "fig8_cyclic.png";
    f.columns = 2;
    Panel pa{"(a) input displacement", "time (s)", "shear displacement (m)", "", {NAN, NAN}, {NAN, NAN},
             {line(t, h.col("shear_displacement"), "")}};
    Panel pb{"(b) excess pore water pressure", "time (s)", "u (Pa)", "", {NAN, NAN}, {NAN, NAN}, {}};
    Panel pc{"(c) void ratio", "time (s)", "e", "", {NAN, NAN}, {NAN, NAN}, {}};
    Panel pd{"(d) shear stress at the base", "time (s)", "τ (Pa)", "", {NAN, NAN}, {NAN, NAN},
             {line(t, h.col("shear_stress_base"), "")}};
    probePanels(h, {"3_3_2", "3_3_3", "3_3_4"}, pb, pc);
    f.panels = {pa, pb, pc, pd};
    rep.text("### Fig. 8: the cyclic test\n\nThe paper: a sinusoidal shear displacement; the excess pressure "
             "in cells (3,3,2)–(3,3,4) climbs cycle by cycle to the confining pressure; the cells' void "
             "ratio stays nearly constant (undrained); the base shear stress decays as the sand liquefies.\n");
    rep.figure(f, "Fig. 8 with this program (`quicksand run cyclic-torsion`, specimen seed 1).");
  }
  // Figs. 9-11: sand boiling.
  const Group& sb = plan["sand-boiling"];
  if (sb.finished(0)) {
    const std::vector<std::string> names = sortedFrames(sb.dir(0));
    if (!names.empty()) {
      rep.text("### Fig. 9: the boil at the surface, seen from above\n\nThe paper: the excess pressure "
               "injected into cell (3,3,2) spreads upward and dissipates at the surface, where the grains "
               "above the injection are lifted.\n");
      const std::size_t n = names.size();
      rep.image(names[n / 3], "fig9a_boil.png", "Fig. 9, early: seen from above, coloured by excess pressure.");
      rep.image(names[n - 1], "fig9b_boil.png", "Fig. 9, at the end of the injection window shown.");
    }
    const History& h = sb.history(0);
    const std::vector<double> t = h.col("time");
    Figure f10;
    f10.file = "fig10_boiling.png";
    Panel pu{"(a) excess pore water pressure", "time (s)", "u (Pa)", "", {NAN, NAN}, {NAN, NAN}, {}};
    Panel pe{"(b) void ratio", "time (s)", "e", "", {NAN, NAN}, {NAN, NAN}, {}};
    probePanels(h, {"3_3_2", "3_3_3", "3_3_4", "3_3_5"}, pu, pe);
    f10.panels = {pu, pe};
    rep.text("### Fig. 10: pressure and void ratio during the boil\n\nThe paper: the injection cell's "
             "pressure rises first and most, the cells above follow; their void ratio grows as the "
             "grains are lifted.\n");
    rep.figure(f10, "Fig. 10 with this program (`quicksand run sand-boiling`).");
    if (plan.has("sand-boiling-constant-k") && plan["sand-boiling-constant-k"].finished(0)) {
      const History& c = plan["sand-boiling-constant-k"].history(0);
      Figure fv;
      fv.file = "boil_vents.png";
      Panel vu{"injection cell (3,3,2): excess pressure", "time (s)", "u (Pa)", "", {NAN, NAN}, {NAN, NAN},
               {line(t, h.col("u_3_3_2"), "Kozeny–Carman (the default)"), line(c.col("time"), c.col("u_3_3_2"), "constant permeability", "--")}};
      Panel ve{"injection cell (3,3,2): void ratio", "time (s)", "e", "", {NAN, NAN}, {NAN, NAN},
               {line(t, h.col("e_3_3_2"), "Kozeny–Carman (the default)"), line(c.col("time"), c.col("e_3_3_2"), "constant permeability", "--")}};
      fv.panels = {vu, ve};
      const auto peak = [](const std::vector<double>& v) { return maxOf(v); };
      const std::vector<double> uk = h.col("u_3_3_2"), uc = c.col("u_3_3_2");
      rep.text("**An emptied cell vents.** With the permeability following the porosity (Kozeny–Carman) the "
               "injection cell's pressure peaks at " + num(peak(uk)) + " Pa and falls to " +
               num(uk.empty() ? kNaN : uk.back()) + " Pa as the boil opens it; with a constant permeability it "
               "peaks at " + num(peak(uc)) + " Pa and ends at " + num(uc.empty() ? kNaN : uc.back()) +
               " Pa, its void ratio " + num(maxOf(c.col("e_3_3_2"))) + " at most (`docs/pore_water.md`).\n");
      rep.figure(fv, "The injection cell with and without the porosity-dependent permeability.");
    }
    try {
      const CsvTable strip = readCsvTable(sb.dir(0) + "/strip.csv");
      const std::vector<double> st = strip.column("time"), x0 = strip.column("x0"), z0 = strip.column("z0"),
                                dx = strip.column("dx"), dz = strip.column("dz");
      const double t_end = st.empty() ? 0.0 : st.back();
      Figure f11;
      f11.file = "fig11_strip.png";
      for (double frac : {0.5, 1.0}) {
        // The output row nearest frac t_end.
        double best = kNaN;
        for (double v : st) {
          if (std::isnan(best) || std::abs(v - frac * t_end) < std::abs(best - frac * t_end)) best = v;
        }
        Series q;
        q.kind = "quiver";
        q.color = "C0";
        Series c = points({}, {}, "", "k", 2.0);
        for (std::size_t r = 0; r < st.size(); ++r) {
          if (st[r] != best) continue;
          q.x.push_back(x0[r] * 1e3);
          q.y.push_back(z0[r] * 1e3);
          q.u.push_back(dx[r] * 1e3);
          q.v.push_back(dz[r] * 1e3);
          c.x.push_back(x0[r] * 1e3);
          c.y.push_back(z0[r] * 1e3);
        }
        f11.panels.push_back(Panel{"t = " + num(best, "%.3g") + " s", "x (mm)", "z (mm)", "", {NAN, NAN}, {NAN, NAN}, {c, q}});
      }
      rep.text("### Fig. 11: the strip's displacement vectors\n\nThe paper: the elements of the strip "
               "(j,3,l), j, l = 2..5, drawn small, with their displacement from the start: the ones "
               "above the injection move up, more as the boil develops.\n");
      rep.figure(f11, "Fig. 11 with this program: the strip's elements (dots, initial centres) and their "
                      "displacement since the injection began (arrows, to scale).");
    } catch (const std::exception& e) {
      rep.text("(no strip.csv: " + std::string(e.what()) + ")\n\n");
    }
  }
}

std::string hostDescription() {
  std::string cpu = "unknown CPU";
  std::ifstream in("/proc/cpuinfo");
  for (std::string l; std::getline(in, l);) {
    if (l.rfind("model name", 0) == 0) {
      cpu = l.substr(l.find(':') + 2);
      break;
    }
  }
  return cpu + ", " + std::to_string(std::thread::hardware_concurrency()) + " cores";
}

}  // namespace

int runValidation(const ValidateOptions& o, std::ostream& log) {
  const auto start = std::chrono::steady_clock::now();
  const std::string work = o.work.empty() ? (o.quick ? "out/validation-runs-quick" : "out/validation-runs") : o.work;
  fs::create_directories(o.out);
  Plan plan(o, work);
  if (o.quick) {
    // Small specimens (3 x 3 x 8 lattice), the demo's cyclic test.
    const std::vector<std::string> small = {"specimen.lattice=[3,3,8]", "output.probes=[]"};
    plan.add("cyclic-torsion", "demo", {}, 5, true);
    plan.add("cyclic-torsion-drained", "demo", {"faces.test.top=drained"}, 3);
    std::vector<std::string> qc = small;
    plan.add("quick-condition", "quick-condition", qc, 2);
    plan.add("consolidation", "consolidation", small, 5);
  } else {
    // Ten specimens for the cyclic test: between seeds N_L spreads by ±40 %, so five cannot
    // decide whether two grids' means lie within 30 %.
    plan.add("cyclic-torsion", "cyclic-torsion", {}, 10, true);
    plan.add("cyclic-torsion-4", "cyclic-torsion", {"water.cells=[4,4,4]"}, 10);
    plan.add("cyclic-torsion-9", "cyclic-torsion", {"water.cells=[9,9,9]"}, 10);
    plan.add("cyclic-torsion-drained", "cyclic-torsion-drained", {}, 5);
    plan.add("quick-condition", "quick-condition", {}, 3);
    plan.add("quick-condition-constant-k", "quick-condition", {"water.kozeny_carman=false"}, 1);
    plan.add("consolidation", "consolidation", {"water.permeability=[3e-5,3e-5,3e-5]"}, 5);
    plan.add("consolidation-permeable", "consolidation", {"water.permeability=[1e-4,1e-4,1e-4]"}, 5);
    plan.add("consolidation-fine", "consolidation", {"water.cells=[9,9,7]"}, 5);
    plan.add("consolidation-seed-flux", "consolidation", {"water.grain_advection=false"}, 5);
    plan.add("packing", "packing", {}, 1, false, {"--frames", "--view", "y", "--color-by", "single", "--fps", "20", "--speed", "1"});
    plan.add("sand-boiling", "sand-boiling", {}, 1, false, {"--frames", "--view", "z", "--fps", "20", "--speed", "1"});
    plan.add("sand-boiling-constant-k", "sand-boiling", {"water.kozeny_carman=false"}, 1);
  }
  log << "quicksand validate" << (o.quick ? " --quick" : "") << ": " << plan.runCount()
      << " runs into " << work << ", the report into " << o.out << "/validation.md\n";
  plan.run(o.jobs, log);
  const std::vector<std::string> failed = plan.failures();
  for (const std::string& f : failed) log << "  did not finish: " << f << " (its log.txt says why)\n";

  fs::create_directories(work);
  Report rep(o.out, work + "/figures.json");
  closedForms(rep);
  diffusionCase(rep);
  quickCondition(rep, plan);
  consolidationCase(rep, plan, o.quick);
  cyclicCase(rep, plan, "cyclic-torsion", "cyclic-torsion-drained");
  if (!o.quick) {
    cellSizeCase(rep, plan);
    paperFigures(rep, plan);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // The runs' own timing, kept beside them so that --report-only can say how they were made.
  std::string made;
  char date[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%d", std::gmtime(&now));
  if (o.report_only) {
    std::ifstream in(work + "/timing.txt");
    std::getline(in, made);
    made = (made.empty() ? std::string("Runs of an earlier `quicksand validate`") : made) +
           "; this report written again from their outputs on " + date + ".";
  } else {
    made = "Made by `quicksand validate" + std::string(o.quick ? " --quick" : "") + "` on " + date + " (" +
           hostDescription() + "): " + std::to_string(plan.runCount()) + " runs, " +
           num(plan.wallSeconds() / 60.0, "%.1f") + " min of runs in " + num(wall / 60.0, "%.1f") +
           " min of wall time";
    writeFileAtomically(work + "/timing.txt", made + "\n");
    made += ".";
  }
  std::string head = std::string("# Validation") + (o.quick ? " (quick)" : "") + "\n\n" + made +
                     " Every check states its theory, its measurement and its tolerance; "
                     "single DEM runs are chaotic, so the soil-mechanics checks are over ensembles of "
                     "specimen seeds (1, 2, ...). Each run's outputs are kept in `" + work + "`.\n";
  if (!failed.empty()) {
    head += "\nRuns that did not finish:";
    for (const std::string& f : failed) head += " " + f;
    head += "\n";
  }
  rep.write(head, assetPath("validation/plot.py"));
  log << "  report: " << o.out << "/validation.md (" << (rep.allPassed() ? "every check passed" : std::to_string(rep.failedCount()) + " checks failed")
      << ", " << num(wall / 60.0, "%.1f") << " min)\n";
  return rep.allPassed() && failed.empty() ? kExitOk : kExitCheckFailed;
}

}  // namespace qs::app
