#include "fem/graphite_properties.h"

#include "params/parameters.h"
#include "common/units.h"

#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace hotpress::fem
{
  namespace
  {
    namespace P = hotpress::parameters;

    // Ranges of the patterns: what a scene file may ask for.
    constexpr double min_temperature_C      = -units::zero_celsius_K; // absolute zero
    constexpr double max_temperature_C      = 3500.0; // graphite sublimates near 3600 degC
    constexpr double max_youngs_modulus_GPa = 1000.0;
    constexpr double min_youngs_modulus_GPa = 1e-3;
    constexpr double max_poissons_ratio     = 0.49; // below the incompressible limit 0.5
    constexpr double max_abs_cte_per_K      = 1e-4;
    constexpr double max_density_kg_per_m3  = 1e5;

    const std::string              section = "Tooling/Graphite/";
    const std::vector<std::string> path    = {"Tooling", "Graphite"};

    std::string number_text(const double v)
    {
      std::ostringstream o;
      o << v;
      return o.str();
    }

    /// degC:GPa -> K:Pa, degC:- -> K:-, degC:1/K -> K:1/K.
    PiecewiseLinear to_SI(const PiecewiseLinear &t_in_celsius, const double y_factor)
    {
      return t_in_celsius.transformed(1.0, units::zero_celsius_K, y_factor, 0.0);
    }
  } // namespace

  GraphiteProperties::GraphiteProperties()
    : youngs_modulus(
          to_SI(P::parse_table(default_youngs_modulus_GPa, "E(T)"), units::GPa(1.0))),
      poissons_ratio(to_SI(P::parse_table(default_poissons_ratio, "nu(T)"), 1.0)),
      mean_thermal_expansion(
          to_SI(P::parse_table(default_mean_thermal_expansion_per_K, "alpha_mean(T)"), 1.0)),
      reference_temperature(units::celsius_to_kelvin(default_reference_temperature_C)),
      density(default_density_kg_per_m3)
  {
  }

  void GraphiteProperties::declare(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Tooling");
    prm.enter_subsection("Graphite");
    prm.declare_entry("Young's modulus [GPa]", default_youngs_modulus_GPa,
                      P::Table("temperature [degC]", min_temperature_C, max_temperature_C,
                               "E [GPa]", min_youngs_modulus_GPa, max_youngs_modulus_GPa),
                      "Young's modulus E(T) of the graphite [GPa] as a piecewise-linear table "
                      "'T [degC]:E [GPa], ...', constant beyond its ends. Default: isostatic "
                      "graphite, docs/model.md section 9.");
    prm.declare_entry(
        "Poisson's ratio", default_poissons_ratio,
        P::Table("temperature [degC]", min_temperature_C, max_temperature_C, "nu [-]", 0.0,
                 max_poissons_ratio),
        "Poisson's ratio nu(T) of the graphite [-] as a table 'T [degC]:nu, ...'. "
        "Default: docs/model.md section 9.");
    prm.declare_entry(
        "mean thermal expansion [1/K]", default_mean_thermal_expansion_per_K,
        P::Table("temperature [degC]", min_temperature_C, max_temperature_C, "alpha_mean [1/K]",
                 -max_abs_cte_per_K, max_abs_cte_per_K),
        "Mean (secant) coefficient of thermal expansion alpha_mean(T) [1/K] from "
        "the reference temperature, as a table 'T [degC]:alpha, ...': the free "
        "thermal strain is alpha_mean(T) (T - T_ref). Default: docs/model.md section 9.");
    prm.declare_entry(
        "reference temperature [degC]", number_text(default_reference_temperature_C),
        P::in_range(min_temperature_C, max_temperature_C, "degC"),
        "Temperature T_ref [degC] at which the tooling is stress-free and has its "
        "nominal dimensions.");
    prm.declare_entry("density [kg/m^3]", number_text(default_density_kg_per_m3),
                      P::positive(max_density_kg_per_m3, "kg/m^3"),
                      "Density of the graphite [kg/m^3]; reported only (quasi-static model).");
    prm.leave_subsection();
    prm.leave_subsection();
  }

  void GraphiteProperties::parse(const dealii::ParameterHandler &prm)
  {
    // parse_table throws std::invalid_argument naming its 'what'.
    youngs_modulus = to_SI(P::parse_table(prm.get(path, "Young's modulus [GPa]"),
                                          section + "Young's modulus [GPa]"),
                           units::GPa(1.0));
    poissons_ratio = to_SI(
        P::parse_table(prm.get(path, "Poisson's ratio"), section + "Poisson's ratio"), 1.0);
    mean_thermal_expansion = to_SI(P::parse_table(prm.get(path, "mean thermal expansion [1/K]"),
                                                  section + "mean thermal expansion [1/K]"),
                                   1.0);
    reference_temperature =
        units::celsius_to_kelvin(prm.get_double(path, "reference temperature [degC]"));
    density = prm.get_double(path, "density [kg/m^3]");
  }

  double free_thermal_strain(const GraphiteProperties &graphite, const double T_K)
  {
    // eps_th = alpha_mean(T) (T - T_ref)   (secant CTE, docs/model.md section 9)
    return graphite.alpha_mean(T_K) * (T_K - graphite.reference_temperature);
  }
} // namespace hotpress::fem
