// The VTK files read back through VTK's own readers, and the ParaView series.

#include "dem/engine/measurements.h"
#include "viz/particle_fields.h"
#include "viz/particle_vtk_writer.h"
#include "viz/pvd_series.h"
#include "viz/run_visualization.h"
#include "viz_test_utils.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationStringKey.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkQuad.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridWriter.h>
#include <vtkXMLUtilities.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <utility>
#include <vector>

using namespace hotpress;
namespace fs = std::filesystem;

namespace
{
  vtkSmartPointer<vtkPolyData> read_vtp(const std::string &file)
  {
    vtkNew<vtkXMLPolyDataReader> r;
    r->SetFileName(file.c_str());
    r->Update();
    vtkSmartPointer<vtkPolyData> out = r->GetOutput();
    return out;
  }

  /// The range of component @p c of a point or cell array (fails if absent).
  void expect_array(vtkFieldData *data, const char *name, int components, vtkIdType tuples)
  {
    vtkDataArray *a = data->GetArray(name);
    ASSERT_NE(a, nullptr) << "array " << name << " missing";
    EXPECT_EQ(a->GetNumberOfComponents(), components) << name;
    EXPECT_EQ(a->GetNumberOfTuples(), tuples) << name;
  }

  std::array<double, 2> range(vtkFieldData *data, const char *name, int component = 0)
  {
    std::array<double, 2> r{NAN, NAN};
    if (vtkDataArray *a = data->GetArray(name))
      a->GetRange(r.data(), component);
    return r;
  }

  using viz::testing::write_tooling_vtu;

  struct PvdEntry
  {
    double      time;
    int         part;
    std::string name, file;
  };

  /// Parses a .pvd with VTK's XML parser (fails the test if it is not a valid document).
  std::vector<PvdEntry> read_pvd(const std::string &file)
  {
    std::vector<PvdEntry> out;
    vtkXMLDataElement    *root = vtkXMLUtilities::ReadElementFromFile(file.c_str());
    EXPECT_NE(root, nullptr) << file << " is not a valid XML document";
    if (!root)
      return out;
    EXPECT_STREQ(root->GetName(), "VTKFile");
    EXPECT_STREQ(root->GetAttribute("type"), "Collection");
    vtkXMLDataElement *c = root->FindNestedElementWithName("Collection");
    EXPECT_NE(c, nullptr);
    for (int k = 0; c && k < c->GetNumberOfNestedElements(); ++k)
      {
        vtkXMLDataElement *ds = c->GetNestedElement(k);
        PvdEntry           e;
        ds->GetScalarAttribute("timestep", e.time);
        ds->GetScalarAttribute("part", e.part);
        e.name = ds->GetAttribute("name");
        e.file = ds->GetAttribute("file");
        out.push_back(e);
      }
    root->Delete();
    return out;
  }
} // namespace

TEST(VtkOutput, ParticlesReadBackWithTheirFields)
{
  const auto sys = viz::testing::small_pressed_system(1400.0, 10);
  const auto net = viz::contact_network(*sys);
  const auto f   = viz::particle_fields(*sys, net);
  const auto dir = viz::testing::scratch_dir("particles");
  const std::string file = dir + "/p.vtp";
  viz::write_particles_vtp(file, *sys, f, viz::DisplayFrame::identity(), 12.5);
  EXPECT_FALSE(fs::exists(file + ".partial"));

  const auto       poly = read_vtp(file);
  const vtkIdType  n    = static_cast<vtkIdType>(sys->particles().size());
  ASSERT_EQ(poly->GetNumberOfPoints(), n);
  EXPECT_EQ(poly->GetNumberOfVerts(), n);
  vtkPointData *pd = poly->GetPointData();
  expect_array(pd, "id", 1, n);
  expect_array(pd, "radius", 1, n);
  expect_array(pd, "display_radius", 1, n);
  expect_array(pd, "velocity", 3, n);
  expect_array(pd, "force", 3, n);
  expect_array(pd, "stress", 6, n);
  expect_array(pd, "mean_stress", 1, n);
  expect_array(pd, "coordination", 1, n);
  expect_array(pd, "wall_contacts", 1, n);
  expect_array(pd, "bonded_contacts", 1, n);
  expect_array(pd, "neck_ratio", 1, n);
  expect_array(pd, "display_diameter", 1, n);
  EXPECT_STREQ(pd->GetArray("stress")->GetComponentName(3), "XY");
  // every field carries its unit as VTK metadata (what ParaView and VTK readers see)
  for (const auto &[name, unit] : std::vector<std::pair<const char *, const char *>>{
         {"radius", "m"}, {"display_radius", "m"}, {"display_diameter", "m"}, {"velocity", "m/s"},
         {"force", "N"}, {"stress", "Pa"}, {"mean_stress", "Pa"}, {"coordination", "1"},
         {"neck_ratio", "1"}})
    {
      vtkInformation *info = pd->GetArray(name)->GetInformation();
      ASSERT_TRUE(info->Has(vtkDataArray::UNITS_LABEL())) << name;
      EXPECT_STREQ(info->Get(vtkDataArray::UNITS_LABEL()), unit) << name;
    }
  // the Glyph filter's scale: the diameter (its sphere has radius 0.5)
  for (vtkIdType p = 0; p < n; p += 97)
    EXPECT_EQ(pd->GetArray("display_diameter")->GetTuple1(p), 2.0 * pd->GetArray("display_radius")->GetTuple1(p));

  EXPECT_GT(range(pd, "radius")[0], 0.0);
  EXPECT_LT(range(pd, "radius")[1], 20e-6);
  EXPECT_EQ(range(pd, "radius"), range(pd, "display_radius")); // S = 1 in the DEM frame
  EXPECT_GE(range(pd, "neck_ratio")[0], 0.0);
  EXPECT_LE(range(pd, "neck_ratio")[1], 1.0);
  EXPECT_GT(range(pd, "neck_ratio")[1], 0.0); // bonds formed at 1400 K
  EXPECT_GE(range(pd, "coordination")[0], 0.0);
  EXPECT_LE(range(pd, "bonded_contacts")[1], range(pd, "coordination")[1]);
  EXPECT_EQ(range(pd, "id")[0], 0.0);
  EXPECT_EQ(range(pd, "id")[1], double(n - 1));

  // values: the points are the centres; the fields those computed
  const auto &P = sys->particles();
  for (vtkIdType p : {vtkIdType(0), n / 2, n - 1})
    {
      double X[3];
      poly->GetPoint(p, X);
      EXPECT_EQ(X[0], P.x[p]);
      EXPECT_EQ(X[2], P.z[p]);
      EXPECT_EQ(pd->GetArray("radius")->GetTuple1(p), P.r[p]);
      EXPECT_EQ(pd->GetArray("stress")->GetComponent(p, 2), f.stress[p][2]);
      EXPECT_EQ(pd->GetArray("coordination")->GetTuple1(p), f.coordination[p]);
    }
  vtkDataArray *t = poly->GetFieldData()->GetArray("TimeValue");
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->GetTuple1(0), 12.5);
}

TEST(VtkOutput, ContactNetworkReadsBackAsLines)
{
  const auto sys = viz::testing::small_pressed_system(1400.0, 10);
  const auto net = viz::contact_network(*sys);
  const auto dir = viz::testing::scratch_dir("contacts");
  const std::string file = dir + "/c.vtp";
  viz::write_contacts_vtp(file, *sys, net, viz::DisplayFrame::identity(), 1.0);

  const auto      poly = read_vtp(file);
  const vtkIdType m    = static_cast<vtkIdType>(dem::measure(*sys).contacts);
  ASSERT_GT(m, 0);
  EXPECT_EQ(poly->GetNumberOfPoints(), static_cast<vtkIdType>(sys->particles().size()));
  EXPECT_EQ(poly->GetNumberOfLines(), m);
  EXPECT_EQ(poly->GetNumberOfCells(), m);
  for (vtkIdType c = 0; c < m; c += m / 7 + 1)
    {
      EXPECT_EQ(poly->GetCellType(c), VTK_LINE);
      vtkIdType        npts;
      const vtkIdType *ids;
      poly->GetCellPoints(c, npts, ids);
      ASSERT_EQ(npts, 2);
      EXPECT_EQ(ids[0], net.i[c]);
      EXPECT_EQ(ids[1], net.j[c]);
    }
  vtkCellData *cd = poly->GetCellData();
  expect_array(cd, "normal_force", 1, m);
  expect_array(cd, "neck_radius", 1, m);
  expect_array(cd, "neck_ratio", 1, m);
  expect_array(cd, "bonded", 1, m);
  expect_array(cd, "broken", 1, m);
  const auto b = range(cd, "bonded");
  EXPECT_TRUE(b[0] == 0.0 || b[0] == 1.0);
  EXPECT_TRUE(b[1] == 0.0 || b[1] == 1.0);
  EXPECT_EQ(b[1], 1.0); // some bonds at 1400 K
  EXPECT_GE(range(cd, "neck_radius")[0], 0.0);
  EXPECT_LT(range(cd, "neck_radius")[1], 20e-6);
  EXPECT_GE(range(cd, "neck_ratio")[0], 0.0);
  EXPECT_LE(range(cd, "neck_ratio")[1], 1.0);
  // a neck only where there is a bond
  vtkDataArray *bonded = cd->GetArray("bonded"), *neck = cd->GetArray("neck_radius");
  for (vtkIdType c = 0; c < m; ++c)
    if (bonded->GetTuple1(c) == 0.0)
      EXPECT_EQ(neck->GetTuple1(c), 0.0);
}

TEST(VtkOutput, SeriesTimesExactAndInOrder)
{
  const auto dir = viz::testing::scratch_dir("series");
  viz::PvdSeries s(dir + "/s.pvd");
  const double t1 = 0.1 + 0.2, t2 = 3600.0 + 1e-7;
  s.add_step(0.0, {{"a", dir + "/a0.vtp"}});
  s.add_step(t1, {{"a", dir + "/a1.vtp"}, {"b", dir + "/b1.vtp"}});
  s.add_step(t2, {{"b", dir + "/b2.vtp"}});
  s.write();
  EXPECT_THROW(s.add_step(1.0, {{"a", dir + "/x.vtp"}}), std::invalid_argument);
  const auto e = read_pvd(dir + "/s.pvd");
  ASSERT_EQ(e.size(), 4u);
  EXPECT_EQ(e[0].time, 0.0);
  EXPECT_EQ(e[1].time, t1); // round-trips (17 digits)
  EXPECT_EQ(e[3].time, t2);
  EXPECT_EQ(e[1].part, 0);
  EXPECT_EQ(e[2].part, 1);
  EXPECT_EQ(e[3].part, 1);
  EXPECT_EQ(e[2].name, "b");
  EXPECT_EQ(e[2].file, "b1.vtp"); // relative to the index
}

// Three snapshots of a coupled-like run: the series is a valid document after
// each, lists the right times in order with every block, and references
// files that exist and read back (tooling through the unstructured-grid reader).
TEST(VtkOutput, RunVisualizationSeriesValidAfterEverySnapshot)
{
  const auto sys = viz::testing::small_pressed_system(293.15, 5);
  const auto run = viz::testing::scratch_dir("run");
  viz::RunVisualization vis(run, true);
  EXPECT_EQ(vis.directory(), fs::path(run + "/vtk").lexically_normal().string());
  const double z_b = 17.5e-3, R = 10e-3, H = 5e-3;
  const std::vector<double> times = {0.0, 600.0, 1200.0};
  for (std::size_t k = 0; k < times.size(); ++k)
    {
      const std::string vtu = write_tooling_vtu(vis.next_tooling_base(), times[k]);
      vis.snapshot(times[k], sys.get(), vtu, z_b, R, H);
      const auto e = read_pvd(run + "/vtk/run.pvd");
      ASSERT_EQ(e.size(), 3 * (k + 1)) << "after snapshot " << k;
      const auto d = read_pvd(run + "/vtk/dem.pvd");
      ASSERT_EQ(d.size(), 2 * (k + 1));
    }
  EXPECT_EQ(vis.snapshots(), 3u);
  const auto e = read_pvd(run + "/vtk/run.pvd");
  for (std::size_t k = 0; k < e.size(); ++k)
    {
      EXPECT_EQ(e[k].time, times[k / 3]);
      EXPECT_EQ(e[k].name, (std::array<const char *, 3>{"tooling", "particles", "contacts"})[k % 3]);
      EXPECT_EQ(e[k].part, int(k % 3));
      EXPECT_TRUE(fs::exists(run + "/vtk/" + e[k].file)) << e[k].file;
    }
  EXPECT_EQ(e[4].file, "particles_die_0001.vtp");
  EXPECT_EQ(e[3].file, "tooling_0001.vtu");
  // PvdSeries::read gives the same steps back, the files joined to the index's directory
  const auto steps = viz::PvdSeries::read(run + "/vtk/run.pvd");
  ASSERT_EQ(steps.size(), times.size());
  for (std::size_t k = 0; k < steps.size(); ++k)
    {
      EXPECT_EQ(steps[k].time_s, times[k]);
      ASSERT_EQ(steps[k].parts.size(), 3u);
      EXPECT_EQ(steps[k].parts[1].name, "particles");
      EXPECT_EQ(steps[k].parts[1].file, (fs::path(run) / "vtk" / e[3 * k + 1].file).lexically_normal().string());
    }
  EXPECT_THROW(viz::PvdSeries::read(run + "/vtk/none.pvd"), std::runtime_error);

  // the tooling block reads back through VTK
  vtkNew<vtkXMLUnstructuredGridReader> ug;
  ug->SetFileName((run + "/vtk/" + e[6].file).c_str());
  ug->Update();
  EXPECT_EQ(ug->GetOutput()->GetNumberOfCells(), 1);
  EXPECT_EQ(ug->GetOutput()->GetPointData()->GetArray("hoop_stress")->GetTuple1(0), 1.2e9);

  // the die-frame particles sit in the bore, between the punch faces
  const auto die = read_vtp(run + "/vtk/" + e[7].file);
  ASSERT_EQ(die->GetNumberOfPoints(), static_cast<vtkIdType>(sys->particles().size()));
  vtkDataArray *dr = die->GetPointData()->GetArray("display_radius");
  for (vtkIdType p = 0; p < die->GetNumberOfPoints(); ++p)
    {
      double X[3];
      die->GetPoint(p, X);
      const double s = dr->GetTuple1(p);
      EXPECT_LE(std::hypot(X[0], X[2]) + s, R * (1 + 1e-9));
      EXPECT_GE(X[1] - s, z_b - 1e-9 * H);
      EXPECT_LE(X[1] + s, z_b + H + 1e-9 * H);
    }
  const double S = die->GetFieldData()->GetArray("display_scale")->GetTuple1(0);
  EXPECT_GT(S, 10.0); // um -> mm
  EXPECT_NEAR(dr->GetTuple1(0), S * die->GetPointData()->GetArray("radius")->GetTuple1(0), 1e-20);

  // same time again: replaces the last snapshot; earlier: refused, nothing written
  const std::size_t files_before = vis.files().size();
  vis.snapshot(1200.0, sys.get(), write_tooling_vtu(vis.next_tooling_base(), 1200.0), z_b, R, H);
  const auto e2 = read_pvd(run + "/vtk/run.pvd");
  ASSERT_EQ(e2.size(), 9u);
  EXPECT_EQ(e2[7].file, "particles_die_0003.vtp");
  EXPECT_FALSE(fs::exists(run + "/vtk/particles_die_0002.vtp"));
  EXPECT_EQ(vis.files().size(), files_before); // four replaced by four
  EXPECT_THROW(vis.snapshot(100.0, sys.get(), "", z_b, R, H), std::invalid_argument);
  EXPECT_THROW(vis.snapshot(1300.0, sys.get(), run + "/none.vtu", z_b, R, H), std::invalid_argument);
  EXPECT_EQ(read_pvd(run + "/vtk/run.pvd").size(), 9u);
  for (const auto &f : vis.files())
    EXPECT_TRUE(fs::exists(f)) << f;
}

// DEM-only (no die frame) and tooling-only snapshots.
TEST(VtkOutput, RunVisualizationWithoutDieFrameOrParticles)
{
  const auto sys = viz::testing::small_pressed_system(293.15, 2);
  const auto run = viz::testing::scratch_dir("dem_only");
  {
    viz::RunVisualization vis(run, false);
    vis.snapshot(0.0, sys.get(), "", 0.0, 0.0, 0.0);
    vis.snapshot(60.0, sys.get(), "", 0.0, 0.0, 0.0);
    const auto e = read_pvd(run + "/vtk/run.pvd");
    ASSERT_EQ(e.size(), 2u); // particles only, in the DEM frame, no contacts
    EXPECT_EQ(e[1].name, "particles");
    EXPECT_EQ(e[1].file, "particles_0001.vtp");
    EXPECT_FALSE(fs::exists(run + "/vtk/contacts_0000.vtp"));
  }
  const auto tool = viz::testing::scratch_dir("tooling_only");
  viz::RunVisualization vis(tool, true);
  vis.snapshot(0.0, nullptr, write_tooling_vtu(vis.next_tooling_base(), 0.0), 17.5e-3, 10e-3, 5e-3);
  const auto e = read_pvd(tool + "/vtk/run.pvd");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].name, "tooling");
  EXPECT_FALSE(fs::exists(tool + "/vtk/dem.pvd"));
}

TEST(VtkOutput, OnlyTheChosenParticleFieldsAreComputedAndWritten)
{
  const auto sys = viz::testing::small_pressed_system(1400.0, 10);
  const auto net = viz::contact_network(*sys);
  const auto f   = viz::particle_fields(*sys, net, /*with_stress=*/false);
  EXPECT_TRUE(f.stress.empty()) << "the stress is not computed when it is not written";
  viz::ParticleOutput out;
  out.velocity = out.stress = out.contacts = false; // force and neck ratio only
  const auto        dir  = viz::testing::scratch_dir("particles_fields");
  const std::string file = dir + "/p.vtp";
  viz::write_particles_vtp(file, *sys, f, viz::DisplayFrame::identity(), 1.0, out);
  const auto      poly = read_vtp(file);
  const vtkIdType n    = static_cast<vtkIdType>(sys->particles().size());
  vtkPointData   *pd   = poly->GetPointData();
  expect_array(pd, "radius", 1, n);
  expect_array(pd, "force", 3, n);
  expect_array(pd, "neck_ratio", 1, n);
  for (const char *absent : {"velocity", "stress", "mean_stress", "coordination", "bonded_contacts"})
    EXPECT_EQ(pd->GetArray(absent), nullptr) << absent;
  // asking for the stress without computing it is an error, not garbage
  out.stress = true;
  EXPECT_THROW(viz::write_particles_vtp(file, *sys, f, viz::DisplayFrame::identity(), 1.0, out),
               std::invalid_argument);
}
