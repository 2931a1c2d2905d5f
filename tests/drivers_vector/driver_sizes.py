#!/usr/bin/env python3
"""Regenerates the tables of docs/driver-sizes.md from the vector driver benchmark.

    build/catoptric_bench --benchmark_filter=VectorDriver --benchmark_format=json > sizes.json
    python3 tests/drivers_vector/driver_sizes.py sizes.json
"""
import json
import sys

DRIVERS = ["png", "pdf", "pdf-haru", "svg", "hpgl", "hpgl-hatch"]


def size(n):
    return f"{n / 1024:.1f} KiB" if n < 1024 * 1024 else f"{n / 1048576:.2f} MiB"


def main(path):
    rows, order = {}, []
    for b in json.load(open(path))["benchmarks"]:
        _, forest, driver = b["name"].split("/")[:3]
        if forest not in rows:
            rows[forest] = {}
            order.append(forest)
        rows[forest][driver] = b
    print("| forest | patches | Coons patches | " + " | ".join(DRIVERS) + " |")
    print("|" + " --- |" * (3 + len(DRIVERS)))
    for f in order:
        r = rows[f]
        png = r["png"]["bytes"]
        cells = [size(r[d]["bytes"]) + ("" if d == "png" else f" ({r[d]['bytes'] / png:.2f}x)")
                 for d in DRIVERS]
        print(f"| {f} | {int(r['png']['patches'])} | {int(r['png']['coons'])} | " + " | ".join(cells) + " |")
    print()
    print("| forest | hpgl travel before | after | hatched: before | after |")
    print("| --- | --- | --- | --- | --- |")
    for f in order:
        h, hh = rows[f]["hpgl"], rows[f]["hpgl-hatch"]
        print(f"| {f} | {h['travel_before']:.0f} | {h['travel_after']:.0f} | "
              f"{hh['travel_before']:.0f} | {hh['travel_after']:.0f} |")
    print()
    print("| forest | " + " | ".join(DRIVERS) + " |")
    print("|" + " --- |" * (1 + len(DRIVERS)))
    for f in order:
        print(f"| {f} | " + " | ".join(f"{rows[f][d]['real_time']:.0f} ms" for d in DRIVERS) + " |")


if __name__ == "__main__":
    main(sys.argv[1])
