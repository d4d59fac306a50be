#include "scene/vtk_output.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkXMLPolyDataWriter.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <unordered_map>

#include "dem/atomic_file.h"
#include "dem/tool_contact.h"

namespace fs = std::filesystem;

namespace tillage::scene {

namespace {

using dem::Vec3;

ParticleField vector_field(const std::string& name, std::function<Vec3(size_t)> v) {
  return {name, 3, [v = std::move(v)](size_t i, double* out) {
            const Vec3 x = v(i);
            out[0] = x.x();
            out[1] = x.y();
            out[2] = x.z();
          }};
}

ParticleField scalar_field(const std::string& name, std::function<double(size_t)> v) {
  return {name, 1, [v = std::move(v)](size_t i, double* out) { out[0] = v(i); }};
}

// Bonds each particle holds now and has lost since the bed was bonded.
std::vector<ParticleField> bond_fields(const dem::Simulation& sim) {
  const dem::Particles& p = sim.particles();
  auto intact = std::make_shared<std::vector<int>>(p.size(), 0);
  auto broken = std::make_shared<std::vector<int>>(p.size(), 0);
  for (const dem::Bond& b : sim.bonds()->bonds()) {
    ++(*intact)[b.i];
    ++(*intact)[b.j];
  }
  const std::unordered_map<uint32_t, size_t> index = p.index_by_id();
  for (const dem::BondBreak& b : sim.bonds()->breaks())
    for (uint32_t id : {b.id_i, b.id_j})
      if (auto it = index.find(id); it != index.end()) ++(*broken)[it->second];
  return {scalar_field("bonds_intact", [intact](size_t i) { return (*intact)[i]; }),
          scalar_field("bonds_broken", [broken](size_t i) { return (*broken)[i]; })};
}

vtkNew<vtkDoubleArray> double_array(const std::string& name, int components, vtkIdType tuples) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name.c_str());
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(tuples);
  return a;
}

void write_polydata(vtkPolyData* data, const fs::path& path) {
  dem::write_file_atomically_by_name(path, [data](const std::string& partial) {
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetFileName(partial.c_str());
    w->SetInputData(data);
    w->SetDataModeToAppended();
    w->SetCompressorTypeToZLib();
    if (w->Write() != 1) throw std::runtime_error("cannot write " + partial);
  });
}

vtkNew<vtkStringArray> names_array(const std::string& name, const std::vector<std::string>& names) {
  vtkNew<vtkStringArray> a;
  a->SetName(name.c_str());
  for (const auto& n : names) a->InsertNextValue(n);
  return a;
}

vtkNew<vtkPolyData> particles_data(const dem::Simulation& sim, const TillagePass* pass) {
  const dem::Particles& p = sim.particles();
  const auto n = static_cast<vtkIdType>(p.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  vtkNew<vtkCellArray> verts;  // one vertex cell per particle: ParaView's Points and Point Gaussian draw them
  verts->AllocateExact(n, n);
  for (vtkIdType i = 0; i < n; ++i) {
    points->SetPoint(i, p.x[i].x(), p.x[i].y(), p.x[i].z());
    verts->InsertNextCell(1, &i);
  }
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetVerts(verts);
  for (const ParticleField& f : particle_fields(sim, pass)) {
    auto a = double_array(f.name, f.components, n);
    double* values = a->GetPointer(0);
    for (vtkIdType i = 0; i < n; ++i) f.value(static_cast<size_t>(i), values + f.components * i);
    data->GetPointData()->AddArray(a);
  }
  data->GetPointData()->SetActiveScalars("radius");
  return data;
}

// Every tool link's mesh at its pose at `time`; cell data: the link's index and the soil's force
// on it (N, world axes); field data: the link names in index order.
vtkNew<vtkPolyData> tools_data(const dem::Simulation& sim) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIntArray> link;
  link->SetName("link");
  auto force = double_array("link_force", 3, 0);
  std::vector<std::string> names;
  if (const dem::ToolSet* tools = sim.tools())
    for (size_t l = 0; l < tools->size(); ++l) {
      const dem::ToolLink& t = tools->link(l);
      names.push_back(t.name());
      const Eigen::Isometry3d pose = t.pose(sim.time()).transform;
      const vtkIdType first = points->GetNumberOfPoints();
      for (const Vec3& v : t.spec().mesh.vertices) {
        const Vec3 w = pose * v;
        points->InsertNextPoint(w.x(), w.y(), w.z());
      }
      const Vec3 f = t.loads().force;
      for (const auto& tri : t.spec().mesh.triangles) {
        const vtkIdType ids[3] = {first + tri[0], first + tri[1], first + tri[2]};
        polys->InsertNextCell(3, ids);
        link->InsertNextValue(static_cast<int>(l));
        force->InsertNextTuple3(f.x(), f.y(), f.z());
      }
    }
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetPolys(polys);
  data->GetCellData()->AddArray(link);
  data->GetCellData()->AddArray(force);
  data->GetFieldData()->AddArray(names_array("link_names", names));
  return data;
}

// The walls whose planes cut the bin's box, as rectangles spanning it (a wall moved out of the
// box - the opened rear wall or funnel gate - is not drawn); cell data: the wall's index.
vtkNew<vtkPolyData> walls_data(const dem::Simulation& sim, const BinSpec& bin) {
  const Vec3 lo(0.0, -0.5 * bin.width, 0.0), hi(bin.length, 0.5 * bin.width, bin.depth);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIntArray> index;
  index->SetName("wall");
  std::vector<std::string> names;
  const auto& walls = sim.walls().walls();
  for (size_t k = 0; k < walls.size(); ++k) {
    names.push_back(walls[k].name);
    int axis = -1;
    for (int a = 0; a < 3; ++a)
      if (std::fabs(std::fabs(walls[k].normal[a]) - 1.0) < 1e-9) axis = a;
    const double at = axis >= 0 ? walls[k].point[axis] : 0.0;
    if (axis < 0 || at < lo[axis] - 1e-9 || at > hi[axis] + 1e-9) continue;  // oblique or outside the box
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    vtkIdType ids[4];
    for (int c = 0; c < 4; ++c) {
      Vec3 corner;
      corner[axis] = at;
      corner[u] = (c == 1 || c == 2) ? hi[u] : lo[u];
      corner[v] = (c >= 2) ? hi[v] : lo[v];
      ids[c] = points->InsertNextPoint(corner.x(), corner.y(), corner.z());
    }
    polys->InsertNextCell(4, ids);
    index->InsertNextValue(static_cast<int>(k));
  }
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetPolys(polys);
  data->GetCellData()->AddArray(index);
  data->GetFieldData()->AddArray(names_array("wall_names", names));
  return data;
}

const char* const kParts[] = {"particles", "tools", "bin"};

std::string frame_file(const char* part, size_t frame) {
  std::ostringstream s;
  s << "vtk/" << part << "_" << std::setw(5) << std::setfill('0') << frame << ".vtp";
  return s.str();
}

}  // namespace

std::vector<ParticleField> particle_fields(const dem::Simulation& sim, const TillagePass* pass) {
  const dem::Particles& p = sim.particles();
  std::vector<ParticleField> f{scalar_field("id", [&p](size_t i) { return p.id[i]; }),
                               scalar_field("radius", [&p](size_t i) { return p.radius[i]; }),
                               vector_field("velocity", [&p](size_t i) { return p.v[i]; }),
                               vector_field("angular_velocity", [&p](size_t i) { return p.omega[i]; }),
                               vector_field("displacement", [&p](size_t i) { return Vec3(p.x[i] - p.x0[i]); }),
                               scalar_field("layer", [&p](size_t i) { return p.layer[i]; })};
  if (sim.bonds())
    for (ParticleField& b : bond_fields(sim)) f.push_back(std::move(b));
  bool clumped = false;
  for (int32_t c : p.clump) clumped = clumped || c >= 0;
  if (clumped) f.push_back(scalar_field("clump", [&p](size_t i) { return p.clump[i]; }));
  if (pass && !pass->markers().empty()) {
    const auto marks = std::make_shared<TillagePass::ParticleMarks>(pass->particle_marks());
    f.push_back(scalar_field("marker", [marks](size_t i) { return marks->marker[i]; }));
    f.push_back(scalar_field("fate", [marks](size_t i) { return marks->fate[i]; }));
  }
  return f;
}

VtkSeries::VtkSeries(std::string dir, BinSpec bin) : dir_(std::move(dir)), bin_(std::move(bin)) {
  pvd_ = (fs::path(dir_) / "run.pvd").string();
  remove(dir_);
  fs::create_directories(fs::path(dir_) / "vtk");
}

void VtkSeries::remove(const std::string& dir) {
  fs::remove(fs::path(dir) / "run.pvd");
  fs::remove_all(fs::path(dir) / "vtk");
}

void VtkSeries::write_frame(const dem::Simulation& sim, double time, const TillagePass* pass) {
  const size_t frame = times_.size();
  const fs::path d(dir_);
  write_polydata(particles_data(sim, pass), d / frame_file(kParts[0], frame));
  write_polydata(tools_data(sim), d / frame_file(kParts[1], frame));
  write_polydata(walls_data(sim, bin_), d / frame_file(kParts[2], frame));
  times_.push_back(time);
}

void VtkSeries::finish() const {
  std::ostringstream x;
  x << std::setprecision(10) << "<?xml version=\"1.0\"?>\n"
    << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n";
  for (size_t k = 0; k < times_.size(); ++k)
    for (int part = 0; part < 3; ++part)
      x << "    <DataSet timestep=\"" << times_[k] << "\" group=\"\" part=\"" << part << "\" name=\"" << kParts[part]
        << "\" file=\"" << frame_file(kParts[part], k) << "\"/>\n";
  x << "  </Collection>\n</VTKFile>\n";
  dem::write_file_atomically(pvd_, x.str());
}

}  // namespace tillage::scene
