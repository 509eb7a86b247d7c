#include "app/io/history_csv.h"

#include <cstdio>
#include <fstream>
#include <utility>

#include "app/io/atomic_file.h"

namespace qs::app {

std::string historyHeader(const History& h) {
  std::string s;
  HistoryRow r;
  forEachColumn(r, [&](const char* name, const auto&) { s += (s.empty() ? "" : ",") + std::string(name); });
  for (const std::string& n : h.probe_names) s += ",u_" + n;
  for (const std::string& n : h.probe_names) s += ",e_" + n;
  return s;
}

std::string historyLine(const HistoryRow& r) {
  std::string s;
  char buf[40];
  auto put = [&](double v) {
    std::snprintf(buf, sizeof buf, "%.10g", v);
    if (!s.empty()) s += ',';
    s += buf;
  };
  forEachColumn(r, [&](const char*, const auto& v) { put(static_cast<double>(v)); });
  for (double v : r.probe_u) put(v);
  for (double v : r.probe_e) put(v);
  return s;
}

std::string historyText(const History& h) {
  std::string s = historyHeader(h) + "\n";
  for (const HistoryRow& r : h.rows) s += historyLine(r) + "\n";
  return s;
}

HistoryFile::HistoryFile(std::string path, const History& h) : path_(std::move(path)) { rewrite(h); }

void HistoryFile::update(const History& h) {
  if (h.rows.size() < written_) {
    rewrite(h);
    return;
  }
  if (h.rows.size() == written_) return;
  std::ofstream out(path_, std::ios::app);
  for (std::size_t i = written_; i < h.rows.size(); ++i) out << historyLine(h.rows[i]) << "\n";
  written_ = h.rows.size();
}

void HistoryFile::rewrite(const History& h) {
  writeFileAtomically(path_, historyText(h));
  written_ = h.rows.size();
}

}  // namespace qs::app
