"""The wear-evolution report's measures (wheelrailwear.evolution_report) on a made-up campaign
directory holding the unworn LMA at three distances: the milestones are the steps that end on a
multiple of 25 000 km; the conicity conditioning reads the profile's 3 mm conicity as
profile_metrics does and reports the largest change under its ±5 µm bumps, which is that of one of
the bumps computed on its own; the tread shape difference ignores a uniform depth and measures a
shape change by its RMS."""

import csv

import numpy as np
import pytest

from wheelrailwear import evolution_report as er
from wheelrailwear import profile_metrics as pm


def _campaign(tmp_path, kms=(0.0, 12_345.0, 25_000.0)):
    pts = np.column_stack(pm.read_profile("LMA"))
    (tmp_path / "profiles").mkdir()
    for name in ("summary.csv", "summary_right.csv"):
        with (tmp_path / name).open("w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["distance_km", "max_depth_mm", "conicity_3mm"])
            for km in kms:
                w.writerow([km, 0.0, 0.0])
    for k, km in enumerate(kms):
        for side in ("left", "right"):
            er.write_profile(tmp_path / "profiles" / f"{k:03d}_{km:.0f}km_{side}.csv", pts)
    return er.Run(tmp_path), pts


def test_milestones_and_conditioning(tmp_path):
    run, pts = _campaign(tmp_path)
    assert run.config is None                             # no config.json: not a convergence run
    assert er.milestones(run) == [0, 2]
    cond = er.conicity_conditioning(run, tmp_path)
    assert [c["km"] for c in cond] == [0.0, 25_000.0]
    g = pm.equivalent_conicity("LMA", "CHN60", 3.0)
    assert cond[0]["conicity_3mm"] == pytest.approx(g, abs=1e-5)   # the polyline reads back
    assert len(cond[0]["curve"]) == len(er.AMPLITUDES)
    assert cond[0]["curve"][list(er.AMPLITUDES).index(3.0)] == pytest.approx(cond[0]["conicity_3mm"])
    # the worst bump, applied on its own, gives the reported change
    yc, sign = cond[0]["at"]
    bumped = pts.copy()
    bumped[:, 1] += sign * er.BUMP_EPS * np.exp(-0.5 * ((pts[:, 0] - yc) / er.BUMP_WIDTH) ** 2)
    f = tmp_path / "bumped.txt"
    er.write_profile(f, bumped)
    change = (pm.equivalent_conicity(str(f), "CHN60", 3.0) - cond[0]["conicity_3mm"]) / cond[0]["conicity_3mm"]
    assert change == pytest.approx(cond[0]["worst"], rel=1e-9)
    assert 0.0 < abs(cond[0]["worst"]) < 1.0


def test_shape_difference(tmp_path):
    pts = np.column_stack(pm.read_profile("LMA"))
    lowered = pts.copy()
    lowered[:, 1] -= 0.3                                  # a uniform depth is not a shape change
    assert er.shape_difference(pts, lowered) == pytest.approx(0.0, abs=1e-9)
    y = np.arange(er.SHAPE_RANGE[0], er.SHAPE_RANGE[1] + 1e-9, 0.25)
    tilted = pts.copy()
    tilted[:, 1] += 1e-3 * pts[:, 0]                      # 1 µm per mm: RMS of a line over the range
    assert er.shape_difference(pts, tilted) == pytest.approx(1e-3 * np.std(y), rel=1e-6)


def test_refinements_pair_the_runs_that_halve_the_step_or_double_the_distance(tmp_path):
    import json

    def run(name, depth, distance):
        d = tmp_path / name
        _campaign(d.mkdir() or d, kms=(0.0, 25_000.0))
        cases = [{"name": "straight-1", "distance": distance, "weight": 1.0}]
        (d / "config.json").write_text(json.dumps({"step_depth_mm": depth, "step_km": None, "cases": cases}))
        return er.Run(d)

    a, b, c, far = run("a", 0.1, 600.0), run("b", 0.05, 600.0), run("c", 0.025, 600.0), run("d", 0.05, 1200.0)
    pairs = [(u.name, v.name, what.split()[0]) for u, v, what in er.refinements([c, far, a, b])]
    # not (a, d): d changes the step and the distance; (b, d) doubles the distance only
    assert sorted(pairs) == [("a", "b", "Halving"), ("b", "c", "Halving"), ("b", "d", "Doubling")]
    assert er.variant_label(b, c) == "update step 0.025 mm"
    assert er.variant_label(a, far) == "update step 0.05 mm, 1200 m per case"
    assert er.setup_label(a) == "0.1 mm, 600 m per case"   # the figure's base label, from its config
