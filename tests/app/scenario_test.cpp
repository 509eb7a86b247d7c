// Scenario files: the built-ins parse, every documented key round-trips through the resolved
// scenario.toml, and bad input of each kind names the key (exit code 2 is checked in cli_test).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "app/error.h"
#include "app/scenario.h"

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
  ASSERT_EQ(builtinScenarios().size(), 4u);
  for (const std::string& name : builtinScenarios()) {
    SCOPED_TRACE(name);
    const Scenario s = readScenario(name, {});
    EXPECT_EQ(s.name, name);
    EXPECT_FALSE(s.description.empty());
  }
  EXPECT_EQ(readScenario("cyclic-torsion", {}).procedure, Procedure::kCyclicTorsion);
  EXPECT_EQ(readScenario("sand-boiling", {}).procedure, Procedure::kSandBoiling);
  EXPECT_EQ(readScenario("demo", {}).procedure, Procedure::kCyclicTorsion);
}

TEST(Scenario, ResolvedTomlRoundTripsEveryKey) {
  for (const std::string& name : builtinScenarios()) {
    SCOPED_TRACE(name);
    // Change every kind of value away from its default first, so a key that the writer dropped
    // would come back as the default and differ.
    const Scenario s = readScenario(name, {"water.bulk_modulus=1.234567890123e9", "specimen.seed=77",
                                           "water.implicit=false", "boiling.strip=[[1,2,3],[2,2,2]]",
                                           "water.permeability=[1e-4,2e-4,3.3e-3]", "scenario.description=\"x\""});
    const std::string text = resolvedToml(s);
    const Scenario back = parseScenario(text, "resolved");
    EXPECT_EQ(resolvedToml(back), text);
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

  try {
    readScenario("/nonexistent/scenario.toml", {});
    FAIL();
  } catch (const InputError& ex) {
    EXPECT_NE(std::string(ex.what()).find("/nonexistent/scenario.toml"), std::string::npos);
  }
}

}  // namespace
}  // namespace qs::app
