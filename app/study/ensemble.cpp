#include "app/study/ensemble.h"

#include <cmath>
#include <cstdio>

#include "app/io/atomic_file.h"

namespace qs::app {

namespace {

std::string num(double v, const char* f = "%.4g") {
  if (!std::isfinite(v)) return "–";
  char buf[48];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

}  // namespace

std::vector<RunJob> ensembleJobs(const EnsembleRequest& q) {
  std::vector<RunJob> jobs;
  for (int k = 0; k < q.realisations; ++k) {
    const std::uint64_t seed = q.first_seed + static_cast<std::uint64_t>(k);
    RunJob j;
    j.scenario = q.scenario;
    j.sets = q.sets;
    j.sets.push_back("specimen.seed=" + std::to_string(seed));
    j.extra = q.extra;
    j.out = q.out + "/seed_" + std::to_string(seed);
    j.label = (q.name.empty() ? std::string() : q.name + " ") + "seed " + std::to_string(seed);
    jobs.push_back(j);
  }
  return jobs;
}

Ensemble runEnsemble(const EnsembleRequest& q, std::ostream& progress) {
  return summariseEnsemble(q, runJobs(ensembleJobs(q), q.workers, progress));
}

Ensemble summariseEnsemble(const EnsembleRequest& q, std::vector<RunOutcome> runs, bool write) {
  Ensemble e;
  for (int k = 0; k < q.realisations; ++k) {
    const std::uint64_t seed = q.first_seed + static_cast<std::uint64_t>(k);
    e.seeds.push_back(seed);
    e.dirs.push_back(q.out + "/seed_" + std::to_string(seed));
  }
  e.runs = std::move(runs);
  // The metrics, by name in the order of the first run that reported them.
  for (const RunOutcome& r : e.runs) {
    for (const Metric& m : r.metrics) {
      bool known = false;
      for (const Ensemble::Row& row : e.rows) known = known || row.metric.name == m.name;
      if (!known) e.rows.push_back({m, {}, {}});
    }
  }
  for (Ensemble::Row& row : e.rows) {
    for (const RunOutcome& r : e.runs) {
      double v = NAN;
      if (r.exit_code == 0) {
        for (const Metric& m : r.metrics) {
          if (m.name == row.metric.name) v = m.value;
        }
      }
      row.values.push_back(v);
    }
    row.stats = statistics(row.values);
  }
  if (!write) return e;
  std::string csv = "seed,exit_code,wall_seconds";
  for (const Ensemble::Row& row : e.rows) csv += "," + row.metric.name;
  csv += "\n";
  for (std::size_t k = 0; k < e.runs.size(); ++k) {
    csv += std::to_string(e.seeds[k]) + "," + std::to_string(e.runs[k].exit_code) + "," +
           num(e.runs[k].wall_seconds, "%.1f");
    for (const Ensemble::Row& row : e.rows) csv += "," + num(row.values[k], "%.10g");
    csv += "\n";
  }
  writeFileAtomically(q.out + "/ensemble.csv", csv);
  writeFileAtomically(q.out + "/ensemble.md", ensembleMarkdown(e, q.name));
  return e;
}

std::string ensembleMarkdown(const Ensemble& e, const std::string& title) {
  int finished = 0;
  for (const RunOutcome& r : e.runs) finished += r.exit_code == 0;
  std::string md = "# " + title + ": " + std::to_string(e.runs.size()) + " realisations\n\n";
  md += "Specimen seeds " + std::to_string(e.seeds.front()) + "–" + std::to_string(e.seeds.back()) +
        "; " + std::to_string(finished) + " finished";
  std::string failed;
  for (std::size_t k = 0; k < e.runs.size(); ++k) {
    if (e.runs[k].exit_code != 0) {
      failed += (failed.empty() ? "" : ", ") + std::string("seed ") + std::to_string(e.seeds[k]) +
                " (exit " + std::to_string(e.runs[k].exit_code) + ")";
    }
  }
  if (!failed.empty()) md += "; not finished: " + failed;
  md += ". The 95 % interval is that of the mean (Student's t); n counts the realisations that "
        "reported a value (– for the others, e.g. one that never liquefied).\n\n";
  md += "| quantity | unit | n | mean | sd | 95 % interval | min | max | meaning |\n";
  md += "|---|---|---|---|---|---|---|---|---|\n";
  for (const Ensemble::Row& row : e.rows) {
    const Statistics& s = row.stats;
    md += "| `" + row.metric.name + "` | " + row.metric.unit + " | " + std::to_string(s.n) + " | " +
          num(s.mean) + " | " + num(s.sd) + " | " +
          (std::isfinite(s.ci95) ? num(s.mean - s.ci95) + " – " + num(s.mean + s.ci95) : "–") + " | " +
          num(s.min) + " | " + num(s.max) + " | " + row.metric.meaning + " |\n";
  }
  return md;
}

}  // namespace qs::app
