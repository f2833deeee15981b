#!/usr/bin/env bash
# Builds ascendo with its tests and its Python module (installing missing Debian and Python
# packages) and runs the ctest validation suite twice: the Release build in build-tests/, then a build with
# AddressSanitizer and UndefinedBehaviorSanitizer in build-asan/ (RelWithDebInfo, without
# the benchmarks and without the tests labelled `slow`). ASCENDO_SANITIZE=0 in the
# environment skips the second. ccache is used when it is installed. The Release build
# includes ascendo::mpi and its mpiexec tests when an MPI compiler wrapper and launcher are
# installed (scripts/install-deps.sh installs OpenMPI). Between the two, the Python package
# is installed with pip into a virtual environment and its pytest suite run
# (scripts/test-python-package.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/install-python-deps.sh
launcher=()
if command -v ccache >/dev/null 2>&1; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
mpi=()
if command -v mpicxx >/dev/null 2>&1 && command -v mpiexec >/dev/null 2>&1; then
  mpi=(-DASCENDO_WITH_MPI=ON)
fi
cmake -S . -B build-tests -G Ninja -DCMAKE_BUILD_TYPE=Release -DASCENDO_BUILD_TESTS=ON \
  -DASCENDO_BUILD_BENCHMARKS=ON -DASCENDO_BUILD_PYTHON=ON "${launcher[@]}" "${mpi[@]}"
cmake --build build-tests
ctest --test-dir build-tests --output-on-failure --timeout 600 -j2
# The Python package as `pip install .` makes it, in a virtual environment, and its tests.
bash scripts/test-python-package.sh build-tests

if [ "${ASCENDO_SANITIZE:-1}" != 0 ]; then
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DASCENDO_BUILD_TESTS=ON \
    -DASCENDO_BUILD_BENCHMARKS=OFF -DASCENDO_SANITIZE=address,undefined "${launcher[@]}"
  cmake --build build-asan
  # The first report stops the test with a stack trace; leaks are reported at exit.
  export ASAN_OPTIONS=halt_on_error=1:print_stacktrace=1:detect_leaks=1:strict_string_checks=1:check_initialization_order=1
  export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
  ctest --test-dir build-asan --output-on-failure --timeout 900 -j2 -LE slow
fi
