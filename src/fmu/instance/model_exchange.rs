//! Model exchange on the one instance (the FMI 2.0 and FMI 3.0 adapters call these; the calls
//! are named here by their [`Call`]).
//!
//! # The contact as a force element
//! The contact forces are algebraic in the kinematic inputs: the FMU has no continuous states
//! (nx = 0) and no event indicators (nz = 0). The importer's integrator sets the time and the
//! inputs at each stage and reads the outputs, which are evaluated at those inputs (direct
//! feedthrough), exactly as a co-simulation instance evaluates them at a communication point.
//!
//! # Wear and distance: at completed integrator steps
//! They accumulate in CompletedIntegratorStep, over the step from the last completed one,
//! at the step's end point (the inputs the importer set last, which an integrator sets to the
//! accepted solution): `distance += V·Δt` and depth += δ_rev·|ω|·Δt/2π·wearScale. That is the
//! right-point rule of the co-simulation step's left-point rule (which uses the inputs held over
//! the step): first order in Δt, and it runs at the integrator's accepted steps only, never at
//! its trial stages or rejected steps. Continuous states (2 × 201 depths) would make the
//! importer's integrator carry and error-control 402 states that do not act on the dynamics until
//! a profile update: a cost without a use, since the wear's timescale (km) is far beyond the
//! dynamics' (ms). Entering event mode accumulates the rest of the way to the event's time.
//!
//! # Profile updates: events
//! When a completed step makes a profile update due (`profileUpdate`, by distance or depth),
//! CompletedIntegratorStep asks for event mode (`enterEventMode = true`); UpdateDiscreteStates
//! (`fmi2NewDiscreteStates`, `fmi3UpdateDiscreteStates`) makes the update, and the outputs jump
//! to those of the worn wheels. An importer that ignores the request gets the update at its
//! next event.
#![deny(unsafe_code)]

use super::{Instance, Interface, State, Status};
use crate::fmu::adapter::{Call, Func};

/// What an event-mode update tells the importer (`fmi2EventInfo`, the out-arguments of
/// `fmi3UpdateDiscreteStates`).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct EventInfo {
    /// Another update is needed at this time instant (never: one update completes an event).
    pub new_discrete_states_needed: bool,
    /// The simulation should end.
    pub terminate_simulation: bool,
    /// The nominals of the continuous states changed (there are none).
    pub nominals_changed: bool,
    /// The values of the continuous states changed (there are none).
    pub values_changed: bool,
    /// The time of the next time event, if any (none: profile updates follow the distance).
    pub next_event_time: Option<f64>,
}

impl Instance {
    /// The interface the instance serves.
    pub fn interface(&self) -> Interface {
        self.interface
    }

    /// A model-exchange function of the adapter's own on this instance: logs and refuses if it
    /// is a co-simulation one or the state is not one of `mask`.
    pub fn model_exchange_in(&self, func: impl Func, mask: u8) -> bool {
        if self.interface != Interface::ModelExchange {
            self.error(
                func,
                "this is a co-simulation instance (instantiated for co-simulation): the model-exchange functions are refused",
            );
            return false;
        }
        self.allowed_in(func, mask)
    }

    /// A model-exchange operation: as [`Instance::model_exchange_in`] in the states the adapter
    /// allows `call` in.
    fn model_exchange(&self, call: Call) -> bool {
        self.model_exchange_in(call, (self.adapter.allowed)(call))
    }

    /// SetTime: the time of the next evaluations: not before the completed step before the
    /// last one (FMI 2.0 §3.2.3, FMI 3.0 `fmi3SetTime`: an integrator may go back within its last
    /// step), to a round-off of 1e-9 relative.
    pub fn set_time(&mut self, t: f64) -> Status {
        const F: Call = Call::SetTime;
        if !self.model_exchange(F) {
            return Status::Error;
        }
        // an importer's sum of steps may fall short of a completed time by round-off
        let floor = self.v.prev_step_start;
        let tol = 1e-9 * floor.abs().max(1.0);
        if !(t.is_finite() && t >= floor - tol) {
            return self.error(
                F,
                &format!(
                    "time = {t} s is not finite or before the completed integrator step before the last one, {floor} s"
                ),
            );
        }
        // the outputs do not depend on time itself: nothing to evaluate again
        self.v.time = t.max(floor);
        Status::Ok
    }

    /// EnterEventMode: the wear and distance accumulated up to the event's time.
    pub fn enter_event_mode(&mut self) -> Status {
        const F: Call = Call::EnterEventMode;
        if !self.model_exchange(F) {
            return Status::Error;
        }
        if self.v.state == State::ContinuousTimeMode {
            if let Err(s) = self.complete_to_now(F) {
                return s;
            }
        }
        self.v.state = State::EventMode;
        self.outputs_status()
    }

    /// UpdateDiscreteStates: a pending profile update is made (the outputs are those of the
    /// worn wheels from the next getter on).
    pub fn new_discrete_states(&mut self) -> Result<EventInfo, Status> {
        const F: Call = Call::UpdateDiscreteStates;
        if !self.model_exchange(F) {
            return Err(Status::Error);
        }
        if self.v.update_pending {
            self.ensure_model(F)?;
            self.profile_update(F)?;
            self.v.update_pending = false;
        }
        Ok(EventInfo::default())
    }

    /// EnterContinuousTimeMode.
    pub fn enter_continuous_time_mode(&mut self) -> Status {
        const F: Call = Call::EnterContinuousTimeMode;
        if !self.model_exchange(F) {
            return Status::Error;
        }
        self.v.state = State::ContinuousTimeMode;
        Status::Ok
    }

    /// CompletedIntegratorStep: the wear and distance of the step accumulated at its end
    /// point; `Ok(true)` asks for event mode (a profile update is due).
    pub fn completed_integrator_step(&mut self) -> Result<(Status, bool), Status> {
        const F: Call = Call::CompletedIntegratorStep;
        if !self.model_exchange(F) {
            return Err(Status::Error);
        }
        let status = self.complete_to_now(F)?;
        if self.profile_update_due() {
            self.v.update_pending = true;
        }
        Ok((status, self.v.update_pending))
    }

    /// Accumulate from the last completed step to the current time, at the current inputs.
    pub(super) fn complete_to_now(&mut self, func: Call) -> Result<Status, Status> {
        let status = self.up_to_date(func)?;
        // the accepted point's warm start and patch numbering start the evaluations up to the
        // next one
        self.v.guess = self.v.stage_guess;
        self.v.tracker_accepted = self.v.tracker;
        let (t0, t) = (self.v.step_start, self.v.time);
        if t > t0 {
            self.advance(func, t0, t - t0)?;
            self.v.prev_step_start = t0;
            self.v.step_start = t;
        }
        // (a point at or before the last completed one lies within it: its wear is counted)
        Ok(status)
    }

    /// The continuous-state functions with nx = 0 (the adapter's own, in the states `mask`): `Ok`
    /// for an empty array, else an error.
    pub fn no_continuous_states(&self, func: impl Func, mask: u8, n: usize, what: &str) -> Status {
        if !self.model_exchange_in(func, mask) {
            return Status::Error;
        }
        if n != 0 {
            return self.error(
                func,
                &format!(
                    "{what} = {n}: this FMU has no continuous states and no event indicators (the contact forces are algebraic in the inputs)"
                ),
            );
        }
        Status::Ok
    }
}
