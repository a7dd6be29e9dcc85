#!/usr/bin/env bash
# The main job: installs the dependencies, builds, and runs the reference
# hot-pressing process (process I: NiAl, 1751 particles, the deal.II graphite
# die and punches coupled every 30 s) with ParaView output, plots and the
# standard picture of its last instant.
# Results: results/process_I_coupled/ (printed at the end).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
scripts/install_dependencies.sh
scripts/build.sh
out="${1:-results/process_I_coupled}"
hotpress="${BUILD_DIR:-build}/hotpress"
"$hotpress" run inputs/process_I_coupled.prm --output "$out" --force \
  --set "Output/vtk=true"
# the run draws it at its end where it can; otherwise here (offscreen, xvfb-run without a display)
[ -f "$out/snapshot.png" ] || "$hotpress" snapshot "$out"
echo
case "$out" in /*) where="$out" ;; *) where="$root/$out" ;; esac
echo "main job done. Results in $where:"
echo "  history.csv   the curves (density, stresses, shrinkages, tooling) every 30 s"
echo "  summary.json  the key results, the model against the measured densities, timings"
echo "  plots/*.png   density/temperature/pressure, rate, shrinkage, stresses, travel, tooling"
echo "  snapshot.png  die and punches (hoop stress) and the particles (neck ratio) at the end"
echo "                ('$hotpress snapshot $out --time MIN' for another instant)"
echo "  vtk/run.pvd   open in ParaView: die, punches and particles at matching times"
