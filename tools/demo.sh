#!/usr/bin/env bash
# The main job: install what is missing, build, and render the default
# scene (scenes/demo.yaml) to out/demo/frame_NNNNNN.png.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
brownout_build default
./build/brownout render scenes/demo.yaml --out out/demo "$@"
