#!/usr/bin/python3
"""Plots for the seed000 reproduction (Figs. 13, 14, 16, 17) from the CSVs in OUT_DIR."""
import csv
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

out = sys.argv[1]


def read(name):
    path = os.path.join(out, name)
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return list(csv.DictReader(f))


# Fig. 13: log10(mean error) per position x SNR for each technique and length.
tables = [("FDMA-IQ 10b", "seed000_table2_fdma_iq_10bit.csv"), ("FDMA-IQ 8b", "seed000_tableA1_fdma_iq_8bit.csv"),
          ("CDMA 8b", "seed000_tableA2_cdma_bpsk_8bit.csv"), ("CDMA 10b", "seed000_tableA3_cdma_bpsk_10bit.csv"),
          ("FDMA-BPF 8b", "seed000_tableA4_fdma_bpf_8bit.csv"), ("FDMA-BPF 10b", "seed000_tableA5_fdma_bpf_10bit.csv"),
          ("FDMA-FFT 8b", "seed000_tableA6_fdma_fft_8bit.csv"), ("FDMA-FFT 10b", "seed000_tableA7_fdma_fft_10bit.csv")]
present = [(t, read(f)) for t, f in tables if read(f)]
if present:
    fig, axes = plt.subplots(2, 4, figsize=(16, 7), squeeze=False)
    for ax, (title, rows) in zip(axes.flat, present):
        cols = [c for c in rows[0] if c.startswith("snr_")]
        m = np.array([[float(r[c]) for c in cols] for r in rows if r["statistic"] == "mean"])
        im = ax.imshow(np.log10(m), aspect="auto", cmap="viridis", vmin=-4, vmax=-0.5)
        ax.set_title(title)
        ax.set_xticks(range(len(cols)), [c[4:-4] for c in cols], rotation=90)
        ax.set_yticks(range(m.shape[0]), [str(i + 1) for i in range(m.shape[0])])
        ax.set_xlabel("SNR (dBHz)")
        ax.set_ylabel("position index")
    fig.colorbar(im, ax=axes, label="log10(mean error, mm)")
    fig.savefig(os.path.join(out, "fig13_mean_error.png"), dpi=90)

# Fig. 14: impact-point clouds (FDMA-IQ) at 67, 77, 102 dBHz.
for bits in (10, 8):
    pts = read("seed000_fig14_points_%dbit.csv" % bits)
    if not pts:
        continue
    fig, ax = plt.subplots(figsize=(7, 7))
    for snr, colour in ((67, "tab:red"), (77, "tab:green"), (102, "tab:blue")):
        sel = [p for p in pts if abs(float(p["snr_dbhz"]) - snr) < 0.5]
        ax.scatter([float(p["x_mm"]) for p in sel], [float(p["y_mm"]) for p in sel], s=4, c=colour, label="%d dBHz" % snr)
    ax.scatter([float(p["true_x_mm"]) for p in pts], [float(p["true_y_mm"]) for p in pts], marker="+", c="k", label="true")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.set_title("Fig. 14: FDMA-IQ impact points, %d bits" % bits)
    ax.legend()
    ax.set_aspect("equal")
    fig.savefig(os.path.join(out, "fig14_impact_points_%dbit.png" % bits), dpi=90)

# Figs. 16 and 17: CDMA MAI without (x) and with PIC (o).
mai = read("seed000_mai_points.csv")
if mai:
    def panel(ax, sel, title):
        tx = np.array([float(p["true_x_mm"]) for p in sel]); ty = np.array([float(p["true_y_mm"]) for p in sel])
        ax.scatter(tx, ty, marker="+", c="k", s=60, label="true")
        ax.scatter([float(p["x_no_pic_mm"]) for p in sel], [float(p["y_no_pic_mm"]) for p in sel], marker="x", c="tab:red", label="no PIC")
        ax.scatter([float(p["x_pic_mm"]) for p in sel], [float(p["y_pic_mm"]) for p in sel], marker="o", facecolors="none", edgecolors="tab:blue", label="PIC")
        ax.set_title(title)
        ax.set_aspect("equal")
    fig, axes = plt.subplots(1, 2, figsize=(12, 6))
    for ax, bits in zip(axes, (10, 8)):
        panel(ax, [p for p in mai if int(p["scenario"]) == 100 + bits], "Fig. 16: 5 emitters, %d bits" % bits)
    axes[0].legend()
    fig.savefig(os.path.join(out, "fig16_mai_pic.png"), dpi=90)
    fig, axes = plt.subplots(3, 3, figsize=(13, 13))
    for ax, k in zip(axes.flat, range(2, 11)):
        panel(ax, [p for p in mai if int(p["scenario"]) == k], "Fig. 17: %d emitters, 10 bits" % k)
    axes[0][0].legend()
    fig.savefig(os.path.join(out, "fig17_mai_pic_2to10.png"), dpi=80)
