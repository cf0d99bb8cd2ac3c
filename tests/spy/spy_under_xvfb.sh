#!/usr/bin/env bash
# hil-spy as a user runs it, under a virtual X display: record a short run with
# lcm-logger, replay it with lcm-logplayer (the commands of docs/lcm.md), start
# hil-spy, double-click HIL_STATE, click a field to chart it, and check what the
# windows show: the channel table (read from Swing by spy_probe.jar), the viewer
# and chart windows (the probe and xdotool), the chart's pixels (screenshot), and
# no Java exception. Screenshots and logs stay in ARTIFACTS.
# Usage: spy_under_xvfb.sh HIL_SPY PUBLISH_STATES PROBE_JAR ARTIFACTS
# shellcheck disable=SC2016  # the awk programs are in single quotes on purpose
set -euo pipefail
spy=$1 publisher=$2 probe_jar=$3 out=$4
url='udpm://239.255.76.67:7667?ttl=0'  # hil-sim's and hil-spy's default
record_url='udpm://239.255.76.67:7668?ttl=0'
fail() { echo "FAIL: $*" >&2; exit 1; }

# A private network namespace with multicast over lo only: the default URL is
# safe to use there, and nothing reaches another test or host.
if [ "${HIL_SPY_TEST_NETNS:-0}" != 1 ]; then
  [ "$(id -u)" -eq 0 ] || { echo "SKIPPED: needs root for a private network namespace"; exit 77; }
  exec unshare --net env HIL_SPY_TEST_NETNS=1 "$0" "$@"
fi
ip link set lo up
ip route add 224.0.0.0/4 dev lo

for f in "$spy" "$publisher" "$probe_jar"; do [ -x "$f" ] || [ -r "$f" ] || fail "$f was not built"; done
for tool in Xvfb xdotool xwd lcm-logger lcm-logplayer /usr/bin/python3; do
  command -v "$tool" >/dev/null || fail "$tool is missing (scripts/setup installs it)"
done
convert=${HIL_CONVERT:-convert}
rm -rf "$out" && mkdir -p "$out"

pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill -- "$pid" 2>/dev/null || true; done
}
trap cleanup EXIT

say() { printf '%s: %s\n' "$(date +%T.%N | cut -c1-12)" "$*"; }

say "Xvfb"
exec 3>"$out/display"
Xvfb -displayfd 3 -screen 0 1600x1200x24 -nolisten tcp >"$out/xvfb.log" 2>&1 &
pids+=("$!")
exec 3>&-
for _ in $(seq 100); do [ -s "$out/display" ] && break; sleep 0.1; done
[ -s "$out/display" ] || fail "Xvfb did not start: $(cat "$out/xvfb.log")"
DISPLAY=:$(head -n1 "$out/display")
export DISPLAY

say "hil-spy on $DISPLAY"
probe=$out/probe.txt
JAVA_TOOL_OPTIONS="-javaagent:$probe_jar=$probe" "$spy" >"$out/hil-spy.log" 2>&1 &
spy_pid=$!
pids+=("$spy_pid")
say "record 2 s of HIL_STATE at 100 Hz with lcm-logger (on another port: the spy hears only the replay)"
chrt -f 1 lcm-logger -f --lcm-url="$record_url&recv_buf_size=4194304" "$out/run.lcmlog" \
  >"$out/lcm-logger.log" 2>&1 &
logger_pid=$!
pids+=("$logger_pid")
sleep 0.5  # lcm-logger subscribes before the first state
"$publisher" "$record_url" 2 10 >"$out/publisher.log" 2>&1 || fail "publisher: $(cat "$out/publisher.log")"
kill -INT "$logger_pid"
wait "$logger_pid" || true
[ -s "$out/run.lcmlog" ] || fail "lcm-logger recorded nothing"

say "lcm-logplayer replaying it in a loop"
# Its own session, so that the loop and its lcm-logplayer are killed together.
setsid bash -c "while :; do lcm-logplayer --lcm-url='$url' '$out/run.lcmlog'; done" \
  >"$out/lcm-logplayer.log" 2>&1 &
pids+=("-$!")

# wait_for WHAT AWK_PROGRAM: until the probe's dump matches (the program prints the
# match), or 30 s; the match goes to stdout.
wait_for() {
  local what=$1 program=$2 found
  for _ in $(seq 300); do
    kill -0 "$spy_pid" 2>/dev/null || fail "hil-spy exited: $(cat "$out/hil-spy.log")"
    if grep -q 'Exception in thread' "$out/hil-spy.log"; then
      cat "$out/hil-spy.log" >&2
      fail "hil-spy threw while waiting for $what"
    fi
    if [ -s "$probe" ] && found=$(awk -F'\t' "$program" "$probe") && [ -n "$found" ]; then
      printf '%s\n' "$found"
      return 0
    fi
    sleep 0.1
  done
  echo "--- probe:" >&2; cat "$probe" >&2 || true
  echo "--- hil-spy:" >&2; cat "$out/hil-spy.log" >&2
  fail "timed out waiting for $what"
}
screenshot() {
  xwd -root -silent | "$convert" xwd:- "png:$out/$1" || fail "screenshot $1 failed"
  say "screenshot $out/$1"
}
# place TITLE_REGEX X Y: moves the windows xdotool finds by that name.
place() {
  local ids
  ids=$(xdotool search --name "$1") || fail "xdotool finds no window named $1"
  for id in $ids; do xdotool windowmove "$id" "$2" "$3"; done
}
# Window geometry "X Y W H" of the window titled $1 in the probe's dump.
window_geometry() { awk -F'\t' -v t="$1" '$1 == "window" && $2 == t { print $3, $4, $5, $6; exit }' "$probe"; }

# Row columns: x y Channel Type NumMsgs Hz 1/Hz Jitter Bandwidth Undecodable.
row_of() { awk -F'\t' -v c="$1" '$1 == "row" && $4 == c { print; exit }' "$probe"; }
first=$(wait_for "HIL_STATE in the channel table" '$1 == "row" && $4 == "HIL_STATE" && $6 > 0 { print; exit }')
wait_for "HIL_STATS in the channel table" '$1 == "row" && $4 == "HIL_STATS" { print; exit }' >/dev/null
sleep 1.5  # the spy updates its table once a second
row=$(row_of HIL_STATE)
stats=$(row_of HIL_STATS)
screenshot channels.png
say "channel table: ${row//$'\t'/ | }"
say "               ${stats//$'\t'/ | }"
IFS=$'\t' read -r _ _ _ _ _ first_count _ <<<"$first"
IFS=$'\t' read -r _ x y _ type count hz _ _ _ undecodable <<<"$row"
[ "$type" = hil_state_t ] || fail "HIL_STATE shows type '$type', not hil_state_t"
[ "$undecodable" = 0 ] || fail "HIL_STATE: $undecodable undecodable messages"
[ "$count" -gt "$first_count" ] || fail "HIL_STATE: no message decoded in 1.5 s of replay"
IFS=$'\t' read -r _ _ _ _ stats_type _ _ _ _ _ stats_undecodable <<<"$stats"
[ "$stats_type" = hil_stats_t ] || fail "HIL_STATS shows type '$stats_type', not hil_stats_t"
[ "$stats_undecodable" = 0 ] || fail "HIL_STATS: $stats_undecodable undecodable messages"

say "double-click HIL_STATE at $x,$y"
xdotool mousemove "$x" "$y" click --repeat 2 --delay 100 1
wait_for "the HIL_STATE viewer window" '$1 == "window" && $2 == "HIL_STATE" { print; exit }' >/dev/null
# There is no window manager: every window opens at 0,0. Side by side, one
# screenshot shows them all.
place "^HIL_STATE\$" 800 0
wait_for "the viewer at 800,0" '$1 == "window" && $2 == "HIL_STATE" && $3 == 800 { print; exit }' >/dev/null
field=$(wait_for "the viewer's sim_time_s row" '$1 == "field" && $2 == "sim_time_s" && $3 > 800 { print; exit }')
sleep 0.5  # the sparklines get a few points
screenshot viewer.png
IFS=$'\t' read -r _ name fx fy <<<"$field"

say "click $name at $fx,$fy"
xdotool mousemove "$fx" "$fy" click 1
wait_for "a chart window of $name" "\$1 == \"window\" && \$2 == \"$name\" { print; exit }" >/dev/null
place "^$name\$" 0 600
wait_for "the chart at 0,600" "\$1 == \"window\" && \$2 == \"$name\" && \$4 == 600 { print; exit }" >/dev/null
sleep 1.5  # the chart fills with the replay
screenshot chart.png
read -r cx cy cw ch <<<"$(window_geometry "$name")"

# The chart's trace is drawn in a saturated colour; the window's frame, axes and
# labels are grey. A chart without data (or no chart) has none of it.
/usr/bin/python3 - "$out/chart.png" "$cx" "$cy" "$cw" "$ch" <<'EOF' || fail "the chart shows no trace"
import sys
from PIL import Image
path, x, y, w, h = sys.argv[1], *map(int, sys.argv[2:])
chart = Image.open(path).convert("RGB").crop((x, y, x + w, y + h))
saturation = chart.convert("HSV").getchannel("S").histogram()
coloured = sum(saturation[128:])
print(f"chart window {w}x{h} at {x},{y}: {coloured} trace pixels")
sys.exit(0 if coloured > 1000 else 1)
EOF

if grep -E 'Exception|Error' "$out/hil-spy.log"; then fail "hil-spy printed the Java errors above"; fi
# lcm-spy 1.3.1 counts one "undecodable" message when one arrives while the viewer
# it just created is not in its window yet (a NullPointerException of its own);
# more than that one is a real decoding failure.
IFS=$'\t' read -r _ _ _ _ _ _ _ _ _ _ undecodable <<<"$(row_of HIL_STATE)"
[ "$undecodable" -le 1 ] || fail "HIL_STATE: $undecodable undecodable messages after the chart opened"
say "PASS: HIL_STATE hil_state_t, $count messages, $hz Hz, 0 undecodable; chart of $name open"
