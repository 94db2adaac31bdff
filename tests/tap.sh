# tap.sh - the TAP helpers every shell test sources:
#   . "$srcdir/tests/tap.sh"
# ok STATUS DESCRIPTION  prints "ok N - ..." when STATUS is 0, else "not ok"
#                        (and counts it in $failed);
# skip REASON            prints "ok N # SKIP REASON";
# diag FILE...           prints files as TAP comments.
# The script prints the plan itself ("1..$n") at its end.
n=0
failed=0

ok() {
	n=$((n + 1))
	if [ "$1" -eq 0 ]; then
		echo "ok $n - $2"
	else
		echo "not ok $n - $2"
		failed=$((failed + 1))
	fi
}

skip() { n=$((n + 1)); echo "ok $n # SKIP $1"; }

diag() { sed 's/^/# /' "$@"; }
