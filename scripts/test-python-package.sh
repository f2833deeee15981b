#!/usr/bin/env bash
# Installs the Python package with `pip install .` (scikit-build-core, pyproject.toml)
# into a virtual environment under BUILD_DIR (default build-tests) and runs the pytest
# suite of tests/python on it, compared with BUILD_DIR/bin/ascendo.
#
# The environment sees the interpreter's packages (--system-site-packages: NumPy,
# pytest, matplotlib and scikit-build-core from tools/plot/requirements.txt), so nothing
# is downloaded; the wheel's build tree is kept in BUILD_DIR/python-wheel, and ccache
# (when installed) serves the compiler, so a second run rebuilds only what changed.
# PYTHON names the interpreter (default python3).
set -euo pipefail
cd "$(dirname "$0")/.."
root="$PWD"
build="$(cd "${1:-build-tests}" && pwd)"
PY="${PYTHON:-python3}"
venv="$build/python-venv"
if [ ! -x "$venv/bin/python" ]; then
  "$PY" -m venv --system-site-packages "$venv"
fi
settings=(-C "build-dir=$build/python-wheel")
if command -v ccache >/dev/null 2>&1; then
  settings+=(-C cmake.define.CMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
start=$(date +%s)
"$venv/bin/python" -m pip install -q --disable-pip-version-check --no-build-isolation --no-deps \
  --force-reinstall "${settings[@]}" .
echo "ascendo: pip install . took $(( $(date +%s) - start )) s"
# From outside the source tree, so that `import ascendo` is the installed package.
cd "$build"
ASCENDO_CLI="$build/bin/ascendo" "$venv/bin/python" -m pytest -q -p no:cacheprovider "$root/tests/python"
