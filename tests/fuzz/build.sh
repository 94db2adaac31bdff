#!/bin/sh
# build.sh - build the fuzzing harness with the given compiler and flags.
#
#   tests/fuzz/build.sh OUT CC COMPILE_FLAGS LINK_FLAGS [EXTRA.c...]
#
# Compiles the command layer, the numeric layer and the engine (every
# src/{cmd,numeric,engine}/*.c; not the front ends of src/ui/) and
# tests/fuzz/fuzz-hardpoint.c with
# COMPILE_FLAGS into OUT.d/ (or $obj), then links them (and EXTRA.c, e.g.
# driver.c) with LINK_FLAGS into OUT.  With reuse=1, objects that $obj
# holds from the same compiler and flags ($obj/flags) are linked as they
# are, not compiled again (fuzz.sh links two programs from one build).  Environment: srcdir (the source tree), build
# (the configured build tree: config.h, src/cmd/presets-data.c), and
# engine_cflags: flags added for the engine's files only (src/engine/), e.g.
# -fno-sanitize-coverage=trace-cmp: libFuzzer's comparison tracing costs
# half the time of an input in the engine, where it cannot guide the fuzzer
# (its comparisons are of doubles and loop counters; the name lookup's
# strcasecmp is intercepted anyway), and helps it in the parsers.
set -e
out=$1 cc=$2 cflags=$3 lflags=$4
shift 4
: "${srcdir:=.}" "${build:=.}"
: "${obj:=$out.d}"
mkdir -p "$obj"
incs=$(pkg-config --cflags-only-I nlopt gsl 2>/dev/null || true)
libs="$(pkg-config --libs nlopt gsl 2>/dev/null || echo -lnlopt -lgsl -lgslcblas) -lm"
ls "$srcdir"/src/engine/*.c "$srcdir"/src/numeric/*.c "$srcdir"/src/cmd/*.c | grep -v '/presets-data\.c$' >"$obj/sources"
echo "$build/src/cmd/presets-data.c" >>"$obj/sources"
echo "$srcdir/tests/fuzz/fuzz-hardpoint.c" >>"$obj/sources"
ls "$srcdir"/src/engine/*.c | sed 's|.*/||' >"$obj/engine"
: "${engine_cflags:=}"
export cc cflags build srcdir incs obj engine_cflags
key="$cc $cflags / $engine_cflags"
if [ "${reuse:-0}" = 1 ] && [ -f "$obj/flags" ] && [ "$(cat "$obj/flags")" = "$key" ]; then
	"$cc" $lflags "$obj"/*.o "$@" $libs -o "$out"
	exit 0
fi
rm -f "$obj/flags"
# One compiler per core.
# shellcheck disable=SC2016
tr '\n' '\0' <"$obj/sources" | xargs -0 -P "$(nproc 2>/dev/null || echo 2)" -n 1 sh -c '
	extra=
	grep -qx "$(basename "$1")" "$obj/engine" && extra=$engine_cflags
	$cc -std=c11 $cflags $extra -D_GNU_SOURCE -I"$build" -I"$build/src/cmd" -I"$srcdir/src/cmd" \
		-I"$srcdir/src/numeric" -I"$srcdir/src/engine" $incs \
		-DHP_PKGDATADIR="\"$srcdir\"" -DHP_SRCDIR="\"$srcdir\"" -DHP_BUILDDIR="\"$build\"" \
		-c "$1" -o "$obj/$(basename "$1" .c).o" || exit 255' sh
echo "$key" >"$obj/flags"
# shellcheck disable=SC2086
"$cc" $lflags "$obj"/*.o "$@" $libs -o "$out"
