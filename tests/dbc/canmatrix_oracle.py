#!/usr/bin/env python3
"""Independent oracle: canmatrix (Debian's python3-canmatrix) and hil-dbc must
read the same raw signal values out of the same random frames.

For every message of every DBC file given, random payloads are written as a
candump -L log, decoded by `hil-dbc decode --raw`, and compared signal by signal
with canmatrix's Frame.decode() raw values. Bytes are drawn either from 0..255
or from 0..7, so that small multiplexor values (which select variants) occur.
canmatrix 0.9 does not decode extended multiplexing (SG_MUL_VAL_), so for such
messages only the signals outside any multiplex variant are compared. A signal
reaching past its frame (a warning for hil-dbc, which never decodes it) makes
canmatrix fail on the whole frame: it is left out of canmatrix's frame, and
hil-dbc must not report it.

Exit status: 0 all equal, 1 a mismatch, 77 canmatrix is not importable (skip).
"""
import argparse
import math
import random
import struct
import subprocess
import sys
import tempfile

try:
    import canmatrix.formats
except ImportError as error:  # pragma: no cover - depends on the machine
    print(f"SKIP: canmatrix is not importable ({error}); install python3-canmatrix")
    sys.exit(77)


def as_float32(x):
    return struct.unpack("<f", struct.pack("<f", x))[0]


def same(ours, theirs, is_float, size):
    """Compare one raw value: integers exactly, IEEE values bit-for-bit equal."""
    if not is_float:
        return int(ours) == int(theirs)
    a = float(ours)
    b = float(theirs)
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    if size == 32:
        return as_float32(a) == as_float32(b)
    return a == b


def compared_signals(frame):
    """Names of the signals canmatrix decodes reliably for this frame."""
    if not frame.is_complex_multiplexed:
        return None  # all
    return {s.name for s in frame.signals if s.multiplex is None or s.multiplex == "Multiplexor"
            and not s.mux_val_grp}


def signal_bits(start, length, intel):
    """Frame bit positions of a DBC signal (bit k of byte b is position 8 b + k)."""
    if intel:
        return list(range(start, start + length))
    bits, pos = [], start
    for _ in range(length):
        bits.append(pos)
        pos = pos + 15 if pos % 8 == 0 else pos - 1
    return bits


def past_frame(frame):
    """Remove and return the names of the signals that reach past the frame."""
    names = set()
    for sig in list(frame.signals):
        start = sig.get_startbit(bit_numbering=1, start_little=sig.is_little_endian)
        bits = signal_bits(start, sig.size, sig.is_little_endian)
        if any(b >= 8 * frame.size or b < 0 for b in bits):
            names.add(sig.name)
            frame.signals.remove(sig)
    return names


def random_dbc(path, messages, rng):
    """A DBC of random, non-overlapping signals of every kind the format has."""
    out = ['VERSION "random"', "", "BU_: TX RX", ""]
    valtypes = []
    for m in range(messages):
        size = rng.choice([1, 2, 3, 8, 8, 8, 12, 64])
        used = set()
        out.append(f"BO_ {0x400 + m} Random{m}: {size} TX")
        for n in range(40):
            kind = rng.choice(["u", "s", "s", "u", "f", "d"])
            length = {"f": 32, "d": 64}.get(kind, rng.randint(1, 64))
            intel = rng.random() < 0.5
            start = rng.randint(0, 8 * size - 1)
            bits = signal_bits(start, length, intel)
            if any(b >= 8 * size or b < 0 for b in bits) or used.intersection(bits):
                continue
            used.update(bits)
            sign = "+" if kind == "u" else "-"
            factor = rng.choice(["1", "0.5", "0.01", "-2", "3.25"])
            out.append(f' SG_ S{n}_{kind}{length} : {start}|{length}@{1 if intel else 0}{sign}'
                       f' ({factor},{rng.choice(["0", "-40", "7.5"])}) [0|0] "" RX')
            if kind in "fd":
                valtypes.append(f"SIG_VALTYPE_ {0x400 + m} S{n}_{kind}{length} : "
                                f"{1 if kind == 'f' else 2};")
        out.append("")
    out.extend(valtypes)
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


def run(hil_dbc, dbc_path, frames_per_message, rng):
    db = canmatrix.formats.loadp_flat(dbc_path)
    frames = [f for f in db.frames
              if f.size > 0 and f.name != "VECTOR__INDEPENDENT_SIG_MSG"]
    absent = {f.name: past_frame(f) for f in frames}
    log_lines = []
    expected = []
    for frame in frames:
        aid = frame.arbitration_id
        id_text = f"{aid.id:08X}" if aid.extended else f"{aid.id:03X}"
        for _ in range(frames_per_message):
            top = 7 if rng.random() < 0.5 else 255
            data = bytes(rng.randint(0, top) for _ in range(frame.size))
            sep = "##1" if frame.size > 8 else "#"
            log_lines.append(f"(0.0) vcan0 {id_text}{sep}{data.hex().upper()}")
            expected.append((frame, id_text, data))
    with tempfile.NamedTemporaryFile("w", suffix=".log") as log:
        log.write("\n".join(log_lines) + "\n")
        log.flush()
        result = subprocess.run([hil_dbc, "decode", "--raw", dbc_path, log.name],
                                capture_output=True, text=True, check=False)
    if result.returncode != 0:
        print(f"{dbc_path}: hil-dbc exited {result.returncode}: {result.stderr}")
        return 1, 0
    lines = result.stdout.splitlines()
    if len(lines) != len(expected):
        print(f"{dbc_path}: {len(lines)} output lines for {len(expected)} frames")
        return 1, 0
    mismatches = 0
    values = 0
    for line, (frame, id_text, data) in zip(lines, expected):
        fields = line.split()
        if fields[0] != id_text or fields[1] != frame.name:
            print(f"{dbc_path}: expected {id_text} {frame.name}, got: {line}")
            mismatches += 1
            continue
        ours = dict(f.split("=", 1) for f in fields[2:])
        if absent[frame.name].intersection(ours):
            print(f"{dbc_path}: {frame.name}: hil-dbc decoded signals past the frame: {line}")
            mismatches += 1
            continue
        theirs = {name: d.raw_value for name, d in frame.decode(data).items()}
        keep = compared_signals(frame)
        if keep is not None:
            ours = {k: v for k, v in ours.items() if k in keep}
            theirs = {k: v for k, v in theirs.items() if k in keep}
        if set(ours) != set(theirs):
            print(f"{dbc_path}: {frame.name} {data.hex()}: signals differ: "
                  f"hil-dbc {sorted(ours)} canmatrix {sorted(theirs)}")
            mismatches += 1
            continue
        for name, value in theirs.items():
            sig = frame.signal_by_name(name)
            values += 1
            if not same(ours[name], value, sig.is_float, sig.size):
                print(f"{dbc_path}: {frame.name}.{name} {data.hex()}: "
                      f"hil-dbc {ours[name]} canmatrix {value}")
                mismatches += 1
    return mismatches, values


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--hil-dbc", required=True, help="path of the hil-dbc executable")
    parser.add_argument("--frames", type=int, default=200, help="random frames per message")
    parser.add_argument("--seed", type=int, default=4)
    parser.add_argument("--random-messages", type=int, default=0,
                        help="also compare on a generated DBC with this many random messages")
    parser.add_argument("dbc", nargs="*")
    args = parser.parse_args()
    rng = random.Random(args.seed)
    total_mismatches = 0
    total_values = 0
    paths = list(args.dbc)
    tmp = tempfile.TemporaryDirectory()
    if args.random_messages > 0:
        generated = f"{tmp.name}/random.dbc"
        random_dbc(generated, args.random_messages, rng)
        paths.append(generated)
    for path in paths:
        mismatches, values = run(args.hil_dbc, path, args.frames, rng)
        total_mismatches += mismatches
        total_values += values
        print(f"{path}: {values} raw values compared, {mismatches} mismatches")
    if total_values == 0:
        print("nothing was compared")
        return 1
    return 1 if total_mismatches else 0


if __name__ == "__main__":
    sys.exit(main())
