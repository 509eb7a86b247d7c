// Scenario files: the built-ins parse, every documented key round-trips through the resolved
// scenario.toml, and bad input of each kind names the key (exit code 2 is checked in cli_test).
#include <gtest/gtest.h>

#include <cmath>

#include <fstream>
#include <sstream>

#include "app/sim/error.h"
#include "app/io/scenario_file.h"

namespace qs::app {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream b;
  b << in.rdbuf();
  return b.str();
}

std::string errorOf(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    parseScenario(text, "bad.toml", sets);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Scenario, BuiltinsParse) {
  ASSERT_EQ(builtinScenarios().size(), 7u);
  for (const std::string& name : builtinScenarios()) {
    SCOPED_TRACE(name);
    const Scenario s = readScenario(name, {});
    EXPECT_EQ(s.name, name);
    EXPECT_FALSE(s.description.empty());
  }
  EXPECT_EQ(readScenario("cyclic-torsion", {}).procedure, Procedure::kCyclicTorsion);
  EXPECT_EQ(readScenario("sand-boiling", {}).procedure, Procedure::kSandBoiling);
  EXPECT_EQ(readScenario("demo", {}).procedure, Procedure::kCyclicTorsion);
  EXPECT_EQ(readScenario("quick-condition", {}).procedure, Procedure::kSeepage);
  EXPECT_EQ(readScenario("consolidation", {}).procedure, Procedure::kConsolidation);
}

// Kozeny-Carman permeability by default where cells can empty (a free surface: sand boiling,
// seepage), constant elsewhere; a file's choice is kept.
TEST(Scenario, KozenyCarmanDefaultsOnWhereCellsCanEmpty) {
  EXPECT_EQ(readScenario("sand-boiling", {}).kozeny_carman, 1);
  EXPECT_EQ(readScenario("quick-condition", {}).kozeny_carman, 1);
  EXPECT_EQ(readScenario("cyclic-torsion", {}).kozeny_carman, 0);
  EXPECT_EQ(readScenario("consolidation", {}).kozeny_carman, 0);
  EXPECT_EQ(readScenario("sand-boiling", {"water.kozeny_carman=false"}).kozeny_carman, 0);
  EXPECT_EQ(readScenario("demo", {"water.kozeny_carman=true"}).kozeny_carman, 1);
  EXPECT_EQ(readScenario("consolidation", {}).grain_advection, 1);
  EXPECT_EQ(readScenario("sand-boiling", {}).grain_advection, 0);
  EXPECT_EQ(readScenario("quick-condition", {}).grain_advection, 0);
  EXPECT_EQ(readScenario("cyclic-torsion", {}).grain_advection, 0);
  EXPECT_EQ(readScenario("cyclic-torsion", {"water.grain_advection=true"}).grain_advection, 1);
}

// water.cells left out: x and y cells about kCellRadii mean radii wide (whole cells over the
// length), z from the specimen's top when the test begins (0 here); given, kept.
TEST(Scenario, WaterCellsFollowTheGrainSizeWhenLeftOut) {
  const Scenario a = parseScenario("[specimen]\nlattice = [10, 5, 12]\n", "a.toml");
  const double lx = 2 * 10 * a.spacing, ly = 2 * 5 * a.spacing;
  EXPECT_EQ(a.cells[0], static_cast<int>(std::lround(lx / (kCellRadii * a.radius_mean))));
  EXPECT_EQ(a.cells[1], static_cast<int>(std::lround(ly / (kCellRadii * a.radius_mean))));
  EXPECT_EQ(a.cells[0], 12);
  EXPECT_EQ(a.cells[1], 6);
  EXPECT_EQ(a.cells[2], 0);
  const double width = lx / a.cells[0];
  EXPECT_GE(width, 2.0 * a.radius_mean);  // at least a diameter
  const Scenario b = parseScenario("[specimen]\nradius_mean = 0.5e-3\nradius_min = 0.3e-3\n"
                                   "radius_max = 0.7e-3\n", "b.toml");
  EXPECT_EQ(b.cells[0], static_cast<int>(std::lround(2 * 5 * b.spacing / (kCellRadii * 0.5e-3))));
  EXPECT_EQ(readScenario("cyclic-torsion", {}).cells, (std::array<int, 3>{6, 6, 6}));
}

TEST(Scenario, ResolvedTomlRoundTripsEveryKey) {
  for (const std::string& name : builtinScenarios()) {
    SCOPED_TRACE(name);
    // Change every kind of value away from its default first, so a key that the writer dropped
    // would come back as the default and differ.
    const Scenario s = readScenario(name, {"water.bulk_modulus=1.234567890123e9", "specimen.seed=77",
                                           "water.implicit=false", "boiling.strip=[[1,2,3],[2,2,2]]",
                                           "water.permeability=[1e-4,2e-4,3.3e-3]", "scenario.description=\"x\"",
                                           "faces.test.top={pressure=[[0,0],[0.1,500.5]]}",
                                           "faces.test.side_low={drained=250.0}",
                                           "faces.consolidation.base={inflow=[[0,1e-9],[0.2,1e-9],[0.2,0]]}",
                                           "water.sources=[{cell=[1,1,1],rate=[[0,1e-8],[0.5,0]]},"
                                           "{cell=[2,1,1],rate=[[0,-1e-9]]}]"});
    const std::string text = resolvedToml(s);
    const Scenario back = parseScenario(text, "resolved");
    EXPECT_EQ(resolvedToml(back), text);
    ASSERT_EQ(back.sources.size(), 2u);
    EXPECT_EQ(back.sources[1].cell.j, 2);
    EXPECT_EQ(back.sources[0].rate[1][0], 0.5);
    EXPECT_EQ(back.faces_test[3].kind, FaceSpec::Kind::kPressure);
    EXPECT_EQ(back.faces_test[3].history[1][1], 500.5);
    EXPECT_EQ(back.faces_test[0].kind, FaceSpec::Kind::kDrained);
    EXPECT_EQ(back.faces_test[0].pressure, 250.0);
    EXPECT_EQ(back.faces_consolidation[2].kind, FaceSpec::Kind::kInflow);
    EXPECT_EQ(back.faces_consolidation[2].history.size(), 3u);
    EXPECT_EQ(back.faces_consolidation[3].kind, FaceSpec::Kind::kDrained);  // the default kept
    EXPECT_EQ(back.bulk_modulus, 1.234567890123e9);
    EXPECT_EQ(back.seed, 77u);
    EXPECT_FALSE(back.implicit);
    ASSERT_EQ(back.strip.size(), 2u);
    EXPECT_EQ(back.strip[0].l, 3);
    EXPECT_EQ(back.permeability[2], 3.3e-3);
    for (const std::string& key : scenarioKeys()) {
      const std::string k = key.substr(key.find('.') + 1);
      EXPECT_NE(text.find("\n" + k + " = "), std::string::npos) << key;
    }
  }
}

TEST(Scenario, EveryKeyIsDocumented) {
  const std::string doc = slurp(std::string(QS_SOURCE_DIR) + "/docs/scenario.md");
  ASSERT_FALSE(doc.empty());
  for (const std::string& key : scenarioKeys()) {
    const std::string section = "### [" + key.substr(0, key.find('.')) + "]";
    const std::string k = "| `" + key.substr(key.find('.') + 1) + "` |";
    const auto at = doc.find(section);
    ASSERT_NE(at, std::string::npos) << section;
    const auto next = doc.find("### [", at + 1);
    const auto found = doc.find(k, at);
    EXPECT_TRUE(found != std::string::npos && (next == std::string::npos || found < next)) << key;
  }
}

// The docs and the checks come from one table: the range column of every numeric key begins
// with the range the reader enforces (cross-key conditions may follow after a ";").
TEST(Scenario, DocumentedRangesAreTheReadersRanges) {
  const std::string doc = slurp(std::string(QS_SOURCE_DIR) + "/docs/scenario.md");
  ASSERT_FALSE(doc.empty());
  int checked = 0;
  for (const std::string& key : scenarioKeys()) {
    const std::string range = keyRange(key);
    if (range.empty()) continue;
    const std::string section = "### [" + key.substr(0, key.find('.')) + "]";
    const auto at = doc.find(section);
    ASSERT_NE(at, std::string::npos) << section;
    const auto row = doc.find("| `" + key.substr(key.find('.') + 1) + "` |", at);
    ASSERT_NE(row, std::string::npos) << key;
    // Columns: key | type | unit | default | range | meaning.
    std::string line = doc.substr(row, doc.find('\n', row) - row);
    std::vector<std::string> cols;
    for (std::size_t p = 0, q; (q = line.find(" | ", p)) != std::string::npos; p = q + 3) {
      cols.push_back(line.substr(p, q - p));
    }
    ASSERT_GE(cols.size(), 5u) << line;
    EXPECT_EQ(cols[4].substr(0, range.size()), range) << key << ": the docs say '" << cols[4] << "'";
    EXPECT_TRUE(cols[4].size() == range.size() || cols[4][range.size()] == ';') << key << ": " << cols[4];
    ++checked;
  }
  EXPECT_GE(checked, 40);
}

// The faces a file leaves out: the consolidation drains through its top; the test is undrained
// in cyclic torsion, drained through the top in sand boiling. One face set changes only that
// face.
TEST(Scenario, FacesDefaultByProcedureAndChangeOneByOne) {
  using K = FaceSpec::Kind;
  const Scenario ct = readScenario("cyclic-torsion", {});
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(ct.faces_test[i].kind, K::kClosed) << kFaceNames[i];
    EXPECT_EQ(ct.faces_consolidation[i].kind, i == 3 ? K::kDrained : K::kClosed) << kFaceNames[i];
  }
  const Scenario sb = readScenario("sand-boiling", {});
  EXPECT_EQ(sb.faces_test[3].kind, K::kDrained);
  EXPECT_EQ(sb.faces_test[2].kind, K::kClosed);
  const Scenario drained = readScenario("cyclic-torsion-drained", {});
  EXPECT_EQ(drained.faces_test[3].kind, K::kDrained);
  const Scenario qc = readScenario("quick-condition", {});
  EXPECT_EQ(qc.faces_test[2].kind, K::kSeepageRamp);
  EXPECT_EQ(qc.faces_test[3].kind, K::kDrained);
  EXPECT_EQ(qc.faces_consolidation[2].kind, K::kClosed);
  const Scenario oed = readScenario("consolidation", {});
  EXPECT_EQ(oed.faces_test[3].kind, K::kDrained);
  EXPECT_EQ(oed.faces_test[2].kind, K::kClosed);
  const Scenario one = readScenario("cyclic-torsion", {"faces.test.base=drained"});
  EXPECT_EQ(one.faces_test[2].kind, K::kDrained);
  EXPECT_EQ(one.faces_test[3].kind, K::kClosed);
  EXPECT_EQ(one.faces_consolidation[3].kind, K::kDrained);
}

TEST(Scenario, SetOverridesKeys) {
  const Scenario s = readScenario("demo", {"water.bulk_modulus=2.2e9", "cyclic.cycles=3",
                                           "scenario.procedure=sand-boiling"});
  EXPECT_EQ(s.bulk_modulus, 2.2e9);
  EXPECT_EQ(s.cycles, 3);
  EXPECT_EQ(s.procedure, Procedure::kSandBoiling);
}

TEST(Scenario, BadInputNamesFileKeyValueAndExpectation) {
  std::string e = errorOf("[water]\nbulk_modulos = 2.2e9\n");
  EXPECT_NE(e.find("bad.toml"), std::string::npos) << e;
  EXPECT_NE(e.find("water.bulk_modulos"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'water.bulk_modulus'?"), std::string::npos) << e;
  // A slip of a few characters is told the nearest key; a word far from every key is not.
  e = errorOf("[cyclic]\namplitud = 0.1\n");
  EXPECT_NE(e.find("did you mean 'cyclic.amplitude'?"), std::string::npos) << e;
  e = errorOf("[water]\ncolour = 3\n");
  EXPECT_EQ(e.find("did you mean"), std::string::npos) << e;
  EXPECT_NE(e.find("docs/scenario.md"), std::string::npos) << e;

  e = errorOf("[water]\nbulk_modulus = \"stiff\"\n");
  EXPECT_NE(e.find("water.bulk_modulus"), std::string::npos) << e;
  EXPECT_NE(e.find("\"stiff\""), std::string::npos) << e;
  EXPECT_NE(e.find("expected a number"), std::string::npos) << e;

  e = errorOf("[contact]\npoisson_ratio = 0.7\n");
  EXPECT_NE(e.find("contact.poisson_ratio"), std::string::npos) << e;
  EXPECT_NE(e.find("0.7"), std::string::npos) << e;
  EXPECT_NE(e.find("<= 0.49"), std::string::npos) << e;

  e = errorOf("[time]\ndt = -1e-5\n");
  EXPECT_NE(e.find("time.dt"), std::string::npos) << e;
  EXPECT_NE(e.find("> 0"), std::string::npos) << e;

  e = errorOf("[water]\nsolver_tolerance = 0\n");
  EXPECT_NE(e.find("water.solver_tolerance"), std::string::npos) << e;
  EXPECT_NE(e.find("> 0"), std::string::npos) << e;
  e = errorOf("[water]\nsolver_max_iterations = 0\n");
  EXPECT_NE(e.find("water.solver_max_iterations"), std::string::npos) << e;
  EXPECT_NE(e.find(">= 1"), std::string::npos) << e;

  e = errorOf("[cyclic]\ncycles = 2.5\n");
  EXPECT_NE(e.find("cyclic.cycles"), std::string::npos) << e;
  EXPECT_NE(e.find("integer"), std::string::npos) << e;

  e = errorOf("[output]\nprobes = [[9, 1, 1]]\n");
  EXPECT_NE(e.find("output.probes"), std::string::npos) << e;

  e = errorOf("[scenario]\nprocedure = \"shake\"\n");
  EXPECT_NE(e.find("scenario.procedure"), std::string::npos) << e;
  EXPECT_NE(e.find("cyclic-torsion"), std::string::npos) << e;

  e = errorOf("", {"water.nope=1"});
  EXPECT_NE(e.find("water.nope"), std::string::npos) << e;

  e = errorOf("[water\n");
  EXPECT_NE(e.find("not valid TOML"), std::string::npos) << e;

  // Faces and sources: the key named down to the face or the history.
  struct Bad {
    std::string text, key, what;
  };
  const std::vector<Bad> bad = {
      {"[faces.test]\ntops = \"drained\"\n", "faces.test.tops", "top, base, side_low or side_high"},
      {"[faces.test]\ntop = \"wet\"\n", "faces.test.top", "\"closed\", \"drained\""},
      {"[faces.test]\nx_low = \"drained\"\n", "faces.test.x_low", "periodic"},
      {"[faces.test]\ntop = { pressure = [[1.0, 0.0], [0.5, 5.0]] }\n", "faces.test.top.pressure",
       "ascending"},
      {"[faces.test]\ntop = { pressure = [[0.0, nan]] }\n", "faces.test.top.pressure", "history"},
      {"[faces.test]\ntop = { pressure = [] }\n", "faces.test.top.pressure", "one or more points"},
      {"[faces.test]\ntop = { inflow = [[0.0, 1e9]] }\n", "faces.test.top.inflow", "<= 1000"},
      {"[faces.test]\ntop = { drained = 1.0, inflow = [[0.0, 1.0]] }\n", "faces.test.top",
       "{ drained = u }"},
      {"[faces.consolidation]\nbase = { drained = \"zero\" }\n", "faces.consolidation.base.drained",
       "a pressure in Pa"},
      {"[faces]\ntest = 3\n", "faces.test", "a table of faces"},
      {"[faces.test]\ntop = \"seepage\"\n", "faces.test.top", "only at faces.test.base"},
      {"[scenario]\nprocedure = \"seepage\"\n[faces.consolidation]\nbase = \"seepage\"\n",
       "faces.consolidation.base", "only at faces.test.base"},
      {"[faces.test]\nbase = \"seepage\"\n", "faces.test.base", "procedure = \"seepage\""},
      {"[water]\nsources = [{ cell = [9, 1, 1], rate = [[0.0, 1e-8]] }]\n", "water.sources",
       "inside water.cells"},
      {"[water]\nsources = [{ cell = [1, 1, 1] }]\n", "water.sources", "rate = [[t, q], ...]"},
      {"[water]\nsources = [{ cell = [1, 1, 1], rate = [[0.0, 1e-8, 3.0]] }]\n", "water.sources.rate",
       "history"},
  };
  for (const Bad& b : bad) {
    SCOPED_TRACE(b.text);
    e = errorOf(b.text);
    EXPECT_NE(e.find("bad.toml"), std::string::npos) << e;
    EXPECT_NE(e.find("'" + b.key + "'"), std::string::npos) << e;
    EXPECT_NE(e.find(b.what), std::string::npos) << e;
  }
  e = errorOf("", {"faces.test.top=wet"});
  EXPECT_NE(e.find("faces.test.top"), std::string::npos) << e;
  e = errorOf("", {"faces.tests.top=closed"});
  EXPECT_NE(e.find("unknown key 'faces.tests.top'"), std::string::npos) << e;

  try {
    readScenario("/nonexistent/scenario.toml", {});
    FAIL();
  } catch (const InputError& ex) {
    EXPECT_NE(std::string(ex.what()).find("/nonexistent/scenario.toml"), std::string::npos);
  }
}

}  // namespace
}  // namespace qs::app
