#pragma once
// Thermo-elastic properties of the graphite of die and punches (isostatic
// grade), as piecewise-linear tables of temperature. The defaults are the
// ranges of docs/model.md section 9: E about 10-11 GPa stiffening slightly with
// temperature, nu about 0.2-0.33, a mean (secant) coefficient of thermal
// expansion rising from 1.2e-6 1/K at 20 degC to 4.7e-6 1/K at 1400 degC,
// density 1750-1850 kg/m^3.
//
// Units: scene files give temperatures in degC, E in GPa; everything held
// here is SI (temperatures in K, E in Pa).
//
// The CTE is the MEAN (secant) coefficient from the reference temperature:
// the free thermal strain at T is alpha_mean(T) * (T - T_ref), not an
// integral of an instantaneous coefficient. A state therefore never
// compounds thermal strain from step to step (ARCHITECTURE.md pitfalls).

#include <deal.II/base/parameter_handler.h>

#include "common/piecewise_linear.h"

namespace hotpress::fem
{
  struct GraphiteProperties
  {
    /// Default tables, in the scene-file units (x = temperature [degC]).
    /// Source: docs/model.md section 9 (isostatic graphite).
    static constexpr const char *default_youngs_modulus_GPa = "20:10.5, 1400:11.5";
    static constexpr const char *default_poissons_ratio     = "20:0.25";
    static constexpr const char *default_mean_thermal_expansion_per_K =
        "20:1.2e-6, 1400:4.7e-6";
    static constexpr double default_reference_temperature_C = 20.0;
    static constexpr double default_density_kg_per_m3       = 1800.0;

    /// The defaults above, converted to SI.
    GraphiteProperties();

    /// E(T): T [K] -> Young's modulus [Pa].
    PiecewiseLinear youngs_modulus;
    /// nu(T): T [K] -> Poisson's ratio [-].
    PiecewiseLinear poissons_ratio;
    /// alpha_mean(T): T [K] -> mean (secant, from T_ref) CTE [1/K].
    PiecewiseLinear mean_thermal_expansion;
    /// T_ref [K]: the temperature at which the tooling is stress-free and has
    /// its nominal dimensions.
    double reference_temperature;
    /// rho [kg/m^3]: reported only (the model is quasi-static).
    double density;

    double E(const double T_K) const { return youngs_modulus(T_K); }
    double nu(const double T_K) const { return poissons_ratio(T_K); }
    double alpha_mean(const double T_K) const { return mean_thermal_expansion(T_K); }

    /// Declares subsection "Tooling/Graphite" (prm at top level: this enters
    /// "Tooling" and "Graphite" itself and leaves them again).
    static void declare(dealii::ParameterHandler &prm);
    /// Reads "Tooling/Graphite" from a top-level prm; throws
    /// std::invalid_argument naming the entry.
    void parse(const dealii::ParameterHandler &prm);
  };

  /// Free (unconstrained) thermal strain of graphite at T [K]:
  /// eps_th = alpha_mean(T) * (T - T_ref). Used by the FEM body load and by the
  /// rigid-die mode of the coupling (die bore radius R(T) = R_0 (1 + eps_th)).
  double free_thermal_strain(const GraphiteProperties &graphite, double T_K);
} // namespace hotpress::fem
