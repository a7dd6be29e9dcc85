// Benchmark (not a test: no timing assertions in tests). Cost of the tooling per coupling step on the default mesh, for both
// solvers: the first step (assembly + factorization / AMG setup + solve) and
// repeated steps where only the loads change (band height, stresses and the
// temperature, hence E, change every step; nu does not).
#include "fem/tooling_model.h"
#include "tooling_test_support.h"

#include <deal.II/base/mpi.h>

#include <chrono>
#include <cstdio>

using namespace hotpress::fem;

namespace
{
  double seconds_since(const std::chrono::steady_clock::time_point t0)
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  struct Timing
  {
    unsigned int n_dofs, n_cells;
    double       setup_ms, first_ms, repeated_ms, mean_iterations;
  };

  Timing time_steps(const SolverMethod method, const unsigned int n_steps,
                    const bool print_sections)
  {
    ToolingParameters p;
    p.solver.method = method;
    auto         t0 = std::chrono::steady_clock::now();
    ToolingModel model(p, MPI_COMM_WORLD);
    Timing       t{model.n_dofs(), model.n_cells(), 1e3 * seconds_since(t0), 0, 0, 0};

    ToolingLoads l;
    l.temperature_K        = 293.15;
    l.radial_stress_Pa     = 10e6;
    l.wall_shear_stress_Pa = 1e6;
    l.axial_stress_Pa      = 30e6;
    l.compact_height_m     = 5e-3;
    t0                     = std::chrono::steady_clock::now();
    const auto first       = model.solve_step(l);
    t.first_ms             = 1e3 * seconds_since(t0);
    if (!first.matrix_rebuilt)
      std::printf("[timing] warning: the first step did not build the matrix\n");

    unsigned long iterations = 0;
    t0                       = std::chrono::steady_clock::now();
    for (unsigned int k = 1; k <= n_steps; ++k)
      {
        l.temperature_K += 4.0;             // heating: E(T) changes
        l.compact_height_m *= (1.0 - 2e-4); // densification: the band moves
        l.radial_stress_Pa += 1e4;
        const auto r = model.solve_step(l);
        if (r.matrix_rebuilt)
          std::printf("[timing] warning: a repeated step rebuilt the matrix\n");
        iterations += r.linear_iterations;
      }
    t.repeated_ms     = 1e3 * seconds_since(t0) / n_steps;
    t.mean_iterations = static_cast<double>(iterations) / n_steps;
    if (print_sections)
      model.print_timing_summary();
    return t;
  }
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const Timing d = time_steps(SolverMethod::direct, 200, true);
  const Timing c = time_steps(SolverMethod::cg_amg, 20, false);
  std::printf("[timing] default mesh: %u cells, %u dofs\n", d.n_cells, d.n_dofs);
  std::printf("[timing] direct : setup %.1f ms, first step %.1f ms, repeated step %.3f ms\n",
              d.setup_ms, d.first_ms, d.repeated_ms);
  std::printf("[timing] cg-amg : setup %.1f ms, first step %.1f ms, repeated step %.3f ms "
              "(%.1f CG iterations)\n",
              c.setup_ms, c.first_ms, c.repeated_ms, c.mean_iterations);
  return 0;
}
