#!/usr/bin/env python3
"""Draws the validation report's figures (quicksand validate) with matplotlib.

The program does the analysis and writes a manifest (JSON): per figure its file, size and
panels; per panel its axes and series, each a kind ("line", "points", "errorbar", "quiver")
with its data. This script only draws them, so what a figure shows is decided in one place
(app/study/validate.cpp).

    python3 plot.py MANIFEST.json
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def finite(v):
    return v is not None and v == v and abs(v) != float("inf")


def draw_series(ax, s):
    kind = s.get("kind", "line")
    if not any(finite(x) and finite(y) for x, y in zip(s["x"], s["y"])):
        return  # nothing to draw (a case whose runs did not finish)
    style = dict(label=s.get("label"))
    if "color" in s:
        style["color"] = s["color"]
    if kind == "line":
        ax.plot(s["x"], s["y"], s.get("style", "-"), lw=s.get("width", 1.5), alpha=s.get("alpha", 1.0), **style)
    elif kind == "points":
        ax.plot(s["x"], s["y"], s.get("style", "o"), ms=s.get("size", 3), alpha=s.get("alpha", 1.0), **style)
    elif kind == "errorbar":
        ax.errorbar(s["x"], s["y"], yerr=s["err"], fmt=s.get("style", "o"), capsize=4, **style)
    elif kind == "quiver":
        ax.quiver(s["x"], s["y"], s["u"], s["v"], angles="xy", scale_units="xy", scale=1.0,
                  width=0.004, **style)
        ax.set_aspect("equal")
    else:
        raise ValueError("unknown series kind " + kind)


def main(path):
    with open(path) as f:
        manifest = json.load(f)
    for fig_spec in manifest["figures"]:
        panels = fig_spec["panels"]
        cols = fig_spec.get("columns", len(panels))
        rows = (len(panels) + cols - 1) // cols
        w, h = fig_spec.get("size", [6.4 * cols, 4.2 * rows])
        fig, axes = plt.subplots(rows, cols, figsize=(w, h), squeeze=False)
        for k, p in enumerate(panels):
            ax = axes[k // cols][k % cols]
            for s in p["series"]:
                draw_series(ax, s)
            ax.set_xlabel(p.get("xlabel", ""))
            ax.set_ylabel(p.get("ylabel", ""))
            if p.get("title"):
                ax.set_title(p["title"], fontsize=10)
            if p.get("xscale"):
                ax.set_xscale(p["xscale"])
            if p.get("xlim"):
                ax.set_xlim(p["xlim"])
            if p.get("ylim"):
                ax.set_ylim(p["ylim"])
            ax.grid(True, alpha=0.3)
            if any(s.get("label") for s in p["series"]):
                ax.legend(fontsize=8)
        for k in range(len(panels), rows * cols):
            axes[k // cols][k % cols].axis("off")
        if fig_spec.get("title"):
            fig.suptitle(fig_spec["title"])
        fig.tight_layout()
        fig.savefig(fig_spec["file"], dpi=fig_spec.get("dpi", 100))
        plt.close(fig)


if __name__ == "__main__":
    main(sys.argv[1])
