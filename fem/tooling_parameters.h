#pragma once
// The "Tooling" subsection of a scene file: geometry of die and punches,
// graphite, mesh, linear solver. One struct per subsection, each with a
// declare()/parse() pair (ARCHITECTURE.md 6). Scene files use process-engineer
// units (mm, GPa, degC), named in the entries; the structs hold SI values.
//
//   subsection Tooling
//     subsection Geometry
//       set bore diameter [mm]       = 20
//       set die outer diameter [mm]  = 50
//       set die height [mm]          = 40
//       set punch length [mm]        = 30
//       set compact height [mm]      = 5
//     end
//     subsection Graphite            (see graphite_properties.h)
//     subsection Mesh
//       set polynomial degree        = 2
//       set cells per mm             = 1
//     end
//     subsection Solver
//       set method                   = direct
//       set relative tolerance       = 1e-10
//       set refactorization tolerance for nu = 1e-6
//     end
//   end
//
// declare() and parse() work on a ParameterHandler at its top level: they
// enter "Tooling" (and the subsections) themselves. parse() checks the
// entries against each other and throws std::invalid_argument with a message
// that names the entry ("Tooling/Geometry/die outer diameter [mm]"), its value
// and what is allowed.

#include <deal.II/base/parameter_handler.h>

#include "params/parameters.h"
#include "fem/graphite_properties.h"

namespace hotpress::fem
{
  /// How the tooling's linear system is solved.
  enum class SolverMethod
  {
    direct, ///< Trilinos Amesos KLU: factorize once per Poisson's ratio, back-substitute per
            ///< step
    cg_amg  ///< CG preconditioned by Trilinos ML AMG (built once per Poisson's ratio)
  };

  /// The choice list behind "Tooling/Solver/method" (pattern, help and parsing).
  const parameters::Choices<SolverMethod> &solver_method_choices();

  struct ToolingParameters
  {
    /// Die and punch dimensions (SI). Layout, z along the press axis, r radial:
    ///   die          r in [R_bore, R_out],  z in [0, H_die]
    ///   compact      r in [0, R_bore],      z in [z_b, z_b + H_real(t)],
    ///                z_b = H_die/2 - H_real0/2 (centred in the die initially)
    ///   lower punch  r in [0, R_bore],      z in [z_b - L_p, z_b]
    ///   upper punch  r in [0, R_bore],      z in [z_b + H_real0, z_b + H_real0 + L_p]
    struct Geometry
    {
      double bore_radius      = 10e-3; ///< R_bore [m] (punch radius = bore radius)
      double die_outer_radius = 25e-3; ///< R_out [m]
      double die_height       = 40e-3; ///< H_die [m]
      double punch_length     = 30e-3; ///< L_p [m]
      double compact_height   = 5e-3;  ///< H_real0 [m], initial real compact height

      /// z_b [m]: the compact's bottom, i.e. the lower punch face.
      double compact_bottom() const { return 0.5 * (die_height - compact_height); }
      /// z of the upper punch face [m] (fixed: the model is linear, reference configuration).
      double upper_punch_face() const { return compact_bottom() + compact_height; }
      double lower_punch_bottom() const { return compact_bottom() - punch_length; }
      double upper_punch_top() const { return upper_punch_face() + punch_length; }

      static void declare(dealii::ParameterHandler &prm);
      void        parse(const dealii::ParameterHandler &prm);
    };

    /// Each body (die, punches) is a rectangle in (r, z) divided into
    /// n_r x n_z equal cells, n = ceil(length [mm] * cells per mm), at least 1.
    /// No adaptive refinement: the coarse cells are the cells.
    struct Mesh
    {
      unsigned int polynomial_degree = 2;   ///< degree of FE_Q in each displacement component
      double       cells_per_mm      = 1.0; ///< target cell density [1/mm]

      static void declare(dealii::ParameterHandler &prm);
      void        parse(const dealii::ParameterHandler &prm);
    };

    struct Solver
    {
      SolverMethod method             = SolverMethod::direct;
      double       relative_tolerance = 1e-10; ///< CG: ||r|| <= tol ||b||
      /// The stiffness matrix (and factorization/AMG) is rebuilt when
      /// |nu(T) - nu_matrix| > tol * nu_matrix; E only rescales.
      double nu_refactorization_tolerance = 1e-6;

      static void declare(dealii::ParameterHandler &prm);
      void        parse(const dealii::ParameterHandler &prm);
    };

    Geometry           geometry;
    GraphiteProperties graphite;
    Mesh               mesh;
    Solver             solver;

    /// Declares all of "Tooling" (prm at top level).
    static void declare(dealii::ParameterHandler &prm);
    /// Reads all of "Tooling" from a top-level prm and checks it.
    void parse(const dealii::ParameterHandler &prm);
  };
} // namespace hotpress::fem
