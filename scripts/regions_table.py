#!/usr/bin/env python3
"""Issue 14's regions, refined as placed and with the default smoothing:
elements, minimum scaled Jacobian (corners; Verdict's, with the hex centre)
before and after smoothing, whether `pillowref check` passed (refine runs it
on what it writes), and the time. Prints a Markdown table.
   scripts/regions_table.py PILLOWREF [--quick] [--as-placed | --smoothed-only] [--only SUBSTRING] [--except SUBSTRING ...]
--quick: the balls of 24^3 with r = 4 and 8 and one of each other region
but the random ones on the uniform grid. --as-placed: no smoothed runs, and exit status 1 when
any refine failed or any region is below issue 14's placement bounds, 0.2 at the
corners and 0.15 with the hex centre (the ctest cli.regions_as_placed: every region
on every grid passes every claim and `pillowref check`, and meets the bounds). Regions other than balls are given as cell files (cells
whose centre, in index space, lies in the shape), so that the same cells are
selected on the warped, cylindrical-shell and spherical-shell grids (node files)."""
import json, math, os, random, subprocess, sys, tempfile, time

pr = sys.argv[1]
quick = '--quick' in sys.argv
as_placed = '--as-placed' in sys.argv
smoothed_only = '--smoothed-only' in sys.argv  # no as-placed runs (placement unchanged, smoothing measured again)
only = sys.argv[sys.argv.index('--only') + 1] if '--only' in sys.argv else None
excepts = [sys.argv[i + 1] for i, a in enumerate(sys.argv[:-1]) if a == '--except']  # may be given more than once
work = tempfile.mkdtemp(prefix='pillowref-regions-')


def run(args):
    out = os.path.join(work, 's.json')
    t = time.time()
    r = subprocess.run([pr, 'refine'] + args + ['-q', '--metrics', '--summary', out], capture_output=True, text=True)
    dt = time.time() - t
    s = json.load(open(out)) if os.path.exists(out) else None
    if os.path.exists(out): os.remove(out)
    return r.returncode, s, dt, (r.stderr.strip().splitlines() or [''])[-1]


def cells_file(name, n, inside):
    """The cells of an n^3 grid whose centre satisfies inside(x, y, z)."""
    path = os.path.join(work, name + '.txt')
    with open(path, 'w') as f:
        for k in range(n):
            for j in range(n):
                for i in range(n):
                    if inside(i + 0.5, j + 0.5, k + 0.5): f.write(f'{i} {j} {k}\n')
    return path


def nodes_file(name, n, place):
    """Node coordinates of an n^3 grid, axis 1 fastest, from place(i, j, k)."""
    path = os.path.join(work, name + '-nodes.txt')
    with open(path, 'w') as f:
        for k in range(n + 1):
            for j in range(n + 1):
                for i in range(n + 1):
                    f.write('%.17g %.17g %.17g\n' % place(i, j, k))
    return path


def smooth_warp(n, a=0.3):
    """The property generators' smooth warp (tests/support/region_case.hpp),
    amplitude a cells; the domain's faces stay planar."""
    def place(i, j, k):
        q = (i, j, k)
        return tuple(q[d] + a * math.sin(2 * math.pi * q[(d + 1) % 3] / n) * math.sin(math.pi * q[d] / n)
                     for d in range(3))
    return place


def cylindrical_shell(n):
    """r in [1, 2] along axis 1, the angle in [0, pi/2] along axis 2, the height in [0, 1] along axis 3."""
    def place(i, j, k):
        r, t = 1 + i / n, (math.pi / 2) * j / n
        return (r * math.cos(t), r * math.sin(t), k / n)
    return place


def spherical_shell(n):
    """r in [1, 2] along axis 1, the polar angle in [pi/4, 3pi/4] along axis 2, the azimuth in [0, pi/2] along axis 3
    (the property generators' spherical shell sector, tests/support/region_case.hpp)."""
    def place(i, j, k):
        r, polar, azimuth = 1 + i / n, math.pi / 4 + (math.pi / 2) * j / n, (math.pi / 2) * k / n
        return (r * math.sin(polar) * math.cos(azimuth), r * math.sin(polar) * math.sin(azimuth), r * math.cos(polar))
    return place


def rotation(ax, ay):
    ca, sa, cb, sb = math.cos(ax), math.sin(ax), math.cos(ay), math.sin(ay)
    def rot(x, y, z):
        y, z = ca * y - sa * z, sa * y + ca * z
        x, z = cb * x + sb * z, -sb * x + cb * z
        return x, y, z
    return rot


def shapes(n):
    c = n / 2
    rot = rotation(math.radians(30), math.radians(20))
    def ellipsoid(a, b, e, tilt=False):
        def inside(x, y, z):
            p = (x - c, y - c, z - c)
            if tilt: p = rot(*p)
            return (p[0] / a) ** 2 + (p[1] / b) ** 2 + (p[2] / e) ** 2 <= 1
        return inside
    def random_cells(fraction):
        rng = random.Random(14)  # one stream per fraction, drawn in the cell files' order
        return lambda x, y, z: rng.random() < fraction
    lo, hi, ilo, ihi = n / 6, 5 * n / 6, n / 3, 2 * n / 3
    return [
        ('ellipsoid 9×6×4', ellipsoid(0.375 * n, 0.25 * n, n / 6)),
        ('tilted ellipsoid 9×6×4', ellipsoid(0.375 * n, 0.25 * n, n / 6, tilt=True)),
        ('diagonal slab, 5 cells thick', lambda x, y, z: abs(x + y + z - 3 * c) / math.sqrt(3) <= 2.5),
        ('hollow box', lambda x, y, z: all(lo <= v <= hi for v in (x, y, z)) and not all(ilo <= v <= ihi for v in (x, y, z))),
        ('half ball on a domain face', lambda x, y, z: (x - c) ** 2 + (y - c) ** 2 + z ** 2 <= (n / 3) ** 2),
        ('random 10 %', random_cells(0.10)),
        ('random 30 %', random_cells(0.30)),
    ]


regions = []
for n in ([24] if quick else [24, 32]):
    for r in ([4, 8] if quick else [4, 6, 8, 10]):
        c = n // 2
        regions.append((f'ball r = {r} in {n}³', ['--grid', f'{n}x{n}x{n}', '--select', f'sphere:{c},{c},{c},{r}']))
n = 24
grids = [('', [])] if quick else [('', []), (', warped 30 %', ['--nodes', nodes_file('warped', n, smooth_warp(n))]),
                                   (', cylindrical shell', ['--nodes', nodes_file('shell', n, cylindrical_shell(n))]),
                                   (', spherical shell', ['--nodes', nodes_file('sphere-shell', n, spherical_shell(n))])]
# Each region's cell file once (index space): every grid selects the same cells.
cell_files = [(sname, cells_file(sname.replace(' ', '_').replace('%', 'pc').replace('×', 'x'), n, inside))
              for sname, inside in shapes(n) if not (quick and sname.startswith('random'))]
for gname, gargs in grids:
    for sname, path in cell_files:
        regions.append((f'{sname} in {n}³{gname}', ['--grid', f'{n}x{n}x{n}', '--select-file', path] + gargs))
rows = []
below = []  # as placed: the regions below issue 14's placement bounds (corners 0.2, Verdict's 0.15)
for name, args in regions:
    if only and only not in name: continue
    if any(e in name for e in excepts): continue
    code0, s0, t0, e0 = (0, None, 0.0, '') if smoothed_only else run(args + ['--smooth', 'none'])
    code1, s1, t1, e1 = (0, None, 0.0, '') if as_placed else run(args)
    def mins(s):
        m = s['metrics']
        return '%.3f' % m['scaled_jacobian']['min'], '%.3f' % m['verdict_scaled_jacobian']['min']
    b, bv = mins(s0) if s0 else ('–', '–')
    if s0 and (s0['metrics']['scaled_jacobian']['min'] < 0.2 or s0['metrics']['verdict_scaled_jacobian']['min'] < 0.15):
        below.append(f'{name} ({b}, Verdict {bv})')
    a, av = mins(s1) if s1 else ('–', '–')
    ok = 'yes' if code0 == 0 and code1 == 0 else f'no (exit {code0}/{code1}: {e0 if code0 else e1})'
    elements = s0['elements'] if s0 else (s1['elements'] if s1 else '–')
    rows.append(f"| {name} | {elements} | {b} | {bv} | {a} | {av} | {ok} | {t0:.1f} s / {t1:.1f} s |")
    print(rows[-1], file=sys.stderr, flush=True)
print('| region (Alternative D) | elements | min SJ as placed | Verdict as placed | min SJ smoothed | Verdict smoothed | passes `check` | time (placed / smoothed) |')
print('|---|---:|---:|---:|---:|---:|---|---:|')
print('\n'.join(rows))
failed = [r for r in rows if '| no (' in r]
if as_placed:
    print(f'{len(rows) - len(failed)} of {len(rows)} regions pass every claim and pillowref check', file=sys.stderr)
    for b in below: print(f'below the placement bounds: {b}', file=sys.stderr)
    print(f'{len(rows) - len(below)} of {len(rows)} regions meet the placement bounds (0.2 at the corners, 0.15 with the centre)',
          file=sys.stderr)
    sys.exit(1 if failed or below or not rows else 0)
