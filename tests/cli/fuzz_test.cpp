// Fuzzed scenarios: a fixed-seed set of mutated scenario files and --set values (wrong types,
// NaN and infinities, huge and negative values, wrong lengths, lost section headers, duplicated
// and unknown keys, truncation, garbage bytes), each run under a time limit. Every one must end
// with exit 0 (it ran), 2 (refused) or 3 (blew up, said so) — never a signal or a time-out — and
// a mutation that is nonsense whatever the key (a NaN, an infinity, a value beyond every range,
// a duplicated or unknown key, a negative number where every range starts at 0) must never run.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "app/io/scenario_file.h"
#include "tests/test_util.h"

namespace qs::app {
namespace {

using namespace qs::app::testing;

struct Mutation {
  std::string kind;
  std::string file;                // the scenario text ("" for a --set case on the base file)
  std::string set;                 // a --set value, or ""
  bool nonsense = false;           // must be refused (exit 2)
  std::string key;                 // the key mutated, which a refusal must name ("" if none)
};

// Values a careless hand or a broken script writes; the first group is nonsense for every key.
const std::vector<std::string> kNonsense = {"nan", "inf", "-inf", "1e300", "-1e300", "99999999999999999999",
                                            "[1e-4, nan, 1e-4]", "[inf, 1, 1]"};
const std::vector<std::string> kOdd = {"0", "-0", "1.5", "\"text\"", "\"\"", "[]", "[1, 2]", "[1, 2, 3, 4]",
                                       "true", "{ a = 1 }", "[[1, 2], [3]]", "3", "1e-300", "'x'", "1000"};

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

std::string joinLines(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

bool keyLine(const std::string& l) { return !l.empty() && l[0] != '#' && l[0] != '[' && l.find(" = ") != std::string::npos; }

std::vector<Mutation> mutations(const std::string& base, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
  const std::vector<std::string> lines = splitLines(base);
  std::vector<std::size_t> key_lines, headers;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (keyLine(lines[i])) key_lines.push_back(i);
    if (!lines[i].empty() && lines[i][0] == '[') headers.push_back(i);
  }
  const std::vector<std::string> keys = scenarioKeys();
  std::vector<std::string> numeric;  // keys with a range that starts at 0 or above
  for (const std::string& k : keys) {
    if (!keyRange(k).empty()) numeric.push_back(k);
  }
  std::vector<Mutation> out;
  for (int n = 0; n < count; ++n) {
    Mutation m;
    std::vector<std::string> l = lines;
    switch (n % 10) {
      case 0:
      case 1: {  // a value replaced in the file
        const std::size_t i = key_lines[pick(key_lines.size())];
        const bool bad = n % 2 == 0;
        const std::string v = bad ? kNonsense[pick(kNonsense.size())] : kOdd[pick(kOdd.size())];
        l[i] = l[i].substr(0, l[i].find(" = ")) + " = " + v;
        std::string section;
        for (std::size_t h : headers) {
          if (h < i) section = lines[h].substr(1, lines[h].find(']') - 1);
        }
        m.key = section + "." + l[i].substr(0, l[i].find(" = "));
        m.kind = bad ? "nonsense value in the file" : "odd value in the file";
        m.nonsense = bad;
        break;
      }
      case 2: {  // a --set of any key
        const bool bad = pick(2) == 0;
        const std::string v = bad ? kNonsense[pick(kNonsense.size())] : kOdd[pick(kOdd.size())];
        m.key = keys[pick(keys.size())];
        m.set = m.key + "=" + v;
        m.kind = bad ? "nonsense --set" : "odd --set";
        m.nonsense = bad;
        break;
      }
      case 3: {  // a negative number for a key whose range starts at 0 or above
        m.key = numeric[pick(numeric.size())];
        m.set = m.key + "=-" + std::to_string(1 + pick(1000)) + "e-3";
        m.kind = "negative --set";
        m.nonsense = true;
        break;
      }
      case 4: {  // a section header lost: its keys fall into the section above, or the root
        l.erase(l.begin() + static_cast<long>(headers[pick(headers.size())]));
        m.kind = "lost section header";
        m.nonsense = true;
        break;
      }
      case 5: {  // a key given twice, or one that does not exist
        const std::size_t i = key_lines[pick(key_lines.size())];
        if (pick(2) == 0) {
          l.insert(l.begin() + static_cast<long>(i), l[i]);
          m.kind = "duplicated key";
        } else {
          l.insert(l.begin() + static_cast<long>(i), "frobnication = 1");
          m.kind = "unknown key";
        }
        m.nonsense = true;
        break;
      }
      case 6: {  // a whole section left out: its defaults
        const std::size_t h = pick(headers.size());
        const std::size_t end = h + 1 < headers.size() ? headers[h + 1] : l.size();
        l.erase(l.begin() + static_cast<long>(headers[h]), l.begin() + static_cast<long>(end));
        m.kind = "missing section";
        break;
      }
      case 7: {  // truncated
        m.file = base.substr(0, pick(base.size()));
        m.kind = "truncated";
        break;
      }
      case 8: {  // garbage bytes (any byte, NUL included) somewhere
        std::string s = base;
        const std::size_t at = pick(s.size());
        std::string junk;
        for (std::size_t k = 0, len = 1 + pick(8); k < len; ++k) junk += static_cast<char>(pick(256));
        m.file = s.insert(at, junk);
        m.kind = "garbage bytes";
        break;
      }
      case 9: {  // an array of the wrong length, or a number where an array belongs
        const char* arrays[] = {"specimen.lattice", "water.cells", "water.permeability", "boiling.injection_cell"};
        const char* values[] = {"[1, 2]", "[1, 2, 3, 4]", "[]", "2", "[[1, 2, 3]]"};
        m.key = arrays[pick(4)];
        m.set = m.key + "=" + values[pick(5)];
        m.kind = "wrong length";
        m.nonsense = true;
        break;
      }
    }
    if (m.file.empty()) m.file = joinLines(l);
    out.push_back(m);
  }
  return out;
}

TEST(Fuzz, MutatedScenariosExitCleanlyAndNonsenseNeverRuns) {
  const std::string dir = scratch("fuzz");
  const std::string cache = dir + "/specimens";
  // The base: a small cyclic test (96 elements, 2 x 2 x 2 cells) whose packing takes a second, as
  // its resolved scenario: every key written out, so every key can be mutated.
  const std::string small = " --set 'specimen.lattice=[2,2,3]' --set 'water.cells=[2,2,2]' --set 'output.probes=[]' "
                            "--set packing.max_time=0.05 --set packing.min_time=0 --set 'boiling.injection_cell=[1,1,1]' "
                            "--set specimen.cache_dir=" + cache;
  ASSERT_EQ(shell(program() + " run demo --until 0.001 --out " + dir + "/base" + small, dir + "/base.txt"), 0)
      << slurp(dir + "/base.txt");
  const std::string base = slurp(dir + "/base/scenario.toml");
  ASSERT_FALSE(base.empty());

  const std::vector<Mutation> cases = mutations(base, 240, 20261217);
  std::map<std::string, std::map<int, int>> outcomes;  // kind -> exit code -> count
  int wrong = 0;
  int misnamed = 0;  // refusals that did not name the key mutated
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const Mutation& m = cases[k];
    const std::string file = dir + "/case.toml";
    std::ofstream(file, std::ios::binary | std::ios::trunc) << m.file;
    // The size and the packing pinned on the command line (a file cut short falls back on the
    // default 2 800-element specimen and minutes of packing); the --set under test comes last.
    std::string cmd = "timeout 120 " + program() + " run " + file + " --until 0.002 --out " + dir + "/run" + small;
    if (!m.set.empty()) cmd += " --set '" + m.set + "'";
    const std::string log = dir + "/log.txt";
    const int rc = shell(cmd, log);
    ++outcomes[m.kind][rc];
    const bool clean = rc == 0 || rc == 2 || rc == 3;
    const bool refused_nonsense = !m.nonsense || rc == 2;
    if (!clean || !refused_nonsense) {
      ++wrong;
      ADD_FAILURE() << "case " << k << " (" << m.kind << (m.set.empty() ? "" : ", --set " + m.set) << "): exit " << rc
                    << "\n" << slurp(log).substr(0, 2000);
      std::filesystem::copy_file(file, dir + "/failed_" + std::to_string(k) + ".toml",
                                 std::filesystem::copy_options::overwrite_existing);
    }
    // A refusal names what it refuses: the key it mutated where there is one.
    if (rc == 2) {
      const std::string text = slurp(log);
      EXPECT_NE(text.find("quicksand: "), std::string::npos) << "case " << k << ": " << text;
      if (!m.key.empty() && text.find(m.key) == std::string::npos) {
        ++misnamed;
        std::printf("refused without naming %s: %s", m.key.c_str(), text.substr(0, 400).c_str());
      }
    }
  }
  // The counts, for the record (the closing note of the hardening work quotes them).
  std::printf("fuzz: %zu cases\n", cases.size());
  for (const auto& [kind, codes] : outcomes) {
    std::printf("  %-28s", kind.c_str());
    for (const auto& [rc, n] : codes) std::printf("  exit %d: %d", rc, n);
    std::printf("\n");
  }
  std::printf("  refused without naming the mutated key: %d\n", misnamed);
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(misnamed, 0);
}

}  // namespace
}  // namespace qs::app
