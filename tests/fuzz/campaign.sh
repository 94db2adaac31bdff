#!/bin/sh
# campaign.sh - a libFuzzer campaign on the in-process harness (make fuzz).
#
#   tests/fuzz/campaign.sh [SECONDS [WORKERS]]
#
# Builds tests/fuzz/fuzz-hardpoint.c and the command layer with clang
# -fsanitize=fuzzer,$FUZZ_SANITIZE (default address,undefined) into
# $FUZZ_DIR (default ./fuzz-out), seeds $FUZZ_DIR/corpus from
# tests/fuzz/corpus and tests/fuzz/crashes, and fuzzes for SECONDS (default
# 600) with WORKERS processes (default 1; more run as libFuzzer -jobs, each
# with its own log fuzz-N.log, sharing the corpus).
# Crashes go to $FUZZ_DIR/crashes/: add each to tests/fuzz/crashes/ with
# its fix.  Each worker's log ends with its figures: executions
# (stat::number_of_executed_units), exec/s, and coverage (cov: edges, ft:
# features); the script sums them over the workers, with the wall time.  Paths are made absolute: the harness works in a scratch directory
# of its own.
#
# FUZZ_MAX_LEN (default 256) bounds an input: its work grows with its
# commands, and 256 bytes hold a dozen of them.  The engine is built
# without libFuzzer's comparison tracing (build.sh, engine_cflags).  Run it
# at `nice -n 19` on a shared machine.
set -e
secs=${1:-600} workers=${2:-1}
here=$(cd "$(dirname "$0")/../.." && pwd)
: "${srcdir:=$here}" "${build:=$(pwd)}" "${FUZZ_DIR:=$(pwd)/fuzz-out}"
: "${FUZZ_SANITIZE:=address,undefined}" "${FUZZ_CC:=clang}" "${FUZZ_OPT:=-O1}" "${FUZZ_MAX_LEN:=256}"
mkdir -p "$FUZZ_DIR/corpus" "$FUZZ_DIR/crashes"
FUZZ_DIR=$(cd "$FUZZ_DIR" && pwd)
engine_cflags=-fno-sanitize-coverage=trace-cmp
export srcdir build engine_cflags
sh "$srcdir/tests/fuzz/build.sh" "$FUZZ_DIR/fuzz-hardpoint" "$FUZZ_CC" \
	"-g $FUZZ_OPT -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,$FUZZ_SANITIZE -fno-sanitize-recover=undefined" \
	"-fsanitize=fuzzer,$FUZZ_SANITIZE"
cp "$srcdir"/tests/fuzz/corpus/* "$FUZZ_DIR/corpus/"
cp "$srcdir"/tests/fuzz/crashes/* "$FUZZ_DIR/corpus/" 2>/dev/null || true
set -- -max_total_time="$secs" -max_len="$FUZZ_MAX_LEN" -timeout=10 -rss_limit_mb=2048 \
	-print_final_stats=1 -artifact_prefix="$FUZZ_DIR/crashes/"
[ "$workers" -gt 1 ] && set -- "$@" -jobs="$workers" -workers="$workers"
echo "fuzzing for $secs s with $workers worker(s) in $FUZZ_DIR: $FUZZ_DIR/fuzz-hardpoint $* $FUZZ_DIR/corpus"
cd "$FUZZ_DIR"
rm -f fuzz-*.log fuzz.log
t0=$(date +%s)
"$FUZZ_DIR/fuzz-hardpoint" "$@" "$FUZZ_DIR/corpus" >"$FUZZ_DIR/fuzz.log" 2>&1 || st=$?
t1=$(date +%s)
# One log per worker: fuzz.log alone, or with -jobs fuzz-N.log (fuzz.log
# then holds a copy of each worker's log as it ends: not summed).
logs=fuzz.log
[ "$workers" -gt 1 ] && logs=$(ls fuzz-*.log 2>/dev/null)
for f in $logs; do
	[ -f "$f" ] && echo "$f: $(grep -a -E '^#[0-9]+.*(DONE|pulse|NEW|REDUCE)' "$f" | tail -n 1)"
done
# shellcheck disable=SC2086
cat $logs 2>/dev/null | awk -v wall=$((t1 - t0)) -v w="$workers" '
	/stat::number_of_executed_units/ { n += $2 } /stat::average_exec_per_sec/ { r += $2 }
	END { printf "executions %d in %d s wall with %d worker(s), exec/s %d (all workers)\n", n, wall, w, r }'
ls crashes | sed 's/^/crash: /'
exit "${st:-0}"
