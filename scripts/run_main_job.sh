#!/usr/bin/env bash
# The main job: installs the dependencies, builds, and runs the reference
# hot-pressing process (process I: NiAl, 1751 particles, the deal.II graphite
# die and punches coupled every 30 s) with ParaView output and plots.
# Results: results/process_I_coupled/ (printed at the end).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
scripts/install_dependencies.sh
scripts/build.sh
out="${1:-results/process_I_coupled}"
"${BUILD_DIR:-build}/hotpress" run inputs/process_I_coupled.prm --output "$out" --force \
  --set "Output/vtk=true"
echo
echo "main job done. Results in $root/$out:"
echo "  history.csv   the curves (density, stresses, shrinkages, tooling) every 30 s"
echo "  summary.json  the key results, the model against the measured densities, timings"
echo "  plots/*.png   density/temperature/pressure, rate, shrinkage, stresses, travel, tooling"
echo "  vtk/run.pvd   open in ParaView: die, punches and particles at matching times"
