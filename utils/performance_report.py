#!/usr/bin/env python3
"""Turns one run of rigc-bench (Google Benchmark JSON) into docs/performance.md's tables.

    performance_report.py RESULTS.json SIZES.json --markdown OUT.md --chart-data OUT.dat

RESULTS.json is `rigc-bench --benchmark_out=... --benchmark_out_format=json`, run with
repetitions (the median of each benchmark is used when present). SIZES.json is written by
utils/bench.sh: compiled-rig bytes measured with the rigc of the same build. Every ratio compares
two figures of this one run. The chart data is one line per bar for utils/plot_performance.sh:
name, ns per character and kind: `expressions` for each engine of workload (2), `job` for the
whole pose job of its 147-joint character (scalar, batch of 4, batch of 8).
"""
import argparse
import json
import re
import sys


def load(path):
    with open(path) as f:
        data = json.load(f)
    runs = {}
    for b in data["benchmarks"]:
        if b.get("error_occurred"):
            runs[b.get("run_name", b["name"])] = {"error": b.get("error_message", "error")}
            continue
        name = b.get("run_name", b["name"])
        kind = b.get("run_type", "iteration")
        if kind == "aggregate" and b.get("aggregate_name") != "median":
            continue
        # A median replaces the individual repetitions.
        if kind == "iteration" and name in runs and runs[name].get("_median"):
            continue
        entry = dict(b)
        entry["_median"] = kind == "aggregate"
        runs[name] = entry
    return data.get("context", {}), runs


SCALE = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}


def ns(entry, field="cpu_time"):
    return entry[field] * SCALE[entry.get("time_unit", "ns")]


def counter_ns(entry, name):
    """A kIsRate|kInvert counter: seconds per unit in the JSON."""
    return entry[name] * 1e9


def fmt_ns(v):
    if v >= 1e6:
        return f"{v / 1e6:,.2f} ms"
    if v >= 1e4:
        return f"{v / 1e3:,.1f} µs"
    if v >= 1e3:
        return f"{v / 1e3:,.2f} µs"
    return f"{v:,.0f} ns" if v >= 100 else f"{v:,.1f} ns"


ENGINE_LABELS = {
    "GeneratedCpp": "generated C++ (native reference)",
    "Batch": "FastProgram batch, 8 lanes (AVX2) per character",
    "FastProgram": "FastProgram (load-time translation), scalar",
    "VmRecursive": "recursive VM on the .rigb",
    "VmIterative": "iterative VM on the .rigb",
    "Interpreter": "compiler's reference interpreter (-O2 IR)",
    "LuaJIT_RaisedTraces": "LuaJIT 2.1, raised trace limits",
    "LuaJIT": "LuaJIT 2.1, default trace limits",
    "Muparser": "muparser",
    "Lua54": "Lua 5.4",
}


# The batch job's rows of the job table: benchmark, label (per character, the crowd of 64).
BATCH_JOB_ROWS = [
    ("BM_Job_Batch/4", "batch job, 4 characters per step (float)"),
    ("BM_Job_Batch/8", "batch job, 8 characters per step (float, AVX2)"),
    ("BM_Job_BatchSkin/4", "batch job, 4 per step, with skinning matrices"),
    ("BM_Job_BatchSkin/8", "batch job, 8 per step, with skinning matrices"),
]

# The world scene's job and its skeleton alone (bench/JobBench.cpp says what each holds).
WORLD_JOB_ROWS = [
    ("BM_Job_World", "with its constraints and matrix nodes, scalar job"),
    ("BM_Job_WorldJointsOnly", "its skeleton alone (no node, helpers at bind), scalar job"),
    ("BM_Job_WorldBatch/4", "with its nodes, batch job, 4 per step"),
    ("BM_Job_WorldJointsOnlyBatch/4", "its skeleton alone, batch job, 4 per step"),
    ("BM_Job_WorldBatch/8", "with its nodes, batch job, 8 per step"),
    ("BM_Job_WorldJointsOnlyBatch/8", "its skeleton alone, batch job, 8 per step"),
]

# The chart's bars for the whole job (the expressions of rig (2) plus the pose conversion of
# its 147-joint character), beside the expression engines of table (2).
JOB_CHART_ROWS = [
    ("BM_Job_SingleThread", None, "whole pose job, scalar (double)"),
    ("BM_Job_Batch/4", "per_character", "whole pose job, batch of 4 (float)"),
    ("BM_Job_Batch/8", "per_character", "whole pose job, batch of 8 (float, AVX2)"),
]


def job_chart_rows(get):
    """(label, ns per character) of each whole-job bar the run measured."""
    rows = []
    for name, counter, label in JOB_CHART_ROWS:
        e = get(name)
        if e and (counter is None or counter in e):
            rows.append((label, ns(e) if counter is None else e[counter] * 1e9))
    return rows


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("results")
    ap.add_argument("sizes")
    ap.add_argument("--markdown", required=True)
    ap.add_argument("--chart-data", required=True)
    args = ap.parse_args()
    context, runs = load(args.results)
    sizes = json.load(open(args.sizes))
    out = []
    w = out.append

    def get(name):
        e = runs.get(name)
        if e is None or "error" in e:
            return None
        return e

    w(f"Run: {context.get('date', '?')}, {context.get('num_cpus', '?')} CPUs at "
      f"{context.get('mhz_per_cpu', '?')} MHz, load average "
      f"{', '.join(f'{x:.2f}' for x in context.get('load_avg', []))}; "
      "medians of 3 repetitions (utils/bench.sh), CPU time (wall time where a row says so).")
    w("")

    # --- per workload ---------------------------------------------------------------------
    chart = []
    for workload, title in [("Seed36", "(1) the example rig, examples/seed-rig.xml: 36 expressions"),
                            ("Synthetic134", "(2) the synthetic character: 134 expressions"),
                            ("Synthetic255", "(3) the synthetic character at 255 expressions")]:
        ref = get(f"BM_{workload}_GeneratedCpp")
        if ref is None:
            continue
        ref_ns = counter_ns(ref, "ns/character")
        w(f"#### {title}")
        w("")
        w("| engine | ns per character | ns per expression | × generated C++ | allocations |")
        w("|---|---:|---:|---:|---:|")
        rows = []
        for key, label in ENGINE_LABELS.items():
            e = get(f"BM_{workload}_{key}")
            if e is None:
                continue
            per_char = counter_ns(e, "ns/character")
            rows.append((per_char, label, e, key))
        for per_char, label, e, key in sorted(rows, key=lambda r: r[0]):
            per_expr = counter_ns(e, "ns/expr")
            allocs = e.get("allocs/iter")
            allocs_text = "—" if allocs is None else f"{allocs:.0f}"
            w(f"| {label} | {per_char:,.1f} | {per_expr:,.2f} | {per_char / ref_ns:.2f} | {allocs_text} |")
            if workload == "Synthetic134":
                chart.append((label, per_char, "expressions"))
        w("")

    # --- crowd --------------------------------------------------------------------------------
    crowd_ref = get("BM_Crowd1000_GeneratedCpp")
    if crowd_ref:
        ref_ns = counter_ns(crowd_ref, "ns/character")
        w("#### (4) a crowd of 1000 characters sharing rig (2), each its own pose")
        w("")
        w("| engine | ns per character | × generated C++ on the crowd |")
        w("|---|---:|---:|")
        for key, label in [("GeneratedCpp", "generated C++, one character after the other"),
                           ("FastProgram", "FastProgram, scalar"),
                           ("Batch4", "FastProgram batch, 4 lanes (SSE2)"),
                           ("Batch8", "FastProgram batch, 8 lanes (AVX2)")]:
            e = get(f"BM_Crowd1000_{key}")
            if e:
                v = counter_ns(e, "ns/character")
                w(f"| {label} | {v:,.1f} | {v / ref_ns:.2f} |")
        w("")

    # --- job ----------------------------------------------------------------------------------
    job = get("BM_Job_SingleThread")
    if job:
        w("#### The whole job: pose in, expressions, render pose out (147-joint skeleton, rig (2))")
        w("")
        w("| measurement | time per character | allocations |")
        w("|---|---:|---:|")
        for name, label in [("BM_Job_SingleThread", "single thread"),
                            ("BM_Job_SingleThreadSkin", "single thread, with skinning matrices"),
                            ("BM_Job_Expressions", "its expressions alone, recursive VM"),
                            ("BM_Job_ExpressionsFast", "its expressions alone, FastProgram")]:
            e = get(name)
            if e:
                w(f"| {label} | {fmt_ns(ns(e))} | {e.get('allocs/iter', 0):.0f} |")
        # The batch job (Character::evaluateMany), the crowd of 64, per character.
        for name, label in BATCH_JOB_ROWS:
            e = get(name)
            if e and "per_character" in e:
                w(f"| {label} | {fmt_ns(e['per_character'] * 1e9)} | {e.get('allocs/iter', 0):.0f} |")
        for n in (1, 10, 100):
            e = get(f"BM_Job_Growth/1/{n}/process_time/real_time")
            if e:
                w(f"| {n} character{'s' if n > 1 else ''} per batch, one thread (wall time) | "
                  f"{fmt_ns(e['per_character'] * 1e9)} | {e.get('allocs/iter', 0):.0f} |")
        for bench, crowd in (("BM_Job_ThreadPool", "batch of 64"), ("BM_Job_Crowd1000", "crowd of 1000")):
            for threads in (1, 2):
                e = get(f"{bench}/{threads}/process_time/real_time")
                if e:
                    w(f"| {crowd} on {threads} thread{'s' if threads > 1 else ''} (wall time, "
                      f"parallelism {e.get('parallelism', 0):.2f}) | {fmt_ns(e['per_character'] * 1e9)} | "
                      f"{e.get('allocs/iter', 0):.0f} |")
        w("")
        for label, value in job_chart_rows(get):
            chart.append((label, value, "job"))

    # --- world-space nodes --------------------------------------------------------------------
    world_rows = [(label, e) for label, e in ((label, get(name)) for name, label in WORLD_JOB_ROWS) if e]
    if world_rows:
        world = get("BM_Job_World") or {}
        joints, animated = world.get("joints"), world.get("animated")
        shape = (f", {joints:.0f} joints, {animated:.0f} animated, {joints - animated:.0f} driven"
                 if joints is not None and animated is not None else "")
        w(f"#### The job with and without world-space nodes (examples/world/world.ma{shape})")
        w("")
        w("| measurement | time per character | allocations |")
        w("|---|---:|---:|")
        for label, e in world_rows:
            value = e["per_character"] * 1e9 if "per_character" in e else ns(e)
            w(f"| {label} | {fmt_ns(value)} | {e.get('allocs/iter', 0):.0f} |")
        w("")

    # --- compile ------------------------------------------------------------------------------
    if get("BM_Compile/2"):
        w("#### Compile time")
        w("")
        w("| measurement | time | per expression |")
        w("|---|---:|---:|")
        for level in (0, 1, 2):
            e = get(f"BM_Compile/{level}")
            if e:
                w(f"| rig (2), -O{level}, in process (XML text to .rigb bytes) | {fmt_ns(ns(e))} | "
                  f"{fmt_ns(ns(e) / e['expressions'])} |")
        for n in (134, 1340, 13400):
            e = get(f"BM_CompileGrowth/{n}")
            if e:
                w(f"| {n} expressions, -O2, in process | {fmt_ns(ns(e))} | {fmt_ns(ns(e) / n)} |")
        for name, label in [("BM_CompileGame_Process/iterations:10/real_time",
                             "45 characters (6030 expressions), one `rigc compile` process"),
                            ("BM_CompileGame_ProcessPerCharacter/iterations:5/real_time",
                             "45 characters, one `rigc compile` process each")]:
            e = get(name)
            if e:
                w(f"| {label} (wall) | {fmt_ns(ns(e, 'real_time'))} | {fmt_ns(ns(e, 'real_time') / 6030)} |")
        w("")

    # --- size ---------------------------------------------------------------------------------
    w("#### Compiled size")
    w("")
    w("| rig | plug names kept | plug names stripped | per expression (stripped) |")
    w("|---|---:|---:|---:|")
    for s in sizes["rigs"]:
        w(f"| {s['name']} | {s['keep']:,} B | {s['strip']:,} B | {s['strip'] / s['expressions']:.1f} B |")
    w("")

    # --- targets ------------------------------------------------------------------------------
    def ratio(a, b, field_a="ns/character", field_b="ns/character"):
        ea, eb = get(a), get(b)
        if not ea or not eb:
            return None
        return counter_ns(ea, field_a) / counter_ns(eb, field_b)

    w("#### Targets")
    w("")
    w("| target | measured | met |")
    w("|---|---:|:---:|")

    def target(text, value, ok, shown):
        if value is None:
            w(f"| {text} | not measured | — |")
        else:
            w(f"| {text} | {shown} | {'yes' if ok else '**no**'} |")

    r = ratio("BM_Synthetic134_FastProgram", "BM_Synthetic134_GeneratedCpp")
    target("best VM engine ≤ 3× the generated C++ (rig 2)", r, r is not None and r <= 3, f"{r:.2f}×" if r else "")
    target("FastProgram scalar ≤ 2× the generated C++ (rig 2)", r, r is not None and r <= 2, f"{r:.2f}×" if r else "")
    r = ratio("BM_Synthetic134_Muparser", "BM_Synthetic134_FastProgram")
    target("best VM engine ≥ 3× faster than muparser", r, r is not None and r >= 3, f"{r:.1f}× faster" if r else "")
    r = ratio("BM_Crowd1000_Batch8", "BM_Crowd1000_GeneratedCpp")
    target("batch (the width this CPU picks: 8, AVX2) ≤ ½ the generated C++ per character, crowd of 1000", r, r is not None and r <= 0.5,
           f"{r:.2f}×" if r else "")
    e = get("BM_Job_SingleThread")
    target("whole job ≤ 5 µs per character, single thread", e and ns(e), e is not None and ns(e) <= 5000,
           fmt_ns(ns(e)) if e else "")
    target("scalar job (double) ≤ 4 µs per character, single thread", e and ns(e),
           e is not None and ns(e) <= 4000, fmt_ns(ns(e)) if e else "")
    batch = [get(f"BM_Job_Batch/{width}") for width in (4, 8)]
    batch = [b["per_character"] * 1e9 for b in batch if b and "per_character" in b]
    target("batch job ≤ 2 µs per character, single thread (the faster width)", min(batch) if batch else None,
           bool(batch) and min(batch) <= 2000, fmt_ns(min(batch)) if batch else "")
    e1, e2 = get("BM_Job_ThreadPool/1/process_time/real_time"), get("BM_Job_ThreadPool/2/process_time/real_time")
    if e1 and e2:
        s = e1["per_character"] / e2["per_character"]
        target("thread pool ≥ 1.8× on 2 cores", s, s >= 1.8, f"{s:.2f}×")
    e1, e2 = get("BM_Job_Crowd1000/1/process_time/real_time"), get("BM_Job_Crowd1000/2/process_time/real_time")
    if e1 and e2:
        s = e1["per_character"] / e2["per_character"]
        target("crowd of 1000 on 2 threads ≥ 1.9× one thread", s, s >= 1.9, f"{s:.2f}×")
    e = get("BM_Compile/2")
    target("-O2 compile of rig (2) < 1 ms in process", e and ns(e), e is not None and ns(e) < 1e6,
           fmt_ns(ns(e)) if e else "")
    e = get("BM_CompileGame_Process/iterations:10/real_time")
    target("45-character game (6030 expressions) < 100 ms as a process", e and ns(e, "real_time"),
           e is not None and ns(e, "real_time") < 1e8, fmt_ns(ns(e, "real_time")) if e else "")
    a, b = get("BM_CompileGrowth/134"), get("BM_CompileGrowth/13400")
    if a and b:
        g = (ns(b) / 13400) / (ns(a) / 134)
        target("linear compile growth (per-expression time at 100× ÷ at 1×)", g, g <= 1.5, f"{g:.2f}")
    s134 = next((s for s in sizes["rigs"] if s["expressions"] == 134), None)
    if s134:
        target("134-expression rig < 6 kB (names stripped)", s134["strip"], s134["strip"] < 6000,
               f"{s134['strip']:,} B")
        target("134-expression rig ≤ 4.5 kB (names stripped, every value exact)", s134["strip"],
               s134["strip"] <= 4500, f"{s134['strip']:,} B")
        target("… aiming at 4 kB", s134["strip"], s134["strip"] <= 4096, f"{s134['strip']:,} B")
    allocs = [e.get("allocs/iter") for n, e in runs.items()
              if "error" not in e and e.get("allocs/iter") is not None and "Interpreter" not in n]
    if allocs:
        target("no allocation while evaluating (every VM, batch and job benchmark)", max(allocs),
               max(allocs) == 0, f"max {max(allocs):.0f} per iteration")
    w("")

    with open(args.markdown, "w") as f:
        f.write("\n".join(out) + "\n")
    with open(args.chart_data, "w") as f:
        for label, v, kind in sorted(chart, key=lambda c: c[1]):
            f.write(f"\"{label}\" {v:.2f} {kind}\n")


if __name__ == "__main__":
    main()
