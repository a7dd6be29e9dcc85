#!/usr/bin/env bash
# The whole test suite: installs the dependencies, builds (Release), and runs
# every test with CTest. Exit code 0 only if all tests pass.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
scripts/install_dependencies.sh
scripts/build.sh
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
ctest --test-dir "${BUILD_DIR:-build}" --output-on-failure --timeout 1200 -j "$(nproc)"
