#!/usr/bin/env bash
# The main job: installs what is missing, builds, then derives the single rotary pendulum
# from its spec, prints its equations, generates its C++ and proves it right; then LQR, the
# swing-up on the simulated plant, and the exported controller run as firmware under QEMU.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh" > "$root/build-demo.log" 2>&1 || { tail -40 "$root/build-demo.log"; exit 1; }
furuta="${FURUTA_BUILD_DIR:-$root/build}/tools/cli/furuta"
spec="$root/examples/furuta_single.yaml"
out="$root/out/furuta_single"
echo "== furuta inspect examples/furuta_single.yaml"
"$furuta" inspect "$spec"
echo
echo "== furuta generate examples/furuta_single.yaml -o out/furuta_single"
"$furuta" generate "$spec" -o "$out"
grep -A14 "^// Operation counts" "$out/furuta_single.hpp"
echo
echo "== furuta verify examples/furuta_single.yaml"
"$furuta" verify "$spec"
echo
echo "== furuta lqr examples/furuta_single.yaml --q-diag 1,0,1,0"
"$furuta" lqr "$spec" --q-diag 1,0,1,0
echo
echo "== furuta simulate examples/furuta_single.yaml --scenario velocity-estimate"
"$furuta" simulate "$spec" --scenario velocity-estimate --csv "$root/out/lqr_ekf.csv" --plot "$root/out/lqr_ekf.png"
echo
echo "== furuta simulate examples/furuta_single.yaml --scenario swingup"
"$furuta" simulate "$spec" --scenario swingup --csv "$root/out/swingup.csv" --plot "$root/out/swingup.png"
echo
echo "== furuta sweep examples/sweeps/single_encoders_noise_mass.yaml -o out/single_sweep"
rm -rf "$root/out/single_sweep"
"$furuta" sweep "$root/examples/sweeps/single_encoders_noise_mass.yaml" -o "$root/out/single_sweep"
echo
echo "== furuta generate examples/furuta_single.yaml --controller -o out/controller"
"$furuta" generate "$spec" --controller -o "$root/out/controller"
echo
echo "== the controller as Cortex-M4F firmware, run under QEMU (scripts/firmware.sh all)"
"$root/scripts/firmware.sh" all "$furuta"
"$root/scripts/fil_plot.sh" "$root/build-arm/fil-qemu.txt" "$root/out/fil.png"
