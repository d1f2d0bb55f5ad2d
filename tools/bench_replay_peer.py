#!/usr/bin/python3
"""numpy/scipy peers of `vlp replay`'s methods, single-threaded BLAS: the
fastest version a user would write. IQ: one matrix product of each window
(N x 4) with its cos/sin table (2K x N); Goertzel: scipy.signal.lfilter of
the resonator over all windows at once, then the last two states. FFT:
numpy.fft.rfft per window and channel, bins read. End to end: the WAV is read
with numpy.memmap-free np.fromfile (whole file, as a user would).
Prints lines "peer <bank|e2e> <method> <K> <channel*emitter*samples/s>"."""
import sys
import time

import numpy as np
from scipy.signal import lfilter

FS = 1e6
N = 10000
FRAMES = 2_000_000


def best(f, reps=3):
    t = 1e30
    for _ in range(reps):
        t0 = time.perf_counter()
        f()
        t = min(t, time.perf_counter() - t0)
    return t


def iq(x, freqs):
    w = x.reshape(-1, N, 4)
    t = np.arange(N)
    table = np.concatenate([np.cos(2 * np.pi * np.outer(freqs, t) / FS), np.sin(2 * np.pi * np.outer(freqs, t) / FS)])
    return table @ w  # (W, 2K, 4): one BLAS product per window


def goertzel(x, freqs):
    w = x.reshape(-1, N, 4)
    out = []
    for f in freqs:
        c = np.cos(2 * np.pi * f / FS)
        s = lfilter([1.0], [1.0, -2 * c, 1.0], w, axis=1)
        out.append(s[:, -1, :] - np.exp(-2j * np.pi * f / FS) * s[:, -2, :])
    return out


def fft(x, freqs):
    w = x.reshape(-1, N, 4)
    spec = np.fft.rfft(w, axis=1)
    return spec[:, np.round(np.asarray(freqs) * N / FS).astype(int), :]


def main():
    wav = sys.argv[1] if len(sys.argv) > 1 else None
    rng = np.random.default_rng(1)
    x = np.round(800 * np.cos(2 * np.pi * 50000 * np.arange(FRAMES)[:, None] / FS + np.arange(4)) +
                 rng.normal(0, 30, (FRAMES, 4)))
    for k in (1, 3, 8):
        freqs = [30000 + 20000.0 * i for i in range(k)]
        work = 4.0 * k * FRAMES
        for name, fn in (("iq", iq), ("goertzel", goertzel), ("fft", fft)):
            print("peer bank %s %d %.4g" % (name, k, work / best(lambda: fn(x, freqs))), flush=True)
            if wav:
                def e2e():
                    raw = np.fromfile(wav, dtype="<i2", offset=44).reshape(-1, 4).astype(np.float64)
                    fn(raw, freqs)
                print("peer e2e %s %d %.4g" % (name, k, work / best(e2e)), flush=True)


if __name__ == "__main__":
    main()
