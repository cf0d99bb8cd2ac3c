#!/usr/bin/env bash
# Soak: hil-sim at 1 kHz under hil-ecu's closed speed loop for HIL_SOAK_S seconds
# (CMake's HIL_SOAK_SECONDS; 120 in CI, 3600 for the opt-in long run), with one fault
# every 3 s cycling through a wrong CRC, a stuck counter, a counter jump, a short
# frame and a 100 ms silence of the torque command. Judged: hil-sim's resident memory
# stays flat after warm-up (within 1 MiB over the last 80 % of the run), and every
# counter is explained by what was injected: each fault rejected exactly once under
# its cause (never excused), one input timeout per silence.
source "$(dirname "$0")/common.sh"
seconds=${HIL_SOAK_S:-120}
start_sim $((seconds + 60))
python3 "$(dirname "$0")/soak_driver.py" "$sim_pid" "$seconds" "$out/rss.txt" 2>/dev/null |
  "$hil_ecu" --config config/hil.yaml --interface "$iface" --mode speed --target-speed-mps 15 \
  --duration "$seconds" --faults-stdin --summary-json "$out/hil-ecu.json" >"$out/hil-ecu.log" 2>&1 || true
stop_sim
tail -n 20 "$out/hil-ecu.log"
python3 - "$out/hil-ecu.json" "$out/hil-sim.log" "$out/rss.txt" "$seconds" <<'PY'
import json, sys
import verdict
ecu = json.load(open(sys.argv[1]))
stats = verdict.sim_stats(sys.argv[2])
samples = [line.split() for line in open(sys.argv[3])]
rss = [(float(t), int(kb)) for t, kb in samples]
seconds = int(sys.argv[4])
f = ecu["faults"]
silences = len(ecu["silences"])
t0 = rss[0][0] if rss else 0.0
after_warmup = [kb for t, kb in rss if t - t0 >= 0.2 * seconds]
growth = max(after_warmup) - min(after_warmup) if after_warmup else None
print(f"hil-ecu injected {f}, {silences} silences of the torque command; hil-sim rejected "
      f"{stats['rejected_by']}, timeouts {stats['timeouts']}")
if after_warmup:
    print(f"hil-sim resident memory: {rss[0][1]} kB at start, {min(after_warmup)} to "
          f"{max(after_warmup)} kB after warm-up ({len(after_warmup)} samples), growth {growth} kB")
injected = {"checksum": f["wrong-crc"], "counter": f["stuck-counter"] + f["skip-counter"],
            "wrong length": f["wrong-dlc"]}
faults = sum(injected.values()) + silences
expected_timeouts = silences + 3  # and each input once when hil-ecu stops first
verdict.judge([
    # One every 3 s as planned; a loaded guest's sleeps run long, so half is enough.
    (f"faults injected through the run: {faults} >= {seconds // 6}", faults >= seconds // 6,
     False),
    *verdict.rejection_checks(stats, injected),
    (f"resident memory sampled after warm-up ({len(after_warmup)} samples)",
     len(after_warmup) >= 5, False),
    (f"resident memory flat after warm-up: growth {growth} kB <= 1024 kB",
     growth is not None and growth <= 1024, False),
    (f"one timeout per silence: {stats['timeouts']} == {silences} + 3",
     stats["timeouts"] == expected_timeouts, True),
    ("SIM_Status seen by hil-ecu", bool(ecu["sim_status_seen"]), False),
], verdict.overload(stats, expected_timeouts=expected_timeouts, injected=injected),
   f"{seconds} s at 1 kHz with {faults} faults: memory flat, every counter explained")
PY
