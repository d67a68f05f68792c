#!/usr/bin/env bash
# Regenerates the golden frames from the current renderer, for a change that is meant to alter them.
# The goldens hold the windows alone (--no-interior): the interior is tested against its own
# reference (tests/core/test_interior.cpp, tests/gpu/test_interior_gpu.cpp).
# Run from the repository root after `cmake --build --preset release`; review the difference, then commit.
set -euo pipefail
vitrail=${1:-build/release/app/vitrail}
"$vitrail" render --no-interior data/scenes/chartres.toml --view west --time 2026-06-21T10:00:00 --width 320 --height 240 \
  --out tests/golden/chartres-2026-06-21T10.exr
"$vitrail" render --no-interior data/scenes/sainte-chapelle.toml --time 2026-12-21T12:00:00 --width 320 --height 240 \
  --optics paper --samples rgb --out tests/golden/sainte-chapelle-2026-12-21T12-paper-rgb.exr
