"""The result of homap.infer: the fields of result.json (docs/result-format.md) as numpy arrays. The C++
reader (include/homap/result_format.h) validates them; here they are only converted."""

import json

import numpy as np

from . import _homap
from . import _validate

_INT_MATRICES = ("homology_map", "cohomology_map", "intersection_form_a", "intersection_form_b")
_REAL_MATRICES = ("unconstrained_cohomology_map", "period_matrix")


def _int_matrix(rows):
    return np.array(rows, dtype=np.int64).reshape(len(rows), len(rows[0]) if len(rows) else 0)


def _real_matrix(rows):
    return np.array(rows, dtype=np.float64).reshape(len(rows), len(rows[0]) if len(rows) else 0)


class Result:
    """Homology map A -> B and everything `homap infer` writes to result.json.

    With n = 2g:

    - ``format``, ``version``: "homap-result", 1 (absent in results written before the schema was versioned)
    - ``genus``: g
    - ``homology_map``: (n, n) int64 M, coordinates on A's basis -> coordinates on B's basis; Mᵀ Ω_B M = Ω_A
      for an orientation-preserving map, −Ω_A for a reversing one
    - ``orientation``: "preserving" or "reversing"; ``orientation_evidence``: dict with "mode" ("auto" or the
      forced one), "decided", "margin" (lattice units to the other orientation's best answer), "other_objective",
      "other_lower_bound", "other_proven", "form_sign", "other_cohomology_map" ((n, n) int64) (docs/orientation.md)
    - ``cohomology_map``: (n, n) int64 M̄ = M⁻ᵀ
    - ``intersection_form_a``, ``intersection_form_b``: (n, n) int64 Ω_A, Ω_B
    - ``basis_a``, ``basis_b``: lists of n int64 arrays, closed vertex sequences (first vertex not repeated)
    - ``unconstrained_cohomology_map``: (n, n) float64 real least-squares solution C
    - ``period_matrix``: (n, n) float64, Eq. (16) before rounding
    - ``objective``, ``lower_bound``, ``residual_constant``, ``runner_up_lower_bound``: floats
    - ``status``: "optimal" or "time_limit"
    - ``uninformative_columns``: list of int, columns of C that round to 0 (the map does not see class j)
    - ``runner_up``: None or dict {"cohomology_map", "homology_map": (n, n) int64, "objective": float,
      "differing_columns": list of int}
    - ``confidence``: dict: "support" ("determined", "completed" or "ambiguous", the weakest column's), "columns"
      (per column: "agreement" of the resampled inferences, "fit" of the transported class, "support"),
      "warnings" (plain-language reasons), "resamples", "target_spread", "evidence", "margin"
      (docs/confidence.md); ``determined`` is True when every column is determined
    - ``settings``, ``solver`` (with "gram" as an (n, n) array), ``map``, ``harmonic_residuals``, ``timings``:
      dicts

    ``to_dict()`` returns the plain JSON object (identical to the CLI's result.json apart from timings).
    """

    def __init__(self, data):
        self._data = data
        for key, value in data.items():
            if key in _INT_MATRICES:
                value = _int_matrix(value)
            elif key in _REAL_MATRICES:
                value = _real_matrix(value)
            elif key in ("basis_a", "basis_b"):
                value = [np.array(loop, dtype=np.int64) for loop in value]
            elif key == "runner_up" and value is not None:
                value = dict(value, cohomology_map=_int_matrix(value["cohomology_map"]))
                if "homology_map" in value:
                    value["homology_map"] = _int_matrix(value["homology_map"])
            elif key == "orientation_evidence" and isinstance(value, dict):
                value = dict(value)
                if value.get("other_cohomology_map") is not None:
                    value["other_cohomology_map"] = _int_matrix(value["other_cohomology_map"])
            elif key == "solver" and "gram" in value:
                value = dict(value, gram=_real_matrix(value["gram"]))
            elif isinstance(value, dict):
                value = dict(value)
            setattr(self, key, value)

    @property
    def determined(self):
        """True when the map determines every column of the answer (confidence "support" is "determined")."""
        return getattr(self, "confidence", {}).get("support") == "determined"

    @classmethod
    def from_json(cls, text, source="result"):
        """A Result from result.json text (e.g. written by `homap infer`). Raises ValueError (naming ``source``
        and the key) unless the text is a result of a version this homap reads (docs/result-format.md)."""
        if not isinstance(text, (str, bytes)):
            raise ValueError(f"{source}: expected JSON text, got {type(text).__name__}")
        return cls(_homap.parse_result(text, str(source)))

    @classmethod
    def load(cls, path):
        """A Result from a result.json file; ValueError if it is missing, unreadable or not a result."""
        path = _validate.existing_file(path, "path")
        try:
            with open(path, encoding="utf-8-sig") as f:
                text = f.read()
        except (OSError, UnicodeDecodeError) as e:
            raise ValueError(f"{path}: cannot read ({e})") from None
        return cls.from_json(text, path)

    def to_dict(self):
        """The result as plain JSON data (lists, numbers, strings), keys as in result.json."""
        return json.loads(json.dumps(self._data))

    def to_json(self, indent=1):
        return json.dumps(self._data, indent=indent) + "\n"

    def __repr__(self):
        rows = "\n".join("  " + " ".join(f"{x:3d}" for x in row) for row in self.homology_map)
        return f"<homap.Result genus {self.genus}, status {self.status}, homology map\n{rows}>"
