#!/usr/bin/env python3
"""Chart of contour time against achieved error from bench/contour_bench.cpp's CSV.

  build/catoptric_bench --benchmark_filter=ContourTrace --benchmark_format=csv \
      > docs/contour-bench.csv
  python3 tools/contour_chart.py docs/contour-bench.csv docs/contour-bench.svg

One line per algorithm and string (the label "ALGORITHM STRING"), log-log axes: x = achieved
error (fraction of the image height, measured by the independent oracle), y = CPU ms per contour.
Plain python3, no modules beyond the standard library: it writes SVG text.
"""
import csv
import math
import sys


def main(src, dst):
    series = {}
    with open(src) as f:
        lines = [l for l in f if l.startswith('name,') or l.startswith('"BM_')]
    for row in csv.DictReader(lines):
        if not row.get('label'):
            continue
        err, ms = float(row['achieved_error']), float(row['cpu_time'])
        if err > 0 and ms > 0:
            series.setdefault(row['label'], []).append((err, ms, float(row['segments'])))
    W, H, L, R, T, B = 720, 460, 80, 190, 30, 60
    xs = [math.log10(e) for s in series.values() for e, _, _ in s]
    ys = [math.log10(m) for s in series.values() for _, m, _ in s]
    x0, x1 = math.floor(min(xs)), math.ceil(max(xs))
    y0, y1 = math.floor(min(ys) * 4) / 4, math.ceil(max(ys) * 4) / 4
    if y1 == y0:
        y1 = y0 + 1
    px = lambda v: L + (math.log10(v) - x0) / (x1 - x0) * (W - L - R)
    py = lambda v: H - B - (math.log10(v) - y0) / (y1 - y0) * (H - T - B)
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" font-family="sans-serif" font-size="12">',
           f'<rect width="{W}" height="{H}" fill="white"/>',
           f'<text x="{W/2}" y="18" text-anchor="middle" font-size="14">Contour time against achieved error (two-spheres sample)</text>']
    for k in range(x0, x1 + 1):
        x = L + (k - x0) / (x1 - x0) * (W - L - R)
        out.append(f'<line x1="{x}" y1="{T}" x2="{x}" y2="{H-B}" stroke="#ddd"/>')
        out.append(f'<text x="{x}" y="{H-B+16}" text-anchor="middle">1e{k}</text>')
    k = y0
    while k <= y1 + 1e-9:
        y = H - B - (k - y0) / (y1 - y0) * (H - T - B)
        out.append(f'<line x1="{L}" y1="{y}" x2="{W-R}" y2="{y}" stroke="#ddd"/>')
        out.append(f'<text x="{L-6}" y="{y+4}" text-anchor="end">{10**k:.3g}</text>')
        k += 0.25
    out.append(f'<rect x="{L}" y="{T}" width="{W-L-R}" height="{H-T-B}" fill="none" stroke="black"/>')
    out.append(f'<text x="{(L+W-R)/2}" y="{H-20}" text-anchor="middle">achieved error (fraction of image height, oracle-measured)</text>')
    out.append(f'<text x="20" y="{(T+H-B)/2}" text-anchor="middle" transform="rotate(-90 20 {(T+H-B)/2})">CPU ms per contour</text>')
    colours = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#8c564b']
    for i, (label, pts) in enumerate(sorted(series.items())):
        c = colours[i % len(colours)]
        pts.sort()
        path = ' '.join(f'{px(e):.1f},{py(m):.1f}' for e, m, _ in pts)
        out.append(f'<polyline points="{path}" fill="none" stroke="{c}" stroke-width="2"/>')
        for e, m, seg in pts:
            out.append(f'<circle cx="{px(e):.1f}" cy="{py(m):.1f}" r="3" fill="{c}"><title>{label}: error {e:.2g}, {m:.1f} ms, {seg:.0f} cubics</title></circle>')
        ly = T + 16 + 18 * i
        out.append(f'<line x1="{W-R+12}" y1="{ly-4}" x2="{W-R+32}" y2="{ly-4}" stroke="{c}" stroke-width="2"/>')
        out.append(f'<text x="{W-R+38}" y="{ly}">{label}</text>')
    out.append('</svg>')
    with open(dst, 'w') as f:
        f.write('\n'.join(out) + '\n')


if __name__ == '__main__':
    main(sys.argv[1], sys.argv[2])
