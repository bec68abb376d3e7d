"""Where the vehicle run takes its flange substeps (cosim.RunConfig.flange_angle, docs/vehicle-run.md
§4.2): h/16 exists for the flange wall's lateral stiffness. The explicit update of the flexible rail
is stable while h·K/c_r < 2 (K = |∂F_y/∂y| of the wheelset in prescribedLoad, c_r the rail's lateral
damping); the angle that switches the substeps on must sit above the contacts whose stiffness is
below that limit (tread, and a worn tread's grooves) and below the flange contact.

Measured on a 0.25 mm sweep of the lateral shift (73.5 kN per wheel, yaw 0, the FMU's forces),
K as the secant over 10 µm. Tolerances: every tread point's angle below the threshold; the 95th
percentile of the tread's K below c_r/h (half the stability limit) — a secant that straddles a
contact jump (two-point contact moving between patches) is a force step, not a stiffness, and is
allowed among the 5 %; the LMA's flange contact (9.25 mm toward the flange, past the jump at 9.1 mm) above the threshold."""

import numpy as np
import pytest

from wheelrailwear import cosim
from wheelrailwear.fmu import Fmu
from wheelrailwear.vehicle import VehicleParams

pytestmark = pytest.mark.skipif(not cosim.fmu_available(), reason="needs target/fmu/WheelRailWear.fmu")

#: A hollow-worn LMA with grooves (0.15–0.43 rad): the 250 000 km wheels of the campaign run with
#: the former threshold 0.15 rad (docs/wear-evolution.md), kept as test data.
WORN = [str(cosim.ROOT / "tests" / "data" / "profiles" / f"worn_LMA_250000km_{s}.csv")
        for s in ("left", "right")]


def _sweep(wheel, ys_mm):
    left, right = (wheel, "") if isinstance(wheel, str) else wheel
    pars = {"wheelProfile": left, "wheelProfileRight": right, "railProfile": "CHN60",
            "nominalRadius": 0.43, "normalMode": "prescribedLoad", "rigidSlip": "curved"}
    angles = ("left.p1.contactAngle", "left.p2.contactAngle", "right.p1.contactAngle",
              "right.p2.contactAngle")
    out = []
    with Fmu(cosim.DEFAULT_FMU) as f:
        inst = f.instance("sweep", **pars)
        for y in ys_mm:
            fy = []
            for dy in (0.0, 1e-5):
                inst.step(1e-3, **{"ws.y": y * 1e-3 + dy})
                fy.append(inst.get("left.Fy") + inst.get("right.Fy"))
                if dy == 0.0:
                    ang = max(abs(inst.get(a)) for a in angles)
            out.append((ang, abs(fy[1] - fy[0]) / 1e-5))
    return np.array(out)


@pytest.mark.parametrize("wheel", ["LMA", WORN], ids=["LMA", "worn-250000km"])
def test_tread_contacts_are_below_the_flange_angle_and_soft(wheel):
    cfg, p = cosim.RunConfig(), VehicleParams()
    limit = p.rail_lateral_damping / cfg.step  # h·K/c_r ≤ 1: half the stability limit
    r = _sweep(wheel, np.arange(-7.0, 7.01, 0.25))
    assert r[:, 0].max() < cfg.flange_angle, r[:, 0].max()
    assert np.percentile(r[:, 1], 95) < limit, (np.percentile(r[:, 1], 95), limit)


def test_the_worn_tread_is_steeper_than_the_former_threshold():
    """The reason for the threshold: the worn tread's grooves are steeper than 0.15 rad (the former
    threshold, which took h/16 there) and as soft as the tread."""
    r = _sweep(WORN, np.arange(-7.0, 7.01, 0.25))
    assert r[:, 0].max() > 0.3, r[:, 0].max()


def test_the_flange_contact_is_above_the_flange_angle():
    cfg = cosim.RunConfig()
    r = _sweep("LMA", [9.25, -9.25])
    assert (r[:, 0] > cfg.flange_angle).all(), r[:, 0]
