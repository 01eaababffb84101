#!/usr/bin/env bash
# Builds a fuzz target with clang (ASan+UBSan+coverage) and runs it for SECONDS
# (default 600): `language` (the default) grows tests/fuzz/corpus/ from the example and
# golden plans; `script` grows tests/fuzz/script-corpus/ from the golden scripts;
# `checkpoint` grows tests/fuzz/checkpoint-corpus/ (seeded with the checkpoints of every
# golden trace at every step, written by `yalta run --stop-at-step`); `run` runs plans
# against the embedded world, from the example plans, into a scratch corpus
# (build-fuzz/run-corpus: byte mutations rarely keep a plan valid, so it is not kept).
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
seconds="${1:-600}"
target="${2:-language}"
CC=clang CXX=clang++ cmake -S "$root" -B "$root/build-fuzz" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DYALTA_FUZZ=ON -DYALTA_SANITIZE=ON -DYALTA_CORE_ONLY=ON -DYALTA_BENCHMARKS=OFF >/dev/null
cmake --build "$root/build-fuzz" -j2 --target "yalta_fuzz_$target"
cd "$root/build-fuzz"
ulimit -s 1048576 # the main thread's stack, for inputs nested thousands deep
export ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
if [ "$target" = language ]; then
    mkdir -p "$root/tests/fuzz/corpus"
    seeds=("$root/plans")
    while IFS= read -r dir; do seeds+=("$dir"); done < <(find "$root/tests/golden" -mindepth 2 -maxdepth 2 -type d)
    ./tests/fuzz/yalta_fuzz_language -max_total_time="$seconds" -max_len=16384 \
        -dict="$root/tests/fuzz/yalta.dict" -print_final_stats=1 \
        "$root/tests/fuzz/corpus" "${seeds[@]}"
elif [ "$target" = run ]; then
    mkdir -p run-corpus
    ./tests/fuzz/yalta_fuzz_run -max_total_time="$seconds" -max_len=16384 \
        -dict="$root/tests/fuzz/yalta.dict" -print_final_stats=1 run-corpus "$root/plans"
elif [ "$target" = checkpoint ]; then
    mkdir -p "$root/tests/fuzz/checkpoint-corpus"
    ./tests/fuzz/yalta_fuzz_checkpoint -max_total_time="$seconds" -max_len=16384 \
        -dict="$root/tests/fuzz/yalta.dict" -print_final_stats=1 \
        "$root/tests/fuzz/checkpoint-corpus"
else
    mkdir -p "$root/tests/fuzz/script-corpus"
    ./tests/fuzz/yalta_fuzz_script -max_total_time="$seconds" -max_len=4096 -print_final_stats=1 \
        "$root/tests/fuzz/script-corpus"
fi
