#!/usr/bin/env python3
"""Wall time of `homap layout` (docs/layout.md) on reference pairs. Plain script (standard library only):

    /usr/bin/python3 bench/layout.py [--homap build/homap] [--data ../shared/data/reference] [--runs N]

Per case: M is inferred first (not timed); the layout has three nodes on basis loop k of A joined by its arcs
(given paths) and a node at the vertex farthest from the loop joined to two of them by computed paths (4 nodes,
5 edges, 2 cycles; k: the first simple basis loop whose image the handle twist changes, the same layout for the identity map,
the first simple basis loop for komainu). Then
`homap layout ... --vtpm MAP` (or without a map) is timed, median of N runs; the library's own time and the
vertices the refinement added are read from layout.json. Prints one Markdown table row per case.
"""
import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time


def vertices(obj):
    out = []
    with open(obj) as f:
        for line in f:
            if line.startswith("v "):
                out.append(tuple(float(x) for x in line.split()[1:4]))
    return out


def layout_text(result, positions, k):
    loop = result["basis_a"][k]
    n = len(loop)
    cut = [0, n // 3, 2 * n // 3, n]
    on = [positions[v] for v in loop]
    far = max(range(len(positions)), key=lambda v: min(math.dist(positions[v], p) for p in on[:: max(1, n // 40)]))
    lines = [f"node {loop[c]}" for c in cut[:3]] + [f"node {far}"]
    closed = loop + [loop[0]]
    for i in range(3):
        lines.append(f"edge {i} {(i + 1) % 3} " + " ".join(map(str, closed[cut[i]:cut[i + 1] + 1])))
    lines += ["edge 3 0", "edge 1 3"]
    return "\n".join(lines) + "\n"


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--homap", default="build/homap")
    p.add_argument("--data", default="../shared/data/reference")
    p.add_argument("--runs", type=int, default=3)
    args = p.parse_args()
    d = args.data
    dt = ("double_torus_round_iso.obj", "double_torus_blocky.obj")
    cases = [(f"double torus {m}", *dt, f"double_torus_round_iso_on_blocky_{m}.vtpm") for m in ("handle_twist", "id")]
    cases.append(("komainu (projection map)", "komainu_a_25k.obj", "komainu_b_31k.obj", None))
    print("| case | vertices A / B | `homap layout` wall s (median) | library s | vertices added A / B | classes match |")
    print("|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        twist_layout = None
        for name, a, b, vtpm in cases:
            a, b = os.path.join(d, a), os.path.join(d, b)
            result_path = os.path.join(tmp, "result.json")
            map_args = ["--vtpm", os.path.join(d, vtpm)] if vtpm else ["--project"]
            subprocess.run([args.homap, "infer", a, b, *map_args, "-o", result_path, "-q"], check=True,
                           stdout=subprocess.DEVNULL)
            result = json.load(open(result_path))
            m = result["homology_map"]
            simple = [j for j, loop in enumerate(result["basis_a"]) if len(set(loop)) == len(loop)]
            pos = vertices(a)
            if vtpm and "handle_twist" in vtpm:  # a loop whose image the twist changes (against the identity map)
                id_path = os.path.join(tmp, "id.json")
                subprocess.run([args.homap, "infer", a, b, "--vtpm", os.path.join(d, vtpm.replace("handle_twist", "id")),
                                "-o", id_path, "-q"], check=True, stdout=subprocess.DEVNULL)
                m_id = json.load(open(id_path))["homology_map"]
                k = next(j for j in simple if [r[j] for r in m] != [r[j] for r in m_id])
                text = twist_layout = layout_text(result, pos, k)
            elif vtpm and twist_layout:  # the identity map: the twist case's layout, for comparison
                text = twist_layout
            else:
                text = layout_text(result, pos, simple[0])
            with open(os.path.join(tmp, "layout.txt"), "w") as f:
                f.write(text)
            times = []
            for _ in range(args.runs):
                out = os.path.join(tmp, "out")
                t0 = time.perf_counter()
                subprocess.run([args.homap, "layout", result_path, a, b, os.path.join(tmp, "layout.txt"),
                                *(["--vtpm", os.path.join(d, vtpm)] if vtpm else []), "-o", out, "-q"], check=True)
                times.append(time.perf_counter() - t0)
            s = json.load(open(os.path.join(tmp, "out", "layout.json")))
            print(f"| {name} | {len(pos)} / {len(vertices(b))} | {statistics.median(times):.2f} | {s['seconds']:.2f} | "
                  f"{s['vertices_added_a']} / {s['vertices_added_b']} | {s['classes_match']} |")
            sys.stdout.flush()


if __name__ == "__main__":
    main()
