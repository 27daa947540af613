"""Why noise breaks the double torus handle twist first (docs/robustness.md): on the twisted ring, how coherent
the samples' phases are with the true image class and with the untwisted class, as the geodesic noise grows.

For A's cohomology class j with periodic potential z_j on A and a candidate class m on B (periodic potential
Π_k z_{B,k}^{m_k}), each sample (x, y) gives s = z_j(x) · conj(z_m(y)); |mean s| over the samples on the ring is
near its noise-free value for the right class and near 0 for a class that winds differently. When the two
classes' coherences meet, the samples no longer tell the twist from no twist, whatever the transport does.

Usage: PYTHONPATH=build/python /usr/bin/python3 bench/twist_coherence.py [--seeds 3] [--data ../shared/data/reference]
"""
import argparse
import pathlib

import numpy as np

import homap
from noise_coherence import at, potentials


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--data", default=str(pathlib.Path(__file__).resolve().parents[2] / "shared/data/reference"))
    args = ap.parse_args()
    d = pathlib.Path(args.data)
    if not d.exists():
        print(f"skipped: no reference data at {d}")
        return
    VA, FA = homap.read_mesh(d / "double_torus_round_iso.obj")
    VB, FB = homap.read_mesh(d / "double_torus_blocky.obj")
    vtpm = d / "double_torus_round_iso_on_blocky_handle_twist.vtpm"
    result = homap.infer(VA, FA, VB, FB, vtpm=vtpm)
    truth = result.cohomology_map
    za, zb = potentials(VA, FA, result.basis_a), potentials(VB, FB, result.basis_b)
    # The column the twist changes, and the same column without the twist's component.
    untwisted_map = homap.infer(VA, FA, VB, FB, vtpm=d / "double_torus_round_iso_on_blocky_id.vtpm").cohomology_map
    j = int(np.flatnonzero((truth != untwisted_map).any(axis=0))[0])
    classes = {"true (twisted)": truth[:, j], "untwisted": untwisted_map[:, j]}
    print(f"column {j}: true class {truth[:, j].tolist()}, untwisted {untwisted_map[:, j].tolist()}")
    print("noise  " + "  ".join(f"{k:>22}" for k in classes) + "   samples on the ring")
    for noise in [0.0, 0.04, 0.08, 0.12, 0.16, 0.20, 0.24, 0.32]:
        cells = {k: [] for k in classes}
        count = 0
        for seed in range(args.seeds):
            fa, ba, fb, bb = homap.degrade(VA, FA, VB, FB, vtpm=vtpm, noise=noise, seed=seed)
            y = np.einsum("ij,ijk->ik", bb, VB[FB[fb]])
            ring = y[:, 2] < -0.9  # the twisted ring is the lower half of B (z < -0.9)
            count = ring.sum()
            sa = at(FA, za, fa, ba)[ring, j]
            for k, m in classes.items():
                zm = np.prod(at(FB, zb, fb, bb)[ring] ** m[None, :], axis=1)
                cells[k].append(abs(np.mean(sa * np.conj(zm))))
        print(f"{noise:5.2f}  " + "  ".join(f"{np.mean(v):>16.3f} ± {np.std(v):.3f}" for v in cells.values()) +
              f"   {count}")


if __name__ == "__main__":
    main()
