"""The file formats through Python (docs/result-format.md): homap.solve returns exactly the fields `homap solve`
writes, Result reads through the C++ reader (versioned, errors naming file and key), and infer writes reports."""
import json

import numpy as np
import pytest

import homap
from conftest import run_cli


def mesh_args(ex):
    return ex["VA"], ex["FA"], ex["VB"], ex["FB"]


def test_solve_fields_equal_the_cli(tmp_path):
    inst = homap.benchmark_instance(2, 0.5, 1)  # has a runner-up
    doc = {"gram": inst["G"].tolist(), "target": inst["C"].tolist(), "omega_a": inst["omega_a"].tolist(),
           "omega_b": inst["omega_b"].tolist()}
    (tmp_path / "i.json").write_text(json.dumps(doc))
    p = run_cli("solve", tmp_path / "i.json", "-o", tmp_path / "out.json", "--threads", 1)
    assert p.returncode == 0, p.stderr
    cli = json.loads((tmp_path / "out.json").read_text())
    py = homap.solve(inst["G"], inst["C"], inst["omega_a"], inst["omega_b"], threads=1)
    assert set(py) == set(cli)
    assert py["format"] == "homap-solve" and py["version"] == 1
    assert py["runner_up"] is not None and set(py["runner_up"]) == set(cli["runner_up"])
    for key in cli:
        if key == "seconds":
            continue
        value = py[key]
        if key == "runner_up":
            value = {k: v.tolist() if isinstance(v, np.ndarray) else v for k, v in value.items()}
        elif isinstance(value, np.ndarray):
            assert value.dtype == np.int64
            value = value.tolist()
        assert value == cli[key], key


def test_result_is_versioned_and_read_by_the_cpp_reader(example, tmp_path):
    r = homap.infer(*mesh_args(example), vtpm=example["vtpm"])
    assert r.format == "homap-result" and r.version == 1
    doc = r.to_dict()
    doc["version"] = 2
    with pytest.raises(ValueError, match="r2.json: key 'version': version 2 of homap-result is newer"):
        homap.Result.from_json(json.dumps(doc), "r2.json")
    doc["version"] = 1
    doc["runner_up"]["homology_map"] = [[1]]
    with pytest.raises(ValueError, match=r"r.json: key 'runner_up'.homology_map: expected a 4 x 4 matrix"):
        homap.Result.from_json(json.dumps(doc), "r.json")
    path = tmp_path / "solve.json"
    path.write_text(json.dumps({"format": "homap-solve", "version": 1}))
    with pytest.raises(ValueError, match="solve.json: key 'format': expected \"homap-result\""):
        homap.Result.load(path)


def test_infer_writes_the_report(example, tmp_path):
    report = tmp_path / "report.html"
    r = homap.infer(*mesh_args(example), vtpm=example["vtpm"], report=report)
    html = report.read_text()
    assert html.startswith("<!DOCTYPE html>") and 'id="homap-meta"' in html
    meta = html.split('id="homap-meta">', 1)[1].split("</script>", 1)[0].replace("<\\/", "</")
    meta = json.loads(meta)
    assert meta["result"]["homology_map"] == r.homology_map.tolist()
    assert meta["a"]["potential_count"] == 4 and meta["b"]["potential_count"] == 4
    assert len(meta["image_cycles_b"]) == 4 and meta["a"]["samples"] is not None


def test_infer_report_path_is_checked_before_the_work(example, tmp_path):
    with pytest.raises(ValueError, match="does not exist"):
        homap.infer(*mesh_args(example), vtpm=example["vtpm"], report=tmp_path / "no" / "report.html")
    with pytest.raises(ValueError, match="report: expected a file path"):
        homap.infer(*mesh_args(example), vtpm=example["vtpm"], report=3)
    with pytest.raises(ValueError, match="twist.vtpm"):  # would overwrite an input
        homap.infer(*mesh_args(example), vtpm=example["vtpm"], report=example["vtpm"])


def test_no_leaked_module_names():
    for name in ("np", "os", "time"):
        assert not hasattr(homap, name), name
