"""Model Exchange through fmpy (issue 14 items 2-4): `fmpy simulate` runs both FMUs' ME interface
with its own solver, and the wheelset on its primary suspension (`wheelrailwear.force_element`) is
stable at h = 1 ms under an implicit method with the FMU's Jacobian where held forces are not, and
agrees with the explicit reference at 10 µs.

Tolerances, fixed before the runs (docs/fmu.md, "Model exchange: the FMU as a force element"):
- fixed-step Radau IIA at 1 ms and scipy's adaptive Radau (max. step 1 ms): every coordinate's
  largest deviation from the 10 µs RK4 reference within 2 % of the reference's excursion;
- forces held over 1 ms steps (co-simulation): more than 10 % off in y, or stopped early.
"""
import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

from wheelrailwear import cosim, force_element as fe

FMI3 = cosim.ROOT / "target" / "fmu" / "WheelRailWear_fmi3.fmu"


@pytest.mark.parametrize("path", [cosim.DEFAULT_FMU, FMI3], ids=["fmi2", "fmi3"])
def test_fmpy_simulates_the_model_exchange_interface(path):
    md = read_model_description(str(path))
    assert md.modelExchange is not None and md.coSimulation is not None
    start = {"normalMode": 1, "contactModel": 1, "ws.z": -8e-5, "ws.y": 2e-3}
    outputs = ["left.Fz", "left.Fy", "distance"]
    me = simulate_fmu(str(path), fmi_type="ModelExchange", stop_time=0.05, output_interval=1e-3,
                      start_values=start, output=outputs)
    cs = simulate_fmu(str(path), fmi_type="CoSimulation", stop_time=0.05, output_interval=1e-3,
                      start_values=start, output=outputs)
    # constant inputs: the forces are those of co-simulation, the distance V·t at every output
    assert me["left.Fz"] == pytest.approx(cs["left.Fz"], rel=1e-12)
    assert me["left.Fy"] == pytest.approx(cs["left.Fy"], rel=1e-12)
    assert me["distance"][-1] == pytest.approx(0.05 * 300 / 3.6, rel=1e-9)


@pytest.fixture(scope="module")
def force_element():
    return fe.run("Hertz", duration=0.1, h=1e-3, log=print)


def test_an_implicit_method_with_the_fmu_jacobian_is_stable_at_1_ms(force_element):
    r = force_element
    # the contact is as stiff as the issue says (≈ 2.6e9 N/m per wheelset)
    assert 2.0e9 < r["vertical_stiffness_N_per_m"] < 3.2e9
    for name in ("radau_fixed", "radau"):
        run = r["runs"][name]
        for coord, d in run["deviation"].items():
            assert d["reached_s"] == pytest.approx(0.1), (name, coord)
            assert d["relative"] <= 0.02, (name, coord, d)
    assert r["runs"]["radau"]["jacobians"] > 0


def test_held_forces_are_not_stable_at_1_ms(force_element):
    d = force_element["runs"]["held"]["deviation"]["y"]
    assert d["reached_s"] < 0.1 or d["relative"] > 0.10, d


def test_bdf2_is_stable_at_1_ms(force_element):
    """BDF2 (order 2) is stable; its accuracy at 1 ms is reported (docs/fmu.md), not gated."""
    for d in force_element["runs"]["bdf2"]["deviation"].values():
        assert d["reached_s"] == pytest.approx(0.1)
        assert np.isfinite(d["relative"]) and d["relative"] < 1.5
