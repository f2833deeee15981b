#!/usr/bin/env bash
# Long fuzz runs with libFuzzer. Builds the fuzz targets of tests/fuzz/ with clang,
# libFuzzer, AddressSanitizer and UndefinedBehaviorSanitizer in build-fuzz/, then runs each
# target for its share of SECONDS (default 600) at low priority.
#
#   bash tools/fuzz/run-fuzz.sh [SECONDS] [case|cli ...]
#
# Each target starts from the committed seeds (tests/fuzz/corpus/<target>/) and keeps what
# it learns in build-fuzz/corpus/<target>/ (reused by the next run). libFuzzer runs in a
# child process (-fork=1) and goes on after a crash, time-out or memory exhaustion, so a
# long run is not stopped by the first finding; findings go to build-fuzz/findings/ and the
# log to build-fuzz/fuzz-<target>.log. Replay a finding with
#   build-fuzz/bin/fuzz_<target> FILE
# The bounded ctest runs (fuzz_*_mutation, any compiler) use tests/fuzz/mutation_driver.cpp.
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$(pwd)
seconds=${1:-600}
[ $# -gt 0 ] && shift
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(case cli)

# clang, libFuzzer's runtime (Debian's compiler-rt package) and clang's OpenMP (SUNDIALS's
# CMake package asks for OpenMP).
missing=()
for p in clang libclang-rt-14-dev libomp-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
launcher=()
if command -v ccache >/dev/null 2>&1; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DASCENDO_BUILD_TESTS=ON -DASCENDO_BUILD_BENCHMARKS=OFF \
  -DASCENDO_SANITIZE=address,undefined,fuzzer-no-link -DASCENDO_LIBFUZZER=ON "${launcher[@]}"
cmake --build build-fuzz --target "${targets[@]/#/fuzz_}"

per=$(( seconds / ${#targets[@]} ))
mkdir -p build-fuzz/findings build-fuzz/work
# Memory exhaustion is thrown as std::bad_alloc (a finding for the CLI's exit status 1),
# and libFuzzer stops an input above 3 GiB resident or 10 s.
export ASAN_OPTIONS=allocator_may_return_null=1:print_stacktrace=1:detect_leaks=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
for t in "${targets[@]}"; do
  mkdir -p "build-fuzz/corpus/$t"
  (cd build-fuzz/work &&
   nice -n 10 "$root/build-fuzz/bin/fuzz_$t" -max_total_time="$per" -timeout=10 -rss_limit_mb=3072 \
     -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 \
     -dict="$root/tests/fuzz/$t.dict" -artifact_prefix="$root/build-fuzz/findings/$t-" \
     "$root/build-fuzz/corpus/$t" "$root/tests/fuzz/corpus/$t") \
    > "build-fuzz/fuzz-$t.log" 2>&1 || true
  grep -E "^#[0-9]+: |INFO: (fuzzed|exiting)|ERROR|SUMMARY|crash|timeout|oom" "build-fuzz/fuzz-$t.log" | tail -n 30
done
ls -l build-fuzz/findings
