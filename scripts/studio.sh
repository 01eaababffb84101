#!/usr/bin/env bash
# Builds yalta-studio (Release, in build-studio/) if needed and opens it on the given
# plan. Without a display, it runs under a virtual X server (xvfb-run).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$root/build-studio"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DYALTA_CORE_ONLY=OFF -DYALTA_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j"$(nproc)" --target yalta-studio yalta
if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ] && [ -z "${QT_QPA_PLATFORM:-}" ]; then
    exec xvfb-run -a "$build/app/yalta-studio" "$@"
fi
exec "$build/app/yalta-studio" "$@"
