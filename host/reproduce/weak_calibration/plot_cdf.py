#!/usr/bin/python3
"""CDF of the positioning error like the paper's Figure 7b: plot_cdf.py ERRORS.csv OUT.png"""
import csv
import sys

import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt
import numpy as np

series = {}
with open(sys.argv[1]) as f:
    for row in csv.DictReader(f):
        series.setdefault(row['series'], []).append(float(row['error_mm']))
fig, ax = plt.subplots(figsize=(6, 4))
for name, errors in sorted(series.items()):
    e = np.sort(errors)
    ax.step(e, np.arange(1, len(e) + 1) / len(e), where='post', label=name)
ax.set_xlabel('positioning error (mm)')
ax.set_ylabel('CDF')
ax.set_title('seed003: emitters 2-4, 44 positions (simulation)')
ax.grid(True, alpha=0.3)
ax.legend()
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=120)
