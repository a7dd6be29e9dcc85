#pragma once
// Inside fem/: conventions shared by the translation units of ToolingModel
// (tooling_model.cc, tooling_model_setup.cc). Not part of the interface.

#include <deal.II/base/numbers.h>

namespace hotpress::fem::detail
{
  /// 2 pi: the axisymmetric volume element dV = 2 pi r dr dz.
  inline constexpr double two_pi = 2.0 * dealii::numbers::PI;

  inline constexpr unsigned int r_component = 0; ///< u_r: x component of the FESystem
  inline constexpr unsigned int z_component = 1; ///< u_z: y component
} // namespace hotpress::fem::detail
