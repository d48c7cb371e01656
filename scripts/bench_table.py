#!/usr/bin/env python3
"""Issue 15's figures in one table (scripts/bench.sh runs this after the build).
   scripts/bench_table.py BUILD_DIR [--full] [--quick]
Whole-process runs of `pillowref refine --smooth none` (every claim and the
external check, no output file), `pillowref check` and the default smoothing,
timed by /usr/bin/time (user + system CPU seconds, peak resident memory); then
the Google Benchmark programs of bench/ for the phase shares, the writers and
the property throughput. --full adds the 128^3 ball and the 8^3 box in 256^3
(minutes and gigabytes); --quick keeps the small sizes only."""
import json, os, subprocess, sys, tempfile

build = sys.argv[1]
full, quick = '--full' in sys.argv, '--quick' in sys.argv
pr = os.path.join(build, 'pillowref')
work = tempfile.mkdtemp(prefix='pillowref-bench-')


def timed(args):
    """CPU seconds (user + sys), peak RSS in bytes and wall seconds of one command."""
    out = os.path.join(work, 'time.txt')
    r = subprocess.run(['/usr/bin/time', '-o', out, '-f', '%U %S %M %e'] + args, capture_output=True, text=True)
    u, s, m, wall = open(out).read().split()[-4:]
    if r.returncode != 0:
        sys.exit('bench: ' + ' '.join(args) + ' failed: ' + (r.stderr.strip().splitlines() or ['?'])[-1])
    return float(u) + float(s), int(m) * 1024, float(wall)


def refine(grid, select, extra=(), threads=1):
    """One refine run: its elements, CPU seconds, peak RSS and wall seconds. One thread unless asked: the table's
    figures are per core, as issue 15's targets are."""
    summary = os.path.join(work, 's.json')
    cpu, rss, wall = timed([pr, 'refine', '--grid', grid, '--select', select, '-q', '--summary', summary,
                            '--threads', str(threads)] + list(extra))
    return json.load(open(summary))['elements'], cpu, rss, wall


rows = []


def num(x, digits=0):
    """x with a space between thousands (the README's style)."""
    return f'{x:,.{digits}f}'.replace(',', ' ')


def row(case, elements, cpu, rss, note=''):
    rows.append((case, elements, cpu, elements / cpu if cpu > 0 else float('inf'), rss / 1e6, rss / elements, note))


ball_sizes = [16, 32] if quick else [16, 32, 64, 96] + ([128] if full else [])
for n in ball_sizes:
    c, r = n / 2, n / 4
    e, cpu, rss, _ = refine(f'{n}x{n}x{n}', f'sphere:{c},{c},{c},{r}', ['--smooth', 'none'])
    row(f'ball r={n // 4} in {n}³', e, cpu, rss)
box_cpu = {}
for n in ([16, 32] if quick else [16, 32, 64, 128] + ([256] if full else [])):
    lo, hi = n // 2 - 4, n // 2 + 4
    e, cpu, rss, _ = refine(f'{n}x{n}x{n}', f'box:{lo}:{hi},{lo}:{hi},{lo}:{hi}', ['--smooth', 'none'])
    box_cpu[n] = cpu
    row(f'8³ box in {n}³', e, cpu, rss, f'{cpu / box_cpu[32]:.1f}× the 32³ case' if 32 in box_cpu else '')
for n in ([256] if quick else [256, 512, 1024]):
    c, r = n / 2, n / 4
    e, cpu, rss, _ = refine(f'{n}x{n}', f'sphere:{c},{c},{r}', ['--smooth', 'none'])
    row(f'2D ball r={n // 4} in {n}²', e, cpu, rss, 'quads')

# The default smoothing of the 32^3 ball against its refinement alone.
e, cpu_none, _, _ = refine('32x32x32', 'sphere:16,16,16,8', ['--smooth', 'none'])
e, cpu_opt, rss, _ = refine('32x32x32', 'sphere:16,16,16,8')
row('ball r=8 in 32³, default smoothing', e, cpu_opt, rss, f'smoothing {(cpu_opt - cpu_none) / cpu_none:.1f}× the refinement')
# The default refine (smoothing on) of the fixed 8^3 box: on a window, so the grid's size barely shows.
smooth_box_cpu = {}
for n in ([32] if quick else [32, 128]):
    lo, hi = n // 2 - 4, n // 2 + 4
    e, cpu, rss, _ = refine(f'{n}x{n}x{n}', f'box:{lo}:{hi},{lo}:{hi},{lo}:{hi}', [])
    smooth_box_cpu[n] = cpu
    row(f'8³ box in {n}³, default smoothing', e, cpu, rss,
        f'{cpu / smooth_box_cpu[32]:.1f}× the 32³ case' if n != 32 else '')
# The same on every core (--threads 0): wall seconds against one thread's, and the two outputs compared byte for byte.
cores = os.cpu_count() or 1
outs = [os.path.join(work, f'threads{t}.vtu') for t in (1, 0)]
walls = []
for t, out in zip((1, 0), outs):
    e, cpu_t, _, wall = refine('32x32x32', 'sphere:16,16,16,8', ['-o', out, '--binary'], threads=t)
    walls.append((wall, cpu_t))
same = open(outs[0], 'rb').read() == open(outs[1], 'rb').read()
threads_line = (f'Threads: the default smoothing of the 32³ ball with --threads 1 took {walls[0][0]:.2f} s wall '
                f'({walls[0][1]:.2f} CPU-s), on all {cores} cores {walls[1][0]:.2f} s wall ({walls[1][1]:.2f} CPU-s): '
                f'{walls[0][0] / walls[1][0]:.2f}× faster; the two outputs are '
                + ('identical, byte for byte.' if same else 'DIFFERENT (claim C7 fails).'))

# pillowref check of a refined mesh (binary .vtu).
vtu = os.path.join(work, 'ball.vtu')
n = 32 if quick else 64
subprocess.run([pr, 'refine', '--grid', f'{n}x{n}x{n}', '--select', f'sphere:{n/2},{n/2},{n/2},{n/4}', '--smooth', 'none',
                '-q', '--binary', '-o', vtu], check=True)
mb = os.path.getsize(vtu) / 1e6
cpu, rss, _ = timed([pr, 'check', vtu, '--grid', f'{n}x{n}x{n}', '--select', f'sphere:{n/2},{n/2},{n/2},{n/4}'])
elements = e if quick else [r for r in rows if r[0] == f'ball r={n // 4} in {n}³'][0][1]
row(f'check of the ball r={n // 4} in {n}³ (binary .vtu, {mb:.1f} MB)', elements, cpu, rss, 'check')


def gbench(program, args):
    out = os.path.join(work, 'g.json')
    subprocess.run([os.path.join(build, 'bench', program), '--benchmark_out=' + out, '--benchmark_out_format=json'] + args,
                   check=True, capture_output=True)
    runs = json.load(open(out))['benchmarks']
    for b in runs:
        if b.get('error_occurred'):
            sys.exit(f'bench: {program} {b["name"]}: {b.get("error_message", "failed")}')
    return {b['name']: b for b in runs}


phases = gbench('refine_benchmark', ['--benchmark_filter=phases_ball3|random_regions'] + (['--smoke'] if quick else []))
ph = next(v for k, v in phases.items() if k.startswith('phases_ball3'))
rr = next(v for k, v in phases.items() if k.startswith('random_regions'))
writers = gbench('check_benchmark', ['--benchmark_filter=BM_write'] + (['--smoke'] if quick else []))

print('| case | output elements | CPU s | elements per CPU-s | peak MB | bytes per element | note |')
print('|---|---:|---:|---:|---:|---:|---|')
for case, e, cpu, rate, mbytes, bpe, note in rows:
    print(f'| {case} | {num(e)} | {cpu:.2f} | {num(rate)} | {mbytes:.0f} | {bpe:.0f} | {note} |')
print()
print(f'Phases of `refine --smooth none` on {ph["name"].split("/")[1]}³ (ball r = n/4, {num(ph["elements"])} hexes, '
      f'{ph["total_cpu_s"]:.2f} CPU-s): kernel passes {ph["kernel_pct"]:.0f} %, claims C1-C6 {ph["claims_pct"]:.0f} %, '
      f'external check {ph["external_pct"]:.0f} %, summary {ph["summary_pct"]:.0f} %, binary .vtu {ph["write_pct"]:.0f} % '
      f'(the claims and the external check together {ph["claims_pct"] + ph["external_pct"]:.0f} %).')
print(threads_line)
print(f'Random 3D regions on grids up to {rr["name"].split("/")[1]}³, every claim and the external check: '
      f'{rr["regions_per_cpu_s"]:.0f} regions per CPU-second.')
for k, v in sorted(writers.items()):
    seconds = v['cpu_time'] / {'ns': 1e9, 'us': 1e6, 'ms': 1e3, 's': 1}[v['time_unit']]
    print(f'Writer {k.split("/")[1]}: {v["MB"]:.1f} MB in {seconds * 1e3:.0f} ms '
          f'({v["MB"] / seconds:.0f} MB/s, {num(v["elements/s"])} hexes/s).')
