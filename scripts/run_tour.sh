#!/usr/bin/env bash
# The main job: install everything, then run the tour on the bundled sample.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/install.sh"
cd "$root"
"$root/.venv/bin/python" examples/tour.py "${@}"
