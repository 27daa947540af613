"""How much information noisy samples still carry about each column of the answer, on every dense reference pair
(docs/robustness.md, "The limit"): an upper bound on what any transport can recover, to compare with
bench_robustness's breaking points.

For A's cohomology class j (periodic potential z_j on A) and a class m on B (potential z_m = Π_k z_{B,k}^{m_k}), each
sample (x, y) gives s = z_j(x) · conj(z_m(y)); the coherence K(m) = |mean s| is near its noise-free value for the
true image class m̄_j and near 0 for a class that winds differently. A column is *resolved* by the samples while
K(m̄_j) exceeds every neighbouring class's K(m̄_j ± e_k) and the no-information class 0 by more than 3/√N (N
samples: the spread of |mean s| of unrelated phases). Beyond the noise at which a column stops being resolved, the
samples cannot tell its class from a neighbour's, whatever the transport does; the answer there is the
constraint's completion, right only when the truth is the simplest compatible class.

--reference harmonic (default) compares with B's harmonic potentials z_m, which only fits a map close to isometric:
the image of a far-from-isometric map (pretzel -> three hole) winds with an exact part, so even clean samples
resolve few columns. --reference transported compares instead with the clean dense map's own transported field
ẑ_j (the least-squares fit of all correspondences at the smoothness the clean inference chose, normalized), and
its rivals with ẑ_j · z_{B,k}^{±1}: a matched filter that also knows the map's exact part (no "class 0" rival
then, it has no such field). It also prints K(true), the mean coherence of the samples with ẑ_j.

Usage: PYTHONPATH=build/python /usr/bin/python3 bench/noise_coherence.py [--seeds 3] [--pairs SUBSTR,...]
       [--data ../shared/data/reference] [--reference harmonic|transported]
"""
import argparse
import pathlib

import numpy as np
import scipy.sparse as sp
import scipy.sparse.csgraph as csgraph
import scipy.sparse.linalg as spla
from scipy.spatial import cKDTree

import homap

PAIRS = [
    ("double torus id", "double_torus_round_iso.obj", "double_torus_blocky.obj", "double_torus_round_iso_on_blocky_id.vtpm"),
    ("double torus handle twist", "double_torus_round_iso.obj", "double_torus_blocky.obj",
     "double_torus_round_iso_on_blocky_handle_twist.vtpm"),
    ("double torus half twist", "double_torus_round_iso.obj", "double_torus_blocky.obj",
     "double_torus_round_iso_on_blocky_half_twist.vtpm"),
    ("double torus full twist", "double_torus_round_iso.obj", "double_torus_blocky.obj",
     "double_torus_round_iso_on_blocky_full_twist.vtpm"),
    ("bob -> donut", "bob_tri.obj", "donut.obj", "bob_tri_on_donut.vtpm"),
    ("pretzel -> three hole", "pretzel.obj", "three_hole_smooth.obj", "pretzel_on_three_hole_smooth.vtpm"),
    ("komainu projection", "komainu_a_25k.obj", "komainu_b_31k.obj", None),
]
LEVELS = [0.0, 0.04, 0.08, 0.12, 0.16, 0.20, 0.24, 0.32, 0.40, 0.48]


def potentials(V, F, loops):
    """exp(2πiφ) per vertex of the harmonic forms dual to `loops`, φ integrated along a spanning tree."""
    forms, E = homap.harmonic_basis(V, F, loops)
    n = len(V)
    g = sp.coo_matrix((np.arange(1, len(E) + 1), (E[:, 0], E[:, 1])), shape=(n, n)).tocsr()
    order, parent = csgraph.breadth_first_order(g + g.T, 0, directed=False, return_predecessors=True)
    phi = np.zeros((n, forms.shape[1]))
    for v in order[1:]:
        p = parent[v]
        phi[v] = phi[p] + (forms[g[p, v] - 1] if p < v else -forms[g[v, p] - 1])
    return np.exp(2j * np.pi * phi)


def at(F, Z, face, bary):
    return np.einsum("ij,ijk->ik", bary, Z[F[face]])


def vertex_points(V, F, vertices):
    """Each given vertex as a surface point (face, barycentric coordinates) at a corner of one of its faces."""
    corner = np.full(len(V), -1)
    for c in range(3):
        corner[F[:, c]] = np.arange(len(F)) * 3 + c
    face, c = corner[vertices] // 3, corner[vertices] % 3
    bary = np.zeros((len(vertices), 3))
    bary[np.arange(len(vertices)), c] = 1.0
    return face, bary


def nearest_vertex_samples(VA, FA, VB, FB):
    """Komainu has no dense map: every vertex of A with B's closest vertex, like the projection's first guess."""
    _, nearest = cKDTree(VB).query(VA)
    return (*vertex_points(VA, FA, np.arange(len(VA))), *vertex_points(VB, FB, nearest))


def transported_field(VA, FA, VB, FB, za, samples, smoothness):
    """The clean map's transported fields on B (docs/transport.md): argmin Σ_i |z(p_b,i) − z_A(p_a,i)|² +
    w zᴴ L M̃⁻¹ L z with M̃ the lumped mass scaled to mean 1, normalized to unit modulus."""
    fa, ba, fb, bb = samples
    n = len(VB)
    P = sp.csr_matrix((bb.ravel(), (np.repeat(np.arange(len(fb)), 3), FB[fb].ravel())), shape=(len(fb), n))
    L = sp.csc_matrix(homap.cotan_laplacian(VB, FB))
    m = homap.lumped_mass(VB, FB)
    K = (P.T @ P + smoothness * (L @ sp.diags(m.mean() / m) @ L)).tocsc()
    lu = spla.splu(K)
    rhs = P.T @ at(FA, za, fa, ba)
    z = lu.solve(np.ascontiguousarray(rhs.real)) + 1j * lu.solve(np.ascontiguousarray(rhs.imag))
    return z / np.maximum(np.abs(z), 1e-300)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--pairs", default="")
    ap.add_argument("--data", default=str(pathlib.Path(__file__).resolve().parents[2] / "shared/data/reference"))
    ap.add_argument("--reference", choices=("harmonic", "transported"), default="harmonic")
    args = ap.parse_args()
    d = pathlib.Path(args.data)
    if not d.exists():
        print(f"skipped: no reference data at {d}")
        return
    wanted = [s for s in args.pairs.split(",") if s]
    rivals = "neighbour or 0" if args.reference == "harmonic" else "neighbour"
    print(f"pair, noise: per column j, K(true) − max K({rivals}), in units of 3/√N (< 1: not resolved);"
          " then the resolved column count")
    for name, fa_name, fb_name, vtpm in PAIRS:
        if wanted and not any(w in name for w in wanted):
            continue
        VA, FA = homap.read_mesh(d / fa_name)
        VB, FB = homap.read_mesh(d / fb_name)
        if vtpm is None:
            source = dict(samples=nearest_vertex_samples(VA, FA, VB, FB))
            result = homap.infer(VA, FA, VB, FB, project=True)
        else:
            source = dict(vtpm=d / vtpm)
            result = homap.infer(VA, FA, VB, FB, **source)
        truth = result.cohomology_map
        za, zb = potentials(VA, FA, result.basis_a), potentials(VB, FB, result.basis_b)
        n = truth.shape[0]
        if args.reference == "transported":
            # Every correspondence of the dense map (the vertices of A; komainu: the nearest-vertex samples).
            clean = source["samples"] if vtpm is None else homap.degrade(
                VA, FA, VB, FB, n=len(VA), **source)
            zt = transported_field(VA, FA, VB, FB, za, clean, result.map["smoothness"])
        for noise in LEVELS:
            margins = np.zeros((args.seeds, n))
            coherence_true = np.zeros((args.seeds, n))
            for seed in range(args.seeds):
                fa, ba, fb, bb = homap.degrade(VA, FA, VB, FB, noise=noise, seed=seed, **source)
                sa, sb = at(FA, za, fa, ba), at(FB, zb, fb, bb)
                sa, sb = sa / np.abs(sa), sb / np.abs(sb)
                floor = 3 / np.sqrt(len(fa))
                if args.reference == "transported":
                    st = at(FB, zt, fb, bb)
                    st /= np.maximum(np.abs(st), 1e-300)
                    for j in range(n):
                        base = sa[:, j] * np.conj(st[:, j])
                        true = abs(np.mean(base))
                        rivals = [abs(np.mean(base * sb[:, k] ** -s)) for k in range(n) for s in (1, -1)]
                        margins[seed, j] = (true - max(rivals)) / floor
                        coherence_true[seed, j] = true
                    continue
                for j in range(n):
                    def coherence(m):
                        return abs(np.mean(sa[:, j] * np.conj(np.prod(sb ** m[None, :], axis=1))))
                    true = coherence(truth[:, j])
                    rivals = [coherence(np.zeros(n, dtype=int))]
                    for k in range(n):
                        for s in (1, -1):
                            m = truth[:, j].copy()
                            m[k] += s
                            rivals.append(coherence(m))
                    margins[seed, j] = (true - max(rivals)) / floor
            worst = margins.min(axis=0)
            extra = ""
            if args.reference == "transported":
                extra = "   K(true) " + " ".join(f"{x:4.2f}" for x in coherence_true.mean(axis=0))
            print(f"{name:26s} {noise:4.2f}  " + " ".join(f"{x:6.1f}" for x in worst) +
                  f"   resolved {int((worst >= 1).sum())}/{n}" + extra, flush=True)


if __name__ == "__main__":
    main()
