#!/bin/sh
# campaign.sh - a libFuzzer campaign on the in-process harness (make fuzz).
#
#   tests/fuzz/campaign.sh [SECONDS [WORKERS]]
#
# Builds tests/fuzz/fuzz-hardpoint.c and the command layer with clang
# -fsanitize=fuzzer,$FUZZ_SANITIZE (default address,undefined) into
# $FUZZ_DIR (default ./fuzz-out), seeds $FUZZ_DIR/corpus from
# tests/fuzz/corpus and tests/fuzz/crashes, and fuzzes for SECONDS (default
# 600) with WORKERS processes (default 1; more run in libFuzzer's fork
# mode, sharing the corpus; its log is fuzz.log).
# Crashes go to $FUZZ_DIR/crashes/: add each to tests/fuzz/crashes/ with
# its fix.  The script prints the executions of all workers, the wall time
# and exec/s, and the coverage (cov: edges, ft: features) of the corpus it
# ends with.
# libFuzzer gets a dictionary of hardpoint's words (tests/fuzz/dict.sh, from
# the registries through $build/tests/fuzz/words, made if missing: every
# command, option, setting, point, metric, characteristic, keyword,
# topology and preset, and the special paths).  Paths are made absolute:
# the harness works in a scratch directory of its own.
#
# FUZZ_MAX_LEN (default 256) bounds an input: its work grows with its
# commands, and 256 bytes hold a dozen of them.  The engine is built
# without libFuzzer's comparison tracing (build.sh, engine_cflags).  Run it
# at `nice -n 19` on a shared machine.
set -e
secs=${1:-600} workers=${2:-1}
here=$(cd "$(dirname "$0")/../.." && pwd)
: "${srcdir:=$here}" "${build:=$(pwd)}" "${FUZZ_DIR:=$(pwd)/fuzz-out}"
# FUZZ_ENGINE=afl: AFL++ persistent mode instead (campaign-afl.sh).
if [ "${FUZZ_ENGINE:-libfuzzer}" = afl ]; then
	export srcdir build FUZZ_DIR
	exec sh "$srcdir/tests/fuzz/campaign-afl.sh" "$secs" "$workers"
fi
: "${FUZZ_SANITIZE:=address,undefined}" "${FUZZ_CC:=clang}" "${FUZZ_OPT:=-O1}" "${FUZZ_MAX_LEN:=256}"
mkdir -p "$FUZZ_DIR/corpus" "$FUZZ_DIR/crashes"
FUZZ_DIR=$(cd "$FUZZ_DIR" && pwd)
engine_cflags=-fno-sanitize-coverage=trace-cmp
export srcdir build engine_cflags
sh "$srcdir/tests/fuzz/build.sh" "$FUZZ_DIR/fuzz-hardpoint" "$FUZZ_CC" \
	"-g $FUZZ_OPT -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,$FUZZ_SANITIZE -fno-sanitize-recover=undefined" \
	"-fsanitize=fuzzer,$FUZZ_SANITIZE"
# The dictionary of hardpoint's words (dict.sh), from the built program.
[ -x "$build/tests/fuzz/words" ] || make -C "$build" tests/fuzz/words >/dev/null
sh "$srcdir/tests/fuzz/dict.sh" "$build/tests/fuzz/words" "$srcdir" >"$FUZZ_DIR/hardpoint.dict"
cp "$srcdir"/tests/fuzz/corpus/* "$FUZZ_DIR/corpus/"
cp "$srcdir"/tests/fuzz/crashes/* "$FUZZ_DIR/corpus/" 2>/dev/null || true
set -- -max_total_time="$secs" -max_len="$FUZZ_MAX_LEN" -timeout=10 -rss_limit_mb=2048 -dict="$FUZZ_DIR/hardpoint.dict" \
	-print_final_stats=1 -artifact_prefix="$FUZZ_DIR/crashes/"
# More than one worker: libFuzzer's fork mode, whose children share the
# corpus and are restarted as they end; a crash, timeout or out-of-memory
# input is kept in crashes/ and the campaign goes on (with -jobs, a worker
# that found something stopped for the rest of the campaign).
[ "$workers" -gt 1 ] && set -- "$@" -fork="$workers" -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1
echo "fuzzing for $secs s with $workers worker(s) in $FUZZ_DIR: $FUZZ_DIR/fuzz-hardpoint $* $FUZZ_DIR/corpus"
cd "$FUZZ_DIR"
rm -f fuzz-*.log fuzz.log
t0=$(date +%s)
"$FUZZ_DIR/fuzz-hardpoint" "$@" "$FUZZ_DIR/corpus" >"$FUZZ_DIR/fuzz.log" 2>&1 || st=$?
t1=$(date +%s)
# One worker: its final stats.  Fork mode: the last '#N: cov: ...' line of
# the parent, whose N counts the executions of all children.
if [ "$workers" -gt 1 ]; then
	grep -a -E '^#[0-9]+: cov:' fuzz.log | tail -n 1 | awk -v wall=$((t1 - t0)) -v w="$workers" '
		{ sub(/^#/, ""); sub(/:$/, "", $1); n = $1 }
		END { printf "executions %d in %d s wall with %d worker(s), exec/s %d (all workers)\n", n, wall, w, wall ? n / wall : 0 }'
else
	grep -a -E '^#[0-9]+.*(DONE|pulse|NEW|REDUCE)' fuzz.log | tail -n 1
	awk -v wall=$((t1 - t0)) '
		/stat::number_of_executed_units/ { n += $2 } /stat::average_exec_per_sec/ { r += $2 }
		END { printf "executions %d in %d s wall with 1 worker, exec/s %d\n", n, wall, r }' fuzz.log
fi
# The coverage of the corpus the campaign ends with, counted as one worker
# counts it (fork mode's cov: counts otherwise): a run of no new inputs.
"$FUZZ_DIR/fuzz-hardpoint" -runs=0 -max_len="$FUZZ_MAX_LEN" -timeout=10 "$FUZZ_DIR/corpus" 2>&1 |
	grep -a -E '^#[0-9]+.*INITED' | sed 's/^/corpus: /'
ls crashes | sed 's/^/crash: /'
exit "${st:-0}"
