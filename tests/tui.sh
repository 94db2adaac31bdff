#!/bin/sh
# tui.sh - the full-screen view in a real pseudo-terminal (tmux), TAP.
#
# Runs hardpoint in a shell in a private tmux server (120x40, TERM=xterm)
# and reads the screen with capture-pane, polling in 0.1 s steps for at
# most 5 s.  Checks: the numbers shown are the design's (the preset file)
# and the characteristic ranges are those of the `sweep travel` table
# (min and max worked out here with awk); + changes A.z and the ranges,
# u restores them; G shows the geometry panel, where a nudge of A.z moves
# the drawn lower arm (and nothing above C), V its views, at 80x24 too,
# in braille on a UTF-8 terminal; t builds the equivalent wishbone, shows
# both, and back;
# ? shows the key help; : runs commands (one line, error, pager); an
# unsolvable design shows its reason; a 30x10 window asks to be enlarged;
# s asks for a file name and saves; q asks about unsaved changes; NO_COLOR
# and a monochrome terminal mean no colour; leaving restores the normal screen and the shell; from
# the REPL, q returns to the prompt with the edit kept.
# Needs TMUX_BIN (tmux's path; empty: skip) and HARDPOINT.

if [ -z "$TMUX_BIN" ] || [ ! -x "$TMUX_BIN" ]; then
	echo "1..0 # SKIP tmux not found"
	exit 0
fi
: "${HARDPOINT:?HARDPOINT must name the program}"
. "${srcdir:-.}/tests/tap.sh"
unset TMUX  # our own server, even when make check runs inside tmux
srcdir=${srcdir:-.}

tmp=$(mktemp -d "${TMPDIR:-/tmp}/hp-tui.XXXXXX") || exit 1
sock=hp-tui-$$
tm() { "$TMUX_BIN" -L "$sock" -f /dev/null "$@"; }
cleanup() { tm kill-server >/dev/null 2>&1; rm -rf "$tmp"; }
trap cleanup EXIT
trap 'exit 1' INT TERM HUP


esc=$(printf '\033')
colour_re="$esc\\[([0-9]+;)*(3[0-7]|4[0-7]|38|48|9[0-7]|10[0-7])(;[0-9]+)*m"

snap() { tm capture-pane -p -t hp > "$tmp/screen" 2>/dev/null; }
# wait_for ERE: the screen shows a line matching it within 5 s.
wait_for() {
	i=0
	while :; do
		snap
		grep -Eq -- "$1" "$tmp/screen" && return 0
		i=$((i + 1))
		[ $i -ge 50 ] && return 1
		sleep 0.1
	done
}
# wait_gone ERE: no line matches any more within 5 s.
wait_gone() {
	i=0
	while :; do
		snap
		grep -Eq -- "$1" "$tmp/screen" || return 0
		i=$((i + 1))
		[ $i -ge 50 ] && return 1
		sleep 0.1
	done
}
alt_off() {
	i=0
	while [ "$(tm display -p -t hp '#{alternate_on}')" != 0 ]; do
		i=$((i + 1))
		[ $i -ge 50 ] && return 1
		sleep 0.1
	done
}
# shell_back: the pane's foreground program is the shell again (10 s), so
# what is typed next goes to it and not to a hardpoint still exiting.
shell_back() {
	i=0
	while [ "$(tm display -p -t hp '#{pane_current_command}')" != sh ]; do
		i=$((i + 1))
		[ $i -ge 100 ] && return 1
		sleep 0.1
	done
}
keys() { tm send-keys -t hp "$@"; }
type_line() { tm send-keys -t hp -l "$1"; tm send-keys -t hp Enter; }
near() { awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { exit !(a - b <= t && b - a <= t) }'; }
re() { printf '%s' "$1" | sed 's/[.[\*^$()+?{|]/\\&/g'; }

# The camber range the view shows (lo hi), from the last snapshot.
shown_camber() {
	awk '{ for (i = 1; i + 3 <= NF; i++) if ($i == "camber" && $(i + 2) == "..") { print $(i + 1), $(i + 3); exit } }' "$tmp/screen"
}
# min and max of the camber column of `sweep travel` after commands $1.
batch_camber() {
	"$HARDPOINT" -c "$1; sweep travel" |
		awk '$NF == "ok" { v = $3 + 0; if (k++ == 0 || v < lo) lo = v; if (k == 1 || v > hi) hi = v }
		     END { print lo, hi }'
}
camber_is() { # expected "lo hi"
	set -- $1 $(shown_camber)
	[ $# -eq 4 ] && near "$1" "$3" 0.0011 && near "$2" "$4" 0.0011
}

# The preset's own numbers for A.
az=$(awk '$1 == "point" && $2 == "A" { print $5 }' "$srcdir/presets/peugeot405.hp")
ax=$(awk '$1 == "point" && $2 == "A" { printf "%.3f", $3 }' "$srcdir/presets/peugeot405.hp")
ay=$(awk '$1 == "point" && $2 == "A" { printf "%.3f", $4 }' "$srcdir/presets/peugeot405.hp")
a_row() { echo "^ A +$(re "$ax") +$(re "$ay") +$(re "$(awk -v z="$az" -v d="$1" 'BEGIN { printf "%.3f", z + d }')") "; }

mkdir -p "$tmp/state"
tm new-session -d -s hp -x 120 -y 40 \
	"env -i PATH='$PATH' HOME='$tmp' XDG_STATE_HOME='$tmp/state' TERM=xterm HARDPOINT_DATADIR='${HARDPOINT_DATADIR:-}' PS1='$ ' sh" ||
	{ echo "1..0 # SKIP tmux cannot start a server"; exit 0; }
shell_back
type_line "cd '$tmp' && '$HARDPOINT' --tui"

# --- the view opens on the default design ---
wait_for 'Hard points'
ok $? "hardpoint --tui opens the full-screen view"
wait_for "$(a_row 0)"
ok $? "the A row shows the preset's A ($ax $ay $az)"
wait_for ' A\.z = '"$(re "$(printf %.3f "$az")")"' mm'
ok $? "A.z is the selected coordinate"
before=$(batch_camber "echo")
camber_is "$before"
ok $? "camber range shown ($(shown_camber)) is min..max of 'sweep travel' ($before)"
tm capture-pane -e -p -t hp | grep -Eq -- "$colour_re"
ok $? "with colours allowed, the screen uses colours"
cost_line=$("$HARDPOINT" -q -c cost 2>/dev/null | head -1) # cost T = wheel travel W + steering S
cost_total=$(echo "$cost_line" | awk '{ print $2 }')
# the steering share of the cost's "shares:" line; over 90 %, the panel says so
cost_share=$("$HARDPOINT" -q -c cost 2>/dev/null | sed -n 's/^  shares:.* steering \([0-9.]*\) %.*/\1/p')
cost_parts="! steering is $cost_share % of it"
grep -q "Cost $(re "$cost_total")" "$tmp/screen" && grep -q "$(re "$cost_parts")" "$tmp/screen"
ok $? "the cost shown is the cost command's: $cost_total, $cost_parts"

# --- S: the selected coordinate's sensitivities, as the command has them ---
keys S
wait_for 'd metric / d A\.z per mm'
ok $? "S shows the sensitivities of the selected coordinate A.z"
want=$("$HARDPOINT" -c 'sensitivity A.z toe-range; export csv -' --csv 2>/dev/null | awk -F, 'NR == 2 { printf "%.3g", $3 }')
grep -Eq "toe-range +$(re "$want") deg/mm" "$tmp/screen"
ok $? "its toe-range derivative is the sensitivity command's ($want deg/mm)"
keys S
wait_for 'Statics at design'
ok $? "S again brings the statics back"

# --- G: the geometry panel; a nudge of A.z moves the drawn lower arm ---
# The panel is columns 44 on, rows 3 to 38 of the 120x40 screen (its
# header on row 2); without UTF-8 (this shell has no locale) it draws in
# plain characters, the selected point A as '@'.
panel() { cut -c 44- "$1" | sed -n '3,38p'; }
# at CHAR FILE: "row col" of the first CHAR in the panel
at() { panel "$2" | awk -v c="$1" '{ i = index($0, c); if (i) { print NR, i; exit } }'; }
keys G
wait_for 'front view at design, a cell [0-9]+ mm'
ok $? "G shows the geometry panel: the front view of the design pose"
panel "$tmp/screen" > "$tmp/geo-before"
for p in C0 B0 C B P D E; do
	grep -Eq -- "o$p|${p}o" "$tmp/geo-before" || ok 1 "the front view names $p beside its point"
done
grep -q '@A' "$tmp/geo-before" && grep -q 'C0' "$tmp/geo-before" && grep -q 'B0' "$tmp/geo-before" &&
	grep -Eq '[-|/\\]' "$tmp/geo-before" && ! grep -q "$(printf '\342\240')" "$tmp/geo-before"
ok $? "without UTF-8 the panel draws in plain characters, the points named, A selected (@)"
! grep -q 'Statics at design' "$tmp/screen" && grep -q 'camber (deg) over travel' "$tmp/screen"
ok $? "the geometry panel takes the info panel's place, the curve stays"
a0=$(at @ "$tmp/screen"); c0=$(at C "$tmp/screen")
keys ']' + + + + +
wait_for "$(a_row 50)"
ok $? "] and + five times raise A.z by 50 mm"
sleep 0.3; snap
panel "$tmp/screen" > "$tmp/geo-after"
a1=$(at @ "$tmp/screen")
set -- $a0 $a1 $c0
[ $# -eq 6 ] && [ "$3" -lt "$1" ]
ok $? "the selected A is drawn higher after the nudge (row $1 -> $3 of the panel)"
# The cells that changed: all below C's row, some on the lower arm's
# span (between A's column and the pivots D, E inboard of it).
changed=$(awk 'NR == FNR { b[FNR] = $0; next } { n = length($0) > length(b[FNR]) ? length($0) : length(b[FNR])
	for (i = 1; i <= n; i++) if (substr($0, i, 1) != substr(b[FNR], i, 1)) print FNR, i }' "$tmp/geo-before" "$tmp/geo-after")
arm=$(echo "$changed" | awk -v r="$1" -v c="$2" '$1 >= r - 5 && $1 <= r + 1 && $2 > c + 3' | wc -l)
above=$(echo "$changed" | awk -v cr="$5" '$1 < cr - 1' | wc -l)
[ -n "$changed" ] && [ "$arm" -ge 3 ] && [ "$above" -eq 0 ]
ok $? "the drawn lower arm moves: $arm changed cells on its span, $above above C (row $5), of $(echo "$changed" | wc -l)"
keys u u u u u '['
wait_for "$(a_row 0)"
keys V
wait_for 'side view at design'
ok $? "V turns the panel to the side view"
keys V
wait_for 'top view at design'
ok $? "V again: the top view"
keys V G
wait_for 'Statics at design'
ok $? "G again brings the info panel back"

# --- an edit changes the numbers, undo restores them ---
keys + + +
wait_for "$(a_row 3)"
ok $? "+ three times raises A.z by 3 mm (step 1 mm)"
after=$(batch_camber "move A 0 0 3")
camber_is "$after"
ok $? "camber range follows the edit ($(shown_camber); sweep says $after)"
[ "$before" != "$after" ] && ! camber_is "$before"
ok $? "the camber range shown changed"
grep -q '\[modified\]' "$tmp/screen"
ok $? "the title says the design is modified"
keys u
wait_for "$(a_row 2)"
ok $? "u undoes one nudge"
keys u u
wait_for "$(a_row 0)" && camber_is "$before"
ok $? "u u restores A.z and the camber range"
! grep -q '\[modified\]' "$tmp/screen"
ok $? "after undoing every edit the design is not modified"
keys u
wait_for 'nothing to undo'
ok $? "u with nothing to undo says so"

# --- t cycles the topologies: the equivalent wishbone, both shown, the
# five-link, and back ---
keys t
wait_for 'wishbone: C C0 F G built as the equivalent design'
ok $? "t builds the equivalent double wishbone"
grep -Eq '^ *kpi +deg +10\.0016 +10\.0016 +0\.0000' "$tmp/screen" &&
	grep -Eq '^ *camber \+80 +deg +-0\.5505 +-2\.3471' "$tmp/screen"
ok $? "t shows both topologies' figures at once: KPI matched, camber at +80 not"
keys q
wait_for '^ hardpoint .*\| wishbone \|'
ok $? "t switches to the double wishbone"
! grep -q 'not solved' "$tmp/screen"
ok $? "the built wishbone reaches every pose of the sweep (none counted unsolved)"
keys t
wait_for 'fivelink: C F G built as the equivalent design'
ok $? "t again builds the five-link"
keys q
wait_for '^ hardpoint .*\| fivelink \|'
ok $? "t again switches to the five-link"
keys t
wait_for 'macpherson: C C0 restored as kept'
ok $? "t a third time restores the strut's own points"
keys q
wait_for '^ hardpoint .*\| macpherson \|'
ok $? "t a third time switches back to MacPherson"

# --- key help ---
keys '?'
wait_for 'Keys of the full-screen view'
ok $? "? opens the key help"
cp "$tmp/screen" "$tmp/help-page" # and its last page, if it has more
keys G # the pager's end
wait_for 'for a command of the language'
cat "$tmp/screen" >> "$tmp/help-page"
for k in '+' 'u' 't' 'q' ':' '?' 'G' 'V'; do
	grep -Eq "^  $(re "$k") +[a-z]" "$tmp/help-page" || { ok 1 "the help lists key $k"; continue; }
	ok 0 "the help lists key $k"
done
key_rows() { grep -E '^  ([^ ]|Ctrl-L|Up|Down|Left|Right|Enter) {2,}[a-z]' "$1" | sed 's/ *$//' | sort -u; }
key_rows "$tmp/help-page" > "$tmp/keys-view"
key_rows "$srcdir/help/tui.txt" > "$tmp/keys-topic"
[ -s "$tmp/keys-view" ] && cmp -s "$tmp/keys-view" "$tmp/keys-topic"
ok $? "help/tui.txt lists the keys exactly as ? shows them ($(wc -l < "$tmp/keys-view") keys)"
keys q
wait_for 'Hard points'
ok $? "q closes the help"

# --- the command line ---
keys :
wait_for '^:'
type_line 'echo hello-from-tui'
wait_for '^hello-from-tui'
ok $? ": runs a command, its one line of output in the message line"
keys :
type_line 'point Q 1 2 3'
wait_for "unknown point 'Q'"
ok $? ": shows a command's error in the message line"
keys :
type_line 'show points'
wait_for 'lines 1-[0-9]+ of [0-9]+'
ok $? ": shows longer output in a pager"
keys q
wait_for 'Hard points'
ok $? "q closes the pager"

# --- a design that cannot be solved at all ---
keys :
type_line "point C $ax $ay $az"
wait_for 'the design cannot be solved: points A and C coincide'
ok $? "an unsolvable design shows its reason"
grep -Eq '^.* caster +- deg' "$tmp/screen"
ok $? "... and '-' for its values"
keys u
wait_gone 'cannot be solved'
ok $? "u brings the solvable design back"

# --- a small window ---
tm resize-window -t hp -x 30 -y 10
wait_for 'enlarge the window'
ok $? "a 30x10 window shows the enlarge message"
grep -q '80x24' "$tmp/screen"
ok $? "... with the size needed"
tm resize-window -t hp -x 120 -y 40
wait_for 'Hard points'
ok $? "back at 120x40 the panels return"

# --- save asks for a name ---
keys +
wait_for "$(a_row 1)"
keys s
wait_for '^save as:'
ok $? "s asks for a file name when the design has none"
type_line 'saved.hp'
wait_for '^saved saved\.hp'
ok $? "s saves and says so"
grep -qx "point A $(awk '$1 == "point" && $2 == "A" { print $3, $4 }' "$srcdir/presets/peugeot405.hp") $(awk -v z="$az" 'BEGIN { print z + 1 }')" "$tmp/saved.hp"
ok $? "the saved file has the edited A"
wait_gone '\[modified\]'
ok $? "after saving the design is not modified"

# --- quit asks about unsaved changes ---
keys +
wait_for "$(a_row 2)"
keys q
wait_for 'unsaved changes'
ok $? "q asks first when the design is unsaved"
keys n
wait_gone 'unsaved changes'
grep -q 'Hard points' "$tmp/screen"
ok $? "answering n stays in the view"
keys q
wait_for 'unsaved changes'
keys y
alt_off
ok $? "answering y leaves the alternate screen"
shell_back
type_line 'echo ok-'$$'-$?'
wait_for "^ok-$$-0\$"
ok $? "the shell works after the view, and hardpoint exited 0"

# --- NO_COLOR ---
type_line "NO_COLOR=1 '$HARDPOINT' --tui"
wait_for 'Hard points'
ok $? "NO_COLOR=1 hardpoint --tui opens the view"
tm capture-pane -e -p -t hp > "$tmp/escaped"
! grep -Eq -- "$colour_re" "$tmp/escaped"
ok $? "with NO_COLOR set, no colour on the screen"
grep -q "$esc\\[[0-9;]*7m" "$tmp/escaped"
ok $? "... but reverse video for the bars"
keys q
alt_off
ok $? "q on an unchanged design leaves at once"
shell_back

# --- a terminal without colours ---
type_line "TERM=xterm-mono '$HARDPOINT' --tui"
wait_for 'Hard points'
tm capture-pane -e -p -t hp > "$tmp/escaped"
! grep -Eq -- "$colour_re" "$tmp/escaped" && grep -q "$esc\\[[0-9;]*7m" "$tmp/escaped"
ok $? "on a monochrome terminal (xterm-mono): no colour, reverse video for the bars"
keys q
alt_off
shell_back

# --- 80x24: the cost panel fits, warnings show, the gnuplot panel reads ---
type_line "'$HARDPOINT' --tui"
wait_for 'Hard points'
tm resize-window -t hp -x 80 -y 24
wait_for '^ Hard points.*Statics at design'
info() { cut -c 44- "$tmp/screen"; } # the info panel, right of the points
info | grep -q "^ *Cost $(re "$cost_total") *\$" && info | grep -q "^ *$(re "$cost_parts") *\$"
ok $? "80x24: the cost and its parts are shown whole in the 36-column panel ($(info | grep -A1 Cost | tr -s ' ' | tr '\n' '/'))"
info | grep -Eq '^ *caster +2\.619 KPI +10\.002 deg *$' && info | grep -Eq '^ *scrub +24\.331 trail +15\.459 mm *$'
ok $? "80x24: the statics, two a line, whole"
keys :
type_line 'point A 503.46 687.25 900'
wait_for '! joint-order caster kpi scrub'
ok $? "a ball joint above the top mount: the warnings' checks are shown"
grep -q '^ A!' "$tmp/screen" && grep -q '^ C0!' "$tmp/screen" && grep -q '^ P!' "$tmp/screen" && ! grep -q '^ B!' "$tmp/screen"
ok $? "... and the points they name are marked !"
keys u
wait_gone 'joint-order'
ok $? "undo clears the warnings"
if [ -n "${GNUPLOT:-}" ] && [ -x "$GNUPLOT" ]; then
	keys g
	wait_for 'curve drawn by gnuplot'
	ok $? "80x24: g draws the curve with gnuplot"
	# The y tic numbers, top to bottom: strictly decreasing (none overwrites
	# another), at least three; the x tics of the travel range below.
	labels=$(sed -n '/camber (deg) over travel/,/curve drawn by/p' "$tmp/screen" |
		awk '$1 ~ /^-?[0-9.]+$/ && ($2 ~ /^[+|]/) { print $1 }')
	echo "$labels" | awk 'NR > 1 && $1 >= p { bad = 1 } { p = $1; n++ } END { exit bad || n < 3 }' &&
		grep -Eq '^ *-80 +-60 +-40 +-20 +0 +20 +40 +60 +80 *$' "$tmp/screen"
	ok $? "80x24: the gnuplot panel has distinct y tics ($(echo $labels)) and the x tics"
	rows=$(sed -n '/camber (deg) over travel/,/curve drawn by/p' "$tmp/screen" | grep -c '[*]')
	[ "$rows" -ge 3 ]
	ok $? "80x24: the curve spans $rows rows of the gnuplot panel"
	keys g
else
	skip "gnuplot not found: the gnuplot panel at 80x24"
fi
# the status line keeps whole fields: with the step at 10 mm it is one
# column wider than 60, and the frame time went to "m" (metres?)
keys ']'
wait_for '^ A\.z = .* \| step 10 mm'
tail -1 "$tmp/screen" | grep -Eq '^ [A-Z0-9]+\.[xyz] = [-0-9.]+ mm( \| step [0-9.]+ mm)?( \| curve [a-z_]+)?( \| frame [0-9.]+ ms)? +\? keys +q (quit|leave) *$'
ok $? "80x24: the status line cuts whole fields, never a unit ($(tail -1 "$tmp/screen" | tr -s ' '))"
keys '['
# f frees by a few steps, and says so; : free lists the bounds
keys Down
wait_for '^ B\.z = '
keys f
wait_for 'B\.z free within \+-5 mm \(5 steps of 1 mm\)'
ok $? "f frees B.z by +-5 steps of 1 mm and says so"
bz=$(awk '$1 == "point" && $2 == "B" { print $5 }' "$srcdir/presets/peugeot405.hp")
keys :
type_line 'free'
wait_for 'B\.z +'"$(re "$(printf %.3f "$bz")")"'  in \['
grep -q "B\.z .* in \[$(re "$(awk -v z="$bz" 'BEGIN { print z - 5 }')"), $(re "$(awk -v z="$bz" 'BEGIN { print z + 5 }')")\]" "$tmp/screen"
ok $? "free lists B.z within [$bz - 5, $bz + 5], not +-100"
keys f
keys Up
keys G
wait_for 'front view at design'
small=$(cut -c 44- "$tmp/screen" | sed -n '3,21p')
echo "$small" | grep -q '@A' && echo "$small" | grep -Eq 'oC0|C0o' && echo "$small" | grep -Eq 'oB0|B0o' &&
	echo "$small" | grep -Eq 'oP|Po' && [ "$(echo "$small" | grep -c '[-|/\\]')" -ge 10 ]
ok $? "80x24: the geometry panel draws the front view in 37x19 cells, every point named"
keys G
wait_for 'Statics at design'
tm resize-window -t hp -x 120 -y 40
# --- 120x40: the info panel uses the width: the results beside the design
wait_for '^ Hard points.*Statics at design.*Ackermann'
ok $? "120x40: Ackermann and the cost stand beside the statics"
want=$("$HARDPOINT" -c 'sweep travel' | awk '$NF == "ok" { v = $7 + 0; if (k++ == 0 || v < lo) lo = v; if (k == 1 || v > hi) hi = v } END { printf "%.3f .. %.3f", lo, hi }')
grep -Eq "caster +$(re "$want") deg" "$tmp/screen"
ok $? "120x40: more ranges over travel: caster $want, as sweep travel's column"
keys q
alt_off
shell_back

# --- on a UTF-8 terminal the geometry panel draws in braille ---
type_line "LANG=C.UTF-8 '$HARDPOINT' --tui"
wait_for 'Hard points'
keys G
wait_for 'front view at design'
braille=$(cut -c 44- "$tmp/screen" | grep -c "$(printf '\342\240\|\342\241\|\342\242\|\342\243')")
[ "$braille" -ge 15 ] && grep -q '@A' "$tmp/screen"
ok $? "LANG=C.UTF-8: the geometry panel draws in braille cells ($braille rows), A selected"
keys q
alt_off
shell_back

# --- from the REPL ---
type_line "'$HARDPOINT' -q"
wait_for '^hardpoint> '
type_line 'tui'
wait_for 'Hard points'
ok $? "the tui command opens the view from the REPL"
keys +
wait_for "$(a_row 1)"
keys q
alt_off
ok $? "q leaves the view without asking"
type_line 'point A'
wait_for "^A +$(re "$ax") +$(re "$ay") +$(re "$(awk -v z="$az" 'BEGIN { printf "%.3f", z + 1 }')")\$"
ok $? "back at the prompt, the edit made in the view is kept"
type_line 'quit force'
shell_back
type_line 'echo done-'$$
wait_for "^done-$$\$"
ok $? "the REPL quits normally afterwards"

echo "1..$n"
[ "$failed" -eq 0 ]
