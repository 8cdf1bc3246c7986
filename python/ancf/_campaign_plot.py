"""The campaign's plots: each collected value against the swept parameter
(one-parameter studies) or against the first one with a line per value
of the second (two-parameter studies), drawn by gnuplot as `ancf bench`
draws its own: DIR/plots/NAME.dat, plot.gp, NAME.svg and NAME.png.
Studies of more parameters, and values that are not numbers, are not
plotted; a missing gnuplot is reported, never an error."""
import os
import shutil
import subprocess
import sys


def _number(value):
    if value is None or isinstance(value, bool):
        return None
    try:
        return float(value)
    except (TypeError, ValueError):
        return None


def _safe(name):
    return "".join(c if c.isalnum() or c in "._-" else "_" for c in name)


def plot_campaign(campaign, rows, quiet=False):
    """Writes the plots of the ok rows; returns the PNG paths."""
    axes = campaign.plan["axes"]
    if not 1 <= len(axes) <= 2:
        return []
    rows = sorted((r for r in rows if r["status"] == "ok"),
                  key=lambda r: r["index"])
    x_key = axes[0][0]
    line_key = axes[1][0] if len(axes) == 2 else None
    if not rows or any(_number(r["overrides"].get(x_key)) is None
                       for r in rows):
        return []
    gnuplot = shutil.which("gnuplot")
    if not gnuplot:
        if not quiet:
            print("campaign: gnuplot is missing (apt-get install gnuplot-nox)"
                  ": no plots", file=sys.stderr)
        return []
    folder = os.path.join(campaign.directory, "plots")
    os.makedirs(folder, exist_ok=True)
    xs = [_number(r["overrides"][x_key]) for r in rows]
    logx = min(xs) > 0 and max(xs) / min(xs) >= 20
    script, pngs = [], []
    for kind, name in campaign.collect:
        column = "%s.%s" % (kind, name)
        values = [_number(r["collected"].get(kind, {}).get(name))
                  for r in rows]
        if all(v is None for v in values):
            continue
        lines = {}
        for r, x, v in zip(rows, xs, values):
            if v is not None:
                label = r["overrides"].get(line_key) if line_key else column
                lines.setdefault(label, []).append((x, v))
        dat = os.path.join(folder, _safe(column) + ".dat")
        with open(dat, "w") as f:
            for label, points in lines.items():
                f.write("# %s\n" % label)
                for x, v in sorted(points):
                    f.write("%r %r\n" % (x, v))
                f.write("\n\n")
        base = os.path.join(folder, _safe(column))
        for terminal, ext in (("svg size 800,560", "svg"),
                              ("pngcairo size 800,560", "png")):
            script.append("set terminal %s" % terminal)
            script.append("set output '%s.%s'" % (base, ext))
            script.append("set termoption noenhanced")
            script.append("set grid\nset key outside right")
            script.append("set logscale x" if logx else "unset logscale x")
            script.append("set xlabel '%s'\nset ylabel '%s'" % (x_key,
                                                                  column))
            script.append("set title '%s: %s against %s'" % (
                campaign.plan["name"], column, x_key))
            script.append("plot " + ", ".join(
                "'%s' index %d using 1:2 with linespoints title '%s'"
                % (dat, i, ("%s = %s" % (line_key, label)) if line_key
                   else label)
                for i, label in enumerate(lines)))
        pngs.append(base + ".png")
    if not script:
        return []
    gp = os.path.join(folder, "plot.gp")
    with open(gp, "w") as f:
        f.write("\n".join(script) + "\n")
    done = subprocess.run([gnuplot, gp], capture_output=True, text=True)
    if done.returncode != 0:
        if not quiet:
            print("campaign: gnuplot failed: %s" % done.stderr.strip(),
                  file=sys.stderr)
        return []
    return pngs
