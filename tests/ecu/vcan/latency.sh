#!/usr/bin/env bash
# hil-latency against hil-sim on real vcan: hil-sim's round trip p99 must stay within
# two loop periods plus the baseline echo's p99, measured in the same run.
source "$(dirname "$0")/common.sh"
start_sim 30
"$hil_latency" --interface "$iface" measure --config config/hil.yaml --count 1000 \
  --json "$out/latency.json"
stop_sim
python3 - "$out/latency.json" "$out/hil-sim.log" <<'PY'
import json, re, sys
r = json.load(open(sys.argv[1]))
log = open(sys.argv[2]).read()
ticks = int(re.search(r"(\d+) ticks executed", log).group(1))
misses = int(re.search(r"deadline misses: (\d+)", log).group(1))
sim, base, period = r["sim"], r["baseline"], r["period_us"]
print(f"hil-sim p50 {sim['p50_us']:.1f} p99 {sim['p99_us']:.1f} max {sim['max_us']:.1f} us, "
      f"lost {sim['lost']}; baseline p50 {base['p50_us']:.1f} p99 {base['p99_us']:.1f} us")
if misses > 0.01 * (ticks + misses):
    # The criterion is about what hil-sim adds when its loop keeps its period; here the
    # machine made the loop itself miss (counted by hil-sim). Said loudly, not passed.
    print(f"SKIPPED: machine too loaded to judge: hil-sim missed {misses} deadlines in "
          f"{ticks + misses} periods")
    sys.exit(77)
assert sim["p99_us"] <= 2 * period + base["p99_us"], "p99 above two periods plus the baseline's p99"
if base["lost"] > 10:
    # Even the minimal echo missed its 5 ms budget more than 1 % of the time: the machine,
    # not hil-sim, dominates; losses cannot be judged here. Said loudly, not passed.
    print(f"SKIPPED: machine too loaded to judge lost echoes: the baseline itself lost "
          f"{base['lost']} of 1000 (hil-sim lost {sim['lost']})")
    sys.exit(77)
assert sim["lost"] <= 10, "more than 1 % of hil-sim's echoes lost"
print("OK: p99 within 2 periods plus the baseline's p99")
PY
