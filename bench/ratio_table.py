"""Ratio table of ours vs brute force from Google Benchmark JSON files (standard library only).

Usage: ratio_table.py RESULTS.json [MORE.json ...]
"""
import json
import sys


def main(paths):
    benchmarks = []
    for path in paths:  # later files override earlier ones for the same benchmark
        with open(path) as f:
            benchmarks += json.load(f)["benchmarks"]
    rows = {}
    for b in benchmarks:
        name = b["name"]  # e.g. BM_Epsilon/l1_soft/4
        fn, case, n = name.split("/")[:3]
        brute = fn.endswith("BruteForce")
        metric = fn.replace("BM_", "").replace("BruteForce", "")
        key = (metric, case, int(n))
        entry = rows.setdefault(key, {})
        if b.get("error_occurred"):
            entry["brute" if brute else "ours"] = None
            continue
        entry["brute" if brute else "ours"] = b["real_time"]
        entry["points"] = b.get("points")
        if not brute:
            value = b.get("epsilon", b.get("volume"))
            entry["value"] = "null (over budget)" if value == -1 else f"{value:.6g}"
    print("| metric | grasp | contacts | generating points | value | ours (ms) | brute force (ms) | speed-up |")
    print("|---|---|---:|---:|---:|---:|---:|---:|")
    for (metric, case, n), e in sorted(rows.items()):
        ours = e.get("ours")
        brute = e.get("brute")
        pts = e.get("points")
        fmt = lambda v: "—" if v is None else f"{v:.3g}"
        ratio = f"{brute / ours:.3g}×" if ours and brute else ("brute force intractable" if brute is None and "brute" in e else "—")
        print(f"| {metric} | {case} | {n} | {int(pts) if pts else '—'} | {e.get('value', '—')} | {fmt(ours)} | {fmt(brute)} | {ratio} |")


if __name__ == "__main__":
    main(sys.argv[1:])
