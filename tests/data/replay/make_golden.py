#!/usr/bin/python3
"""Golden captures for `vlp replay` and their expected rows from a double
reference (numpy), independent of the C++ code.

Capture: fs = 1 MS/s, 12-bit ADC range, 3 FDMA emitters (50/70/90 kHz, clocks
+20/-30/+10 ppm off nominal), ambient DC larger than the signals with a 100 Hz
flicker, white noise; 4 channels X1, X2, Y1, Y2 as 16-bit PCM WAV.

Expected: per window of N samples and per emitter, the complex sums
Z_c = sum_t x_c[t] exp(-j 2 pi f t / fs) over absolute sample index t, at the
frequency the receiver's NCO really produces (round(f/fs 2^32) / 2^32 fs);
currents by the coherent estimator I_c = Re(Z_c conj(sum Z)); x, y by eqs.
(1)-(2); amplitude = 2 |sum Z| / N.

Run: /usr/bin/python3 make_golden.py   (writes next to this script)
"""
import os
import wave

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
FS = 1_000_000
N = 1000
WINDOWS = 20
L_MM = 9.0
EMITTERS = [  # id, nominal Hz, clock ppm, peak amplitude (sum of channels), impact (x, y) mm
    (1, 50_000.0, +20.0, 900.0, (1.20, -0.80)),
    (2, 70_000.0, -30.0, 700.0, (-2.50, 1.75)),
    (3, 90_000.0, +10.0, 500.0, (0.30, 3.10)),
]


def channel_weights(x_mm, y_mm):
    """Inverse of eqs. (1)-(2): anode shares (sum 1) for an impact point."""
    u, v = 2 * x_mm / L_MM, 2 * y_mm / L_MM
    # X2+Y1-X1-Y2 = u, X2+Y2-X1-Y1 = v, sum = 1: one free parameter; take
    # the solution with X1 + X2 = Y1 + Y2 = 1/2.
    x2 = (1 + u + v) / 4
    x1 = 0.5 - x2
    y1 = (1 + u - v) / 4
    y2 = 0.5 - y1
    w = np.array([x1, x2, y1, y2])
    assert abs(((w[1] + w[2]) - (w[0] + w[3])) - u) < 1e-12, w
    assert abs(((w[1] + w[3]) - (w[0] + w[2])) - v) < 1e-12, w
    return w


def make_capture(seed=3):
    rng = np.random.default_rng(seed)
    t = np.arange(N * WINDOWS + 437)  # + a partial last window
    x = np.zeros((t.size, 4))
    ambient = np.array([420.0, 300.0, 380.0, 250.0])  # ambient DC per channel (> the tones)
    x += ambient * (1 + 0.15 * np.sin(2 * np.pi * 100 * t / FS + 0.3))[:, None]
    for _, f, ppm, amp, (px, py) in EMITTERS:
        f_true = f * (1 + ppm * 1e-6)
        phase = rng.uniform(0, 2 * np.pi)
        x += amp * channel_weights(px, py)[None, :] * np.cos(2 * np.pi * f_true * t / FS + phase)[:, None]
    x += rng.normal(0, 1.5, x.shape)
    return np.clip(np.round(x), -2048, 2047).astype(np.int16)


def write_wav(path, frames):
    with wave.open(path, "wb") as w:
        w.setnchannels(4)
        w.setsampwidth(2)
        w.setframerate(FS)
        w.writeframes(frames.astype("<i2").tobytes())


def expected_rows(frames):
    rows = []
    for k in range(WINDOWS):
        seg = frames[k * N:(k + 1) * N].astype(np.float64)
        t = np.arange(k * N, (k + 1) * N)
        for eid, f, _, _, _ in EMITTERS:
            word = int(np.floor(f / FS * 2**32 + 0.5))
            f_nco = word * FS / 2**32
            ref = np.exp(-2j * np.pi * ((word * t) % 2**32) / 2**32)
            z = ref @ seg
            total = z.sum()
            cur = (z * np.conj(total)).real
            s = cur.sum()
            xm = L_MM / 2 * ((cur[1] + cur[2]) - (cur[0] + cur[3])) / s
            ym = L_MM / 2 * ((cur[1] + cur[3]) - (cur[0] + cur[2])) / s
            rows.append((k, k * N / FS, eid, f, xm, ym, 2 * abs(total) / N, f_nco))
    return rows


def main():
    frames = make_capture()
    write_wav(os.path.join(HERE, "golden_3emitters.wav"), frames)
    with open(os.path.join(HERE, "golden_3emitters.toml"), "w") as f:
        f.write("# receiver.toml for golden_3emitters.wav (make_golden.py)\n")
        f.write(f"sample_rate_hz = {FS}\nwindow_samples = {N}\nmethod = \"iq\"\n")
        f.write("window_taper = 0.0  # the reference below is rectangular (the paper's integrate-and-dump)\n")
        f.write("[adc]\nbits = 12\n[psd]\nlength_x_mm = 9.0\nlength_y_mm = 9.0\n")
        for eid, freq, _, _, _ in EMITTERS:
            f.write(f"[[emitter]]\nid = {eid}\nfrequency_hz = {freq:g}\n")
    with open(os.path.join(HERE, "golden_3emitters.expected.csv"), "w") as f:
        f.write("window,t_s,emitter,frequency_hz,x_mm,y_mm,amplitude\n")
        for r in expected_rows(frames):
            f.write("%d,%.9f,%d,%.6f,%.9f,%.9f,%.9f\n" % r[:7])


if __name__ == "__main__":
    main()
