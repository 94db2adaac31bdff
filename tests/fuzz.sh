#!/bin/sh
# fuzz.sh - the in-process fuzzing harness in make check, as TAP.
#
# Builds tests/fuzz/fuzz-hardpoint.c and the command layer once with clang
# (or gcc) -fsanitize=address,undefined, then:
#  - runs every input of the seed corpus (tests/fuzz/corpus) and every
#    input that ever crashed (tests/fuzz/crashes) through the harness
#    (tests/fuzz/driver.c): no crash, no failed round trip, no sanitizer
#    report;
#  - the dictionary (tests/fuzz/dict.sh) has every command, setting,
#    metric and point, the special paths and the harness's special files;
#  - when clang's libFuzzer runtime is there, a short fuzzing run
#    (FUZZ_SMOKE_RUNS executions, default 3000) from that corpus with that
#    dictionary, which must find nothing; else that check is skipped,
#    saying why.
# `make fuzz` runs a real campaign (tests/fuzz/campaign.sh, docs/fuzzing.md).
#
# Environment (Makefile.am): HARDPOINT (its directory holds config.h and
# src/cmd/presets-data.c), srcdir.

: "${HARDPOINT:?HARDPOINT must name the program}" "${srcdir:?srcdir must name the source tree}"
. "${srcdir:-.}/tests/tap.sh"
build=$(cd "$(dirname "$HARDPOINT")" && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/fuzz.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT HUP INT TERM
san="-fsanitize=address,undefined -fno-sanitize-recover=undefined"

probe() { # CC FLAGS...: can CC build and run a program with FLAGS?
	c=$1
	shift
	printf 'int main(void) { return 0; }\n' >"$tmp/probe.c"
	"$c" "$@" "$tmp/probe.c" -o "$tmp/probe" >/dev/null 2>&1 && "$tmp/probe"
}
printf '#include <stdint.h>\n#include <stddef.h>\nint LLVMFuzzerTestOneInput(const uint8_t *d, size_t n) { (void)d; (void)n; return 0; }\n' >"$tmp/lf.c"
libfuzzer=no
if command -v clang >/dev/null 2>&1 && clang -fsanitize=fuzzer,address,undefined "$tmp/lf.c" -o "$tmp/lf" >/dev/null 2>&1; then
	libfuzzer=yes
	cc=clang
elif probe clang $san; then
	cc=clang
elif probe gcc $san; then
	cc=gcc
else
	echo "1..0 # SKIP no compiler here builds with -fsanitize=address,undefined"
	exit 0
fi
if [ ! -f "$build/src/cmd/presets-data.c" ] || [ ! -f "$build/config.h" ]; then
	echo "1..0 # SKIP no built src/cmd/presets-data.c and config.h next to $HARDPOINT"
	exit 0
fi
cov=
[ $libfuzzer = yes ] && cov=-fsanitize=fuzzer-no-link engine_cflags=-fno-sanitize-coverage=trace-cmp
export srcdir build engine_cflags
sh "$srcdir/tests/fuzz/build.sh" "$tmp/replay" "$cc" "-g -O1 -fno-omit-frame-pointer $cov $san" \
	"$san" "$srcdir/tests/fuzz/driver.c" >"$tmp/cc.log" 2>&1
st=$?
ok $st "build the harness with $cc and ASan+UBSan"
if [ $st -ne 0 ]; then
	diag "$tmp/cc.log" | head -n 40
	echo "1..$n"
	exit 0
fi

mkdir "$tmp/logs"
ASAN_OPTIONS="log_path=$tmp/logs/asan:detect_leaks=1:exitcode=86"
UBSAN_OPTIONS="log_path=$tmp/logs/ubsan:print_stacktrace=1:halt_on_error=1:exitcode=86"
export ASAN_OPTIONS UBSAN_OPTIONS
inputs="$srcdir/tests/fuzz/corpus"
for f in "$srcdir"/tests/fuzz/crashes/*; do
	[ -f "$f" ] && [ "$(basename "$f")" != README ] && inputs="$inputs $f"
done
# shellcheck disable=SC2086
"$tmp/replay" $inputs >"$tmp/replay.out" 2>"$tmp/replay.err"
st=$?
if grep -q 'LeakSanitizer has encountered a fatal error\|LeakSanitizer does not work' "$tmp"/logs/* 2>/dev/null; then
	rm -f "$tmp"/logs/*
	ASAN_OPTIONS="log_path=$tmp/logs/asan:detect_leaks=0:exitcode=86"
	echo "# LeakSanitizer does not work here: leaks not checked"
	# shellcheck disable=SC2086
	"$tmp/replay" $inputs >"$tmp/replay.out" 2>"$tmp/replay.err"
	st=$?
fi
[ $st -eq 0 ] && [ -z "$(ls "$tmp/logs")" ]
ok $? "the seed corpus and every crash input run clean ($(cat "$tmp/replay.out"))"
[ $st -eq 0 ] || { diag "$tmp/replay.err" | tail -n 30; for f in "$tmp"/logs/*; do [ -f "$f" ] && diag "$f" | head -n 30; done; }

# The dictionary (dict.sh) from the registries: every command, setting,
# point and metric the program knows, the special paths, and each special
# entry of the harness's scratch directory (special[] in fuzz-hardpoint.c).
dict=$tmp/hardpoint.dict
st=1
if [ -x "$build/tests/fuzz/words" ] && sh "$srcdir/tests/fuzz/dict.sh" "$build/tests/fuzz/words" "$srcdir" >"$dict"; then
	st=0
	"$HARDPOINT" -q -c help | awk '/^Other topics/ { exit } /^  [a-z]/ { print $1 }' >"$tmp/want"
	"$HARDPOINT" -q -c 'show params' | awk 'NF { print $1 }' >>"$tmp/want"
	"$HARDPOINT" -q -c metrics | awk 'NF > 2 && $1 ~ /^[a-z]/ { print $1 }' >>"$tmp/want"
	printf '%s\n' A B0 F G L L0 K S S0 C0.z /dev/zero /dev/stdin fifo append -k >>"$tmp/want"
	sed -n 's/^\t{ "\([^"]*\)", SP_.*/\1/p' "$srcdir/tests/fuzz/fuzz-hardpoint.c" >"$tmp/special"
	[ -s "$tmp/special" ] || st=1
	cat "$tmp/special" >>"$tmp/want"
	while IFS= read -r w; do
		grep -qxF "\"$w\"" "$dict" || { echo "# not in the dictionary: $w"; st=1; }
	done <"$tmp/want"
	grep -qv '^".*"$' "$dict" && st=1
fi
ok $st "the dictionary has every command, setting, metric, point, special path and scratch entry ($(wc -l <"$dict") words)"

if [ $libfuzzer = no ]; then
	skip "libFuzzer smoke run: clang's fuzzer runtime (libclang-rt-14-dev) is not installed"
else
	obj=$tmp/replay.d reuse=1 sh "$srcdir/tests/fuzz/build.sh" "$tmp/libfuzzer" clang \
		"-g -O1 -fno-omit-frame-pointer $cov $san" "-fsanitize=fuzzer,address,undefined" >>"$tmp/cc.log" 2>&1 ||
		echo "# link failed" >>"$tmp/cc.log"
	mkdir "$tmp/corpus" "$tmp/found"
	cp "$srcdir"/tests/fuzz/corpus/* "$tmp/corpus/"
	rm -f "$tmp"/logs/*
	(cd "$tmp" && ./libfuzzer -runs="${FUZZ_SMOKE_RUNS:-3000}" -max_len=1024 -timeout=20 -print_final_stats=1 \
		-dict="$dict" -artifact_prefix="$tmp/found/" "$tmp/corpus" >"$tmp/smoke.log" 2>&1)
	st=$?
	[ $st -eq 0 ] && [ -z "$(ls "$tmp/found")" ]
	ok $? "libFuzzer smoke run: $(grep -a -o 'stat::number_of_executed_units: [0-9]*' "$tmp/smoke.log" | sed 's/.*: //') executions, nothing found"
	[ $st -eq 0 ] || tail -n 30 "$tmp/smoke.log" | sed 's/^/# /'
fi
echo "1..$n"
