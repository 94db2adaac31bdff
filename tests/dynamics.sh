#!/bin/sh
# tests/dynamics.sh - the dynamics command as a user runs it: the CSV of a
# run (header, one row per sample, the sample times, the steering-wheel
# angle of a ramp worked here), and in tmux a long run that shows its
# progress line and stops on Ctrl-C, keeping the samples so far for
# export.  Prints TAP; the tmux part skips when tmux is missing.
#
# Environment (Makefile.am): HARDPOINT, srcdir, TMUX_BIN.

: "${HARDPOINT:?HARDPOINT must name the program}" "${srcdir:?srcdir must name the source tree}"
. "${srcdir:-.}/tests/tap.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/hp-dyn.XXXXXX") || exit 1
sock=hp-dyn-$$
unset TMUX TMUX_PANE
cleanup() { [ -n "${TMUX_BIN:-}" ] && "$TMUX_BIN" -L "$sock" kill-server >/dev/null 2>&1; rm -rf "$tmp"; }
trap cleanup EXIT
trap 'exit 1' HUP INT TERM
cd "$tmp" || exit 1

# --- batch: the CSV of a ramp ------------------------------------------------
"$HARDPOINT" -c 'set dyn-time 0.5; set dyn-rate 100; dynamics ramp 90 0.25; export csv ramp.csv' >out 2>err
ok $? "a ramp run and its export exit 0"
head -n 1 ramp.csv | grep -q '^time_s,steering_wheel_deg,pinion_deg,valve_deg,rack_mm,driver_torque_nm,assist_force_n,tyre_force_n,left_steer_deg,right_steer_deg,inner_deg,outer_deg,status$'
ok $? "the CSV header names every column with its unit"
[ "$(wc -l <ramp.csv)" -eq 52 ]
ok $? "0.5 s at 100 Hz: 51 samples and the header ($(wc -l <ramp.csv) lines)"
# the ramp: 90 deg t / 0.25 up to 0.25 s, then 90 deg; samples every 0.01 s
awk -F, 'NR > 1 { t = (NR - 2) / 100; want = t < 0.25 ? 360 * t : 90;
	if ($1 - t > 1e-9 || t - $1 > 1e-9 || $2 - want > 1e-9 || want - $2 > 1e-9) bad++ }
	END { exit bad > 0 }' ramp.csv
ok $? "sample times k/100 s and the steering-wheel angle of the ramp"
awk -F, 'NR > 1 && ($4 != "" || $13 != "ok") { bad++ } END { exit bad > 0 }' ramp.csv
ok $? "no assist: the valve column is empty; every row's road wheels solved"

# --- numbers that cannot be: '-', never nan or inf -------------------------------
# A step the road wheels cannot follow: the summary's road-wheel angles.
"$HARDPOINT" -q -c 'dynamics step 3600' >out 2>err
[ $? -eq 0 ] && grep -q 'inner -, outer - deg' out && ! grep -qiw -e nan -e inf out
ok $? "dynamics: road-wheel angles the wheels cannot reach are '-', never nan"
# A ramp shorter than one sample interval is refused (it printed inf, or a
# 300-digit torque); one sample interval long is a ramp.
"$HARDPOINT" -q -c 'dynamics ramp 90 1e-310' >out 2>err
[ $? -eq 1 ] && [ "$(wc -l <err)" -eq 1 ] && grep -q 'shorter than one sample interval' err && ! grep -qi inf out
ok $? "dynamics ramp 90 1e-310: refused, shorter than a sample interval"
"$HARDPOINT" -q -c 'dynamics ramp 90 1e-300' >out 2>err
[ $? -eq 1 ] && grep -q 'shorter than one sample interval' err
ok $? "dynamics ramp 90 1e-300: refused too"
"$HARDPOINT" -q -c 'set dyn-rate 1000; dynamics ramp 90 0.001' >out 2>err
[ $? -eq 0 ] && ! grep -qiw -e nan -e inf out && [ "$(grep -o 'peak driver torque [0-9.]*' out | wc -c)" -lt 40 ]
ok $? "a ramp of one sample interval runs, with plain numbers"

# --- interactive: progress and Ctrl-C -----------------------------------------
[ "${TMUX_BIN+set}" = set ] || TMUX_BIN=$(command -v tmux || true)
if [ -z "$TMUX_BIN" ] || [ ! -x "$TMUX_BIN" ]; then
	skip "tmux not found"; skip "tmux not found"; skip "tmux not found"
	echo "1..$n"
	exit 0
fi
tm() { "$TMUX_BIN" -L "$sock" "$@"; }
has() { tm capture-pane -p -t hp | grep -qF -- "$1"; }
poll() { i=0; while [ $i -lt 100 ]; do has "$1" && return 0; sleep 0.1; i=$((i + 1)); done; return 1; }
mkdir home
tm new-session -d -s hp -x 160 -y 30 "HOME=$tmp/home HARDPOINT_HISTFILE=$tmp/hist $HARDPOINT; sleep 60"
poll 'hardpoint>'
tm send-keys -t hp 'set dyn-time 3600; set dyn-rate 250; dynamics sine 30 1' Enter
poll 'dynamics: t = '
ok $? "a long run shows its progress line"
tm send-keys -t hp C-c
poll 'dynamics: interrupted at t = '
ok $? "Ctrl-C stops it with one line"
tm send-keys -t hp "export csv $tmp/kept.csv" Enter
i=0; while [ $i -lt 100 ] && [ ! -s kept.csv ]; do sleep 0.1; i=$((i + 1)); done
[ "$(wc -l <kept.csv 2>/dev/null || echo 0)" -gt 100 ]
ok $? "the samples so far are kept and exported ($(wc -l <kept.csv 2>/dev/null || echo 0) lines)"
echo "1..$n"
