#!/usr/bin/python3
"""The whole-process counterpart of `rollbench-cli analyze --json`, in plain numpy/scipy.

    scipy_analyze.py REFERENCE.csv DEVICE.csv > result.json

Reads both "time,angle" CSV files (header row, seconds) with numpy.loadtxt, puts both on the
grid of the overlap at the lower median rate (numpy.interp; the engine's band-limited
alignment also leaves out its 15 ms half-width at each end, so sigma agrees to about 3e-6
relative, not to rounding), and does the same correlations and PSD as the engine
(scipy_reference.py: biased R_x, R_y, R_xy, R_yx by rfft of the padded length, R_e, the
Tukey-Hanning Blackman-Tukey PSD by one DCT-I and its area). Prints one JSON object with
samples, max_lag_samples, error_variance_deg2, error_rms_deg and the PSD under "psd"
(frequency_hz, density_deg2_per_hz), as `analyze --json` does. bench/compare.sh times it
against the CLI on the same files.
"""
import json
import math
import pathlib
import sys

import numpy as np
from scipy import fft

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from scipy_reference import (  # noqa: E402  (same folder)
    LOWEST_FREQUENCY_HZ, blackman_tukey_psd, correlations_rfft)


def max_lag(n, fs):
    """The engine's rule (dynamic_error.h) at the grid rate the engine uses, the median rate."""
    m = min(math.ceil(2.0 * fs / LOWEST_FREQUENCY_HZ), n // 10)
    return min(max(m, min(16, n - 1)), n - 1)


def main():
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    ref = np.loadtxt(sys.argv[1], delimiter=",", skiprows=1)
    dev = np.loadtxt(sys.argv[2], delimiter=",", skiprows=1)
    # The engine's grid (resample.h): the overlap at the lower median rate, linear interpolation.
    fs = min(1.0 / float(np.median(np.diff(r[:, 0]))) for r in (ref, dev))
    start, end = max(ref[0, 0], dev[0, 0]), min(ref[-1, 0], dev[-1, 0])
    n = int(math.floor((end - start) * fs + 1e-9)) + 1
    grid = start + np.arange(n) / fs
    x = np.interp(grid, ref[:, 0], ref[:, 1])
    y = np.interp(grid, dev[:, 0], dev[:, 1])
    m = max_lag(n, fs)
    nfft = fft.next_fast_len(n + m + 1, real=True)
    rx, ry, rxy, ryx = correlations_rfft(x - x.mean(), y - y.mean(), m, nfft)
    frequency, density = blackman_tukey_psd(ry + rx - rxy - ryx, fs)
    variance = float(np.trapz(density, frequency))
    json.dump({"samples": n, "max_lag_samples": m, "error_variance_deg2": variance,
               "error_rms_deg": math.sqrt(max(variance, 0.0)),
               "psd": {"frequency_hz": frequency.tolist(), "density_deg2_per_hz": density.tolist()}},
              sys.stdout)
    print()


if __name__ == "__main__":
    main()
