//! Directional derivatives of the outputs with respect to the inputs
//! (`fmi2GetDirectionalDerivative`, `fmi3GetDirectionalDerivative`), for an importer's implicit
//! integrator and its Newton iteration.
//!
//! # Scheme
//! A central difference along the seed v inside the FMU, from the inputs x of the current
//! evaluation:
//!
//! ```text
//! J·v ≈ (f(x + ε v) − f(x − ε v)) / 2ε,    ε = min_k (a_k + 1e-7·|x_k|) / |v_k|   (v_k ≠ 0)
//! ```
//!
//! with the absolute step a_k of the input's unit: 1e-7 m, 1e-7 rad, 1e-5 m/s, 1e-4 rad/s,
//! 1e-9 1/m, 1e-6 (friction), 0.1 N. The steps are far below the scales on which the contact
//! changes (a penetration of ~0.1 mm, creepages of ~1e-3, a patch of ~10 mm) and far above the
//! round-off of the forces (1e-16 × 1e5 N). The truncation error is O(ε²); the solves of the load
//! modes (z and roll to the pose tolerance) add noise of order tolerance/ε, so the derivatives of
//! the prescribed-penetration mode are the accurate ones (docs/fmu.md, "Directional
//! derivatives", gives the measured accuracy). Both evaluations start from the instance's warm
//! start; neither changes the instance: its outputs, patch tracking, warm start, status and wear
//! rate are those of the current inputs afterwards. The outputs that accumulate over steps
//! (`distance`, the wear) and the integers do not depend on the inputs at an instant: their
//! derivatives are 0.
#![deny(unsafe_code)]

use super::{Instance, Status, Wants};
use crate::boundary::variables::{Causality, INPUTS, InputDef};
use crate::fmu::adapter::{Call, ValueType, View};
use crate::model::STATUS_NOT_CONVERGED;

/// The absolute difference step of an input with `unit` (see the module docs).
fn absolute_step(unit: &str) -> f64 {
    match unit {
        "m" | "rad" => 1e-7,
        "m/s" => 1e-5,
        "rad/s" => 1e-4,
        "1/m" => 1e-9,
        "N" => 0.1,
        _ => 1e-6,
    }
}

impl Instance {
    /// J·v for the outputs `unknowns` and the inputs `knowns` with the seed `seed` (SI units)
    /// into `out`.
    pub fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Status {
        let func = Call::GetDirectionalDerivative;
        if !self.allowed(func) {
            return Status::Error;
        }
        let mut defs: [Option<&'static InputDef>; INPUTS.len()] = [None; INPUTS.len()];
        if knowns.len() > INPUTS.len() {
            return self.error(
                func,
                &format!(
                    "{} knowns: this FMU has {} inputs",
                    knowns.len(),
                    INPUTS.len()
                ),
            );
        }
        for (k, &vr) in knowns.iter().enumerate() {
            match INPUTS.iter().find(|d| d.vr == vr) {
                Some(d) => defs[k] = Some(d),
                None => {
                    return self.error(
                        func,
                        &format!(
                            "known value reference {vr} is not an input: the derivatives are with respect to the inputs ({}…{})",
                            INPUTS[0].vr,
                            INPUTS[INPUTS.len() - 1].vr
                        ),
                    );
                }
            }
        }
        // the unknowns are the table's Real outputs, by their value references in the table
        // (whatever the adapter's description calls a variable)
        for &vr in unknowns {
            let c = match self.find(&View::TABLE, vr, ValueType::Float64) {
                Some((i, _)) => self.vars[i].causality,
                None => return self.not_of_type(func, &View::TABLE, vr, ValueType::Float64),
            };
            if c != Causality::Output {
                return self.error(
                    func,
                    &format!("unknown value reference {vr} is not an output"),
                );
            }
        }
        let outputs = Wants {
            output: true,
            calculated: false,
        };
        let mut status = match self.refresh(func, outputs) {
            Ok(s) => s,
            Err(s) => return s,
        };
        // a restored state's outputs stand without an evaluation: the model (its parameters, its
        // wheels) may still be to build
        if let Err(s) = self.ensure_model(func) {
            return s;
        }
        let x0 = self.input_state();
        let mut eps = f64::INFINITY;
        for (d, &v) in defs.iter().flatten().zip(seed) {
            if v != 0.0 {
                let step = absolute_step(d.unit) + 1e-7 * (d.get)(&x0).abs();
                eps = eps.min(step / v.abs());
            }
        }
        if !eps.is_finite() {
            out.iter_mut().for_each(|o| *o = 0.0);
            return status;
        }
        // what an evaluation writes, to put back afterwards (no allocation)
        self.probe.0.copy_from_slice(&self.v.reals);
        self.probe.1.copy_from_slice(&self.v.ints);
        let (tracker, last_status) = (self.v.tracker, self.v.last_status);
        for sign in [1.0, -1.0] {
            let mut st = x0;
            // a known listed twice adds its seeds
            for (d, &v) in defs.iter().flatten().zip(seed) {
                let x = (d.get)(&st);
                (d.set)(&mut st, x + sign * eps * v);
            }
            let guess = self.v.guess;
            let Some(ev) = self.evaluator.as_mut() else {
                return self.error(func, "no model");
            };
            let mut res = ev.evaluate(&st, guess);
            if guess.is_some() && matches!(&res, Ok(r) if r.status & STATUS_NOT_CONVERGED != 0) {
                res = ev.evaluate(&st, None);
            }
            let r = match res {
                Ok(r) => r,
                Err(e) => {
                    self.restore_probe(tracker, last_status);
                    let msg = format!(
                        "at t = {} s: the evaluation at the inputs moved by ±{eps:e} × the seed failed: {}",
                        self.v.time,
                        e.message(false)
                    );
                    self.log(
                        Status::Discard,
                        super::LOG_WARNING,
                        &format!("{}: {msg}", self.name(func)),
                    );
                    return Status::Discard;
                }
            };
            if r.status & STATUS_NOT_CONVERGED != 0 {
                status = status.max(Status::Warning);
            }
            self.quiet = true;
            self.write_outputs(&r);
            self.quiet = false;
            for (o, &vr) in out.iter_mut().zip(unknowns) {
                let f = self.v.reals[self.index.slot(vr)];
                *o = if sign > 0.0 {
                    f
                } else {
                    (*o - f) / (2.0 * eps)
                };
            }
            self.restore_probe(tracker, last_status);
        }
        if status == Status::Warning {
            self.log(
                Status::Warning,
                super::LOG_WARNING,
                &format!(
                    "{}: a quasi-static solve at the perturbed inputs did not converge: the derivatives hold to the solve's tolerance only",
                    self.name(func)
                ),
            );
        }
        status
    }

    fn restore_probe(&mut self, tracker: super::Tracker, last_status: u32) {
        self.v.reals.copy_from_slice(&self.probe.0);
        self.v.ints.copy_from_slice(&self.probe.1);
        self.v.tracker = tracker;
        self.v.last_status = last_status;
    }
}
