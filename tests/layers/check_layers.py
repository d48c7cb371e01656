#!/usr/bin/env python3
"""The layers of the library, as the includes make them (issue 13).

Every source file of common/<layer>/ (and of the dimension front ends
src2d/, src3d/) may include only files of its own layer or of a layer
below it; the front ends may not include each other. The order, bottom to
top (README "Layers"):

    numerics < kernel < quality < smooth < io < geometry < check < app < src2d, src3d

Exits 1 naming every include that reaches up or sideways; prints the
include counts between layers otherwise.
    check_layers.py REPOSITORY_ROOT
"""
import os
import re
import sys

ORDER = ["numerics", "kernel", "quality", "smooth", "io", "geometry", "check", "app"]
FRONT_ENDS = ["src2d", "src3d"]
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def layer_of(path):
    parts = path.split(os.sep)
    if parts[0] == "common" and len(parts) > 2 and parts[1] in ORDER:
        return parts[1]
    if parts[0] in FRONT_ENDS:
        return parts[0]
    return None


def rank(layer):
    return ORDER.index(layer) if layer in ORDER else len(ORDER)


def main(root):
    os.chdir(root)
    bad, edges = [], {}
    sources = []
    for top in ["common"] + FRONT_ENDS:
        for d, _, names in os.walk(top):
            sources += [os.path.join(d, n) for n in names if n.endswith((".hpp", ".cpp", ".inl"))]
    for f in sorted(sources):
        here = layer_of(f)
        if here is None:
            bad.append(f"{f}: not in a layer folder (common/<layer>/, src2d/, src3d/)")
            continue
        for target in INCLUDE.findall(open(f, encoding="utf-8").read()):
            resolved = os.path.normpath(os.path.join(os.path.dirname(f), target))
            if not os.path.exists(resolved):
                bad.append(f"{f}: includes {target}, which is not a file of the repository (intra-library includes are relative)")
                continue
            there = layer_of(resolved)
            edges[(here, there)] = edges.get((here, there), 0) + 1
            if there is None:
                bad.append(f"{f}: includes {resolved}, outside every layer")
            elif there != here and (rank(there) > rank(here) or (there in FRONT_ENDS and here in FRONT_ENDS)):
                bad.append(f"{f}: includes {resolved}: {here} reaches {'sideways' if rank(there) == rank(here) else 'up'} to {there}")
    for b in bad:
        print("LAYER VIOLATION:", b)
    for (a, b), n in sorted(edges.items(), key=lambda e: (rank(e[0][0]), rank(e[0][1] or ""))):
        if a != b:
            print(f"  {a:9} -> {b:9} {n:3} includes")
    if bad:
        print(f"{len(bad)} includes break the layering")
        return 1
    print(f"every include of {len(sources)} files goes to its own layer or one below")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "."))
