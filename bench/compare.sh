#!/bin/sh
# Runs bench_analysis and scipy_reference.py in one go on this machine and prints
#   N, ours (ms), scipy (ms), speed-up, bare FFTs (ms), ratio; CSV MB/s;
# then the whole process on the same 2 x 900 000-row CSV pair (written by bench_analysis
# --export): `rollbench-cli analyze --json` against scipy_analyze.py, wall-clock medians of
# REPETITIONS hyperfine runs each (one warm-up, page cache hot for both) and the median peak RSS
# (GNU time), with the load average beside them.
# Builds nothing: build the targets bench_analysis and rollbench-cli first.
#   bench/compare.sh [BUILD_DIR]     (default: build-bench beside this folder)
# Environment: PYTHON (default /usr/bin/python3, Debian's numpy/scipy), REPETITIONS (default 5).
# Exit status: 0, 1 when our sigma and scipy's disagree (> 1e-9 relative), 2 on a setup problem.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../build-bench}
binary=$build/bench/bench_analysis
cli=$build/app/cli/rollbench-cli
python=${PYTHON:-/usr/bin/python3}
repetitions=${REPETITIONS:-5}
[ -x "$binary" ] || { echo "compare.sh: $binary not found; build the target bench_analysis" >&2; exit 2; }
[ -x "$cli" ] || { echo "compare.sh: $cli not found; build the target rollbench-cli" >&2; exit 2; }
command -v hyperfine >/dev/null || { echo "compare.sh: hyperfine missing (scripts/setup.sh)" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "compare.sh: GNU time missing (scripts/setup.sh)" >&2; exit 2; }
"$python" -c "import numpy, scipy" 2>/dev/null || { echo "compare.sh: $python lacks numpy/scipy" >&2; exit 2; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

echo "== C++ engine ($binary), $repetitions repetitions, medians"
"$binary" --export="$work" --benchmark_repetitions="$repetitions" \
  --benchmark_report_aggregates_only=true --benchmark_out="$work/cpp.json" \
  --benchmark_out_format=json >/dev/null
echo "== numpy/scipy ($python)"
agree=0
"$python" "$here/scipy_reference.py" --data "$work" --out "$work/scipy.json" || agree=$?

"$python" - "$work/cpp.json" "$work/scipy.json" <<'PY'
import json, sys
cpp, py = (json.load(open(p)) for p in sys.argv[1:3])
median = {b["run_name"]: b for b in cpp["benchmarks"] if b.get("aggregate_name") == "median"}
def ms(name):
    return median[name]["real_time"]
ctx = cpp["context"]
print(f"{ctx['date']}  {ctx['num_cpus']} CPUs @ {ctx['mhz_per_cpu']} MHz  "
      f"numpy {py['numpy']}  scipy {py['scipy']}")
head = ("N", "M", "ours ms", "same-work ms", "scipy ms", "speed-up", "signal ms", "speed-up",
        "bare FFTs ms", "ratio", "sigma rel.diff")
print("".join(f"{h:>15}" for h in head))
for r in py["results"]:
    n = r["N"]
    ours, same, bare = ms(f"BM_Analyze/{n}"), ms(f"BM_CorrelationPsd/{n}"), ms(f"BM_BareFfts/{n}")
    row = (n, r["M"], f"{ours:.2f}", f"{same:.2f}", f"{r['rfft_ms']:.2f}", f"{r['rfft_ms'] / ours:.2f}x",
           f"{r['signal_ms']:.2f}", f"{r['signal_ms'] / ours:.2f}x", f"{bare:.2f}",
           f"{ours / bare:.2f}x", f"{r['rfft_relative_difference']:.1e}")
    print("".join(f"{str(c):>15}" for c in row))
print("ours = analyzeDynamicError (all of it); same-work = the scipy script's steps in C++;")
print("speed-up = scipy / ours; ratio = ours / bare FFTs (target: speed-up >= 20x, ratio <= 3x)")
for name, b in sorted(median.items()):
    if "Csv" in name:
        print(f"{name:<28} {b['file_MB'] / (b['real_time'] / 1e3):8.1f} MB/s wall  ({b['file_MB']:.1f} MB, "
              f"{b['real_time']:.1f} ms)  target >= 50 MB/s")
PY

ref=$work/reference_900000.csv
dev=$work/device_900000.csv
ours="$cli analyze --reference $ref --device $dev --json"
theirs="$python $here/scipy_analyze.py $ref $dev"
echo "== whole process on the CSV pair ($(du -m "$ref" | cut -f1) MB + $(du -m "$dev" | cut -f1) MB), load: $(cut -d' ' -f1-3 /proc/loadavg)"
hyperfine --style basic --runs "$repetitions" --warmup 1 --export-json "$work/whole.json" \
  -n rollbench "$ours > $work/ours.json" -n scipy "$theirs > $work/theirs.json" >/dev/null
for i in $(seq "$repetitions"); do
  /usr/bin/time -f %M -a -o "$work/rss_ours.txt" $ours >/dev/null
  /usr/bin/time -f %M -a -o "$work/rss_theirs.txt" $theirs >/dev/null
done
"$python" - "$work" <<'PY' || agree=1
import json, pathlib, statistics, sys
work = pathlib.Path(sys.argv[1])
runs = {r["command"]: r for r in json.loads((work / "whole.json").read_text())["results"]}
rss = {name: statistics.median(int(v) for v in (work / f"rss_{name}.txt").read_text().split())
       for name in ("ours", "theirs")}
wall = {name: 1e3 * statistics.median(runs[cmd]["times"]) for name, cmd in (("ours", "rollbench"), ("theirs", "scipy"))}
cpu = {name: 1e3 * (runs[cmd]["user"] + runs[cmd]["system"]) for name, cmd in (("ours", "rollbench"), ("theirs", "scipy"))}
sigma = {name: json.loads((work / f"{name}.json").read_text())["error_rms_deg"] for name in ("ours", "theirs")}
print(f"{'':>12}{'wall ms':>12}{'CPU ms':>12}{'peak MB':>12}{'sigma deg':>22}")
for name, label in (("ours", "rollbench"), ("theirs", "scipy")):
    print(f"{label:>12}{wall[name]:>12.0f}{cpu[name]:>12.0f}{rss[name] / 1024:>12.1f}{sigma[name]:>22.15g}")
diff = abs(sigma["ours"] - sigma["theirs"]) / sigma["theirs"]
print(f"speed-up (median wall) {wall['theirs'] / wall['ours']:.1f}x, (mean CPU) {cpu['theirs'] / cpu['ours']:.1f}x; "
      f"sigma rel. diff {diff:.1e}  (targets: >= 10x, peak <= 120 MB)")
# Not to rounding: the engine aligns by band-limited interpolation and leaves out its 15 ms
# half-width at each end, the script interpolates linearly over the whole overlap (3e-6 measured).
sys.exit(0 if diff <= 1e-5 else 1)
PY
if [ "$agree" -ne 0 ]; then
  echo "compare.sh: sigma of scipy and ours disagree (see above)" >&2
  exit 1
fi
