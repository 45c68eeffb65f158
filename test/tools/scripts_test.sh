#!/usr/bin/env bash
# scripts_test.sh plot TOOLS_PLOT | progress MARBLEBOT_PROGRESS: the shared tool scripts.
set -euo pipefail
what="$1" exe="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "scripts_test $what: $*" >&2; exit 1; }
case "$what" in
  plot)
    printf 'x,y\n1,2\n2,4\n3,3\n' > "$work/data.csv"
    echo "plot \"$work/data.csv\" every ::1 using 1:2 with linespoints title \"y\"" |
      "$exe" "$work/chart.png" --size 400,300 || fail "a good chart failed"
    # A PNG file: its 8-byte signature.
    [ "$(head -c 8 "$work/chart.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] ||
      fail "chart.png is not a PNG"
    if echo 'plot sin(' | "$exe" "$work/bad.png" 2> "$work/err"; then fail "a bad command succeeded"; fi
    grep -q "plot: $work/bad.png: gnuplot:" "$work/err" || fail "no one-line error: $(cat "$work/err")"
    [ ! -e "$work/bad.png" ] || fail "a failed chart left a file" ;;
  progress)
    since=$(( $(date +%s) - 60 ))
    "$exe" mission 2 4 --since "$since" --unit seeds --note "seed 102: 20/20" --terminal no \
      2> "$work/err" || fail "exit $?"
    # 60 s for 2 of 4: 60 s left (a second either way if the clock ticks during the call).
    grep -Eq '^mission: 2/4 seeds, 50 %, 1:0[0-2] elapsed, (0:59|1:0[0-2]) left; seed 102: 20/20$' \
      "$work/err" || fail "unexpected line: $(cat "$work/err")"
    [ "$(wc -l < "$work/err")" -eq 1 ] || fail "more than one line"
    if "$exe" mission 2 4 2> /dev/null; then fail "no --since accepted"; fi ;;
  *) fail "unknown test" ;;
esac
echo "scripts_test $what: ok"
