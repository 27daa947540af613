"""A functional map built in Python from a point map, C = Φ_Bᵀ M_B Π Φ_A (pyFM's FM_12 orientation, A -> B),
gives the same homology map as the point map itself."""
import numpy as np
import pytest
import scipy.sparse as sp
from scipy.sparse.linalg import eigsh
from scipy.spatial import cKDTree

import homap
from conftest import assert_same_result, cli_infer, read_vtpm_arrays
from test_stages import cotan_operators

K = 150  # a Dehn twist in a narrow band needs high frequencies: K = 60 or 100 loses the twist


def eigenbasis(V, F, k):
    L, mass = cotan_operators(V, F)
    evals, phi = eigsh(L, k=k, M=sp.diags(mass), sigma=-1e-6, which="LM")
    order = np.argsort(evals)
    return phi[:, order], mass


@pytest.fixture(scope="module")
def spectral(example):
    VA, FA, VB, FB = example["VA"], example["FA"], example["VB"], example["FB"]
    phi_a, mass_a = eigenbasis(VA, FA, K)
    phi_b, mass_b = eigenbasis(VB, FB, K)
    face_b, bary = read_vtpm_arrays(example["vtpm"], FB)
    images = np.einsum("ij,ijk->ik", bary, VB[FB[face_b]])
    # Π (n_B, n_A) pulls functions on A back along the inverse point map: p2p_21 in pyFM's terms.
    _, p2p_ba = cKDTree(images).query(VB)
    Pi = sp.csr_matrix((np.ones(len(VB)), (np.arange(len(VB)), p2p_ba)), shape=(len(VB), len(VA)))
    C = phi_b.T @ (mass_b[:, None] * (Pi @ phi_a))
    return {"C": C, "phi_a": phi_a, "phi_b": phi_b, "p2p_ba": p2p_ba}


def test_fmap_from_point_map_gives_the_point_maps_homology_map(example, spectral):
    s = spectral
    assert s["C"].shape == (K, K)
    r = homap.infer(example["VA"], example["FA"], example["VB"], example["FB"], fmap=(s["C"], s["phi_a"], s["phi_b"]))
    assert r.map["kind"] == "fmap"
    assert r.status == "optimal"
    assert r.homology_map.tolist() == example["cli"]["homology_map"]


def test_fmap_rectangular(example, spectral):
    """k_B != k_A: C is (k_B, k_A)."""
    s = spectral
    kb, ka = K - 10, K
    r = homap.infer(example["VA"], example["FA"], example["VB"], example["FB"],
                    fmap=(s["C"][:kb, :ka], s["phi_a"][:, :ka], s["phi_b"][:, :kb]))
    assert r.homology_map.tolist() == example["cli"]["homology_map"]


def test_fmap_files_match_cli(example, spectral, tmp_path):
    s = spectral
    paths = [tmp_path / n for n in ("C.npy", "phiA.npy", "phiB.npy")]
    for p, x in zip(paths, (s["C"], s["phi_a"], s["phi_b"])):
        np.save(p, x)
    cli = cli_infer(tmp_path, "fmap", example["A"], example["B"], "--fmap", paths[0], "--fmap-bases", *paths[1:])
    args = (example["VA"], example["FA"], example["VB"], example["FB"])
    assert_same_result(homap.infer(*args, fmap=tuple(paths)), cli)
    assert_same_result(homap.infer(*args, fmap=(s["C"], s["phi_a"], s["phi_b"])), cli)


def test_fmap_transposed_matches_cli_flag(example, spectral, tmp_path):
    """A C file written k_A x k_B (the transpose) with --fmap-transposed / fmap_transposed=True."""
    s = spectral
    paths = [tmp_path / n for n in ("Ct.npy", "phiA.npy", "phiB.npy")]
    for p, x in zip(paths, (s["C"].T, s["phi_a"], s["phi_b"])):
        np.save(p, x)
    cli = cli_infer(tmp_path, "fmap_t", example["A"], example["B"], "--fmap", paths[0], "--fmap-bases", *paths[1:],
                    "--fmap-transposed")
    args = (example["VA"], example["FA"], example["VB"], example["FB"])
    assert_same_result(homap.infer(*args, fmap=tuple(paths), fmap_transposed=True), cli)
    r = homap.infer(*args, fmap=(s["C"].T, s["phi_a"], s["phi_b"]), fmap_transposed=True)
    assert_same_result(r, cli)
    assert r.homology_map.tolist() == example["cli"]["homology_map"]


def test_fmap_with_homap_eigenbases_matches_cli_fmap_eigen(example, spectral, tmp_path):
    """(C, "eigen", "eigen"): both bases are homap's Laplacian eigenbases, as `--fmap-eigen K`."""
    VA, FA, VB, FB = example["VA"], example["FA"], example["VB"], example["FB"]
    _, phi_a = homap.laplacian_eigenbasis(VA, FA, K)
    _, phi_b = homap.laplacian_eigenbasis(VB, FB, K)
    Pi = sp.csr_matrix((np.ones(len(VB)), (np.arange(len(VB)), spectral["p2p_ba"])), shape=(len(VB), len(VA)))
    C = phi_b.T @ (homap.lumped_mass(VB, FB)[:, None] * (Pi @ phi_a))
    path = tmp_path / "C.txt"
    np.savetxt(path, C, fmt="%.17g")
    cli = cli_infer(tmp_path, "eigen", example["A"], example["B"], "--fmap", path, "--fmap-eigen", K)
    r = homap.infer(VA, FA, VB, FB, fmap=(path, "eigen", "eigen"))
    assert_same_result(r, cli)
    assert_same_result(homap.infer(VA, FA, VB, FB, fmap=(C, "eigen", "eigen")), cli)
    assert r.homology_map.tolist() == example["cli"]["homology_map"]


def test_fmap_without_bases_refuses(example):
    """C alone would be read in homap's eigenbasis, whose signs are not the user's: refused, not guessed."""
    VA, FA, VB, FB = example["VA"], example["FA"], example["VB"], example["FB"]
    C = np.eye(K)
    for fmap in (C, (C, None, None), (C, "eigen", None)):
        with pytest.raises(ValueError, match="fmap"):
            homap.infer(VA, FA, VB, FB, fmap=fmap)
