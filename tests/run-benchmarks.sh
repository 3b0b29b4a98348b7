#!/usr/bin/env bash
# Every benchmark, each run MOCAP_BENCH_RUNS times (default 2; the best figure of the runs
# is kept), then a Markdown summary: benchmark, figure, same-run baseline, ratio, target,
# and the machine. Builds the release preset first if needed. Run it on a quiet machine.
#   tests/run-benchmarks.sh [OUTPUT.md]   (default build/release/benchmarks.md)
# The soak figures come from the last soak run (build/release/tests/output/soak/).
set -uo pipefail
cd "$(dirname "$0")/.."
runs=${MOCAP_BENCH_RUNS:-2}
out=${1:-build/release/benchmarks.md}
logs=build/release/bench-logs
mkdir -p build "$logs"

if [ ! -x build/release/tests/bench_frame_decoder ]; then
  cmake --preset release >build-release.log 2>&1 && cmake --build --preset release >>build-release.log 2>&1 ||
    { tail -n 40 build-release.log; exit 1; }
fi

declare -A args=(
  [bench_stream_latency_text]="--format text"
  [bench_stream_latency_binary]="--format binary"
  [bench_stream_cpu]="--seconds 10"
)
benches=()
for exe in build/release/tests/bench_*; do
  [ -x "$exe" ] || continue
  name=${exe##*/}
  if [ "$name" = bench_stream_latency ]; then
    benches+=(bench_stream_latency_text bench_stream_latency_binary)
  else
    benches+=("$name")
  fi
done

status=0
for bench in "${benches[@]}"; do
  exe=build/release/tests/${bench%_text}
  exe=${exe%_binary}
  for ((i = 1; i <= runs; i++)); do
    printf '\n=== %s (run %d of %d) ===\n' "$bench" "$i" "$runs"
    # shellcheck disable=SC2086
    "$exe" ${args[$bench]:-} 2>&1 | tee "$logs/$bench.$i.log"
    [ "${PIPESTATUS[0]}" -eq 0 ] || status=1
  done
done

/usr/bin/python3 - "$logs" "$runs" "$out" <<'PY'
import datetime, os, platform, re, subprocess, sys
logs, runs, out = sys.argv[1], int(sys.argv[2]), sys.argv[3]

def texts(name):
    r = []
    for i in range(1, runs + 1):
        p = os.path.join(logs, f"{name}.{i}.log")
        if os.path.exists(p):
            r.append(open(p, errors="replace").read())
    return r

def num(pattern, text, group=1):
    m = re.search(pattern, text, re.S | re.M)
    return float(m.group(group)) if m else None

rows = []
def row(bench, figure, value, unit, baseline, base_unit, target, higher_is_better, ratio=None,
        ratio_text=None):
    rows.append((bench, figure, value, unit, baseline, base_unit, target, higher_is_better, ratio,
                 ratio_text))

def best(name, extract, higher):
    """Runs `extract` (text -> dict of figures) on every run; keeps the run with the best key figure."""
    cands = [d for d in (extract(t) for t in texts(name)) if d and d.get("key") is not None]
    if not cands:
        return None
    return (max if higher else min)(cands, key=lambda d: d["key"])

# bench_bvh_reader
def bvh(t):
    d = {"key": num(r"read_bvh_file: ([\d.]+) MB/s", t)}
    d["base"] = num(r"baseline from_chars loop: ([\d.]+) MB/s", t)
    d["ratio"] = num(r"read_bvh_file: [\d.]+ MB/s\s+ratio to baseline ([\d.]+)", t)
    d["mem"] = num(r"= ([\d.]+)x \(target <= 1.3x\)", t)
    d["mem_mb"] = num(r"peak memory of read_bvh_file: \+([\d.]+) MB", t)
    d["float_mb"] = num(r"VmHWM for ([\d.]+) MB of floats", t)
    return d
d = best("bench_bvh_reader", bvh, True)
if d:
    row("bench_bvh_reader", "read_bvh_file (354 values, file)", d["key"], "MB/s", d["base"],
        "MB/s from_chars loop", ">= 0.6", True, d["ratio"])
    if d["mem"] is not None:
        row("bench_bvh_reader", "peak memory of a read", d["mem_mb"], "MB VmHWM", d["float_mb"],
            "MB of floats", "<= 1.3x", False, d["mem"])

# bench_frame_decoder
def dec(t):
    d = {}
    m = re.search(r"^text .*?FrameDecoder\s+([\d.]+) MB/s\s+([\d.]+) frames/s.*?baseline from_chars\s+([\d.]+) MB/s.*?ratio decoder/baseline ([\d.]+)", t, re.S | re.M)
    b = re.search(r"^binary .*?FrameDecoder\s+([\d.]+) MB/s\s+([\d.]+) frames/s.*?baseline memcpy\s+([\d.]+) MB/s\s+([\d.]+) frames/s.*?ratio decoder/memcpy ([\d.]+)", t, re.S | re.M)
    if not m or not b:
        return None
    d.update(key=float(m.group(1)), t_mb=float(m.group(1)), t_fps=float(m.group(2)),
             t_base=float(m.group(3)), t_ratio=float(m.group(4)), b_mb=float(b.group(1)),
             b_fps=float(b.group(2)), b_base=float(b.group(3)), b_ratio=float(b.group(5)))
    d["allocs"] = num(r"allocations while decoding .*?: (\d+)", t)
    return d
d = best("bench_frame_decoder", dec, True)
if d:
    row("bench_frame_decoder", "text, 64 KiB reads", d["t_mb"], "MB/s", d["t_base"],
        "MB/s from_chars loop", ">= 0.70", True, d["t_ratio"])
    row("bench_frame_decoder", "binary, 64 KiB reads", d["b_fps"], "frames/s", d["b_base"],
        "MB/s memcpy", ">= 1 000 000 frames/s", True, d["b_ratio"],
        f"{d['b_ratio']:.3f} (MB/s vs memcpy)")
    if d["allocs"] is not None:
        row("bench_frame_decoder", "allocations while decoding", d["allocs"], "", None, "",
            "0", False)

# bench_stream_latency
def lat(t):
    e = re.search(r"encode began -> readable in the buffer\s+p50\s+([\d.]+) us\s+p99\s+([\d.]+) us", t)
    b = re.search(r"baseline: encode began -> bare blocking TCP read\s+p50\s+([\d.]+) us\s+p99\s+([\d.]+) us", t)
    if not e or not b:
        return None
    # The ratios the benchmark prints are over the same frames for both (its own figures).
    r = re.search(r"ratio \(encode began -> readable\) / baseline.*?p50 ([\d.]+)x, p99 ([\d.]+)x", t)
    b50, b99 = float(b.group(1)), float(b.group(2))
    return {"key": float(e.group(2)), "p50": float(e.group(1)), "p99": float(e.group(2)),
            "b50": b50, "b99": b99,
            "r50": float(r.group(1)) if r else float(e.group(1)) / b50,
            "r99": float(r.group(2)) if r else float(e.group(2)) / b99}
for fmt in ("text", "binary"):
    d = best(f"bench_stream_latency_{fmt}", lat, False)
    if d:
        row("bench_stream_latency", f"{fmt}, 120 Hz: encode -> readable p50", d["p50"], "us",
            d["b50"], "us bare TCP", "", False, d["r50"])
        row("bench_stream_latency", f"{fmt}, 120 Hz: encode -> readable p99", d["p99"], "us",
            d["b99"], "us bare TCP", "p99 < 200 us", False, d["r99"])

# bench_stream_cpu
def cpu(t):
    m = re.search(r"network thread CPU: [\d.]+ s = ([\d.]+) % of one core \(([\d.]+) us a frame\)", t)
    b = re.search(r"baseline, idle io_context .*?= ([\d.]+) % of one core", t)
    if not m or not b:
        return None
    return {"key": float(m.group(1)), "pct": float(m.group(1)), "us": float(m.group(2)),
            "base": float(b.group(1)), "ratio": num(r"ratio network / idle: ([\d.]+)x", t),
            "allocs": num(r"steady state: (\d+)", t)}
d = best("bench_stream_cpu", cpu, False)
if d:
    row("bench_stream_cpu", f"network thread, 120 Hz text ({d['us']:.1f} us a frame)", d["pct"],
        "% of a core", d["base"], "% idle io_context", "< 2 % of a core", False, d["ratio"])
    row("bench_stream_cpu", "heap allocations, steady state", d["allocs"], "", None, "", "0", False)

# bench_render_frame
def ren(t):
    m = re.search(r"all panels \+ sensor labels\s+frame \(FK .. glFinish\)\s+median\s+([\d.]+) ms.*?baseline clear \+ glFinish\s+median\s+([\d.]+) ms.*?own CPU outside GL\s+median\s+([\d.]+) ms.*?operator new per frame\s+([\d.]+)", t, re.S)
    if not m:
        return None
    return {"key": float(m.group(1)), "frame": float(m.group(1)), "base": float(m.group(2)),
            "own": float(m.group(3)), "news": float(m.group(4))}
d = best("bench_render_frame", ren, False)
if d:
    row("bench_render_frame", "1280x720 all panels: frame median", d["frame"], "ms", d["base"],
        "ms clear + glFinish", "", False, d["frame"] / d["base"])
    row("bench_render_frame", "own CPU outside GL, median", d["own"], "ms", None, "", "< 1 ms",
        False)
    row("bench_render_frame", "operator new per frame", d["news"], "", None, "", "0", False)

# bench_workflow_per_frame
def wf(t):
    base = re.search(r"^(.*?)\s+([\d.]+) ns/call\s+\(baseline\)", t, re.M)
    items = re.findall(r"^(\S.*?)\s+([\d.]+) ns/call\s+([\d.]+)x FK\s+allocations: (\d+)", t, re.M)
    if not base or not items:
        return None
    return {"key": sum(float(i[1]) for i in items), "base_name": base.group(1).strip(),
            "base": float(base.group(2)), "items": items}
d = best("bench_workflow_per_frame", wf, False)
if d:
    for name, ns, ratio, allocs in d["items"]:
        row("bench_workflow_per_frame", f"{name.strip()} (allocations {allocs})", float(ns),
            "ns/call", d["base"], f"ns/call {d['base_name']}", "0 allocations", False,
            float(ratio))

# soak (from the last soak run's report)
soak = "build/release/tests/output/soak/soak-report.txt"
soak_text = open(soak).read() if os.path.exists(soak) else ""

def fmt(v):
    if v is None:
        return ""
    if abs(v) >= 1000:
        return f"{v:,.0f}".replace(",", " ")
    return f"{v:.3g}" if abs(v) < 10 else f"{v:.1f}"

cpu_model = "?"
for line in open("/proc/cpuinfo"):
    if line.startswith("model name"):
        cpu_model = line.split(":", 1)[1].strip()
        break
mem_kb = int(re.search(r"MemTotal:\s+(\d+)", open("/proc/meminfo").read()).group(1))
os_name = platform.platform()
try:
    os_name = re.search(r'PRETTY_NAME="(.*)"', open("/etc/os-release").read()).group(1) + \
        f", kernel {platform.release()}"
except Exception:
    pass
load = open("/proc/loadavg").read().split()[:3]
try:
    commit = subprocess.check_output(["git", "rev-parse", "--short", "HEAD"], text=True).strip()
except Exception:
    commit = "?"

lines = []
lines.append(f"Measured {datetime.datetime.utcnow():%Y-%m-%d %H:%M} UTC at commit {commit}, "
             f"best of {runs} runs each; machine: {os.cpu_count()} cores ({cpu_model}), "
             f"{mem_kb / 1048576:.1f} GiB RAM, {os_name}; load average at the end "
             f"{' '.join(load)} (a shared machine). Reproduce: `tests/run-benchmarks.sh`.")
lines.append("")
lines.append("| benchmark | figure | value | same-run baseline | ratio | target |")
lines.append("|---|---|---|---|---|---|")
for bench, figure, value, unit, baseline, base_unit, target, hib, ratio, rtext in rows:
    b = f"{fmt(baseline)} {base_unit}".strip() if baseline is not None else ""
    r = rtext if rtext else (f"{ratio:.2f}" if ratio is not None else "")
    lines.append(f"| {bench} | {figure} | {fmt(value)} {unit} | {b} | {r} | {target} |")
if soak_text:
    lines.append("")
    lines.append("Soak (`MOCAP_SOAK_SECONDS=600 ctest --preset release -L soak`):")
    lines.append("")
    lines.append("```")
    lines.append(soak_text.rstrip())
    lines.append("```")
md = "\n".join(lines) + "\n"
open(out, "w").write(md)
print("\n" + md)
print(f"(written to {out})")
PY
exit $status
