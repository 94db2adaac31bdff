#!/bin/sh
# campaign-afl.sh - an AFL++ persistent-mode campaign on the in-process
# harness (make fuzz FUZZ_ENGINE=afl, or campaign.sh with FUZZ_ENGINE=afl).
#
#   tests/fuzz/campaign-afl.sh [SECONDS [WORKERS]]
#
# Builds tests/fuzz/fuzz-hardpoint.c and the command layer with
# afl-clang-fast -fsanitize=fuzzer (AFL++'s libFuzzer-compatible driver,
# which runs the harness in persistent mode), with ASan (AFL_USE_ASAN) and
# UBSan (AFL_USE_UBSAN, trapping) as FUZZ_SANITIZE asks (default
# address,undefined), into $FUZZ_DIR (default ./fuzz-out).  Seeds are
# tests/fuzz/corpus, tests/fuzz/crashes and the files of $FUZZ_SEEDS (e.g.
# the corpus of an earlier libFuzzer campaign).  WORKERS afl-fuzz
# processes (one -M, the others -S) share $FUZZ_DIR/afl for SECONDS, with
# the dictionary of tests/fuzz/dict.sh, inputs of at most FUZZ_MAX_LEN
# bytes (256) and a 10 s timeout; with FUZZ_EXECS, each stops after its
# share of that many executions (afl-fuzz -E) if SECONDS have not passed
# first.  Then the script sums the workers' executions (fuzzer_stats
# execs_done), prints the wall time and exec/s, the edges found, and
# copies what crashed or hung to $FUZZ_DIR/crashes/.  With FUZZ_COVERAGE=1
# it then builds the libFuzzer harness (clang -fsanitize=fuzzer) and counts
# the coverage of the seeds and queues as the earlier campaigns were
# counted (-runs=0: cov, ft).  Run it at `nice -n 19` on a shared machine.
set -e
secs=${1:-600} workers=${2:-1}
here=$(cd "$(dirname "$0")/../.." && pwd)
: "${srcdir:=$here}" "${build:=$(pwd)}" "${FUZZ_DIR:=$(pwd)/fuzz-out}"
: "${FUZZ_SANITIZE:=address,undefined}" "${FUZZ_OPT:=-O1}" "${FUZZ_MAX_LEN:=256}"
mkdir -p "$FUZZ_DIR/seeds" "$FUZZ_DIR/crashes" "$FUZZ_DIR/cov"
FUZZ_DIR=$(cd "$FUZZ_DIR" && pwd)
case ",$FUZZ_SANITIZE," in *,address,*) AFL_USE_ASAN=1 && export AFL_USE_ASAN ;; esac
case ",$FUZZ_SANITIZE," in *,undefined,*) AFL_USE_UBSAN=1 && export AFL_USE_UBSAN ;; esac
engine_cflags=
AFL_QUIET=1
export srcdir build engine_cflags AFL_QUIET
sh "$srcdir/tests/fuzz/build.sh" "$FUZZ_DIR/fuzz-hardpoint-afl" afl-clang-fast \
	"-g $FUZZ_OPT -fno-omit-frame-pointer" "-fsanitize=fuzzer"
[ -x "$build/tests/fuzz/words" ] || make -C "$build" tests/fuzz/words >/dev/null
sh "$srcdir/tests/fuzz/dict.sh" "$build/tests/fuzz/words" "$srcdir" >"$FUZZ_DIR/hardpoint.dict"
cp "$srcdir"/tests/fuzz/corpus/* "$FUZZ_DIR/seeds/"
cp "$srcdir"/tests/fuzz/crashes/* "$FUZZ_DIR/seeds/" 2>/dev/null || true
[ -n "${FUZZ_SEEDS:-}" ] && find "$FUZZ_SEEDS" -maxdepth 1 -type f -size -"$((FUZZ_MAX_LEN + 1))"c \
	-exec cp {} "$FUZZ_DIR/seeds/" \;
AFL_NO_UI=1 AFL_SKIP_CPUFREQ=1 AFL_NO_AFFINITY=1 AFL_I_DONT_CARE_ABOUT_MISSING_CRASHES=1 AFL_SKIP_CRASHES=1
export AFL_NO_UI AFL_SKIP_CPUFREQ AFL_NO_AFFINITY AFL_I_DONT_CARE_ABOUT_MISSING_CRASHES AFL_SKIP_CRASHES
cd "$FUZZ_DIR"
set -- -V "$secs" -m none -t 10000 -G "$FUZZ_MAX_LEN" -x "$FUZZ_DIR/hardpoint.dict" -i "$FUZZ_DIR/seeds" -o "$FUZZ_DIR/afl"
[ -n "${FUZZ_EXECS:-}" ] && set -- -E "$((FUZZ_EXECS / workers))" "$@"
echo "fuzzing for $secs s with $workers worker(s) in $FUZZ_DIR: afl-fuzz -M|-S wN $* -- $FUZZ_DIR/fuzz-hardpoint-afl"
t0=$(date +%s)
w=0
while [ "$w" -lt "$workers" ]; do
	role=-S
	[ "$w" = 0 ] && role=-M
	afl-fuzz "$role" "w$w" "$@" -- "$FUZZ_DIR/fuzz-hardpoint-afl" >"$FUZZ_DIR/afl-w$w.log" 2>&1 &
	w=$((w + 1))
done
st=0
wait || st=$?
t1=$(date +%s)
cat "$FUZZ_DIR"/afl/*/fuzzer_stats | awk -v wall=$((t1 - t0)) -v w="$workers" '
	$1 == "execs_done" { n += $3 } $1 == "edges_found" && $3 > e { e = $3 } $1 == "total_edges" { t = $3 }
	$1 == "corpus_count" { c += $3 } $1 == "saved_crashes" || $1 == "unique_crashes" { k += $3 }
	$1 == "saved_hangs" || $1 == "unique_hangs" { h += $3 }
	END { printf "executions %d in %d s wall with %d worker(s), exec/s %d (all workers); edges %d of %d; queues %d; crashes %d, hangs %d\n",
		n, wall, w, wall ? n / wall : 0, e, t, c, k, h }'
for f in "$FUZZ_DIR"/afl/*/crashes/id* "$FUZZ_DIR"/afl/*/hangs/id*; do
	[ -f "$f" ] || continue
	cp "$f" "$FUZZ_DIR/crashes/$(basename "$(dirname "$(dirname "$f")")")-$(basename "$(dirname "$f")")-$(basename "$f" | tr -c 'A-Za-z0-9_.\n-' _)"
done
ls crashes | sed 's/^/crash: /'
if [ "${FUZZ_COVERAGE:-0}" = 1 ]; then
	engine_cflags=-fno-sanitize-coverage=trace-cmp
	export engine_cflags
	sh "$srcdir/tests/fuzz/build.sh" "$FUZZ_DIR/cov/fuzz-hardpoint" clang \
		"-g -O1 -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,address,undefined" \
		"-fsanitize=fuzzer,address,undefined" >"$FUZZ_DIR/cov/build.log" 2>&1 &&
		(cd "$FUZZ_DIR/cov" && ./fuzz-hardpoint -runs=0 -max_len="$FUZZ_MAX_LEN" -timeout=10 \
			"$FUZZ_DIR/seeds" "$FUZZ_DIR"/afl/*/queue 2>&1) | grep -a -E '^#[0-9]+.*INITED' | sed 's/^/coverage: /'
fi
exit "$st"
