// A frame written in pieces (a run shared among processes: a .vtp per rank and a .pvtp over
// them) reads back in VTK's parallel reader, as ParaView reads it, as the whole state.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "app/io/vtk_writer.h"
#include "core/particles.h"

#if QS_HAVE_VTK
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPPolyDataReader.h>
#endif

namespace qs::app {
namespace {

#if QS_HAVE_VTK
TEST(VtkPieces, ThePiecesReadBackAsTheWholeState) {
  const std::string dir = std::string(QS_BINARY_DIR) + "/test-scratch/vtk-pieces";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  core::Model model;
  core::State state;
  for (int i = 0; i < 10; ++i) {
    core::addParticle(state, core::Vec3(0.001 * i, 0.002, 0.003), 1e-4 * (1 + i), 2650.0);
    state.v[i] = core::Vec3(i, 0.0, 0.0);
  }
  // Three ranks' pieces: elements 0-3, 4-8, none, 9 (a rank may own nothing).
  const std::vector<std::vector<std::uint32_t>> owned = {{0, 1, 2, 3}, {4, 5, 6, 7, 8}, {}, {9}};
  std::vector<std::string> pieces;
  for (std::size_t r = 0; r < owned.size(); ++r) {
    pieces.push_back("p_r" + std::to_string(r) + ".vtp");
    writeParticlesVtp(model, state, &owned[r], dir + "/" + pieces.back());
  }
  writeParticlesPvtp(dir + "/p.pvtp", pieces);
  vtkNew<vtkXMLPPolyDataReader> reader;
  reader->SetFileName((dir + "/p.pvtp").c_str());
  reader->Update();
  vtkPolyData* poly = reader->GetOutput();
  ASSERT_NE(poly, nullptr);
  ASSERT_EQ(poly->GetNumberOfPoints(), 10);
  for (const char* a : {"radius", "velocity", "displacement", "type", "cell_pressure", "cell_void_ratio"}) {
    EXPECT_NE(poly->GetPointData()->GetArray(a), nullptr) << a;
  }
  // The pieces in order: every element once, with its own values.
  for (vtkIdType k = 0; k < 10; ++k) {
    double x[3];
    poly->GetPoint(k, x);
    EXPECT_EQ(x[0], 0.001 * k);
    EXPECT_EQ(poly->GetPointData()->GetArray("radius")->GetTuple1(k), 1e-4 * (1 + k));
    EXPECT_EQ(poly->GetPointData()->GetArray("velocity")->GetComponent(k, 0), static_cast<double>(k));
  }
}
#endif

}  // namespace
}  // namespace qs::app
