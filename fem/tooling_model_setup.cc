// Building a ToolingModel: the mesh, then setup_system() in its steps (as in
// deal.II step-8/step-18): degrees of freedom, supports (constraints),
// sparsity and storage, and everything that depends on the geometry only
// (the shape tables of the per-step stress evaluation, the thermal and
// punch-face unit load vectors, the bore faces). Assembly, solve and the
// interface quantities are in tooling_model.cc.

#include "fem/tooling_model.h"

#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/component_mask.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/vector_tools.h>

#include "fem/tooling_model_detail.h"

#include <algorithm>
#include <cmath>

namespace hotpress::fem
{
  using namespace dealii;
  using detail::r_component;
  using detail::two_pi;
  using detail::z_component;

  ToolingModel::ToolingModel(const ToolingParameters &parameters, MPI_Comm mpi_communicator)
    : mpi_communicator_(mpi_communicator), parameters_(parameters),
      pcout_(std::cout, Utilities::MPI::this_mpi_process(mpi_communicator) == 0),
      timer_(mpi_communicator, pcout_, TimerOutput::never, TimerOutput::wall_times),
      triangulation_(mpi_communicator), fe_(FE_Q<2>(parameters.mesh.polynomial_degree), 2),
      dof_handler_(triangulation_), quadrature_(parameters.mesh.polynomial_degree + 1),
      face_quadrature_(parameters.mesh.polynomial_degree + 1),
      linear_solver_(std::make_unique<ToolingLinearSolver>(
          parameters.solver.method, parameters.solver.relative_tolerance))
  {
    TimerOutput::Scope t(timer_, "setup");
    create_tooling_mesh(parameters_.geometry, parameters_.mesh, triangulation_);
    setup_system();
  }

  ToolingModel::~ToolingModel() = default;

  unsigned int ToolingModel::n_dofs() const { return dof_handler_.n_dofs(); }

  unsigned int ToolingModel::n_cells() const { return triangulation_.n_global_active_cells(); }

  // ------------------------------------------------------------- setup_system
  void ToolingModel::setup_system()
  {
    setup_dofs();               // distribute the dofs; owned and relevant index sets
    setup_constraints();        // the supports of the press
    setup_matrix_and_vectors(); // sparsity, K(1, nu) storage, the vectors, AMG constant modes
    setup_stress_tables();      // shape tables of the per-step stress evaluation
    assemble_geometry_loads();  // thermal and punch-face unit vectors, the bore faces
  }

  // --------------------------------------------------------------- setup_dofs
  void ToolingModel::setup_dofs()
  {
    dof_handler_.distribute_dofs(fe_);
    locally_owned_dofs_ = dof_handler_.locally_owned_dofs();
    DoFTools::extract_locally_relevant_dofs(dof_handler_, locally_relevant_dofs_);
  }

  // -------------------------------------------------------- setup_constraints
  // Supports: u_r = 0 on the axis; u_z = 0 at both rams and under the die.
  void ToolingModel::setup_constraints()
  {
    const FEValuesExtractors::Scalar u_r(r_component), u_z(z_component);
    constraints_.clear();
    constraints_.reinit(locally_relevant_dofs_);
    DoFTools::make_hanging_node_constraints(dof_handler_, constraints_);
    VectorTools::interpolate_boundary_values(dof_handler_, boundary_id::axis,
                                             Functions::ZeroFunction<2>(2), constraints_,
                                             fe_.component_mask(u_r));
    for (const auto id :
         {boundary_id::lower_ram, boundary_id::upper_ram, boundary_id::die_support})
      VectorTools::interpolate_boundary_values(dof_handler_, id, Functions::ZeroFunction<2>(2),
                                               constraints_, fe_.component_mask(u_z));
    constraints_.close();

    // The supports are homogeneous Dirichlet conditions without coupling
    // (no hanging nodes on these meshes): a constrained dof is simply zero.
    // The per-step solve zeroes them in the right-hand side and the solution
    // without a collective, at these positions of the owned arrays.
    constrained_local_positions_.clear();
    for (const auto dof : locally_owned_dofs_)
      if (constraints_.is_constrained(dof))
        {
          AssertThrow(
              constraints_.is_inhomogeneously_constrained(dof) == false &&
                  constraints_.get_constraint_entries(dof)->empty(),
              ExcMessage("The tooling supports must be homogeneous Dirichlet conditions."));
          constrained_local_positions_.push_back(locally_owned_dofs_.index_within_set(dof));
        }
  }

  // ------------------------------------------------- setup_matrix_and_vectors
  void ToolingModel::setup_matrix_and_vectors()
  {
    DynamicSparsityPattern dsp(locally_relevant_dofs_);
    DoFTools::make_sparsity_pattern(dof_handler_, dsp, constraints_, false);
    SparsityTools::distribute_sparsity_pattern(dsp, locally_owned_dofs_, mpi_communicator_,
                                               locally_relevant_dofs_);
    unit_stiffness_.reinit(locally_owned_dofs_, locally_owned_dofs_, dsp, mpi_communicator_);
    matrix_ready_ = false;

    for (auto *v : {&thermal_unit_, &band_radial_unit_, &band_axial_unit_, &upper_face_unit_,
                    &lower_face_unit_, &upper_end_unit_, &lower_end_unit_, &system_rhs_,
                    &owned_solution_})
      v->reinit(locally_owned_dofs_, mpi_communicator_);
    ghosted_solution_.reinit(locally_owned_dofs_, locally_relevant_dofs_, mpi_communicator_);
    band_top_ = band_bottom_ - 1.0; // no band assembled yet

    DoFTools::extract_constant_modes(dof_handler_, ComponentMask(2, true), constant_modes_);
  }

  // ------------------------------------------------------ setup_stress_tables
  // Per-step stress evaluation without FEValues: for each locally owned cell,
  // the local indices of its dofs in ghosted_solution_, and per quadrature
  // point and scalar base function (dphi/dr, dphi/dz, phi/r).
  void ToolingModel::setup_stress_tables()
  {
    // Local dof of (component, scalar base function).
    dofs_per_cell_ = fe_.n_dofs_per_cell();
    n_q_points_    = quadrature_.size();
    n_base_        = fe_.base_element(0).n_dofs_per_cell();
    base_to_dof_.assign(n_base_, {{0u, 0u}});
    for (unsigned int i = 0; i < dofs_per_cell_; ++i)
      {
        const auto ck                     = fe_.system_to_component_index(i);
        base_to_dof_[ck.second][ck.first] = i;
      }

    // (the flags of the other FEValues of the model: the same mapping data, bit for bit)
    FEValues<2> fe_values(mapping_, fe_, quadrature_,
                          update_values | update_gradients | update_quadrature_points |
                              update_JxW_values);
    const Epetra_BlockMap               &ghost_map = ghosted_solution_.trilinos_vector().Map();
    std::vector<types::global_dof_index> dof_indices(dofs_per_cell_);
    cell_local_index_.clear();
    cell_shape_.clear();
    for (const auto &cell : dof_handler_.active_cell_iterators())
      {
        if (!cell->is_locally_owned())
          continue;
        fe_values.reinit(cell);
        cell->get_dof_indices(dof_indices);
        for (unsigned int i = 0; i < dofs_per_cell_; ++i)
          {
            const int lid =
                ghost_map.LID(static_cast<TrilinosWrappers::types::int_type>(dof_indices[i]));
            AssertThrow(lid >= 0, ExcInternalError());
            cell_local_index_.push_back(lid);
          }
        for (unsigned int q = 0; q < n_q_points_; ++q)
          {
            const double r = fe_values.quadrature_point(q)[0];
            for (unsigned int k = 0; k < n_base_; ++k)
              {
                const unsigned int i    = base_to_dof_[k][r_component];
                const auto         grad = fe_values.shape_grad(i, q);
                cell_shape_.push_back(grad[0]);
                cell_shape_.push_back(grad[1]);
                cell_shape_.push_back(fe_values.shape_value(i, q) / r);
              }
          }
      }
  }

  // -------------------------------------------------- assemble_geometry_loads
  // The unit load vectors that depend on the geometry only (the band vectors
  // b_r, b_z follow the compact: assemble_band_loads), and the bore faces the
  // band is integrated over.
  void ToolingModel::assemble_geometry_loads()
  {
    FEValues<2>     fe_values(mapping_, fe_, quadrature_,
                              update_values | update_gradients | update_quadrature_points |
                                  update_JxW_values);
    FEFaceValues<2> fe_face_values(mapping_, fe_, face_quadrature_,
                                   update_values | update_quadrature_points |
                                       update_JxW_values);

    std::vector<types::global_dof_index> dof_indices(dofs_per_cell_);
    Vector<double> cell_thermal(dofs_per_cell_), cell_face(dofs_per_cell_);
    double         face_area_local = 0;
    bore_faces_.clear();

    for (const auto &cell : dof_handler_.active_cell_iterators())
      {
        if (!cell->is_locally_owned())
          continue;
        fe_values.reinit(cell);
        cell->get_dof_indices(dof_indices);

        // Thermal unit vector: f_th = int B_i^T D (eps_th m) 2 pi r dA with
        // m = (1, 1, 1, 0) and D m = E/(1 - 2 nu) m, so f_th = E eps_th/(1 - 2 nu) g_th,
        // g_th_i = int (eps_rr + eps_zz + eps_tt)(phi_i) 2 pi r dA   (geometry only).
        cell_thermal = 0;
        for (unsigned int q = 0; q < n_q_points_; ++q)
          {
            const double r = fe_values.quadrature_point(q)[0];
            const double w = two_pi * r * fe_values.JxW(q); // axisymmetric volume element
            for (unsigned int i = 0; i < dofs_per_cell_; ++i)
              {
                const unsigned int c    = fe_.system_to_component_index(i).first;
                const double       phi  = fe_values.shape_value(i, q);
                const auto         grad = fe_values.shape_grad(i, q);
                // trace of the strain of phi_i: u_r,r + u_r/r  or  u_z,z
                cell_thermal(i) += (c == r_component ? grad[0] + phi / r : grad[1]) * w;
              }
          }
        thermal_unit_.add(dof_indices, cell_thermal);

        for (const unsigned int f : cell->face_indices())
          {
            if (!cell->face(f)->at_boundary())
              continue;
            const auto id = cell->face(f)->boundary_id();
            if (id == boundary_id::bore)
              {
                const double za = cell->face(f)->vertex(0)[1], zb = cell->face(f)->vertex(1)[1];
                Assert(std::abs(cell->face(f)->center()[0] - parameters_.geometry.bore_radius) <
                           1e-9 * parameters_.geometry.bore_radius,
                       ExcInternalError());
                bore_faces_.push_back({cell, std::min(za, zb), std::max(za, zb)});
                continue;
              }
            TrilinosWrappers::MPI::Vector *target =
                id == boundary_id::upper_punch_face   ? &upper_face_unit_
                : id == boundary_id::lower_punch_face ? &lower_face_unit_
                : id == boundary_id::upper_ram        ? &upper_end_unit_
                : id == boundary_id::lower_ram        ? &lower_end_unit_
                                                      : nullptr;
            if (target == nullptr)
              continue;
            // p_i = int_face phi_i^(z) 2 pi r dr: the axial load per unit stress,
            // and (divided by the face area) the mean-u_z functional.
            fe_face_values.reinit(cell, f);
            cell_face = 0;
            for (unsigned int q = 0; q < face_quadrature_.size(); ++q)
              {
                const double w =
                    two_pi * fe_face_values.quadrature_point(q)[0] * fe_face_values.JxW(q);
                for (unsigned int i = 0; i < dofs_per_cell_; ++i)
                  if (fe_.system_to_component_index(i).first == z_component)
                    cell_face(i) += fe_face_values.shape_value(i, q) * w;
                if (id == boundary_id::upper_punch_face)
                  face_area_local += w;
              }
            target->add(dof_indices, cell_face);
          }
      }
    for (auto *v : {&thermal_unit_, &upper_face_unit_, &lower_face_unit_, &upper_end_unit_,
                    &lower_end_unit_})
      v->compress(VectorOperation::add);
    punch_face_area_ = Utilities::MPI::sum(face_area_local, mpi_communicator_);
  }
} // namespace hotpress::fem
