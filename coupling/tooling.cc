#include "coupling/tooling.h"

#include "coupling/interface_maps.h"
#include "coupling/mpi_session.h"

#include "fem/tooling_model.h"

#include <cmath>

namespace hotpress::coupling
{
  struct Tooling::Impl
  {
    explicit Impl(const fem::ToolingParameters &p) : model((require_mpi(), p), MPI_COMM_SELF) {}
    fem::ToolingModel model; // serial: the default mesh is fastest on one process
  };

  Tooling::Tooling(const fem::ToolingParameters &p) : impl_(std::make_unique<Impl>(p)) {}
  Tooling::~Tooling() = default;

  ToolingState Tooling::solve(const PowderLoads &l)
  {
    // the one hand-over to the FEM model's own struct (behind the deal.II headers)
    fem::ToolingLoads f;
    f.temperature_K        = l.temperature;
    f.radial_stress_Pa     = l.radial_stress;
    f.wall_shear_stress_Pa = l.wall_shear_stress;
    f.axial_stress_Pa      = l.axial_stress;
    f.compact_height_m     = l.compact_height;
    const fem::ToolingResponse r = impl_->model.solve_step(f);
    ToolingState s;
    s.bore_radial_strain        = r.bore_radial_strain;
    s.bore_radial_displacement  = r.bore_radial_displacement_m;
    s.ram_travel                = r.ram_travel_m;
    s.upper_punch_length_change = r.upper_punch_length_change_m;
    s.lower_punch_length_change = r.lower_punch_length_change_m;
    s.max_von_mises             = r.max_von_mises_Pa;
    s.max_hoop_stress           = r.max_hoop_stress_Pa;
    s.interface_radial_force    = r.interface_radial_force_N;
    s.band_area = band_area(impl_->model.parameters().geometry.bore_radius, l.compact_height);
    return s;
  }

  std::string Tooling::write_vtu(const std::string &base, const double time) const
  {
    return impl_->model.output_results(base, time);
  }

  unsigned Tooling::n_dofs() const { return impl_->model.n_dofs(); }
  unsigned Tooling::n_cells() const { return impl_->model.n_cells(); }
  const fem::ToolingParameters &Tooling::parameters() const { return impl_->model.parameters(); }
} // namespace hotpress::coupling
