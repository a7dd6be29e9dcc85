#pragma once
// Small builders shared by the viz tests.

#include "dem/engine/dem_system.h"
#include "dem/specimen/specimen.h"

#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

namespace hotpress::viz::testing
{
  /// A fresh, empty directory under the build tree for one test (each test
  /// its own name: CTest runs them in parallel processes).
  inline std::string scratch_dir(const std::string &name)
  {
    namespace fs = std::filesystem;
    const fs::path d = fs::path(HOTPRESS_BINARY_DIR) / "tests" / "viz" / "scratch" / name;
    fs::remove_all(d);
    fs::create_directories(d);
    return d.string();
  }

  /// The shipped small specimen (1751 particles in a 29 um die), loaded and
  /// pressed for a few steps so that contacts carry forces.
  inline std::unique_ptr<dem::DemSystem> small_pressed_system(const double temperature_K = 293.15,
                                                              const unsigned steps = 20)
  {
    const dem::Specimen s =
      dem::read_specimen(std::string(HOTPRESS_SOURCE_DIR) + "/inputs/specimens/small.csv");
    dem::DemParameters p;
    p.integration.threads = 1;
    auto sys = std::make_unique<dem::DemSystem>(s, material::PowderMaterial{}, p);
    const double dt = sys->stable_time_step();
    for (unsigned k = 0; k < steps; ++k)
      {
        // after the first neighbour build: DemSystem allocates its sintering
        // state in set_temperature() only for the contacts it has then
        if (k == 1)
          sys->set_temperature(temperature_K);
        sys->walls().v_top = -2e-9 / dt; // the upper punch moves down 2 nm a step
        sys->step(dt);
      }
    return sys;
  }

  /// A stand-in for the deal.II tooling output BASE.vtu: one quad in (r, z)
  /// (r 10..25 mm, z 0..40 mm), the point fields hoop_stress = 1e6 time [Pa],
  /// von_mises_stress [Pa] and temperature [K].
  inline std::string write_tooling_vtu(const std::string &base, const double time)
  {
    vtkNew<vtkPoints> pts;
    pts->InsertNextPoint(10e-3, 0.0, 0.0);
    pts->InsertNextPoint(25e-3, 0.0, 0.0);
    pts->InsertNextPoint(25e-3, 40e-3, 0.0);
    pts->InsertNextPoint(10e-3, 40e-3, 0.0);
    vtkNew<vtkUnstructuredGrid> g;
    g->SetPoints(pts);
    vtkIdType ids[4] = {0, 1, 2, 3};
    g->InsertNextCell(VTK_QUAD, 4, ids);
    const char *names[3] = {"hoop_stress", "von_mises_stress", "temperature"};
    for (int a = 0; a < 3; ++a)
      {
        vtkNew<vtkDoubleArray> f;
        f->SetName(names[a]);
        f->SetNumberOfTuples(4);
        for (vtkIdType k = 0; k < 4; ++k)
          f->SetValue(k, a == 0 ? 1e6 * time : a == 1 ? 1e6 * (k + 1) : 293.15 + 0.5 * time);
        g->GetPointData()->AddArray(f);
      }
    vtkNew<vtkXMLUnstructuredGridWriter> w;
    const std::string file = base + ".vtu";
    w->SetFileName(file.c_str());
    w->SetInputData(g);
    if (w->Write() != 1)
      throw std::runtime_error("cannot write " + file);
    return file;
  }

  /// The first eight bytes of every PNG file.
  inline bool has_png_signature(const std::string &file)
  {
    std::FILE *f = std::fopen(file.c_str(), "rb");
    if (!f)
      return false;
    unsigned char b[8] = {};
    const bool    read = std::fread(b, 1, 8, f) == 8;
    std::fclose(f);
    const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    return read && std::equal(b, b + 8, sig);
  }
} // namespace hotpress::viz::testing
