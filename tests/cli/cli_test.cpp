// The command line end to end: `scenarios`, bad input -> exit 2 naming the key, the demo run
// (shortened with --until) writing every history column, the resolved scenario, and a VTK series
// that VTK's own readers read back with the right points and arrays.
#include <gtest/gtest.h>

#include "tests/test_util.h"

#if QS_HAVE_VTK
#include <vtkCellData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLPolyDataReader.h>
#endif

namespace qs::app {
namespace {

using namespace qs::app::testing;

TEST(Cli, ScenariosListsTheBuiltins) {
  const std::string dir = scratch("cli-scenarios");
  ASSERT_EQ(shell(program() + " scenarios", dir + "/out.txt"), 0);
  const std::string out = slurp(dir + "/out.txt");
  for (const char* name : {"packing", "cyclic-torsion", "cyclic-torsion-drained", "sand-boiling",
                           "quick-condition", "consolidation", "demo"}) {
    EXPECT_NE(out.find(name), std::string::npos) << name;
  }
}

TEST(Cli, BadInputExitsWithCode2NamingTheKey) {
  const std::string dir = scratch("cli-bad");
  struct Case {
    std::string args, needle;
  };
  std::ofstream(dir + "/unknown.toml") << "[water]\nbulk_modulos = 2.2e9\n";
  std::ofstream(dir + "/type.toml") << "[cyclic]\nperiod = \"slow\"\n";
  std::ofstream(dir + "/range.toml") << "[contact]\nfriction = -1\n";
  const std::vector<Case> cases = {
      {dir + "/unknown.toml", "water.bulk_modulos"},
      {dir + "/type.toml", "cyclic.period"},
      {dir + "/range.toml", "contact.friction"},
      {dir + "/missing.toml", "missing.toml"},
      {"demo --set water.bulk_modulus=-3", "water.bulk_modulus"},
      {"demo --set time.dt=1e-3", "time.dt"},
      {"demo --set faces.test.tops=drained", "faces.test.tops"},
      {"demo --set faces.test.top=wet", "faces.test.top"},
      {"demo --set 'faces.test.top={pressure=[[1,0],[0,5]]}'", "faces.test.top.pressure"},
      {"demo --set faces.consolidation.x_high=closed", "periodic"},
      {"demo --set 'water.sources=[{cell=[5,1,1],rate=[[0,1e-8]]}]'", "water.sources"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args);
    const std::string log = dir + "/log.txt";
    EXPECT_EQ(shell(program() + " run " + c.args + " --out " + dir + "/run --set specimen.cache_dir=" +
                        specimenCache(),
                    log),
              2);
    EXPECT_NE(slurp(log).find(c.needle), std::string::npos) << slurp(log);
  }
}

// Nonsense on the command line is refused before anything runs, with exit 2 and a message
// that names the word or the value: an unknown subcommand, a simulated time that is not one, a
// thread count this machine cannot use, a folder given as the scenario.
TEST(Cli, NonsenseOnTheCommandLineExitsWithCode2NamingIt) {
  const std::string dir = scratch("cli-nonsense");
  struct Case {
    std::string args, needle;
  };
  const std::vector<Case> cases = {
      {"frobnicate demo", "unknown subcommand 'frobnicate'"},
      {"run demo --until -1", "'-1'"},
      {"run demo --until 0", "'0'"},
      {"run demo --until nan", "'nan'"},
      {"run demo --until -inf", "'-inf'"},
      {"run demo --until inf", "'inf'"},
      {"run demo --until 1e300", "'1e300'"},
      {"run demo --until ''", "''"},
      {"run demo --threads -1", "'-1'"},
      {"run demo --threads ''", "''"},
      {"run demo --threads 1024", "'1024'"},
      {"bench --render --threads 1024", "'1024'"},
      {"run demo --frames --fps 0", "'0': expected frames per second of film"},
      {"run demo --realisations 2 --jobs -1", "'-1': expected runs at a time"},
      {"bench --steps 0", "'0': expected timed steps"},
      {"validate --jobs -1", "'-1'"},
      {"run " + dir, "is a folder"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args);
    const std::string log = dir + "/log.txt";
    const std::string out = c.args.rfind("run ", 0) == 0 ? " --out " + dir + "/run" : "";
    EXPECT_EQ(shell(program() + " " + c.args + out, log), 2);
    EXPECT_NE(slurp(log).find(c.needle), std::string::npos) << slurp(log);
  }
}

// `bench --near compare` alternates the pair pass without and with its near list on one run;
// both ways give the same bits, so the run ends in the state of a run without it. `--fluid
// compare` alternates two runs, dry and wet.
TEST(Cli, BenchComparingTheNearListOrTheWaterKeepsTheBits) {
  const std::string dir = scratch("cli-bench-near");
  {
    // A small bed in the LAMMPS data format: 6 x 6 x 3 spheres 2.1 mm wide on a 2.2 mm grid.
    std::ofstream bed(dir + "/bed.data");
    bed << "small bed\n\n108 atoms\n1 atom types\n\n0 0.0132 xlo xhi\n0 0.0132 ylo yhi\n"
           "0 0.02 zlo zhi\n\nAtoms\n\n";
    int id = 1;
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 6; ++j)
        for (int i = 0; i < 6; ++i, ++id)
          bed << id << " 1 0.0021 2650 " << 1.1e-3 + 2.2e-3 * i << ' ' << 1.1e-3 + 2.2e-3 * j
              << ' ' << 1.1e-3 + 2.2e-3 * k << '\n';
  }
  const auto hash = [&](const std::string& near) {
    const std::string log = dir + "/" + near + ".txt";
    EXPECT_EQ(shell(program() + " bench --bed " + dir + "/bed.data --threads 2 --steps 400 " +
                        "--warmup 50 --near " + near,
                    log),
              0);
    const std::string out = slurp(log);
    const std::size_t at = out.find("state hash: ");
    return std::make_pair(at == std::string::npos ? "" : out.substr(at, 30), out);
  };
  const auto [compared, out] = hash("compare");
  EXPECT_NE(out.find("near list compared: without"), std::string::npos) << out;
  EXPECT_FALSE(compared.empty()) << out;
  EXPECT_EQ(compared, hash("never").first);
  EXPECT_EQ(compared, hash("always").first);
  EXPECT_EQ(
      shell(program() + " bench --bed " + dir + "/bed.data --near sometimes", dir + "/bad.txt"), 2);

  // `bench --fluid compare` runs the bed dry and with water side by side, alternately every
  // 100 steps: its wet run (half the timed steps) ends in the state of a plain wet run.
  const auto wet = [&](const std::string& fluid, int steps) {
    const std::string log = dir + "/fluid-" + fluid + ".txt";
    EXPECT_EQ(shell(program() + " bench --bed " + dir + "/bed.data --threads 1 --steps " +
                        std::to_string(steps) + " --warmup 50 --fluid " + fluid,
                    log),
              0);
    const std::string text = slurp(log);
    const std::size_t at = text.find("state hash: ");
    return std::make_pair(at == std::string::npos ? "" : text.substr(at, 30), text);
  };
  const auto [wet_compared, wet_out] = wet("compare", 400);
  EXPECT_NE(wet_out.find("water compared: dry "), std::string::npos) << wet_out;
  EXPECT_NE(wet_out.find("steps: 200 in"), std::string::npos) << wet_out;
  EXPECT_FALSE(wet_compared.empty()) << wet_out;
  EXPECT_EQ(wet_compared, wet("on", 200).first);
  EXPECT_NE(wet_compared, wet("off", 200).first);
  EXPECT_EQ(
      shell(program() + " bench --bed " + dir + "/bed.data --fluid sometimes", dir + "/bad.txt"), 2);
  EXPECT_EQ(shell(program() + " bench --bed " + dir + "/bed.data --fluid compare --near compare",
                  dir + "/bad.txt"),
            2);
  EXPECT_NE(slurp(dir + "/bad.txt").find("one thing at a time"), std::string::npos)
      << slurp(dir + "/bad.txt");
}

// In the packing scenario the packing is the run: --until ends it (unsettled) at that time, and
// the resolved scenario says so.
TEST(Cli, PackingRunEndsAtUntil) {
  const std::string dir = scratch("cli-packing-until");
  const std::string log = dir + "/log.txt";
  ASSERT_EQ(shell(program() + " run packing --until 0.003 --out " + dir, log), 0) << slurp(log);
  const Csv h = readCsv(dir + "/history.csv");
  ASSERT_FALSE(h.rows.empty());
  EXPECT_NEAR(h.rows.back()[h.col("time")], 0.003, 1e-9);
  EXPECT_NE(slurp(log).find("before the thresholds"), std::string::npos) << slurp(log);
  const std::string toml = slurp(dir + "/scenario.toml");
  EXPECT_NE(toml.find("max_time = 0.003"), std::string::npos) << toml;
}

TEST(Cli, DemoRunsEndToEndWithEveryColumnAndVtk) {
  const std::string dir = scratch("cli-demo");
  const std::string log = dir + "/log.txt";
  ASSERT_EQ(shell(program() + " run demo --until 0.02 --vtk --out " + dir + " --set time.vtk_interval=0.01 "
                      "--set specimen.cache_dir=" + specimenCache(),
                  log),
            0)
      << slurp(log);
  const Csv h = readCsv(dir + "/history.csv");
  for (const char* col : {"time", "shear_displacement", "shear_stress_base", "sigma_v_eff", "p_eff", "u_mean", "r_u",
                          "sigma_v_eff0", "void_ratio", "settlement", "kinetic_energy", "water_volume",
                          "boundary_inflow", "source_inflow", "water_balance_error", "coordination", "u_2_2_2",
                          "e_2_2_2", "u_2_2_3", "e_2_2_3"}) {
    EXPECT_GE(h.col(col), 0) << col;
  }
  ASSERT_GE(h.rows.size(), 20u);
  EXPECT_NEAR(h.rows.back()[h.col("time")], 0.02, 1e-9);
  for (const auto& row : h.rows) ASSERT_EQ(row.size(), h.header.size());
  // The resolved scenario is complete and is itself a valid scenario for the program.
  const std::string resolved = slurp(dir + "/scenario.toml");
  EXPECT_NE(resolved.find("bulk_modulus = 2200000000"), std::string::npos);
  EXPECT_EQ(shell(program() + " run " + dir + "/scenario.toml --until 0.001 --out " + dir + "/again", dir + "/l2.txt"),
            0)
      << slurp(dir + "/l2.txt");
  EXPECT_TRUE(std::filesystem::exists(dir + "/checkpoint.qs"));

#if QS_HAVE_VTK
  // Frames at t = 0, 0.01, 0.02; the .pvd carries their times.
  const std::string pvd = slurp(dir + "/particles.pvd");
  EXPECT_NE(pvd.find("timestep=\"0.01"), std::string::npos) << pvd;
  vtkNew<vtkXMLPolyDataReader> pr;
  pr->SetFileName((dir + "/vtk/particles_00002.vtp").c_str());
  pr->Update();
  vtkPolyData* poly = pr->GetOutput();
  ASSERT_NE(poly, nullptr);
  EXPECT_EQ(poly->GetNumberOfPoints(), 576);
  for (const char* a : {"radius", "velocity", "displacement", "type", "cell_pressure", "cell_void_ratio"}) {
    EXPECT_NE(poly->GetPointData()->GetArray(a), nullptr) << a;
  }
  EXPECT_EQ(poly->GetPointData()->GetArray("velocity")->GetNumberOfComponents(), 3);
  vtkNew<vtkXMLImageDataReader> ir;
  ir->SetFileName((dir + "/vtk/cells_00002.vti").c_str());
  ir->Update();
  vtkImageData* img = ir->GetOutput();
  ASSERT_NE(img, nullptr);
  EXPECT_EQ(img->GetNumberOfCells(), 4 * 4 * 4);
  for (const char* a : {"pressure", "void_ratio", "porosity", "flow"}) {
    EXPECT_NE(img->GetCellData()->GetArray(a), nullptr) << a;
  }
  // The void ratio in the cells is that of a packed specimen, not of empty water.
  int ijk[3] = {1, 1, 1};
  const double e = img->GetCellData()->GetArray("void_ratio")->GetTuple1(img->ComputeCellId(ijk));
  EXPECT_GT(e, 0.3);
  EXPECT_LT(e, 1.5);
#endif
}

}  // namespace
}  // namespace qs::app
