#!/usr/bin/env bash
# Installs everything, then runs all tests: GoogleTest (ctest) and pytest.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/install.sh"
export PATH=$root/.venv/bin:$PATH
build=$(ls -d "$root"/build/cp*/ 2>/dev/null | head -n 1)
[ -n "$build" ] || { echo "no build folder under build/ after install" >&2; exit 1; }
echo "== C++ tests (ctest) in $build"
ctest --test-dir "$build" --output-on-failure -j2
echo "== The wheel (scripts/build_wheel.sh), for tests_py/test_wheel.py"
cd "$root"
OPENFLIPPER_WHEEL=$(bash scripts/build_wheel.sh "$root/build/dist" | tail -n 1)
export OPENFLIPPER_WHEEL
echo "== Python tests (pytest)"
python -m pytest -q -n 2 tests_py
echo "== Static analysis, clang ASan+UBSan build and tests, fuzzing (scripts/run_checks.sh)"
bash "$root/scripts/run_checks.sh"
