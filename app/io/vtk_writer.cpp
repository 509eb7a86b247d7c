#include "app/io/vtk_writer.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLPolyDataWriter.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "app/io/atomic_file.h"

namespace qs::app {

namespace {

vtkNew<vtkDoubleArray> scalarArray(const char* name, vtkIdType n) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(1);
  a->SetNumberOfTuples(n);
  return a;
}

vtkNew<vtkDoubleArray> vectorArray(const char* name, vtkIdType n) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(n);
  return a;
}

template <class Writer>
void finishWrite(Writer* w, const std::string& path) {
  w->SetDataModeToAppended();
  w->EncodeAppendedDataOff();
  w->SetCompressorTypeToZLib();
  const std::string tmp = path + ".tmp";
  w->SetFileName(tmp.c_str());
  if (w->Write() != 1) throw std::runtime_error("VTK could not write " + path);
  std::filesystem::rename(tmp, path);
}

bool haveCells(const core::Model& model, const core::State& state) {
  const int n = model.fluid.grid.count();
  return model.fluid.enabled && static_cast<int>(state.fluid.pressure.size()) == n &&
         static_cast<int>(state.fluid.pore_volume.size()) == n;
}
bool haveCells(const Simulation& sim) { return haveCells(sim.model, sim.state); }

}  // namespace

void writeParticlesVtp(const Simulation& sim, const std::string& path) {
  writeParticlesVtp(sim.model, sim.state, nullptr, path);
}

void writeParticlesVtp(const core::Model& model, const core::State& st,
                       const std::vector<std::uint32_t>* only, const std::string& path) {
  const vtkIdType n = static_cast<vtkIdType>(only != nullptr ? only->size() : st.size());
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(n);
  vtkNew<vtkCellArray> verts;
  auto radius = scalarArray("radius", n);
  auto velocity = vectorArray("velocity", n);
  auto displacement = vectorArray("displacement", n);
  vtkNew<vtkUnsignedCharArray> type;
  type->SetName("type");
  type->SetNumberOfTuples(n);
  auto pressure = scalarArray("cell_pressure", n);
  auto void_ratio = scalarArray("cell_void_ratio", n);
  const bool cells = haveCells(model, st);
  const core::CellGrid& g = model.fluid.grid;
  for (vtkIdType k = 0; k < n; ++k) {
    const std::size_t i = only != nullptr ? (*only)[static_cast<std::size_t>(k)] : static_cast<std::size_t>(k);
    pts->SetPoint(k, st.x[i].data());
    verts->InsertNextCell(1, &k);
    radius->SetValue(k, st.radius[i]);
    velocity->SetTuple(k, st.v[i].data());
    displacement->SetTuple(k, st.travel[i].data());
    type->SetValue(k, static_cast<unsigned char>(st.type[i]));
    double u = 0.0, e = 0.0;
    if (cells) {
      const int c = g.index(g.cellOf(st.x[i]));
      u = st.fluid.pressure[c];
      e = core::cellVoidRatio(model.fluid, st.fluid, c);
    }
    pressure->SetValue(k, u);
    void_ratio->SetValue(k, e);
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(pts);
  poly->SetVerts(verts);
  vtkPointData* pd = poly->GetPointData();
  pd->AddArray(radius);
  pd->AddArray(velocity);
  pd->AddArray(displacement);
  pd->AddArray(type);
  pd->AddArray(pressure);
  pd->AddArray(void_ratio);
  pd->SetActiveScalars("cell_pressure");
  vtkNew<vtkXMLPolyDataWriter> w;
  w->SetInputData(poly);
  finishWrite(w.Get(), path);
}

void writeCellsVti(const Simulation& sim, const std::string& path) {
  const core::CellGrid& g = sim.model.fluid.grid;
  vtkNew<vtkImageData> img;
  img->SetOrigin(g.origin.x(), g.origin.y(), g.origin.z());
  img->SetSpacing(g.width.x(), g.width.y(), g.width.z());
  img->SetDimensions(g.n.x() + 1, g.n.y() + 1, g.n.z() + 1);
  const vtkIdType n = g.count();
  auto pressure = scalarArray("pressure", n);
  auto void_ratio = scalarArray("void_ratio", n);
  auto porosity = scalarArray("porosity", n);
  auto flow = vectorArray("flow", n);
  const bool cells = haveCells(sim);
  const core::FluidState& fs = sim.state.fluid;
  for (vtkIdType c = 0; c < n; ++c) {
    // VTK's cell order (x fastest, then y, then z) is the grid's index order.
    const int ci = static_cast<int>(c);
    pressure->SetValue(c, cells ? fs.pressure[ci] : 0.0);
    void_ratio->SetValue(c, cells ? core::cellVoidRatio(sim.model.fluid, fs, ci) : 0.0);
    porosity->SetValue(c, cells ? core::cellPorosity(sim.model.fluid, fs, ci) : 1.0);
    double q[3] = {0.0, 0.0, 0.0};
    for (int a = 0; a < 3; ++a) {
      if (static_cast<vtkIdType>(fs.face_flow[a].size()) == n) q[a] = fs.face_flow[a][ci];
    }
    flow->SetTuple(c, q);
  }
  vtkCellData* cd = img->GetCellData();
  cd->AddArray(pressure);
  cd->AddArray(void_ratio);
  cd->AddArray(porosity);
  cd->AddArray(flow);
  cd->SetActiveScalars("pressure");
  vtkNew<vtkXMLImageDataWriter> w;
  w->SetInputData(img);
  finishWrite(w.Get(), path);
}

namespace {
// (time, file) entries of a .pvd written by writeCollections.
std::vector<std::pair<double, std::string>> readCollection(const std::string& path) {
  std::vector<std::pair<double, std::string>> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    const auto t = line.find("timestep=\"");
    const auto f = line.find("file=\"");
    if (t == std::string::npos || f == std::string::npos) continue;
    const double time = std::strtod(line.c_str() + t + 10, nullptr);
    const auto end = line.find('"', f + 6);
    out.emplace_back(time, line.substr(f + 6, end - f - 6));
  }
  return out;
}
}  // namespace

VtkSeries::VtkSeries(const std::string& dir, double resume_time) : dir_(dir) {
  std::filesystem::create_directories(dir_ + "/vtk");
  if (resume_time < 0.0) return;
  const auto p = readCollection(dir_ + "/particles.pvd");
  const auto c = readCollection(dir_ + "/cells.pvd");
  for (std::size_t i = 0; i < p.size() && i < c.size(); ++i) {
    if (p[i].first > resume_time) break;
    times_.push_back(p[i].first);
    particle_files_.push_back(p[i].second);
    cell_files_.push_back(c[i].second);
  }
}

void VtkSeries::write(const Simulation& sim) {
  char name[64];
  const int k = frames();
  std::snprintf(name, sizeof name, "vtk/particles_%05d.vtp", k);
  writeParticlesVtp(sim, dir_ + "/" + name);
  particle_files_.push_back(name);
  std::snprintf(name, sizeof name, "vtk/cells_%05d.vti", k);
  writeCellsVti(sim, dir_ + "/" + name);
  cell_files_.push_back(name);
  times_.push_back(sim.state.time);
  writeCollections();
}

void writeParticlesPvtp(const std::string& path, const std::vector<std::string>& pieces) {
  // The arrays as writeParticlesVtp writes them.
  std::string s =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"PPolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <PPolyData GhostLevel=\"0\">\n"
      "    <PPointData Scalars=\"cell_pressure\">\n"
      "      <PDataArray type=\"Float64\" Name=\"radius\"/>\n"
      "      <PDataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\"/>\n"
      "      <PDataArray type=\"Float64\" Name=\"displacement\" NumberOfComponents=\"3\"/>\n"
      "      <PDataArray type=\"UInt8\" Name=\"type\"/>\n"
      "      <PDataArray type=\"Float64\" Name=\"cell_pressure\"/>\n"
      "      <PDataArray type=\"Float64\" Name=\"cell_void_ratio\"/>\n"
      "    </PPointData>\n"
      "    <PPoints>\n"
      "      <PDataArray type=\"Float64\" NumberOfComponents=\"3\"/>\n"
      "    </PPoints>\n";
  for (const std::string& p : pieces) s += "    <Piece Source=\"" + p + "\"/>\n";
  s += "  </PPolyData>\n</VTKFile>\n";
  writeFileAtomically(path, s);
}

void VtkSeries::writePiece(const Simulation& sim, const VtkPiece& piece) {
  char name[64];
  const int k = frames();
  std::snprintf(name, sizeof name, "vtk/particles_%05d_r%d.vtp", k, piece.rank);
  writeParticlesVtp(sim.model, *piece.state, &piece.owned, dir_ + "/" + name);
  times_.push_back(sim.state.time);
  std::snprintf(name, sizeof name, "vtk/particles_%05d.pvtp", k);
  particle_files_.push_back(name);
  std::snprintf(name, sizeof name, "vtk/cells_%05d.vti", k);
  cell_files_.push_back(name);
}

void VtkSeries::publishPieces(const Simulation& sim, int ranks) {
  char name[64];
  const int k = frames() - 1;
  std::vector<std::string> pieces;
  for (int r = 0; r < ranks; ++r) {
    std::snprintf(name, sizeof name, "particles_%05d_r%d.vtp", k, r);
    pieces.push_back(name);
  }
  writeParticlesPvtp(dir_ + "/" + particle_files_.back(), pieces);
  writeCellsVti(sim, dir_ + "/" + cell_files_.back());
  writeCollections();
}

void VtkSeries::writeCollections() const {
  auto collection = [&](const std::vector<std::string>& files) {
    std::string s = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n";
    char buf[256];
    for (std::size_t i = 0; i < files.size(); ++i) {
      std::snprintf(buf, sizeof buf, "    <DataSet timestep=\"%.17g\" group=\"\" part=\"0\" file=\"%s\"/>\n", times_[i],
                    files[i].c_str());
      s += buf;
    }
    return s + "  </Collection>\n</VTKFile>\n";
  };
  writeFileAtomically(dir_ + "/particles.pvd", collection(particle_files_));
  writeFileAtomically(dir_ + "/cells.pvd", collection(cell_files_));
}

}  // namespace qs::app
