#!/usr/bin/env bash
# Builds shearbox with AddressSanitizer and UndefinedBehaviorSanitizer (-DSHEARBOX_SANITIZE=ON)
# in build-sanitize/ and runs the unit tests under them; a sanitizer report fails the test.
#   bash scripts/sanitize.sh [CTEST_REGEX]     (default: every unit test)
# The tests run the tiny scene; under the sanitizers they take several times as long.
set -euo pipefail
cd "$(dirname "$0")/.."
build=build-sanitize
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSHEARBOX_SANITIZE=ON >/dev/null
cmake --build "$build" -j 2 --target shearbox shearbox_tests
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
checks=abort_on_error=1:strict_string_checks=1
# OpenMPI leaves its own allocations (in plugins it has unloaded, so LeakSanitizer cannot name
# them) at MPI_Finalize: the test under mpirun runs with every check but the leak check.
mpi_test=TwoMpiRanks
ASAN_OPTIONS=detect_leaks=1:$checks ctest --test-dir "$build" -L unit --output-on-failure -j 2 -E "$mpi_test" ${1:+-R "$1"}
if [[ -z "${1:-}" ]]; then
  ASAN_OPTIONS=detect_leaks=0:$checks ctest --test-dir "$build" -L unit --output-on-failure -R "$mpi_test" --no-tests=ignore
fi
