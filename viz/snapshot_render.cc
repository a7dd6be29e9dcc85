// The VTK rendering of the standard picture (viz/snapshot.h): the only
// translation unit of hotpress that includes VTK's rendering classes.

#include "viz/snapshot.h"

#include <vtkActor.h>
#include <vtkAlgorithmOutput.h>
#include <vtkCamera.h>
#include <vtkCleanPolyData.h>
#include <vtkColorTransferFunction.h>
#include <vtkDataSetMapper.h>
#include <vtkDoubleArray.h>
#include <vtkFeatureEdges.h>
#include <vtkGeometryFilter.h>
#include <vtkGlyph3DMapper.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkReflectionFilter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnstructuredGrid.h>
#include <vtkWindowToImageFilter.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace hotpress::viz
{
  namespace
  {
    using Bounds = std::array<double, 6>;

    /// The display values of @p f on the points of @p data, as the active
    /// scalars "display"; returns their range.
    std::array<double, 2> add_display_array(vtkDataSet *data, const SnapshotField &f)
    {
      vtkDataArray *src = data->GetPointData()->GetArray(f.array.c_str());
      if (!src)
        throw std::runtime_error("viz: no point array '" + f.array + "' to colour by");
      const vtkIdType n = src->GetNumberOfTuples();
      vtkNew<vtkDoubleArray> out;
      out->SetName("display");
      out->SetNumberOfTuples(n);
      double lo = INFINITY, hi = -INFINITY;
      for (vtkIdType k = 0; k < n; ++k)
        {
          double v = 0.0;
          if (f.magnitude)
            {
              for (int c = 0; c < src->GetNumberOfComponents(); ++c)
                v += src->GetComponent(k, c) * src->GetComponent(k, c);
              v = std::sqrt(v);
            }
          else
            v = src->GetComponent(k, 0);
          v = f.scale * v + f.offset;
          out->SetValue(k, v);
          lo = std::min(lo, v), hi = std::max(hi, v);
        }
      data->GetPointData()->AddArray(out);
      data->GetPointData()->SetActiveScalars("display");
      if (f.fixed_range)
        return {f.lo, f.hi};
      if (!(lo <= hi))
        return {0.0, 1.0};
      if (f.diverging)
        {
          const double m = std::max(std::fabs(lo), std::fabs(hi));
          return m > 0.0 ? std::array<double, 2>{-m, m} : std::array<double, 2>{-1.0, 1.0};
        }
      return hi > lo ? std::array<double, 2>{lo, hi} : std::array<double, 2>{lo - 0.5, lo + 0.5};
    }

    /// Blue-white-red about 0 (Moreland's cool to warm) for signed fields,
    /// viridis for the others.
    vtkSmartPointer<vtkColorTransferFunction> colour_map(const SnapshotField &f,
                                                         const std::array<double, 2> &range)
    {
      auto lut = vtkSmartPointer<vtkColorTransferFunction>::New();
      auto at  = [&](const double s) { return range[0] + s * (range[1] - range[0]); };
      if (f.diverging)
        {
          lut->SetColorSpaceToDiverging();
          lut->AddRGBPoint(at(0.0), 0.230, 0.299, 0.754);
          lut->AddRGBPoint(at(0.5), 0.865, 0.865, 0.865);
          lut->AddRGBPoint(at(1.0), 0.706, 0.016, 0.150);
        }
      else
        {
          const double viridis[5][3] = {{0.267, 0.005, 0.329}, {0.229, 0.322, 0.546}, {0.128, 0.567, 0.551},
                                        {0.369, 0.789, 0.383}, {0.993, 0.906, 0.144}};
          for (int k = 0; k < 5; ++k)
            lut->AddRGBPoint(at(0.25 * k), viridis[k][0], viridis[k][1], viridis[k][2]);
        }
      return lut;
    }

    /// DejaVu Sans (Debian: fonts-dejavu-core) where installed: it has the
    /// brackets, degree and micro signs VTK's built-in font draws poorly.
    void set_font(vtkTextProperty *t, const int size)
    {
      static const std::string dejavu = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
      if (std::filesystem::is_regular_file(dejavu))
        {
          t->SetFontFamily(VTK_FONT_FILE);
          t->SetFontFile(dejavu.c_str());
        }
      t->SetFontSize(size);
      t->SetColor(0.0, 0.0, 0.0);
      t->ShadowOff();
      t->BoldOff();
      t->ItalicOff();
    }

    vtkSmartPointer<vtkTextActor> text(const std::string &s, const double x, const double y, const int size)
    {
      auto a = vtkSmartPointer<vtkTextActor>::New();
      a->SetInput(s.c_str());
      a->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
      a->GetPositionCoordinate()->SetValue(x, y);
      set_font(a->GetTextProperty(), size);
      a->GetTextProperty()->SetVerticalJustificationToTop();
      return a;
    }

    /// A horizontal colour bar along the bottom of the viewport, its title
    /// (with the unit) centred above it.
    void add_colour_bar(vtkRenderer *r, vtkColorTransferFunction *lut, const std::string &title)
    {
      auto bar = vtkSmartPointer<vtkScalarBarActor>::New();
      bar->SetLookupTable(lut);
      bar->SetOrientationToHorizontal();
      bar->SetTextPositionToPrecedeScalarBar(); // the labels above the bar
      bar->SetNumberOfLabels(5);
      bar->SetLabelFormat("%.3g");
      bar->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
      bar->GetPositionCoordinate()->SetValue(0.15, 0.015);
      bar->SetWidth(0.7);
      bar->SetHeight(0.11);
      bar->SetBarRatio(0.3);
      bar->UnconstrainedFontSizeOn();
      set_font(bar->GetLabelTextProperty(), 15);
      r->AddActor2D(bar);
      auto t = text(title, 0.5, 0.19, 18);
      t->GetTextProperty()->SetJustificationToCentered();
      r->AddActor2D(t);
    }

    /// A parallel projection onto the axial plane (press axis up) that holds
    /// @p b within the band of the viewport between the caption and the bar.
    void frame_camera(vtkRenderer *r, const Bounds &b, const bool die_frame, const double aspect)
    {
      const double c[3] = {0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5])};
      // on screen: die frame x right, y up (looking along -z); DEM frame x right, z up
      const double w = b[1] - b[0], h = die_frame ? b[3] - b[2] : b[5] - b[4];
      const double d = 10.0 * std::max({b[1] - b[0], b[3] - b[2], b[5] - b[4], 1e-12});
      // the data fill 60 % of the height, centred at 56 % (the colour bar is
      // below them), or 90 % of the width
      const double scale = std::max(0.5 * h / 0.6, 0.5 * w / (0.9 * aspect)); // half the visible height
      const double down  = 0.12 * scale;
      vtkCamera   *cam   = r->GetActiveCamera();
      cam->ParallelProjectionOn();
      cam->SetParallelScale(scale);
      if (die_frame)
        {
          cam->SetFocalPoint(c[0], c[1] - down, c[2]);
          cam->SetPosition(c[0], c[1] - down, c[2] + d);
          cam->SetViewUp(0.0, 1.0, 0.0);
        }
      else
        {
          cam->SetFocalPoint(c[0], c[1], c[2] - down);
          cam->SetPosition(c[0], c[1] - d, c[2] - down);
          cam->SetViewUp(0.0, 0.0, 1.0);
        }
      r->ResetCameraClippingRange();
    }

    Bounds bounds_of(vtkDataSet *d)
    {
      Bounds b;
      d->GetBounds(b.data());
      return b;
    }

    /// The data set of a VTK XML file (it outlives its reader).
    template <class Reader, class Data>
    vtkSmartPointer<Data> read_xml(const std::string &file)
    {
      vtkNew<Reader> r;
      r->SetFileName(file.c_str());
      r->Update();
      vtkSmartPointer<Data> d = r->GetOutput();
      if (!d)
        throw std::runtime_error("viz: VTK cannot read '" + file + "'");
      return d;
    }

    /// The colour map of @p f on @p data (its display values added first).
    vtkSmartPointer<vtkColorTransferFunction> coloured(vtkDataSet *data, const SnapshotField &f)
    {
      return colour_map(f, add_display_array(data, f));
    }

    /// The outlines of the bodies of a section (its boundary edges), in dark grey.
    void add_outline(vtkRenderer *r, vtkAlgorithmOutput *section)
    {
      vtkNew<vtkGeometryFilter> surface;
      surface->SetInputConnection(section);
      vtkNew<vtkCleanPolyData> merged; // deal.II writes every cell with its own vertices
      merged->SetInputConnection(surface->GetOutputPort());
      merged->PointMergingOn();
      merged->ToleranceIsAbsoluteOn();
      merged->SetAbsoluteTolerance(0.0);
      vtkNew<vtkFeatureEdges> edges;
      edges->SetInputConnection(merged->GetOutputPort());
      edges->BoundaryEdgesOn();
      edges->FeatureEdgesOff();
      edges->ManifoldEdgesOff();
      edges->NonManifoldEdgesOff();
      edges->ColoringOff();
      vtkNew<vtkPolyDataMapper> m;
      m->SetInputConnection(edges->GetOutputPort());
      m->ScalarVisibilityOff();
      vtkNew<vtkActor> a;
      a->SetMapper(m);
      a->GetProperty()->SetColor(0.25, 0.25, 0.25);
      a->GetProperty()->SetLineWidth(1.5);
      r->AddActor(a);
    }

    /// The die and punches as a full axial section, coloured, outlined and
    /// with their colour bar; returns the section's bounds.
    Bounds add_tooling(vtkRenderer *r, const SnapshotScene &s)
    {
      const auto grid = read_xml<vtkXMLUnstructuredGridReader, vtkUnstructuredGrid>(s.tooling_file);
      const auto lut  = coloured(grid, s.tooling_field);
      // the (r, z) mesh and its mirror image about r = 0
      vtkNew<vtkReflectionFilter> mirror;
      mirror->SetInputData(grid);
      mirror->SetPlane(vtkReflectionFilter::USE_X);
      mirror->SetCenter(0.0);
      mirror->CopyInputOn();
      mirror->Update();
      vtkNew<vtkDataSetMapper> m;
      m->SetInputConnection(mirror->GetOutputPort());
      m->SetLookupTable(lut);
      m->UseLookupTableScalarRangeOn();
      m->SetScalarModeToUsePointFieldData();
      m->SelectColorArray("display");
      vtkNew<vtkActor> a;
      a->SetMapper(m);
      r->AddActor(a);
      add_outline(r, mirror->GetOutputPort());
      add_colour_bar(r, lut, s.tooling_field.title);
      return bounds_of(vtkDataSet::SafeDownCast(mirror->GetOutputDataObject(0)));
    }

    /// The particles as spheres of their radii (the point array display_radius,
    /// the radius in the file's frame), coloured by the active scalars.
    vtkSmartPointer<vtkActor> spheres(vtkPolyData *p, vtkColorTransferFunction *lut)
    {
      vtkNew<vtkSphereSource> sphere;
      sphere->SetRadius(1.0);
      // smooth when a few fill the view, light when thousands do
      const vtkIdType n = p->GetNumberOfPoints();
      sphere->SetThetaResolution(n > 5000 ? 12 : n > 100 ? 20 : 48);
      sphere->SetPhiResolution(n > 5000 ? 8 : n > 100 ? 14 : 32);
      vtkNew<vtkGlyph3DMapper> m;
      m->SetInputData(p);
      m->SetSourceConnection(sphere->GetOutputPort());
      m->SetScaleArray(p->GetPointData()->GetArray("display_radius") ? "display_radius" : "radius");
      m->SetScaleModeToScaleByMagnitude();
      m->SetScaleFactor(1.0);
      m->OrientOff();
      m->SetLookupTable(lut);
      m->UseLookupTableScalarRangeOn();
      m->SetScalarModeToUsePointFieldData();
      m->SelectColorArray("display");
      m->ScalarVisibilityOn();
      auto a = vtkSmartPointer<vtkActor>::New();
      a->SetMapper(m);
      a->GetProperty()->SetAmbient(0.25);
      a->GetProperty()->SetDiffuse(0.8);
      a->GetProperty()->SetSpecular(0.2);
      return a;
    }

    /// Grows a particle bound box by the largest sphere radius.
    Bounds sphere_bounds(vtkPolyData *p)
    {
      Bounds        b = bounds_of(p);
      vtkDataArray *r = p->GetPointData()->GetArray("display_radius");
      const double  rmax = r ? r->GetRange(0)[1] : 0.0;
      for (int k = 0; k < 3; ++k)
        b[2 * k] -= rmax, b[2 * k + 1] += rmax;
      return b;
    }

    void write_png(vtkRenderWindow *window, const std::string &file)
    {
      namespace fs = std::filesystem;
      vtkNew<vtkWindowToImageFilter> grab;
      grab->SetInput(window);
      grab->SetInputBufferTypeToRGB();
      grab->ReadFrontBufferOff();
      grab->Update();
      const std::string aside = file + ".partial.png";
      vtkNew<vtkPNGWriter> w;
      w->SetFileName(aside.c_str());
      w->SetInputConnection(grab->GetOutputPort());
      w->Write();
      std::error_code ec;
      if (w->GetErrorCode() != 0 || !fs::is_regular_file(aside) || fs::file_size(aside, ec) == 0)
        {
          fs::remove(aside, ec);
          throw std::runtime_error("viz: VTK could not write '" + file + "'");
        }
      fs::rename(aside, file); // a reader never sees half a picture
    }
  } // namespace

  void render_snapshot(const SnapshotScene &s)
  {
    const char *display = std::getenv("DISPLAY");
    if (!display || !*display)
      throw std::runtime_error("viz: no X display to render into (DISPLAY is not set); "
                               "'hotpress snapshot' starts one itself with xvfb-run");
    const bool both = !s.tooling_file.empty() && !s.particles_file.empty();

    vtkNew<vtkRenderWindow> window;
    window->SetOffScreenRendering(1);
    window->SetSize(s.width, s.height);
    window->SetMultiSamples(0);
    // the caption across the top, the panels below it
    const double band    = std::min(0.12, 80.0 / s.height);
    auto         renderer = [&](const double x0, const double y0, const double x1, const double y1) {
      auto r = vtkSmartPointer<vtkRenderer>::New();
      r->SetViewport(x0, y0, x1, y1);
      r->SetBackground(1.0, 1.0, 1.0);
      r->UseFXAAOn();
      window->AddRenderer(r);
      return r;
    };
    const auto   top    = renderer(0.0, 1.0 - band, 1.0, 1.0);
    const auto   left   = renderer(0.0, 0.0, both ? 0.5 : 1.0, 1.0 - band);
    const auto   right  = both ? renderer(0.5, 0.0, 1.0, 1.0 - band) : left;
    const double aspect = (both ? 0.5 : 1.0) * s.width / (double(s.height) * (1.0 - band));

    Bounds left_bounds{};
    if (!s.tooling_file.empty())
      left_bounds = add_tooling(left, s);
    if (!s.particles_file.empty())
      {
        const auto p   = read_xml<vtkXMLPolyDataReader, vtkPolyData>(s.particles_file);
        const auto lut = coloured(p, s.particle_field);
        right->AddActor(spheres(p, lut));
        if (both)
          left->AddActor(spheres(p, lut)); // in the bore, at the compact's place
        else
          left_bounds = sphere_bounds(p);
        add_colour_bar(right, lut, s.particle_field.title);
        frame_camera(right, sphere_bounds(p), s.die_frame, aspect);
        right->AddActor2D(text(s.particles_note, both ? 0.03 : 0.55, 0.995, 15));
      }
    frame_camera(left, left_bounds, s.die_frame, aspect);
    std::string caption;
    for (const auto &line : s.caption)
      caption += (caption.empty() ? "" : "\n") + line;
    top->AddActor2D(text(caption, 0.012, 0.92, 19));
    window->Render();
    write_png(window, s.output);
  }
} // namespace hotpress::viz
