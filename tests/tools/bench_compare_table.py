#!/usr/bin/env python3
"""The table of tests/tools/bench_compare.sh: LOGS REPS OLD_REV. Each figure: the median of
the old and the new runs, new/old, the range of the per-repetition ratios, and whether the
difference is within the noise (see bench_compare.sh)."""
import os, re, statistics, sys

logs, reps, old_rev = sys.argv[1], int(sys.argv[2]), sys.argv[3]

def num(pattern, text):
    m = re.search(pattern, text, re.S | re.M)
    return float(m.group(1)) if m else None

# bench (log stem) -> [(figure, regex of its value, higher is better)]
FIGURES = {
    "bench_bvh_reader": [
        ("read_bvh_file MB/s", r"read_bvh_file: ([\d.]+) MB/s", True),
        ("baseline from_chars MB/s", r"baseline from_chars loop: ([\d.]+) MB/s", True),
    ],
    "bench_frame_decoder": [
        ("text decode MB/s", r"^text .*?FrameDecoder\s+([\d.]+) MB/s", True),
        ("binary decode frames/s", r"^binary .*?FrameDecoder\s+[\d.]+ MB/s\s+([\d.]+) frames/s", True),
        ("baseline from_chars MB/s", r"^text .*?baseline from_chars\s+([\d.]+) MB/s", True),
    ],
    "bench_stream_latency_text": [
        ("text encode->readable p50 us", r"encode began -> readable in the buffer\s+p50\s+([\d.]+) us", False),
        ("text encode->readable p99 us", r"encode began -> readable in the buffer\s+p50\s+[\d.]+ us\s+p99\s+([\d.]+) us", False),
        ("text baseline bare TCP p50 us", r"baseline: bare blocking TCP write -> read\s+p50\s+([\d.]+) us", False),
    ],
    "bench_stream_latency_binary": [
        ("binary encode->readable p50 us", r"encode began -> readable in the buffer\s+p50\s+([\d.]+) us", False),
        ("binary encode->readable p99 us", r"encode began -> readable in the buffer\s+p50\s+[\d.]+ us\s+p99\s+([\d.]+) us", False),
        ("binary baseline bare TCP p50 us", r"baseline: bare blocking TCP write -> read\s+p50\s+([\d.]+) us", False),
    ],
    "bench_stream_cpu": [
        ("network thread % of a core", r"network thread CPU: [\d.]+ s = ([\d.]+) % of one core", False),
    ],
    "bench_render_frame": [
        ("frame median ms", r"all panels \+ sensor labels\s+frame \(FK .. glFinish\)\s+median\s+([\d.]+) ms", False),
        ("own CPU outside GL median ms", r"own CPU outside GL\s+median\s+([\d.]+) ms", False),
        ("baseline clear+glFinish ms", r"baseline clear \+ glFinish\s+median\s+([\d.]+) ms", False),
    ],
}

def workflow_figures(text):
    return {name.strip(): float(ns) for name, ns in
            re.findall(r"^(\S.*?)\s+([\d.]+) ns/call\s+(?:\(baseline\)|[\d.]+x FK)", text, re.M)}

def read(stem, side, r):
    p = os.path.join(logs, f"{stem}.{side}.{r}.log")
    return open(p, errors="replace").read() if os.path.exists(p) else None

rows = []
def add(bench, figure, olds, news, higher):
    pairs = [(o, n) for o, n in zip(olds, news) if o and n]
    if not pairs:
        rows.append((bench, figure, None, None, None, None, None, "not in both builds"))
        return
    mo, mn = statistics.median(o for o, _ in pairs), statistics.median(n for _, n in pairs)
    ratios = [n / o for o, n in pairs]
    ratio = mn / mo
    spread = max(o for o, _ in pairs) / min(o for o, _ in pairs) - 1 if len(pairs) > 1 else 0
    straddles = min(ratios) <= 1 <= max(ratios)
    if abs(ratio - 1) <= spread or straddles:
        verdict = "within noise"
    else:
        better = (ratio > 1) == higher
        verdict = "faster" if better else "SLOWER"
        verdict += f" (beyond the old runs' spread {spread * 100:.0f} %)"
    rows.append((bench, figure, mo, mn, ratio, min(ratios), max(ratios), verdict))

for stem, figures in FIGURES.items():
    for figure, pattern, higher in figures:
        olds = [num(pattern, read(stem, "old", r) or "") for r in range(1, reps + 1)]
        news = [num(pattern, read(stem, "new", r) or "") for r in range(1, reps + 1)]
        add(stem, figure, olds, news, higher)
old_wf = [workflow_figures(read("bench_workflow_per_frame", "old", r) or "") for r in range(1, reps + 1)]
new_wf = [workflow_figures(read("bench_workflow_per_frame", "new", r) or "") for r in range(1, reps + 1)]
for name in (old_wf[0] if old_wf else {}):
    add("bench_workflow_per_frame", name + " ns/call", [d.get(name) for d in old_wf],
        [d.get(name) for d in new_wf], False)

def fmt(v):
    if v is None:
        return "-"
    return f"{v:,.0f}".replace(",", " ") if abs(v) >= 1000 else f"{v:.3g}"

load = open("/proc/loadavg").read().split()[:3]
print(f"Benchmarks, new (this tree) against {old_rev}, {reps} interleaved repetitions each; "
      f"load average at the end {' '.join(load)}.\n")
print("| benchmark | figure | old (median) | new (median) | new/old | per-rep ratios | verdict |")
print("|---|---|---|---|---|---|---|")
for bench, figure, mo, mn, ratio, lo, hi, verdict in rows:
    rng = "-" if lo is None else f"{lo:.2f} .. {hi:.2f}"
    print(f"| {bench} | {figure} | {fmt(mo)} | {fmt(mn)} | "
          f"{'-' if ratio is None else f'{ratio:.2f}'} | {rng} | {verdict} |")
