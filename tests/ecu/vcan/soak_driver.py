"""The soak's driver, one process for the whole run: every 3 s the next fault line for
hil-ecu's --faults-stdin (on stdout), every second hil-sim's resident memory (to a file).
A shell loop would fork sleep, date and awk each time, and in the emulated guest every
fork stalls the virtual CPUs for tens of milliseconds: enough to put inputs into
timeout and to count against hil-sim's compute time.
  soak_driver.py SIM_PID SECONDS RSS_FILE"""
import sys
import time

FAULTS = ["wrong-crc frames=1", "stuck-counter frames=1", "skip-counter steps=5",
          "wrong-dlc dlc=4 frames=1", "silence ms=100 message=ECU_TorqueCmd"]


def resident_kb(pid):
    try:
        with open(f"/proc/{pid}/status") as status:
            for line in status:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1])
    except OSError:
        return None
    return None


def main():
    pid, seconds, rss_path = int(sys.argv[1]), float(sys.argv[2]), sys.argv[3]
    start = time.monotonic()
    next_fault, next_sample, fault = start + 3.0, start, 0
    with open(rss_path, "w") as rss:
        while time.monotonic() - start < seconds + 5:
            now = time.monotonic()
            if now >= next_sample:
                kb = resident_kb(pid)
                if kb is None:
                    return
                rss.write(f"{now:.3f} {kb}\n")
                rss.flush()
                next_sample += 1.0
            if now >= next_fault:
                try:
                    print(FAULTS[fault % len(FAULTS)], flush=True)
                except BrokenPipeError:
                    return
                fault += 1
                next_fault += 3.0
            time.sleep(max(0.0, min(next_sample, next_fault) - time.monotonic()))


if __name__ == "__main__":
    main()
