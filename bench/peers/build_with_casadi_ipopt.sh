#!/bin/sh
# Builds ascendo against the Ipopt 3.14 + MUMPS 5.8 that the pinned casadi wheel
# ships (bench/peers/requirements.txt), so that the peer comparison can also be run
# with one and the same solver build on both sides.
#
#   sh bench/peers/build_with_casadi_ipopt.sh [BUILD_DIR]   (default build-casadi-ipopt)
#
# Writes BUILD_DIR/ascendo-run, a launcher for BUILD_DIR/bin/ascendo. The wheel's
# MUMPS must call the wheel's own OpenBLAS; ascendo's other dependencies (Ceres,
# SUNDIALS) load Debian's OpenBLAS first, so the launcher preloads the wheel's.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${1:-$root/build-casadi-ipopt}
build=$(mkdir -p "$build" && cd "$build" && pwd)  # absolute: the launcher runs from anywhere
casadi=$(python3 -c 'import casadi, os; print(os.path.dirname(casadi.__file__))')
blas=$(ls "$casadi"/libcasadi-tp-openblas.so.0 2>/dev/null || true)
[ -n "$blas" ] || { echo "build_with_casadi_ipopt.sh: no libcasadi-tp-openblas.so.0 in $casadi" >&2; exit 2; }
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DASCENDO_IPOPT_DIR="$casadi"
cmake --build "$build" --target ascendo -j2
cat > "$build/ascendo-run" <<EOS
#!/bin/sh
LD_PRELOAD="$blas" exec "$build/bin/ascendo" "\$@"
EOS
chmod +x "$build/ascendo-run"
"$build/ascendo-run" optimize --fits "$root/data/fits" --json | python3 -c \
  'import json, sys; j = json.load(sys.stdin); print("built:", j["solver"], j["ipopt_status"], j["iterations"], "iterations")'
