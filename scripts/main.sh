#!/usr/bin/env bash
# The main job: install, build, and run the bundled demo (dep and vph side by side on the
# paper's Sec. 4.2 corridor), printing where the output went.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
out="${OUT_DIR:-out/demo}"
./build/bin/depbench run scenarios/open_field.yaml --planner direct --out "$out" --force
echo "main: output in $out"
