#!/usr/bin/env bash
# Builds yalta-studio (Release) if needed and opens it on the given plan. Without a
# display, it runs under a virtual X server (xvfb-run).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cmake -S "$root" -B "$root/build-release" -DCMAKE_BUILD_TYPE=Release -DYALTA_BENCHMARKS=OFF >/dev/null
cmake --build "$root/build-release" -j"$(nproc)" --target yalta-studio yalta
if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ] && [ -z "${QT_QPA_PLATFORM:-}" ]; then
    exec xvfb-run -a "$root/build-release/app/yalta-studio" "$@"
fi
exec "$root/build-release/app/yalta-studio" "$@"
