// The studies end to end: an ensemble of realisations (`run --realisations`) keeps each
// realisation's outputs and summarises them, and `validate --quick` runs every validation case
// against its theory with every check held (its report says which, and draws its figures).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "tests/test_util.h"

namespace qs::app {
namespace {

using namespace qs::app::testing;

TEST(Study, RealisationsKeepEachRunAndSummariseThem) {
  const std::string dir = scratch("study-realisations");
  ASSERT_EQ(shell(program() + " run demo --realisations 2 --until 0.05 --out " + dir +
                      " --set specimen.cache_dir=" + specimenCache(),
                  dir + "/log.txt"),
            0)
      << slurp(dir + "/log.txt");
  const Csv e = readCsv(dir + "/ensemble.csv");
  ASSERT_EQ(e.rows.size(), 2u);
  const std::vector<double> seeds = e.column("seed"), codes = e.column("exit_code"), e_end = e.column("void_ratio_end");
  EXPECT_EQ(seeds[0], 1.0);
  EXPECT_EQ(seeds[1], 2.0);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(codes[k], 0.0);
    const std::string run = dir + "/seed_" + std::to_string(k + 1);
    EXPECT_TRUE(std::filesystem::exists(run + "/history.csv")) << run;
    // Each realisation's own summary says the same as the ensemble's row for it.
    const std::string summary = slurp(run + "/summary.csv");
    EXPECT_NE(summary.find("void_ratio_end"), std::string::npos);
    const Csv h = readCsv(run + "/history.csv");
    EXPECT_NEAR(e_end[k], h.column("void_ratio").back(), 1e-6 * e_end[k]);
  }
  // Two specimens, two packings: the realisations differ.
  EXPECT_NE(e_end[0], e_end[1]);
  const std::string md = slurp(dir + "/ensemble.md");
  EXPECT_NE(md.find("2 realisations"), std::string::npos);
  EXPECT_NE(md.find("`void_ratio_end`"), std::string::npos);
  // Options that make no sense for an ensemble are refused.
  EXPECT_EQ(shell(program() + " run demo --realisations 2 --frames --out " + dir + "/bad", dir + "/bad.txt"), 2);
  EXPECT_NE(slurp(dir + "/bad.txt").find("--frames"), std::string::npos);
}

TEST(Study, QuickValidationHoldsEveryCheck) {
  const std::string dir = scratch("study-validate");
  const int code = shell(program() + " validate --quick --out " + dir + " --work " + dir + "/runs --cache " +
                             specimenCache(),
                         dir + "/log.txt");
  const std::string report = slurp(dir + "/validation.md");
  ASSERT_FALSE(report.empty()) << slurp(dir + "/log.txt");
  EXPECT_EQ(code, 0) << report;
  EXPECT_EQ(report.find("FAIL"), std::string::npos) << report;
  for (const char* check : {"free fall", "restitution", "incline", "diffusion", "quick condition: base force",
                            "bed begins to expand", "surface grain", "seepage-force balance", "Terzaghi",
                            "undrained: peak r_u", "drained top: peak r_u", "Seed et al."}) {
    EXPECT_NE(report.find(check), std::string::npos) << check;
  }
  for (const char* png : {"diffusion", "quick_condition", "consolidation", "seed_curve", "drained_undrained"}) {
    const std::string path = dir + "/validation/" + png + ".png";
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
    EXPECT_GT(std::filesystem::file_size(path), 10000u) << path;
  }
}

}  // namespace
}  // namespace qs::app
