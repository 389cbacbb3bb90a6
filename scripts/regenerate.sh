#!/usr/bin/env bash
# Rewrites generated/ from examples/ with the furuta command of a build tree.
# Usage: scripts/regenerate.sh [BUILD_DIR]   (default: build)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
furuta="${1:-$root/build}/tools/cli/furuta"
for model in furuta_single furuta_double furuta_triple; do
  "$furuta" generate "$root/examples/$model.yaml" -o "$root/generated"
done
