"""The line the campaign runs on: straight track and curves of a 300 km/h line, each curve with its
design cant and its transitions (docs/wear-evolution.md §2).

- `Curve`: curvature κ (1/m, positive for a curve to the left, the FMU's `track.curvature`) and the
  cant angle φ (rad, positive toward the curve centre, i.e. with κ) as piecewise linear functions
  of the track position x; the vehicle hosts evaluate them as `linear` does (vehicle_host's
  track.rs the same way).
- `design(radius, speed)`: the cant and transition length of a curve (our choices, stated there).
- `curve_case(...)`: lead-in straight, linear transition of κ and φ (a clothoid with a straight
  cant ramp), full curve to the end.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: Rail base of the cant (m): the cant height e is measured over 1500 mm (Chinese practice; the
#: equilibrium cant e = 11.8 V²/R mm for V in km/h, R in m, is written for it).
CANT_BASE = 1.5
#: Cant deficiency left at the running speed (mm): ours, a line whose cant serves slower trains too.
CANT_DEFICIENCY_MM = 20.0
#: Largest rate of change of the cant along a transition run at speed (mm/s): ours, within the
#: high-speed practice of 30–50 mm/s.
CANT_RATE_MM_S = 35.0


@dataclass
class Curve:
    """κ(x) and φ(x), piecewise linear between the breakpoints `x` (m), constant beyond them."""

    x: np.ndarray
    kappa: np.ndarray
    phi: np.ndarray

    def __post_init__(self):
        self.x = np.asarray(self.x, dtype=float)
        self.kappa = np.asarray(self.kappa, dtype=float)
        self.phi = np.asarray(self.phi, dtype=float)
        if not (len(self.x) == len(self.kappa) == len(self.phi)) or np.any(np.diff(self.x) <= 0):
            raise ValueError("a curve needs increasing breakpoints with one κ and φ each")

    def any(self) -> bool:
        return bool(np.any(self.kappa != 0.0) or np.any(self.phi != 0.0))

    def _linear(self, v: np.ndarray, x: float):
        xs = self.x
        if x <= xs[0]:
            return float(v[0]), 0.0
        k = int(np.searchsorted(xs, x, side="right"))
        if k >= len(xs):
            return float(v[-1]), 0.0
        xa, xb = xs[k - 1], xs[k]
        slope = (v[k] - v[k - 1]) / (xb - xa)
        return float(slope * (x - xa) + v[k - 1]), float(slope)

    def curvature(self, x: float):
        """κ and dκ/dx at x."""
        return self._linear(self.kappa, x)

    def cant(self, x: float) -> float:
        """φ at x."""
        return self._linear(self.phi, x)[0]

    def spec(self) -> dict:
        return {"x": self.x.tolist(), "curvature": self.kappa.tolist(), "cant": self.phi.tolist()}


def design(radius: float, speed_kmh: float = 300.0, cant_mm: float | None = None) -> dict:
    """A curve's design (ours): the equilibrium cant at the running speed less
    `CANT_DEFICIENCY_MM` (or the given `cant_mm`), and a transition over which the cant rises at
    `CANT_RATE_MM_S` at speed (rounded up to 10 m, at least 10 m). Returns {radius, cant_mm,
    cant_rad, transition_m, deficiency_mm, lateral_acceleration (uncompensated, m/s²)}."""
    e_eq = 11.8 * speed_kmh ** 2 / radius
    e = max(0.0, e_eq - CANT_DEFICIENCY_MM) if cant_mm is None else float(cant_mm)
    if not 0.0 <= e < 1e3 * CANT_BASE:
        raise ValueError(f"a cant of {e:.1f} mm over a {1e3 * CANT_BASE:.0f} mm base")
    v = speed_kmh / 3.6
    transition = max(10.0, 10.0 * np.ceil(e / CANT_RATE_MM_S * v / 10.0))
    phi = np.arcsin(e * 1e-3 / CANT_BASE)
    a_nc = v * v / radius - 9.81 * np.sin(phi)
    return {"radius": radius, "cant_mm": round(e, 1), "cant_rad": float(phi),
            "transition_m": float(transition), "deficiency_mm": round(e_eq - e, 1),
            "lateral_acceleration": float(a_nc)}


def curve_case(radius: float, hand: int, start: float, speed_kmh: float = 300.0,
               cant_mm: float | None = None) -> Curve:
    """A curve of `radius` to the left (hand +1) or the right (−1): straight up to `start`, the
    transition of `design`, then the full curve."""
    d = design(radius, speed_kmh, cant_mm)
    k, phi = hand / radius, hand * d["cant_rad"]
    end = start + d["transition_m"]
    return Curve([start, end], [0.0, k], [0.0, phi])
