#!/usr/bin/env bash
# Set up, build, and start RotorTwin on the shipped RK 4 two-disk model fitted to the real
# campaign's run-up: it opens with the measured run-up on the Bode and polar views, the fitted
# twin over it and the measured 1X orbits at both planes (the model's `measurements`). Extra
# arguments go to the application. Without a display (no $DISPLAY), runs the CLI analyses of the
# model instead.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/build.sh release
bin=build/release/app
model=models/rk4-two-disk-fitted.rotor.json
if [ -x "$bin/gui/rotortwin" ] && [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  exec "$bin/gui/rotortwin" "$model" "$@"
fi
echo "== RotorTwin (no display: running the CLI analyses of $model) =="
"$bin/rotortwin-cli" validate "$model"
"$bin/rotortwin-cli" modal "$model" --speed-rpm 1200 --modes 8
"$bin/rotortwin-cli" critical-speeds "$model"
"$bin/rotortwin-cli" unbalance "$model" --speeds-rpm 300:6000:20
