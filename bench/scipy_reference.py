#!/usr/bin/python3
"""The dynamic-error pipeline in numpy/scipy, timed, and checked against the C++ engine.

Reads what `bench_analysis --export=DIR` wrote (roll_<N>.f64: N doubles of x, then N of y;
ours_<N>.txt: samples maxLag fftLength variance rms) and, for each N, computes
  biased R_x, R_y, R_xy, R_yx by FFT, R_e = R_y + R_x - R_xy - R_yx,
  the Blackman-Tukey PSD G(f) = 2 dt [R_e(0) + 2 sum_k w(k) R_e(k) cos(2 pi f k dt)] with the
  Tukey-Hanning lag window on the grid f_j = j fs / (4 M) (one DCT-I), and its trapezoid area,
in two ways: hand-tuned (scipy.fft rfft/irfft of the engine's padded length) and
idiomatic (scipy.signal.correlate(method="fft")). Times are medians of time.perf_counter over
repeats. Exit status 1 when a sigma differs from ours by more than 1e-9 relative.
"""
import argparse
import json
import math
import pathlib
import sys
import time

import numpy as np
from scipy import fft, signal

SAMPLE_RATE_HZ = 1000.0
LOWEST_FREQUENCY_HZ = 1.0 / 30.0  # AnalysisOptions::lowestFrequency_hz
TOLERANCE = 1e-9                  # relative, on sigma


def max_lag(n):
    """The engine's rule: M = min(ceil(2 / (f_low dt)), N // 10), at least min(16, N - 1)."""
    m = min(math.ceil(2.0 * SAMPLE_RATE_HZ / LOWEST_FREQUENCY_HZ), n // 10)
    return min(max(m, min(16, n - 1)), n - 1)


def correlations_rfft(x0, y0, m, nfft):
    """nfft >= N + M + 1 keeps lags 0..M free of circular wrap; any such length gives R."""
    n = len(x0)
    fx, fy = fft.rfft(x0, nfft), fft.rfft(y0, nfft)
    rx = fft.irfft(fx.real**2 + fx.imag**2, nfft)[: m + 1] / n
    ry = fft.irfft(fy.real**2 + fy.imag**2, nfft)[: m + 1] / n
    cxy = fft.irfft(np.conj(fx) * fy, nfft) / n  # sum_n x(n) y(n+k); negative k wraps to the end
    ryx = np.concatenate((cxy[:1], cxy[: -m - 1 : -1]))
    return rx, ry, cxy[: m + 1], ryx


def correlations_signal(x0, y0, m, _nfft):
    n = len(x0)
    centre = n - 1  # index of lag 0 in mode="full"
    rx = signal.correlate(x0, x0, mode="full", method="fft")[centre : centre + m + 1] / n
    ry = signal.correlate(y0, y0, mode="full", method="fft")[centre : centre + m + 1] / n
    cxy = signal.correlate(y0, x0, mode="full", method="fft") / n  # [centre + k] = sum x(n) y(n+k)
    return rx, ry, cxy[centre : centre + m + 1], cxy[centre - m : centre + 1][::-1]


def blackman_tukey_psd(re, fs, oversample=2):
    """G(f_j) on the engine's grid f_j = j fs / (2 M oversample): frequencies and densities."""
    m = len(re) - 1
    grid = m * oversample
    k = np.arange(m + 1)
    weighted = np.zeros(grid + 1)
    weighted[: m + 1] = 0.5 * (1.0 + np.cos(np.pi * k / m)) * re
    weighted[grid] *= 2.0  # DCT-I counts its last point once, eq. (1) every k >= 1 twice
    density = fft.dct(weighted, type=1) * (2.0 / fs)
    return np.arange(grid + 1) * (fs / (2.0 * grid)), density


def blackman_tukey_sigma(re, fs, oversample=2):
    frequency, density = blackman_tukey_psd(re, fs, oversample)
    area = np.trapz(density, dx=frequency[1])
    return math.sqrt(max(area, 0.0))


def analyse(x, y, correlations, nfft):
    x0, y0 = x - x.mean(), y - y.mean()
    rx, ry, rxy, ryx = correlations(x0, y0, max_lag(len(x)), nfft)
    return blackman_tukey_sigma(ry + rx - rxy - ryx, SAMPLE_RATE_HZ)


def median_ms(function, repeats):
    function()  # warm-up: pocketfft caches its plans, as our plans would be
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return 1e3 * float(np.median(times))


def run_one(directory, n, repeats):
    data = np.fromfile(directory / f"roll_{n}.f64", dtype=np.float64)
    if data.size != 2 * n:
        raise SystemExit(f"roll_{n}.f64: {data.size} values, expected {2 * n}")
    x, y = data[:n], data[n:]
    fields = (directory / f"ours_{n}.txt").read_text().split()
    # Our padded length: the same transform sizes as the engine (on this machine scipy's
    # next_fast_len(N + M + 1, real=True), 100 000 and 972 000, was no faster).
    ours_m, nfft, ours_sigma = int(fields[1]), int(fields[2]), float(fields[4])
    out = {"N": n, "M": max_lag(n), "ours_M": ours_m, "ours_sigma_deg": ours_sigma}
    for name, correlations in (("rfft", correlations_rfft), ("signal", correlations_signal)):
        sigma = analyse(x, y, correlations, nfft)
        out[f"{name}_sigma_deg"] = sigma
        out[f"{name}_relative_difference"] = abs(sigma - ours_sigma) / ours_sigma
        out[f"{name}_ms"] = median_ms(lambda c=correlations: analyse(x, y, c, nfft), repeats)
    out["agrees"] = out["M"] == ours_m and all(
        out[f"{name}_relative_difference"] <= TOLERANCE for name in ("rfft", "signal"))
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", required=True, type=pathlib.Path, help="bench_analysis --export dir")
    parser.add_argument("--out", type=pathlib.Path, help="write the results as JSON here")
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--sizes", type=int, nargs="+", default=[90_000, 900_000])
    args = parser.parse_args()
    results = [run_one(args.data, n, args.repeats) for n in args.sizes]
    text = json.dumps({"numpy": np.__version__, "scipy": __import__("scipy").__version__,
                       "results": results}, indent=2)
    if args.out:
        args.out.write_text(text)
    else:
        print(text)
    for r in results:
        if not r["agrees"]:
            print(f"N={r['N']}: sigma or M differs from ours beyond {TOLERANCE:g} relative: {r}",
                  file=sys.stderr)
    return 0 if all(r["agrees"] for r in results) else 1


if __name__ == "__main__":
    sys.exit(main())
