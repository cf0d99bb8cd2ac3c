#!/usr/bin/python3
"""Draw the characteristic curves that hil-tire writes with --plot.

Usage: hil-tire-plot.py CURVES.csv OUT.png TITLE

CURVES.csv has the columns curve,Fz,kappa,alpha_deg,gamma_deg,Vx,Fx,Fy,Mz,Mx,My
(ISO-W axes, SI units; alpha in degrees). Exit status 3 if matplotlib is missing,
2 on bad input.
"""
import csv
import sys
from collections import OrderedDict

try:
    import matplotlib

    matplotlib.use("Agg")  # no display needed
    import matplotlib.pyplot as plt
except ImportError as e:
    sys.stderr.write(
        "hil-tire-plot: cannot import matplotlib (%s); python3-matplotlib is needed "
        "(Debian: apt-get install python3-matplotlib)\n" % e
    )
    sys.exit(3)


def read_curves(path):
    """{curve name: {parameter value: [rows]}} in file order."""
    group_by = {
        "pure_kappa": "Fz",
        "pure_alpha": "Fz",
        "combined_kappa": "alpha_deg",
        "combined_alpha": "kappa",
    }
    curves = {name: OrderedDict() for name in group_by}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            name = row["curve"]
            if name not in curves:
                raise ValueError("unknown curve '%s'" % name)
            values = {k: float(v) for k, v in row.items() if k != "curve"}
            key = values[group_by[name]]
            curves[name].setdefault(key, []).append(values)
    return curves


def draw(ax, groups, x, y, label_format):
    for key, rows in groups.items():
        ax.plot([r[x] for r in rows], [r[y] for r in rows], label=label_format % key)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)


def main(argv):
    if len(argv) != 4:
        sys.stderr.write(__doc__)
        return 2
    csv_path, png_path, title = argv[1], argv[2], argv[3]
    try:
        curves = read_curves(csv_path)
    except (OSError, KeyError, ValueError) as e:
        sys.stderr.write("hil-tire-plot: %s: %s\n" % (csv_path, e))
        return 2

    fig, axes = plt.subplots(2, 3, figsize=(15, 9))
    draw(axes[0][0], curves["pure_kappa"], "kappa", "Fx", "Fz = %.0f N")
    axes[0][0].set(title="Pure longitudinal slip", xlabel="kappa [-]", ylabel="Fx [N]")
    draw(axes[0][1], curves["pure_alpha"], "alpha_deg", "Fy", "Fz = %.0f N")
    axes[0][1].set(title="Pure lateral slip", xlabel="alpha [deg] (ISO-W)", ylabel="Fy [N]")
    draw(axes[0][2], curves["pure_alpha"], "alpha_deg", "Mz", "Fz = %.0f N")
    axes[0][2].set(title="Aligning moment", xlabel="alpha [deg] (ISO-W)", ylabel="Mz [Nm]")
    draw(axes[1][0], curves["combined_kappa"], "kappa", "Fx", "alpha = %g deg")
    axes[1][0].set(title="Combined slip: Fx", xlabel="kappa [-]", ylabel="Fx [N]")
    draw(axes[1][1], curves["combined_alpha"], "alpha_deg", "Fy", "kappa = %g")
    axes[1][1].set(title="Combined slip: Fy", xlabel="alpha [deg] (ISO-W)", ylabel="Fy [N]")
    draw(axes[1][2], curves["combined_alpha"], "Fx", "Fy", "kappa = %g")
    axes[1][2].set(title="Combined slip: Fy vs Fx", xlabel="Fx [N]", ylabel="Fy [N]")
    fig.suptitle(title)
    fig.tight_layout()
    try:
        fig.savefig(png_path, dpi=100)
    except OSError as e:
        sys.stderr.write("hil-tire-plot: %s: %s\n" % (png_path, e))
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
