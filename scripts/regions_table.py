#!/usr/bin/env python3
"""Issue 14's regions, refined as placed and with the default smoothing:
elements, minimum scaled Jacobian (corners; Verdict's, with the hex centre)
before and after smoothing, whether `pillowref check` passed (refine runs it
on what it writes), and the time. Prints a Markdown table.
   scripts/regions_table.py PILLOWREF [--quick]"""
import json, subprocess, sys, tempfile, time, os

pr = sys.argv[1]
quick = '--quick' in sys.argv
work = tempfile.mkdtemp(prefix='pillowref-regions-')

def run(args):
    out = os.path.join(work, 's.json')
    t = time.time()
    r = subprocess.run([pr, 'refine'] + args + ['-q', '--metrics', '--summary', out], capture_output=True, text=True)
    dt = time.time() - t
    s = json.load(open(out)) if os.path.exists(out) else None
    if os.path.exists(out): os.remove(out)
    return r.returncode, s, dt

regions = []
for n in ([24] if quick else [24, 32]):
    for r in ([4, 8] if quick else [4, 6, 8, 10]):
        c = n // 2
        regions.append((f'ball r = {r} in {n}³', ['--grid', f'{n}x{n}x{n}', '--select', f'sphere:{c},{c},{c},{r}']))
rows = []
for name, args in regions:
    code0, s0, t0 = run(args + ['--smooth', 'none'])
    code1, s1, t1 = run(args)
    def mins(s):
        m = s['metrics']
        return m['scaled_jacobian']['min'], m['verdict_scaled_jacobian']['min']
    b, bv = mins(s0)
    a, av = mins(s1)
    ok = 'yes' if code0 == 0 and code1 == 0 else f'no (exit {code0}/{code1})'
    rows.append(f"| {name} | {s0['elements']} | {b:.3f} | {bv:.3f} | {a:.3f} | {av:.3f} | {ok} | {t0:.1f} s / {t1:.1f} s |")
print('| region (Alternative D) | elements | min SJ as placed | Verdict as placed | min SJ smoothed | Verdict smoothed | passes `check` | time (placed / smoothed) |')
print('|---|---:|---:|---:|---:|---:|---|---:|')
print('\n'.join(rows))
