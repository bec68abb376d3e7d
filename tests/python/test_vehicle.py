"""Tests of the vehicle co-simulation: irregularity spectrum, stand-in conventions, vehicle model,
coupling, and a short stable run with the stand-in and (when target/fmu/WheelRailWear.fmu exists)
with the FMU.  .venv/bin/python -m pytest tests/python/test_vehicle.py -q   (≈ 30–50 s)"""

from __future__ import annotations

import numpy as np
import pytest

from wheelrailwear import cosim, hunting, stability, wear_study
from wheelrailwear import irregularity as irr
from wheelrailwear.standin import StandInContact
from wheelrailwear.vehicle import N_WS, VehicleModel, VehicleParams

V = 300 / 3.6
HAVE_FMU = cosim.fmu_available()


# ------------------------------------------------------------------------------ irregularities
@pytest.fixture(scope="module")
def long_track():
    return irr.generate_german(20000.0, seed=7, ramp=0.0)


@pytest.mark.parametrize("channel,key,scale", [
    ("vertical", "vertical", 1.0), ("alignment", "alignment", 1.0), ("gauge", "gauge", 1.0),
    ("cross_level", "cross_level_height", (2 * 0.75) ** 2)])
def test_welch_psd_matches_the_german_spectrum(long_track, channel, key, scale):
    """Welch PSD of 20 km (800 m Hann segments) averaged over octave bands centred at 2–80 m
    (clear of the 1 m and 150 m band edges, where the window leaks): within 10 % of the target; the
    variance within 2 % of the band integral (one-sided convention)."""
    spec = irr.GermanSpectrum("low")
    sig = long_track.channels()[key]
    om, p = irr.welch_psd(sig, 0.05, 800.0)
    for wl in (80, 40, 20, 10, 5, 3, 2):
        sel = (om > 2 * np.pi / wl / 2 ** 0.5) & (om < 2 * np.pi / wl * 2 ** 0.5)
        ratio = p[sel].mean() / (scale * spec.channel(channel, om[sel])).mean()
        assert abs(ratio - 1) < 0.10, f"{channel} at {wl} m: Welch/target = {ratio:.3f}"
    target = scale * irr.band_variance(spec, channel, 1.0, 150.0)
    assert abs(np.var(sig) / target - 1) < 0.02


def test_two_sided_reading_doubles_the_variance():
    one = irr.generate_german(3000.0, seed=3, ramp=0.0).channels()["vertical"]
    two = irr.generate_german(3000.0, seed=3, ramp=0.0, psd_convention="two-sided").channels()["vertical"]
    assert np.var(two) / np.var(one) == pytest.approx(2.0, rel=1e-9)


def test_seed_reproduces_and_differs():
    a = irr.generate_german(500.0, seed=11)
    b = irr.generate_german(500.0, seed=11)
    c = irr.generate_german(500.0, seed=12)
    assert np.array_equal(a.rails, b.rails)
    assert not np.allclose(a.rails, c.rails)


def test_ramp_and_derivatives():
    tr = irr.generate_german(400.0, seed=2, ramp=20.0, ramp_start=31.0)
    assert np.abs(tr.at(np.linspace(0, 30.9, 50))).max() < 1e-15   # zero before the ramp
    assert np.abs(tr.rails[tr.x > 60.0]).max() > 1e-4
    x = np.linspace(100, 120, 2001)
    z = tr.at(x)[:, 2]
    dz = np.gradient(z, x)
    assert np.allclose(tr.at(x, 1)[5:-5, 2], dz[5:-5], atol=2e-3 * np.abs(dz).max())
    with pytest.raises(ValueError):
        tr.at([tr.x[-1] + 1.0])


def test_measured_file_round_trip(tmp_path):
    tr = irr.generate_german(300.0, seed=5, ramp=0.0, dx=0.05)
    path = tmp_path / "measured.csv"
    irr.write_csv(tr, path, every=5)   # 0.25 m spacing
    back = irr.read_measured(path, ramp=0.0)
    x = np.linspace(10, 290, 500)
    assert np.allclose(back.at(x), tr.at(x), atol=2e-3 * np.abs(tr.rails).max())
    bad = tmp_path / "bad.csv"
    bad.write_text("s,yl,yr,zl,zr\n0,0,0,0,0\n1,0,0,0,0\n0.5,0,0,0,0\n2,0,0,0,0\n3,0,0,0,0\n")
    with pytest.raises(ValueError, match="increase"):
        irr.read_measured(bad)


# ------------------------------------------------------------------------------ stand-in conventions
def _inputs(**kw):
    u = {n: 0.0 for n in cosim.INPUT_NAMES}
    u.update(speed=V, friction=0.35, **{"ws.omega": V / 0.429802, "load.left": 73.5e3,
                                        "load.right": 73.5e3})
    for k, v in kw.items():
        u[k.replace("__", ".")] = v
    return u


def test_standin_mirror_symmetry_and_signs():
    unit = StandInContact()
    plus = unit.step(0, 1e-3, _inputs(ws__y=2e-3))
    minus = unit.step(0, 1e-3, _inputs(ws__y=-2e-3))
    assert plus["left.Fz"] == minus["right.Fz"]
    assert plus["left.Fy"] == pytest.approx(-minus["right.Fy"], rel=1e-12)
    assert plus["left.Mz"] + plus["right.Mz"] < 0          # shifted left: steers to the right
    yaw = unit.step(0, 1e-3, _inputs(ws__yaw=1e-3))
    assert yaw["left.Fy"] + yaw["right.Fy"] > 0              # nose left: rails push it left
    slow = unit.step(0, 1e-3, _inputs(ws__omega=V / 0.429802 * (1 - 1e-4)))
    assert slow["left.My"] > 0                               # braking creep accelerates the spin


def test_standin_rigid_misalignment_gives_no_creep():
    """A wheelset that follows a misaligned rigid track exactly (y = y_rail, ψ = y', ẏ = V y') has
    no lateral creepage: the rails' material velocity is zero."""
    unit = StandInContact()
    slope = 2e-4
    out = unit.step(0, 1e-3, _inputs(ws__y=1e-3, rail__left__y=1e-3, rail__right__y=1e-3,
                                     ws__yaw=slope, ws__vy=V * slope))
    assert abs(out["left.p1.creepLat"]) < 1e-15 and abs(out["left.Fy"] + out["right.Fy"]) < 1e-6


# ------------------------------------------------------------------------------ vehicle model
def test_masses_give_the_static_wheel_load():
    p = VehicleParams()
    m = VehicleModel(p)
    total = m.mass[[m.dof(b, "z") for b in range(7)]].sum()
    assert total * 9.81 / 8 == pytest.approx(73.5e3, rel=1e-12)


def test_static_equilibrium_stays_put():
    """Perfect track, centred: the loads are the static ones and nothing moves (stand-in)."""
    x = np.arange(0.0, 80.0, 1.0)
    track = irr.TrackIrregularity(x, np.zeros((x.size, 4)))
    units, _, _ = cosim.make_contacts("standin")
    res = cosim.CoSimulation(units, track, cosim.RunConfig(distance=30.0)).run()
    loads = np.concatenate([res.col(f"ws{j}.load.{s}") for j in range(1, 5) for s in ("left", "right")])
    assert np.allclose(loads, 73.5e3, rtol=1e-9)
    assert np.abs(res.col("car.y")).max() < 1e-12 and np.abs(res.col("ws1.y")).max() < 1e-12


def test_flexible_rail_deflects_away_from_the_wheel_by_force_over_stiffness():
    """A wheel pressing its left rail outward (rail on wheel F_y = −40 kN) and the right rail
    inward (+10 kN): the massless rails settle at u = −F_y/k_r (left +0.755 mm, right −0.189 mm)
    with the time constant (c_r + D)/k_r; k_r = 0 is the rigid track."""
    from scipy.integrate import solve_ivp
    from wheelrailwear.vehicle import StepInputs
    p = VehicleParams()
    m = VehicleModel(p)
    x0 = m.initial_state(V / 0.43)
    ctx = StepInputs(0.0, np.zeros(m.nf), np.zeros(N_WS), np.zeros(2 * N_WS), np.zeros(2 * N_WS),
                     np.zeros(2 * N_WS))
    ctx.fy_wheel = np.tile([-40e3, 10e3], (N_WS, 1))
    ctx.rail_creep_damping = np.full((N_WS, 2), 1.2e5)
    ctx.v0 = np.zeros(m.nf)
    tau = (p.rail_lateral_damping + 1.2e5) / p.rail_lateral_stiffness
    sol = solve_ivp(lambda t, y: np.concatenate([np.zeros(m.n_state - 2 * N_WS),
                                                 m.rail_velocity(t, y, ctx).ravel()]),
                    (0.0, 12 * tau), x0, rtol=1e-9, atol=1e-12)
    u = m.rail_deflection(sol.y[:, -1])
    assert np.allclose(u[:, 0], 40e3 / p.rail_lateral_stiffness, rtol=1e-4)
    assert np.allclose(u[:, 1], -10e3 / p.rail_lateral_stiffness, rtol=1e-4)
    u_tau = m.rail_deflection(solve_ivp(lambda t, y: np.concatenate(
        [np.zeros(m.n_state - 2 * N_WS), m.rail_velocity(t, y, ctx).ravel()]), (0.0, tau), x0,
        rtol=1e-9, atol=1e-12).y[:, -1])
    assert u_tau[0, 0] / u[0, 0] == pytest.approx(1 - np.exp(-1), rel=1e-3)
    rigid = VehicleModel(VehicleParams(rail_lateral_stiffness=0.0))
    assert not rigid.rail_velocity(0.0, x0, ctx).any()


# the FMU's coefficients for LMA on CHN60 at the centred pose (hunting.py prints them)
LIN_LMA = (0.0256, 1.125e7, 9.95e6, 0.4298, 67.8e3)


def test_linear_model_is_stable_at_300_kmh_and_hunts_faster():
    """The chosen set: stable at 300 km/h on the new LMA's conicity with every mode damped by at
    least 5 %; with a worn-wheel conicity of 0.2 it hunts, but only above 300 km/h."""
    m = VehicleModel()
    z, f, re = hunting.least_damped(m, V, LIN_LMA)
    assert re < 0 and z > 0.05
    worn = (0.2,) + LIN_LMA[1:]
    assert m.eigen_speed(V, *worn).real.max() < 0
    assert m.eigen_speed(500 / 3.6, *worn).real.max() > 0
    speed, _ = hunting.critical_speed(m, worn)
    assert 300 < speed < 500


def test_groundwork_set_shows_car_body_hunting():
    """Why the primary and yaw-damper values changed: MPE2019's stiff set is unstable between
    about 160 and 225 km/h at the new LMA's conicity (car-body hunting, ≈ 0.8 Hz)."""
    m = VehicleModel(hunting.groundwork_params())
    windows = hunting.unstable_windows(m, LIN_LMA)
    assert windows and 140 <= windows[0][0] <= 180 and windows[0][1] is not None and windows[0][1] < 300


def test_held_penetration_contact_grows_unless_the_step_is_tiny():
    contact = stability.HertzPair()
    _, z_big = stability.simulate(contact, 1e-4, 0.1)
    _, z_small = stability.simulate(contact, 1e-5, 0.03)
    assert np.abs(z_big).max() > 5e-6            # grew by > 5 from 1 µm
    assert np.abs(z_small[-300:]).max() < 1e-6   # decays


# ------------------------------------------------------------------------------ short runs
def _run(kind, distance, track, step=5e-4, ws_y0=0.0, contact_model=None):
    pars = cosim.default_fmu_parameters("plane", contact_model)
    units, desc, cleanup = cosim.make_contacts(kind, parameters=pars, log=lambda *a: None)
    try:
        res = cosim.CoSimulation(units, track, cosim.RunConfig(distance=distance, step=step,
                                                              ws_y0=ws_y0)).run()
    finally:
        cleanup()
    return res


def _check_run(res, distance, load_tol):
    assert res.info["failure"] is None, res.info["failure"]
    assert res.col("t")[-1] * V > distance - 1.0
    assert np.all(np.isfinite(res.data))
    w = res.col("t") * V > 50.0
    loads = np.concatenate([res.col(f"ws{j}.load.{s}")[w] for j in range(1, N_WS + 1)
                            for s in ("left", "right")])
    fz = np.concatenate([res.col(f"ws{j}.Fz.{s}")[w] for j in range(1, N_WS + 1)
                         for s in ("left", "right")])
    assert abs(loads.mean() / 73.5e3 - 1) < load_tol
    assert np.allclose(fz, loads, rtol=2e-3, atol=50.0)   # the contact carries the asked load
    assert max(np.abs(res.col(f"ws{j}.yrel")).max() for j in range(1, N_WS + 1)) < 0.012


@pytest.fixture(scope="module")
def short_track():
    return irr.generate_german(300.0, seed=1, ramp=20.0, ramp_start=31.0)


def test_short_run_standin(short_track):
    res = _run("standin", 150.0, short_track)
    _check_run(res, 150.0, 0.01)


def test_step_halving_changes_forces_little_standin(short_track):
    rms = []
    for h in (1e-3, 5e-4):
        res = _run("standin", 100.0, short_track, step=h)
        w = res.col("t") * V > 50.0
        rms.append(np.sqrt(np.mean((res.col("ws1.Fy.left") + res.col("ws1.Fy.right"))[w] ** 2)))
    assert abs(rms[1] / rms[0] - 1) < 0.02


def _perturbation_ratio(kind, contact_model=None):
    x = np.arange(0.0, 200.0, 1.0)
    track = irr.TrackIrregularity(x, np.zeros((x.size, 4)))
    res = _run(kind, 120.0, track, ws_y0=0.003, contact_model=contact_model)
    assert res.info["failure"] is None, res.info["failure"]
    t, y = res.col("t"), res.col("ws1.y")
    return np.abs(y[t > t[-1] - 0.5]).max() / 0.003


def test_perturbation_decays_standin():
    assert _perturbation_ratio("standin") < 0.9


@pytest.mark.skipif(not HAVE_FMU, reason="no target/fmu/WheelRailWear.fmu")
def test_short_run_fmu(short_track):
    res = _run("fmu", 80.0, short_track, contact_model="Hertz")
    _check_run(res, 80.0, 0.01)


@pytest.mark.skipif(not HAVE_FMU, reason="no target/fmu/WheelRailWear.fmu")
def test_perturbation_decays_fmu():
    assert _perturbation_ratio("fmu", contact_model="Hertz") < 0.9


# ------------------------------------------------------------------------------ the wear study
def _synthetic_case(plane_peak_y=-2.0, curved_shift=0.4):
    """A wear history with known numbers: Gaussian wear bands, the curved one shifted toward the
    flange (negative y_p), 1 km after a 100 m settling checkpoint."""
    y = np.linspace(-0.06, 0.05, 201)
    band = lambda c: 1e-9 * np.exp(-0.5 * ((1e3 * y - c) / 6.0) ** 2)  # noqa: E731
    per_wheel = lambda c, s: np.broadcast_to(s * band(c), (4, 2, y.size)).copy()  # noqa: E731
    h0 = {"run_m": 100.0, "settle": True, "plane": per_wheel(plane_peak_y, 0.1),
          "curved": per_wheel(plane_peak_y, 0.1)}
    h1 = {"run_m": 600.0, "settle": False, "plane": per_wheel(plane_peak_y, 0.6),
          "curved": per_wheel(plane_peak_y - curved_shift, 0.6)}
    h2 = {"run_m": 1100.0, "settle": False, "plane": per_wheel(plane_peak_y, 1.1),
          "curved": per_wheel(plane_peak_y - curved_shift, 1.1)}
    return {"grid": np.vstack([y, y]), "history": [h0, h1, h2]}


def test_wear_scaling_and_findings_on_known_numbers():
    case = _synthetic_case()
    f = wear_study.fig5_numbers(case)
    # 1e-9 m per wheel accumulated over 1 km after the settling checkpoint → 1e-9 m/km
    assert f["distance_m"] == pytest.approx(1000.0)
    assert f["peak_W_P_mm"] == pytest.approx(1e-9 * 1e3 * 10_000, rel=2e-3)  # grid step 0.55 mm
    assert f["y_peak_W_P_mm"] == pytest.approx(-2.0, abs=0.6)
    assert f["flange_side_diff_rel"] > 0 > f["field_side_diff_rel"]
    conv = wear_study.convergence(case)
    assert conv["plane"]["max_diff_rel_peak"] == pytest.approx(0.0, abs=1e-12)
    rows = wear_study.findings({"standard": f})
    assert [r[2] for r in rows] == ["reproduced", "reproduced"]
    # the curved band shifted toward the field side instead: the side finding turns
    g = wear_study.fig5_numbers(_synthetic_case(curved_shift=-0.4))
    assert wear_study.findings({"standard": g})[1][2] == "not reproduced"


@pytest.mark.skipif(not HAVE_FMU, reason="no target/fmu/WheelRailWear.fmu")
@pytest.mark.parametrize("host", ["compiled", "python"])
def test_short_wear_study_fmu(tmp_path, host):
    """The wear study's short version with the FMU (RNHM, the standard LMA, 120 m, 1 ms, the
    plane shadows every 4 steps), on either host: it completes, the loads average the static one,
    both wear distributions are positive on the tread, and W_C/W_P stays within a factor of 1.5."""
    args = wear_study.parse_args(["--host", host, "--distance", "120", "--settle", "30", "--step", "1e-3",
                                  "--shadow-every", "4", "--cases", "standard", "--checkpoints", "2",
                                  "--progress", "0", "--out", str(tmp_path), "--no-plots"])
    case = wear_study.run_case("standard", "standard LMA", "LMA", args)
    assert case["failure"] is None, case["failure"]
    assert abs(case["stats"]["wheel_load_mean_rel_static"]) < 0.01
    f = wear_study.fig5_numbers(case)
    for key in ("W_P_mm", "W_C_mm"):
        assert np.all(f[key] >= 0) and f[key].max() > 0
    assert -20.0 < f["y_peak_W_C_mm"] < 30.0      # on the tread, not on the flange
    assert 1 / 1.5 < f["area_ratio_C_over_P"] < 1.5
    summary = wear_study.write_outputs({"standard": case}, args, 1.0)
    assert (tmp_path / "fig5_wear.csv").is_file() and summary["findings"]
