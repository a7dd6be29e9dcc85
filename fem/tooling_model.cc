// ToolingModel: assembly of K(1, nu) and of the band loads, the per-step
// right-hand side and solve, the interface quantities and stresses, probes.
// Construction and setup_system() are in tooling_model_setup.cc, the .vtu
// output in tooling_model_output.cc.

#include "fem/tooling_model.h"

#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include "fem/axisymmetric_elasticity.h"
#include "fem/graphite_properties.h"
#include "fem/tooling_model_detail.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace hotpress::fem
{
  using namespace dealii;

  using detail::r_component;
  using detail::two_pi;
  using detail::z_component;

  namespace
  {
    /// Relative tolerance of a band edge lying on the die's ends.
    constexpr double band_edge_tolerance = 1e-12;

    // In-place MPI reductions of a contiguous array (std::array or std::vector).
    template <typename Container> void sum_in_place(Container &a, const MPI_Comm comm)
    {
      using T = typename Container::value_type;
      Utilities::MPI::sum(ArrayView<const T>(a.data(), a.size()), comm,
                          ArrayView<T>(a.data(), a.size()));
    }
    template <typename Container> void max_in_place(Container &a, const MPI_Comm comm)
    {
      using T = typename Container::value_type;
      Utilities::MPI::max(ArrayView<const T>(a.data(), a.size()), comm,
                          ArrayView<T>(a.data(), a.size()));
    }
    template <typename Container> void min_in_place(Container &a, const MPI_Comm comm)
    {
      using T = typename Container::value_type;
      Utilities::MPI::min(ArrayView<const T>(a.data(), a.size()), comm,
                          ArrayView<T>(a.data(), a.size()));
    }
  } // namespace

  // ---------------------------------------------------------- assemble_system
  // K(1, nu)_ij = int B_i^T D(1, nu) B_j 2 pi r dA, B_i the axisymmetric strain
  // of shape function i (axisymmetric_elasticity.h). Then factorize / build AMG.
  void ToolingModel::assemble_system(const double nu)
  {
    {
      TimerOutput::Scope t(timer_, "assembly");
      unit_stiffness_ = 0;
      const auto D    = axisymmetric::Isotropic::from_E_nu(1.0, nu); // unit Young's modulus

      FEValues<2>                          fe_values(mapping_, fe_, quadrature_,
                                                     update_values | update_gradients | update_quadrature_points |
                                                         update_JxW_values);
      FullMatrix<double>                   cell_matrix(dofs_per_cell_, dofs_per_cell_);
      std::vector<types::global_dof_index> dof_indices(dofs_per_cell_);
      std::vector<axisymmetric::Strain>    eps(dofs_per_cell_);
      std::vector<axisymmetric::Stress>    sig(dofs_per_cell_);

      for (const auto &cell : dof_handler_.active_cell_iterators())
        {
          if (!cell->is_locally_owned())
            continue;
          fe_values.reinit(cell);
          cell_matrix = 0;
          for (unsigned int q = 0; q < n_q_points_; ++q)
            {
              const double r = fe_values.quadrature_point(q)[0];
              const double w = two_pi * r * fe_values.JxW(q); // dV = 2 pi r dr dz
              for (unsigned int i = 0; i < dofs_per_cell_; ++i)
                {
                  const double phi  = fe_values.shape_value(i, q);
                  const auto   grad = fe_values.shape_grad(i, q);
                  // B_i = (phi,r ; 0 ; phi/r ; phi,z) for u_r,  (0 ; phi,z ; 0 ; phi,r) for u_z
                  eps[i] = fe_.system_to_component_index(i).first == r_component
                               ? axisymmetric::strain(phi, grad[0], grad[1], 0, 0, r)
                               : axisymmetric::strain(0, 0, 0, grad[0], grad[1], r);
                  sig[i] = D.stress(eps[i]);
                }
              for (unsigned int i = 0; i < dofs_per_cell_; ++i)
                for (unsigned int j = 0; j <= i; ++j)
                  cell_matrix(i, j) +=
                      axisymmetric::contract(sig[i], eps[j]) * w; // B_i^T D B_j
            }
          for (unsigned int i = 0; i < dofs_per_cell_; ++i)
            for (unsigned int j = i + 1; j < dofs_per_cell_; ++j)
              cell_matrix(i, j) = cell_matrix(j, i);
          cell->get_dof_indices(dof_indices);
          constraints_.distribute_local_to_global(cell_matrix, dof_indices, unit_stiffness_);
        }
      unit_stiffness_.compress(VectorOperation::add);
    }
    {
      TimerOutput::Scope t(timer_, "factorization / AMG setup");
      linear_solver_->initialize(unit_stiffness_, constant_modes_);
    }
    nu_matrix_    = nu;
    matrix_ready_ = true;
  }

  // ------------------------------------------------------ assemble_band_loads
  // b_r,i = int_{band} phi_i^(r) 2 pi R_bore dz,  b_z,i = int_{band} phi_i^(z) 2 pi R_bore dz
  // over the EXACT intersection of each bore face [z0, z1] with the band:
  // Gauss points on the clipped interval, so the integral of any polynomial
  // of degree <= 2 (degree + 1) - 1 along the face is exact, whatever the mesh.
  void ToolingModel::assemble_band_loads(const double band_bottom, const double band_top)
  {
    TimerOutput::Scope t(timer_, "band loads");
    band_radial_unit_      = 0;
    band_axial_unit_       = 0;
    const double    R_bore = parameters_.geometry.bore_radius;
    const QGauss<1> gauss(fe_.degree + 1);

    std::vector<types::global_dof_index> dof_indices(dofs_per_cell_);
    Vector<double>                       cell_r(dofs_per_cell_), cell_z(dofs_per_cell_);
    double                               area_local = 0;

    for (const BoreFace &face : bore_faces_)
      {
        const double a = std::max(face.z0, band_bottom), b = std::min(face.z1, band_top);
        if (!(b > a))
          continue; // face outside the band
        cell_r = 0;
        cell_z = 0;
        for (unsigned int q = 0; q < gauss.size(); ++q)
          {
            const double   z = a + (b - a) * gauss.point(q)[0];
            const double   w = two_pi * R_bore * (b - a) * gauss.weight(q); // dA = 2 pi R dz
            const Point<2> unit =
                mapping_.transform_real_to_unit_cell(face.cell, Point<2>(R_bore, z));
            for (unsigned int i = 0; i < dofs_per_cell_; ++i)
              {
                const double phi = fe_.shape_value(i, unit);
                if (fe_.system_to_component_index(i).first == r_component)
                  cell_r(i) += phi * w;
                else
                  cell_z(i) += phi * w;
              }
            area_local += w;
          }
        face.cell->get_dof_indices(dof_indices);
        band_radial_unit_.add(dof_indices, cell_r);
        band_axial_unit_.add(dof_indices, cell_z);
      }
    band_radial_unit_.compress(VectorOperation::add);
    band_axial_unit_.compress(VectorOperation::add);
    band_area_   = Utilities::MPI::sum(area_local, mpi_communicator_);
    band_bottom_ = band_bottom;
    band_top_    = band_top;
  }

  // -------------------------------------------------------------------- solve
  unsigned int ToolingModel::solve()
  {
    TimerOutput::Scope t(timer_, "solve");
    const unsigned int iterations = linear_solver_->solve(owned_solution_, system_rhs_);
    double            *u          = owned_solution_.begin();
    for (const auto k : constrained_local_positions_) // supports: exactly zero
      u[k] = 0.0;
    ghosted_solution_ = owned_solution_; // import ghost values for the evaluation
    return iterations;
  }

  // --------------------------------------------------------------- solve_step
  ToolingResponse ToolingModel::solve_step(const ToolingLoads &loads)
  {
    const auto &g = parameters_.geometry;
    AssertThrow(loads.compact_height_m > 0.0 && std::isfinite(loads.compact_height_m),
                ExcMessage("ToolingLoads::compact_height_m must be positive (got " +
                           std::to_string(loads.compact_height_m) + " m)"));
    const double bottom = g.compact_bottom();
    return solve_step_on_band(loads, bottom, bottom + loads.compact_height_m);
  }

  ToolingResponse ToolingModel::solve_step_on_band(const ToolingLoads &loads,
                                                   const double        band_bottom,
                                                   const double        band_top)
  {
    const auto &g = parameters_.geometry;
    AssertThrow(
        loads.temperature_K > 0.0 && std::isfinite(loads.temperature_K),
        ExcMessage("ToolingLoads::temperature_K must be a positive temperature in K (got " +
                   std::to_string(loads.temperature_K) + ")"));
    AssertThrow(std::isfinite(loads.radial_stress_Pa) &&
                    std::isfinite(loads.wall_shear_stress_Pa) &&
                    std::isfinite(loads.axial_stress_Pa),
                ExcMessage("ToolingLoads: the stresses must be finite numbers"));
    const double edge = band_edge_tolerance * g.die_height;
    AssertThrow(band_bottom >= -edge && band_top <= g.die_height + edge &&
                    band_top > band_bottom,
                ExcMessage("The loaded band of the bore [" + std::to_string(band_bottom) +
                           ", " + std::to_string(band_top) +
                           "] m must lie within the die [0, " + std::to_string(g.die_height) +
                           "] m: the compact is higher than the die allows."));

    // 1. Material at the uniform temperature; rebuild K(1, nu) only if nu moved.
    const auto  &graphite       = parameters_.graphite;
    const double T              = loads.temperature_K;
    const double nu             = graphite.nu(T);
    bool         matrix_rebuilt = false;
    if (!matrix_ready_ ||
        std::abs(nu - nu_matrix_) >
            parameters_.solver.nu_refactorization_tolerance * std::abs(nu_matrix_))
      {
        assemble_system(nu);
        matrix_rebuilt = true;
      }
    state_ = {T, graphite.E(T), nu_matrix_, free_thermal_strain(graphite, T)};

    // 2. Band loads, only when the band moved.
    if (band_bottom != band_bottom_ || band_top != band_top_)
      assemble_band_loads(band_bottom, band_top);

    // 3. Right-hand side f/E of K(1, nu) u = f/E (header comment), constrained
    //    entries zero. One fused pass over the owned entries; readable form:
    //    rhs = sigma_r/E b_r - tau_w/E b_z + sigma_z/E (p_up - p_low) + eps_th/(1 - 2 nu) g_th
    {
      TimerOutput::Scope t(timer_, "right-hand side");
      const double       E   = state_.E;
      const double       c_r = loads.radial_stress_Pa / E; // t = +sigma_r e_r on the bore
      const double c_z = -loads.wall_shear_stress_Pa / E;  // t_z = -tau_w: pulls the die down
      const double c_p = loads.axial_stress_Pa / E;        // +e_z on upper face, -e_z on lower
      const double c_th =
          state_.thermal_strain / (1.0 - 2.0 * state_.nu); // E eps_th/(1-2nu) / E
      double       *rhs = system_rhs_.begin();
      const double *br = band_radial_unit_.begin(), *bz = band_axial_unit_.begin(),
                   *pu = upper_face_unit_.begin(), *pl = lower_face_unit_.begin(),
                   *gt    = thermal_unit_.begin();
      const std::size_t n = system_rhs_.locally_owned_size();
      for (std::size_t k = 0; k < n; ++k)
        rhs[k] = c_r * br[k] + c_z * bz[k] + c_p * (pu[k] - pl[k]) + c_th * gt[k];
      for (const auto k : constrained_local_positions_)
        rhs[k] = 0.0;
    }

    // 4. Solve, 5. evaluate the interface quantities and stresses.
    const unsigned int iterations = solve();
    solved_                       = true;
    ToolingResponse response      = evaluate_response(loads);
    response.linear_iterations    = iterations;
    response.matrix_rebuilt       = matrix_rebuilt;
    return response;
  }

  // -------------------------------------------------------- evaluate_response
  ToolingResponse ToolingModel::evaluate_response(const ToolingLoads &loads) const
  {
    TimerOutput::Scope t(timer_, "response");
    ToolingResponse    out;
    const auto        &g = parameters_.geometry;

    // Linear functionals of the owned solution, one reduction for all.
    // mean u_r over the band = (b_r . u) / int_band 2 pi R dz ;
    // mean u_z over a face   = (p . u) / int_face 2 pi r dr.
    std::array<double, 5> dots{};
    {
      const double *u  = owned_solution_.begin();
      const double *br = band_radial_unit_.begin(), *pu = upper_face_unit_.begin(),
                   *eu = upper_end_unit_.begin(), *pl = lower_face_unit_.begin(),
                   *el    = lower_end_unit_.begin();
      const std::size_t n = owned_solution_.locally_owned_size();
      for (std::size_t k = 0; k < n; ++k)
        {
          dots[0] += br[k] * u[k];
          dots[1] += pu[k] * u[k];
          dots[2] += eu[k] * u[k];
          dots[3] += pl[k] * u[k];
          dots[4] += el[k] * u[k];
        }
      sum_in_place(dots, mpi_communicator_);
    }
    out.bore_radial_displacement_m  = dots[0] / band_area_;
    out.bore_radial_strain          = out.bore_radial_displacement_m / g.bore_radius;
    const double upper_face         = dots[1] / punch_face_area_,
                 upper_end          = dots[2] / punch_face_area_;
    const double lower_face         = dots[3] / punch_face_area_,
                 lower_end          = dots[4] / punch_face_area_;
    out.upper_punch_length_change_m = upper_end - upper_face; // top end above the face
    out.lower_punch_length_change_m = lower_face - lower_end; // face above the bottom end
    // Ram travel: shortening of the compact plus shortening of both punches.
    out.ram_travel_m = (g.compact_height - loads.compact_height_m) -
                       out.upper_punch_length_change_m - out.lower_punch_length_change_m;

    // Applied forces (the integrals of the tractions as assembled).
    out.interface_radial_force_N = loads.radial_stress_Pa * band_area_;
    out.interface_shear_force_N  = loads.wall_shear_stress_Pa * band_area_;
    out.punch_axial_force_N      = loads.axial_stress_Pa * punch_face_area_;

    // Stress extremes over the quadrature points of the owned cells, from the
    // cached shape tables (the readable form is FEValues::get_function_gradients
    // and axisymmetric::strain, as in probe()).
    const auto        D             = axisymmetric::Isotropic::from_E_nu(state_.E, state_.nu);
    const double     *u             = ghosted_solution_.trilinos_vector()[0];
    const std::size_t n_owned_cells = cell_local_index_.size() / dofs_per_cell_;
    constexpr double  lowest        = std::numeric_limits<double>::lowest();
    // maxima of: von Mises, hoop, -hoop, |radial|, |axial|
    std::array<double, 5> extremes{{lowest, lowest, lowest, lowest, lowest}};
    std::vector<double>   ur(n_base_), uz(n_base_);
    for (std::size_t c = 0; c < n_owned_cells; ++c)
      {
        const int *lid = &cell_local_index_[c * dofs_per_cell_];
        for (unsigned int k = 0; k < n_base_; ++k)
          {
            ur[k] = u[lid[base_to_dof_[k][r_component]]];
            uz[k] = u[lid[base_to_dof_[k][z_component]]];
          }
        const double *shape = &cell_shape_[c * n_q_points_ * n_base_ * 3];
        for (unsigned int q = 0; q < n_q_points_; ++q, shape += 3 * n_base_)
          {
            axisymmetric::Strain e;
            for (unsigned int k = 0; k < n_base_; ++k)
              {
                const double dr = shape[3 * k], dz = shape[3 * k + 1], phi_r = shape[3 * k + 2];
                e.rr += ur[k] * dr;              // du_r/dr
                e.zz += uz[k] * dz;              // du_z/dz
                e.tt += ur[k] * phi_r;           // u_r / r
                e.rz += ur[k] * dz + uz[k] * dr; // du_r/dz + du_z/dr
              }
            const axisymmetric::Stress s = D.stress(e, state_.thermal_strain);
            extremes[0]                  = std::max(extremes[0], axisymmetric::von_mises(s));
            extremes[1]                  = std::max(extremes[1], s.tt);
            extremes[2]                  = std::max(extremes[2], -s.tt);
            extremes[3]                  = std::max(extremes[3], std::abs(s.rr));
            extremes[4]                  = std::max(extremes[4], std::abs(s.zz));
          }
      }
    max_in_place(extremes, mpi_communicator_);
    out.max_von_mises_Pa     = extremes[0];
    out.max_hoop_stress_Pa   = extremes[1];
    out.min_hoop_stress_Pa   = -extremes[2];
    out.max_radial_stress_Pa = extremes[3];
    out.max_axial_stress_Pa  = extremes[4];
    return out;
  }

  // -------------------------------------------------------------------- probe
  std::vector<FieldSample> ToolingModel::probe(const std::vector<Point<2>> &points,
                                               const Body                   body) const
  {
    AssertThrow(solved_, ExcMessage("ToolingModel::probe() needs a solve_step() first"));
    const unsigned int     rank     = Utilities::MPI::this_mpi_process(mpi_communicator_);
    const unsigned int     n_ranks  = Utilities::MPI::n_mpi_processes(mpi_communicator_);
    const auto             D        = axisymmetric::Isotropic::from_E_nu(state_.E, state_.nu);
    constexpr unsigned int n_fields = 7;

    std::vector<unsigned int> owner(points.size(), n_ranks);
    std::vector<double>       values(points.size() * n_fields, 0.0);
    for (unsigned int p = 0; p < points.size(); ++p)
      for (const auto &cell : dof_handler_.active_cell_iterators())
        {
          if (!cell->is_locally_owned() ||
              cell->material_id() != static_cast<types::material_id>(body))
            continue;
          // Cells are axis-aligned rectangles: a bounding-box test, with a
          // round-off allowance so that boundary points are found.
          const auto   box = cell->bounding_box();
          const double tol = 1e-10 * cell->diameter();
          const auto  &lo  = box.get_boundary_points().first,
                     &hi   = box.get_boundary_points().second;
          if (points[p][0] < lo[0] - tol || points[p][0] > hi[0] + tol ||
              points[p][1] < lo[1] - tol || points[p][1] > hi[1] + tol)
            continue;
          Point<2> unit = mapping_.transform_real_to_unit_cell(cell, points[p]);
          for (unsigned int d = 0; d < 2; ++d)
            unit[d] = std::clamp(unit[d], 0.0, 1.0);
          const Quadrature<2> at_point(std::vector<Point<2>>{unit}, std::vector<double>{1.0});
          FEValues<2>         fv(mapping_, fe_, at_point,
                                 update_values | update_gradients | update_quadrature_points);
          fv.reinit(cell);
          std::vector<Vector<double>>            val(1, Vector<double>(2));
          std::vector<std::vector<Tensor<1, 2>>> grad(1, std::vector<Tensor<1, 2>>(2));
          fv.get_function_values(ghosted_solution_, val);
          fv.get_function_gradients(ghosted_solution_, grad);
          const double r = fv.quadrature_point(0)[0];
          const auto   e = axisymmetric::strain(val[0][0], grad[0][0][0], grad[0][0][1],
                                                grad[0][1][0], grad[0][1][1], r);
          const auto   s = D.stress(e, state_.thermal_strain);
          const std::array<double, n_fields> f{
              {val[0][0], val[0][1], s.rr, s.zz, s.tt, s.rz, axisymmetric::von_mises(s)}};
          std::copy(f.begin(), f.end(), values.begin() + p * n_fields);
          owner[p] = rank;
          break;
        }
    // The lowest rank that found a point answers for it.
    min_in_place(owner, mpi_communicator_);
    for (unsigned int p = 0; p < points.size(); ++p)
      {
        AssertThrow(owner[p] < n_ranks,
                    ExcMessage("ToolingModel::probe(): point (" + std::to_string(points[p][0]) +
                               ", " + std::to_string(points[p][1]) + ") m is not in the " +
                               body_name(body)));
        if (owner[p] != rank)
          std::fill_n(values.begin() + p * n_fields, n_fields, 0.0);
      }
    sum_in_place(values, mpi_communicator_);

    std::vector<FieldSample> samples(points.size());
    for (unsigned int p = 0; p < points.size(); ++p)
      {
        const double *v = &values[p * n_fields];
        samples[p]      = {v[0], v[1], v[2], v[3], v[4], v[5], v[6]};
      }
    return samples;
  }

  // ---------------------------------------------------------------------- run
  ToolingResponse ToolingModel::run(const ToolingLoads &loads, const std::string &output_file)
  {
    const ToolingResponse response = solve_step(loads);
    if (!output_file.empty())
      output_results(output_file, 0.0);
    return response;
  }

  void ToolingModel::print_timing_summary() const
  {
    timer_.print_wall_time_statistics(mpi_communicator_);
  }
} // namespace hotpress::fem
