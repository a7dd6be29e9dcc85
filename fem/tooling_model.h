#pragma once
// ToolingModel: linear thermo-elastic, axisymmetric (r, z) finite-element
// model of a graphite die and two punches under the powder's stresses and a
// uniform temperature. deal.II, parallel::distributed::Triangulation<2>,
// Trilinos; the same result on any number of MPI processes (MPI must be
// initialized, e.g. by dealii::Utilities::MPI::MPI_InitFinalize).
//
// Geometry (see ToolingParameters::Geometry): die r in [R_bore, R_out],
// z in [0, H_die]; punches r in [0, R_bore], below and above the compact,
// whose bottom is z_b = H_die/2 - H_real0/2. The three bodies are separate
// (no shared vertices, no contact: sliding fit).
//
// Supports (a press):
//   lower punch, bottom end   u_z = 0      (lower ram)
//   upper punch, top end      u_z = 0      (upper ram; the press controls its
//                                           position, what matters here is the
//                                           deformation of the punch)
//   die, bottom face          u_z = 0      (die on its support), free radially
//   punches, axis r = 0       u_r = 0      (symmetry)
// With these, a uniform temperature gives free thermal expansion without
// stress in all three bodies.
//
// Loads and SIGN CONVENTIONS (interface quantities are compression positive,
// like the powder model; stresses in the graphite are tension positive):
//   radial_stress_Pa      sigma_r > 0 pushes the bore outwards: traction
//                         t = +sigma_r e_r on r = R_bore, z in [z_b, z_b + H_real]
//   wall_shear_stress_Pa  tau_w > 0 pulls the die DOWN: t_z = -tau_w on that band
//                         (powder sliding down the wall under the upper punch)
//   axial_stress_Pa       sigma_z > 0 pushes the upper punch up (t = +sigma_z e_z
//                         on its face) and the lower punch down (t = -sigma_z e_z)
//   temperature_K         uniform T; free strain alpha_mean(T)(T - T_ref)
//   compact_height_m      H_real(t): the band height. The model is linear and
//                         in the reference configuration: the punches stay
//                         where they were built, the band is [z_b, z_b + H_real].
// The band edges need not be mesh lines: the traction is integrated over
// the exact intersection of each bore face with the band, so the applied
// force is sigma_r 2 pi R_bore H_real to round-off on any mesh.
//
// Efficiency: with a uniform temperature K(E, nu) = E K(1, nu). The model
// keeps K(1, nu) and its factorization (or AMG) and solves
//     K(1, nu) u = f / E,   f = sigma_r b_r - tau_w b_z + sigma_z (p_up - p_low)
//                                + E eps_th / (1 - 2 nu) g_th,
// with the unit load vectors b_r, b_z (band, rebuilt only when the band
// moves, from the few bore faces it touches), p_up, p_low (punch faces) and
// g_th (thermal) cached. The matrix is reassembled and refactorized only when
// nu(T) moves by more than the refactorization tolerance; otherwise the nu
// of the matrix is used consistently (loads, stresses).

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/point.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/timer.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include "fem/tooling_linear_solver.h"
#include "fem/tooling_mesh.h"
#include "fem/tooling_parameters.h"

#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace hotpress::fem
{
  /// What the coupling gives the tooling each coupling step (SI).
  struct ToolingLoads
  {
    double temperature_K    = 293.15; ///< uniform temperature of the tooling
    double radial_stress_Pa = 0.0;    ///< powder on the bore, compressive positive
    double wall_shear_stress_Pa =
        0.0; ///< powder friction on the bore, positive pulls die down (-z)
    double axial_stress_Pa  = 0.0;  ///< powder on both punch faces, compressive positive
    double compact_height_m = 5e-3; ///< current real compact height H_real(t) (band height)
  };

  /// What the tooling gives back (SI).
  struct ToolingResponse
  {
    /// Mean u_r over the band at r = R_bore: (integral of u_r over the band) / H_real.
    double bore_radial_displacement_m = 0.0;
    /// bore_radial_displacement_m / R_bore: scales the DEM die radius.
    double bore_radial_strain = 0.0;
    /// Change of the upper punch's length, mean u_z(top end) - mean u_z(face)
    /// (means over the end faces, area weighted): negative when compressed.
    double upper_punch_length_change_m = 0.0;
    /// Likewise, mean u_z(face) - mean u_z(bottom end): longer = positive.
    double lower_punch_length_change_m = 0.0;
    /// Closure of the stack ram-punch-compact-punch-ram, what a press
    /// dilatometer reads: (H_real0 - H_real) - dL_upper - dL_lower; positive
    /// when the stack shortens.
    double ram_travel_m = 0.0;
    /// Extremes over the quadrature points of all three bodies (MPI-reduced);
    /// stresses tension positive. von Mises, hoop: signed maximum/minimum;
    /// radial, axial: largest magnitude |sigma_rr|, |sigma_zz|.
    double max_von_mises_Pa     = 0.0;
    double max_hoop_stress_Pa   = 0.0;
    double min_hoop_stress_Pa   = 0.0;
    double max_radial_stress_Pa = 0.0;
    double max_axial_stress_Pa  = 0.0;
    /// Integral of the applied radial traction over the band
    /// (= sigma_r 2 pi R_bore H_real), for the coupling's balance test.
    double interface_radial_force_N = 0.0;
    /// Integral of the applied shear traction over the band (= tau_w 2 pi R_bore
    /// H_real, same sign convention as tau_w: positive pulls the die down).
    double interface_shear_force_N = 0.0;
    /// Integral of sigma_z over one punch face (= sigma_z pi R_bore^2).
    double punch_axial_force_N = 0.0;
    /// Linear solver iterations of this step; 0 for the direct solver.
    unsigned int linear_iterations = 0;
    /// Whether this step reassembled the matrix and refactorized it.
    bool matrix_rebuilt = false;
  };

  /// Displacement and stress at a point of one body (tension positive).
  struct FieldSample
  {
    double u_r = 0, u_z = 0;
    double radial = 0, axial = 0, hoop = 0, shear = 0, von_mises = 0;
  };

  class ToolingModel
  {
  public:
    /// Builds the mesh and the degrees of freedom (setup_system()); the matrix
    /// is assembled and factorized by the first solve_step().
    ToolingModel(const ToolingParameters &parameters, MPI_Comm mpi_communicator);
    ~ToolingModel();

    /// One coupling step: reuses the factorization when nu(T) has not moved,
    /// rebuilds the band loads only when H_real changed.
    ToolingResponse solve_step(const ToolingLoads &loads);

    /// As solve_step(), but the bore stresses act on z in [band_bottom_m,
    /// band_top_m] (within the die) instead of [z_b, z_b + H_real]; the ram
    /// travel still uses loads.compact_height_m. For verification (e.g. a die
    /// loaded over its full height).
    ToolingResponse solve_step_on_band(const ToolingLoads &loads, double band_bottom_m,
                                       double band_top_m);

    /// Tutorial-style driver: solve one load case, and write
    /// output_file_without_extension.vtu unless the name is empty.
    ToolingResponse run(const ToolingLoads &loads,
                        const std::string  &output_file_without_extension = "");

    /// Writes the deformed tooling (true displacement: warp further in
    /// ParaView with the "displacement" field) of the last solve as ONE .vtu
    /// file, written collectively by all processes (MPI I/O). Fields:
    /// displacement [m], von_mises_stress, radial_stress, axial_stress,
    /// hoop_stress, shear_stress [Pa, tension positive], temperature [K],
    /// material_id (0 die, 1 lower punch, 2 upper punch). @p time_s is stored
    /// in the file (VTK TimeValue). Returns the file name and records
    /// (time, name) in written_files() for a ParaView time series.
    std::string output_results(const std::string &filename_without_extension,
                               double             time_s) const;

    /// (time_s, file name) of every output_results() call, in order.
    const std::vector<std::pair<double, std::string>> &written_files() const
    {
      return written_files_;
    }

    /// Displacement and stresses of the last solve at points [m] of @p body
    /// (a point on the boundary of two bodies belongs to the one asked for).
    /// Collective; throws if a point is not in the body.
    std::vector<FieldSample> probe(const std::vector<dealii::Point<2>> &points,
                                   Body                                 body) const;

    const ToolingParameters &parameters() const { return parameters_; }
    unsigned int             n_dofs() const;
    unsigned int             n_cells() const;

    /// Read-only access for verification and output.
    const dealii::DoFHandler<2>                 &dof_handler() const { return dof_handler_; }
    const dealii::TrilinosWrappers::MPI::Vector &solution() const { return ghosted_solution_; }

    /// Wall-time summary of setup, assembly, factorization, solves, response.
    void print_timing_summary() const;

  private:
    // setup_system() in its steps (tooling_model_setup.cc), in this order
    void            setup_system();
    void            setup_dofs();
    void            setup_constraints();
    void            setup_matrix_and_vectors();
    void            setup_stress_tables();
    void            assemble_geometry_loads();
    // each step (tooling_model.cc)
    void            assemble_system(double nu);
    void            assemble_band_loads(double band_bottom, double band_top);
    unsigned int    solve();
    ToolingResponse evaluate_response(const ToolingLoads &loads) const;

    // Material state of the current solve (uniform temperature).
    struct MaterialState
    {
      double temperature_K = 0, E = 0, nu = 0, thermal_strain = 0;
    };

    // A bore face of a locally owned die cell: [z0, z1] at r = R_bore.
    struct BoreFace
    {
      dealii::DoFHandler<2>::active_cell_iterator cell;
      double                                      z0, z1;
    };

    MPI_Comm                                        mpi_communicator_;
    ToolingParameters                               parameters_;
    dealii::ConditionalOStream                      pcout_;
    mutable dealii::TimerOutput                     timer_;
    dealii::parallel::distributed::Triangulation<2> triangulation_;
    dealii::FESystem<2>                             fe_;
    dealii::DoFHandler<2>                           dof_handler_;
    dealii::MappingQ1<2>                            mapping_;
    dealii::QGauss<2>                               quadrature_;
    dealii::QGauss<1>                               face_quadrature_;

    dealii::IndexSet                  locally_owned_dofs_, locally_relevant_dofs_;
    dealii::AffineConstraints<double> constraints_;
    std::vector<std::vector<bool>>    constant_modes_;
    std::vector<std::size_t>          constrained_local_positions_; // in the owned arrays

    dealii::TrilinosWrappers::SparseMatrix unit_stiffness_; // K(E = 1, nu_matrix)
    std::unique_ptr<ToolingLinearSolver>   linear_solver_;
    bool                                   matrix_ready_ = false;
    double                                 nu_matrix_    = 0.0;

    // Unit load vectors (owned, no constraints applied); see the header comment.
    dealii::TrilinosWrappers::MPI::Vector
        thermal_unit_; // g_th: integral of div-like B^T m 2 pi r
    dealii::TrilinosWrappers::MPI::Vector
        band_radial_unit_; // b_r: integral over band of phi_r 2 pi R
    dealii::TrilinosWrappers::MPI::Vector
        band_axial_unit_; // b_z: integral over band of phi_z 2 pi R
    dealii::TrilinosWrappers::MPI::Vector upper_face_unit_,
        lower_face_unit_; // integral phi_z 2 pi r
    dealii::TrilinosWrappers::MPI::Vector upper_end_unit_, lower_end_unit_; //   over the face
    double band_bottom_ = 0, band_top_ = -1; // band of the b_r, b_z in store (none yet)
    double band_area_       = 0;             // quadrature sum of 2 pi R dz over the band
    double punch_face_area_ = 0;             // quadrature sum of 2 pi r dr over one face

    dealii::TrilinosWrappers::MPI::Vector system_rhs_; // f / E with constraints zeroed
    dealii::TrilinosWrappers::MPI::Vector owned_solution_;
    dealii::TrilinosWrappers::MPI::Vector ghosted_solution_;

    std::vector<BoreFace> bore_faces_;

    // Per-step stress evaluation without FEValues: for each locally owned
    // cell, the local indices of its dofs in ghosted_solution_, and per
    // quadrature point and scalar shape function (dphi/dr, dphi/dz, phi/r).
    unsigned int                             dofs_per_cell_ = 0, n_q_points_ = 0, n_base_ = 0;
    std::vector<std::array<unsigned int, 2>> base_to_dof_; // [k] -> local dof of (u_r, u_z)
    std::vector<int>                         cell_local_index_; // n_cells x dofs_per_cell
    std::vector<double>                      cell_shape_;       // n_cells x n_q x n_base x 3

    MaterialState                                       state_;
    bool                                                solved_ = false;
    mutable std::vector<std::pair<double, std::string>> written_files_;
  };
} // namespace hotpress::fem
