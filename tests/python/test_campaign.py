"""The wear-evolution campaign (wheelrailwear.campaign) on Dask: a small campaign — two update
steps of 25 000 km over two short cases (straight track and an R = 7000 m curve) — gives results
bit-identical on a LocalCluster of 2 worker processes and run serially (the line's rate is summed
in the cases' order, every task is deterministic); it resumes from the checkpoint in its output
folder alone; its outputs have the documented columns and the profiles it writes are wheel
profiles the FMU reads."""

import csv
import json
import shutil
import subprocess
import sys
import textwrap

import numpy as np
import pytest

from wheelrailwear import campaign as cp
from wheelrailwear import cosim

pytestmark = pytest.mark.skipif(not cosim.fmu_available(), reason="needs target/fmu/WheelRailWear.fmu")

SCRIPT = textwrap.dedent('''
    import json, sys
    from wheelrailwear import campaign as cp

    def main():
        workers, base, steps = int(sys.argv[1]), sys.argv[2], sys.argv[3]
        cases = [cp.Case("straight-1", None, 1, 1, 250.0, 0.6),
                 cp.Case("R7000L-1", 7000.0, 1, 2, 250.0, 0.4)]
        cfg = cp.Config(wheel="LMA", total_km=50_000.0, step_km=25_000.0, cases=cases, settle_m=100.0,
                        out=base + "/out", work=base + "/work")
        log = []
        st = cp.run(cfg, workers=workers, resume=True, log=log.append,
                    max_steps=None if steps == "all" else int(steps))
        print(json.dumps({"step": st["step"], "total": st["total"], "rows": st["rows"],
                          "resumed": [m for m in log if m.startswith("resuming")],
                          "wall_s": [s["wall_s"] for s in st["steps"]]}))

    if __name__ == "__main__":   # Dask's worker processes re-import the main module
        main()
''')


def _run(tmp_path, workers, base, steps="all"):
    script = tmp_path / "small_campaign.py"
    script.write_text(SCRIPT)
    r = subprocess.run([sys.executable, str(script), str(workers), str(base), steps],
                       capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stderr[-3000:]
    return json.loads(r.stdout.strip().splitlines()[-1])


def test_a_small_campaign_is_bit_identical_on_dask_and_serially_and_resumes(tmp_path):
    dask = _run(tmp_path, 2, tmp_path / "dask")
    # serially, in two sessions: one step, then resumed from the checkpoint in the output folder
    # alone (the work folder with the current profiles deleted, as in a fresh clone)
    first = _run(tmp_path, 0, tmp_path / "serial", steps="1")
    assert first["step"] == 1
    assert (tmp_path / "serial" / "out" / cp.CHECKPOINT).is_file()
    shutil.rmtree(tmp_path / "serial" / "work")
    serial = _run(tmp_path, 0, tmp_path / "serial")
    assert serial["resumed"] == ["resuming LMA at step 1 (25000 km)"], serial["resumed"]
    assert serial["wall_s"][:1] == first["wall_s"]   # step 1 was not run again
    assert serial["step"] == 2 == dask["step"]
    assert serial["total"] == dask["total"]          # bit for bit (JSON keeps every digit)
    assert serial["rows"] == dask["rows"]
    # the outputs
    with (tmp_path / "dask" / "out" / "summary.csv").open() as f:
        rows = list(csv.reader(f))
    assert tuple(rows[0]) == cp.SUMMARY_COLUMNS and len(rows) == 4   # 0 km and two steps
    depth = [float(r[1]) for r in rows[1:]]
    assert depth[0] == 0.0 and 0.0 < depth[1] < depth[2], depth
    profiles = sorted((tmp_path / "dask" / "out" / "profiles").glob("*.csv"))
    assert len(profiles) == 6   # unworn, two steps; left and right


def test_a_campaign_is_extended_by_a_larger_total_but_not_changed_otherwise():
    a = cp._config_key(cp.Config(total_km=50_000.0, cases=cp.line_cases(300.0)))
    longer = cp._config_key(cp.Config(total_km=250_000.0, cases=cp.line_cases(300.0)))
    other = cp._config_key(cp.Config(total_km=50_000.0, step_km=10_000.0, cases=cp.line_cases(300.0)))
    assert cp._same_campaign(a, longer)
    assert not cp._same_campaign(a, other)
    # another clone's FMU is the same campaign (older checkpoints hold the FMU's path)
    assert "fmu" not in a
    assert cp._same_campaign({**a, "fmu": "/elsewhere/WheelRailWear.fmu"}, longer)


def test_relative_output_folders_become_absolute_for_the_fmu():
    c = cp.Config(out="rel/out", work="rel/work").resolved()
    assert c.out.startswith("/") and c.work.startswith("/")


def test_a_derailed_case_is_recorded_with_the_wear_it_accrued(tmp_path):
    """A case whose flange climbs its rail is a result of the profile, not an error of the run: an
    R = 600 m curve without cant at 300 km/h (11.6 m/s² uncompensated) derails the new LMA within
    tens of metres. The compiled host restores the state before the refused step; the case returns
    its wear up to there, the step weights it by the distance it rolled and records the
    derailment, and the campaign goes on."""
    cases = [cp.Case("straight-1", None, 1, 1, 150.0, 0.5),
             cp.Case("R600L-1", 600.0, 1, 2, 300.0, 0.5, cant_mm=0.0)]
    cfg = cp.Config(wheel="LMA", total_km=10_000.0, step_km=10_000.0, cases=cases, settle_m=20.0,
                    out=str(tmp_path / "out"), work=str(tmp_path / "work"))
    log = []
    st = cp.run(cfg, workers=0, resume=False, log=log.append)
    assert st["step"] == 1
    rec = {c["case"]: c for c in st["steps"][0]["cases"]}
    assert rec["straight-1"]["derailed"] is None
    der = rec["R600L-1"]["derailed"]
    assert der is not None and cp.DERAILED in der["message"], rec["R600L-1"]
    # it derailed in the curve (the leading wheelset enters it at 61 m, the car's centre
    # 10 m behind), before the case's end
    assert 61.0 - 10.0 < der["x_m"] < 20.0 + 300.0
    # the wear it accrued between 20 m and the derailment counts, per metre rolled
    assert 0.0 < rec["R600L-1"]["rolled_m"] < 300.0 - 20.0
    assert any("R600L-1 derailed" in m for m in log)
    total = np.array(st["total"])
    assert np.all(np.isfinite(total)) and total.max() > 0.0


@pytest.mark.parametrize("width_mm", [10.0, 1.0])
def test_the_depth_step_is_that_of_the_smoothed_increment(tmp_path, width_mm):
    """`depth_step_m`: a Gaussian wear band of width w at the tape circle, smoothed by the update's
    Gaussian of σ = 2 mm, peaks at w/√(w² + σ²) of its raw value, so the step that removes δ is
    that much longer than δ / peak rate (0.98 for a 10 mm band, 0.45 for a 1 mm spike). Tolerance
    3 %: the wear grid's 0.7 mm spacing, the normal against the vertical depth on the 1:40 tread,
    and the step's linearity in the depth."""
    # the FMU's wear grid on the LMA: 201 points uniform in arc length from y = −60 to 50 mm
    from wheelrailwear import profile_metrics as pm
    y, z = pm.read_profile("LMA")
    arc = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(y), np.diff(z)))])
    ends = np.interp([-60.0, 50.0], y, arc)
    grid = 1e-3 * np.interp(np.linspace(ends[0], ends[1], 201), arc, y)
    peak = 1e-12                                              # m per m rolled
    rate = peak * np.exp(-0.5 * (grid / (1e-3 * width_mm)) ** 2)
    rates = np.vstack([rate, 0.5 * rate])                     # the left wheel wears the more
    grids = np.vstack([grid, grid])
    step = cp.depth_step_m("LMA", ["LMA", "LMA"], grids, rates, 0.1, 2.0, tmp_path)
    factor = width_mm / np.hypot(width_mm, 2.0)
    assert step == pytest.approx(0.1e-3 / peak / factor, rel=0.03)


def test_wear_moves_onto_the_unworn_grid_along_the_normal(tmp_path):
    """`to_unworn_grid`: on the unworn profile the identity; from a profile worn by a uniform
    0.5 mm (normal) the current grid points lie 0.5 mm from their nearest unworn points, and a
    value moved over stays where it was along the curve — on the flange face (y < −36 mm) too,
    where moving it by the lateral coordinate would put it 1–2 mm further along the face."""
    from wheelrailwear import profile_metrics as pm
    y, z = pm.read_profile("LMA")
    arc = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(y), np.diff(z)))])
    ends = np.interp([-60.0, 50.0], y, arc)
    grid0 = 1e-3 * np.interp(np.linspace(ends[0], ends[1], 201), arc, y)
    v = np.sin(np.linspace(0.0, 7.0, 201))
    assert np.array_equal(cp.to_unworn_grid("LMA", "LMA", grid0, v), v)
    worn = cp.worn_profile("LMA", np.full(201, 0.5), 2.0, tmp_path / "worn.txt")
    pts, _, _ = cp.grid_arcs(str(worn), grid0)
    pts0, s0, poly0 = cp.grid_arcs("LMA", grid0)
    sigma = cp.project_arc(pts, poly0)
    near = np.column_stack([np.interp(sigma, s0, pts0[:, 0]), np.interp(sigma, s0, pts0[:, 1])])
    inner = slice(20, -20)                                   # the depth fades in at the grid's ends
    dist = np.hypot(*(pts - near).T)[inner]
    assert np.all(np.abs(dist - 0.5) < 0.02), (dist.min(), dist.max())
    # a bump at a flange-face point of the worn grid lands where its nearest unworn point is
    face = int(np.argmin(np.abs(pts[:, 0] + 38.0)))
    bump = np.exp(-0.5 * ((np.arange(201) - face) / 2.0) ** 2)
    moved = cp.to_unworn_grid("LMA", str(worn), grid0, bump)
    at = float(np.interp(np.argmax(moved), np.arange(201), s0))
    assert abs(at - sigma[face]) < 0.3, (at, sigma[face])


def test_resampled_seeds_are_new_at_every_step():
    """`step_case`: with `resample_seeds` each step's cases get seeds no other step of the campaign
    uses (the first step's are the configured ones); without, every step runs the same ones."""
    cases = cp.line_cases(600.0)
    seen = set()
    for k in range(1, 6):
        seeds = [cp.step_case(c, k, len(cases), True).seed for c in cases]
        assert not seen & set(seeds)
        seen |= set(seeds)
        assert [cp.step_case(c, k, len(cases), False).seed for c in cases] == [c.seed for c in cases]
    assert [cp.step_case(c, 1, len(cases), True).seed for c in cases] == [c.seed for c in cases]
