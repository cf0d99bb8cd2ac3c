#!/usr/bin/python3
"""Draws the plots of a hil-sim run from the CSV files hil-log writes.

Called by `hil-log plot`; usable alone:
  hil-log-plot.py --state state.csv --histogram latency_histogram.csv --out DIR
Writes speed.png, yaw_rate.png, lateral_acceleration.png, wheel_speeds.png,
torques.png and latency_histogram.png into DIR.
"""
import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

WHEELS = ("fl", "fr", "rl", "rr")


def read_columns(path):
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        columns = {name: [] for name in reader.fieldnames or []}
        for row in reader:
            for name, value in row.items():
                columns[name].append(float(value))
    return columns


def read_histogram(path):
    bins, counts = [], []
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            bins.append(int(row["latency_us"]))
            counts.append(int(row["count"]))
    return bins, counts


def save(fig, out_dir, name):
    path = os.path.join(out_dir, name)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    print("wrote", path)


def line_plot(state, out_dir, name, title, ylabel, series, scale=1.0):
    fig, ax = plt.subplots(figsize=(10, 4))
    t = state["sim_time_s"]
    for column, label in series:
        ax.plot(t, [v * scale for v in state[column]], label=label)
    ax.set_title(title)
    ax.set_xlabel("simulated time [s]")
    ax.set_ylabel(ylabel)
    ax.grid(True)
    ax.legend(loc="best")
    save(fig, out_dir, name)


def torque_plot(state, out_dir):
    fig, axes = plt.subplots(2, 2, figsize=(12, 7), sharex=True)
    t = state["sim_time_s"]
    for ax, wheel in zip(axes.flat, WHEELS):
        ax.plot(t, state["commanded_drive_torque_Nm_" + wheel], label="drive commanded")
        ax.plot(t, state["wheel_drive_torque_Nm_" + wheel], "--", label="drive applied")
        ax.plot(t, state["commanded_brake_torque_Nm_" + wheel], label="brake commanded")
        ax.plot(t, [abs(v) for v in state["wheel_brake_torque_Nm_" + wheel]], "--",
                label="brake applied (magnitude)")
        ax.set_title("wheel " + wheel)
        ax.set_ylabel("torque [Nm]")
        ax.grid(True)
    for ax in axes[1]:
        ax.set_xlabel("simulated time [s]")
    axes[0][0].legend(loc="best", fontsize="small")
    fig.suptitle("Torques: commanded by the ECU (after timeout fallback) vs applied after limits")
    save(fig, out_dir, "torques.png")


def latency_plot(state, bins, counts, out_dir):
    fig, ax = plt.subplots(figsize=(10, 4))
    if sum(counts) > 0:
        last = max(i for i, c in enumerate(counts) if c > 0)
        ax.bar(bins[: last + 1], counts[: last + 1], width=1.0, align="edge")  # bin i: [i, i+1) us
        source = "HIL_STATS histogram, %d ticks (last bin = overflow)" % sum(counts)
    else:
        samples = [v / 1000.0 for v in state.get("latency_ns", [])]
        top = int(math.ceil(max(samples))) + 1 if samples else 1
        ax.hist(samples, bins=range(0, top + 1))
        source = "per-state latency, %d samples (no HIL_STATS)" % len(samples)
    ax.set_yscale("log")
    ax.set_title("Loop wake-up latency: " + source)
    ax.set_xlabel("latency [us]")
    ax.set_ylabel("ticks")
    ax.grid(True)
    save(fig, out_dir, "latency_histogram.png")


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--state", required=True, help="HIL_STATE CSV from hil-log csv")
    parser.add_argument("--histogram", required=True, help="latency_us,count CSV")
    parser.add_argument("--out", required=True, help="directory for the PNG files")
    args = parser.parse_args()

    state = read_columns(args.state)
    if not state.get("sim_time_s"):
        print("hil-log-plot: no states in " + args.state, file=sys.stderr)
        return 1
    bins, counts = read_histogram(args.histogram)

    line_plot(state, args.out, "speed.png", "Speed", "speed [m/s]",
              [("speed_over_ground_mps", "over ground"),
               ("velocity_body_mps_x", "longitudinal (body x)")])
    line_plot(state, args.out, "yaw_rate.png", "Yaw rate", "yaw rate [deg/s]",
              [("angular_rate_body_radps_z", "yaw rate")], scale=180.0 / math.pi)
    line_plot(state, args.out, "lateral_acceleration.png",
              "Lateral acceleration (IMU specific force, body y)", "a_y [m/s^2]",
              [("imu_specific_force_mps2_y", "a_y")])
    line_plot(state, args.out, "wheel_speeds.png", "Wheel speeds (omega * r)", "speed [m/s]",
              [("wheel_speed_mps_" + w, w) for w in WHEELS])
    torque_plot(state, args.out)
    latency_plot(state, bins, counts, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
