//! One FMU instance, the same under both standards: its state machine, its variable values (the
//! value API, `instance/values.rs`), the model it evaluates, the patch tracking, the wear accumulation
//! and profile update ([`crate::wear::accumulate`]) and the FMU state (get/set/serialise). The
//! interface (co-simulation or model exchange, [`Interface`]) is a property of the instance,
//! chosen at instantiation. Safe Rust: the C functions of each adapter's `export` turn pointers
//! into slices and call these methods; everything a standard decides — the function and state
//! names of the messages, the states each call is allowed in, what its model description calls
//! a variable — comes from the instance's [`Adapter`].
//!
//! # Per step
//! A co-simulation step (`DoStep`) evaluates the model if an input or parameter changed, adds
//! `speed·h` to `distance`, adds each wheel's wear (depth per revolution × |ω|·h/2π × wearScale)
//! and writes the wear outputs where the depth changed, then applies a profile update if one is
//! due. Nothing of it allocates but the profile update.
//!
//! # State machine (co-simulation)
//! By [`Call`]; FMI 3.0 sets up the experiment in `fmi3EnterInitializationMode` and calls
//! StepComplete Step Mode.
//! ```text
//!  Instantiate ─► Instantiated ──EnterInitializationMode──► InitializationMode
//!                    ▲   (SetupExperiment)                       │ ExitInitializationMode
//!                    │                                           ▼
//!                  Reset ◄──────────── Terminated ◄─Terminate── StepComplete ◄─┐ DoStep
//!                  (from every state)                               │ └──────┘
//!                                                  an evaluation fails ▼
//!                                                                   Error
//! ```
//! A call not allowed in the current state ([`Adapter::allowed`]) returns `Error`, logs the
//! function and the state, and leaves the instance unchanged. A call with bad arguments (unknown
//! value reference, a value of the wrong kind) likewise. A failed evaluation (a refused input, a
//! derailed wheelset) or a refused parameter set moves the instance to Error; from there Reset,
//! SetFMUState or freeing the instance go on.
#![deny(unsafe_code)]

use std::ffi::CString;
use std::path::PathBuf;

use super::adapter::{Adapter, Call, Func};
use super::log::{LOG_CALLS, LOG_CATEGORIES, LOG_ERROR, LOG_EVENTS, LOG_WARNING};
use crate::boundary::config::{Evaluator, Guess, Parameters, STATUS_MORE_PATCHES};
use crate::boundary::si::{WrwResult, WrwState, WrwWheel};
use crate::boundary::variables::{
    Causality, FMU_PATCHES, INPUTS, INT_PARAMS, INT_VR, PATCH_OUTPUTS, REAL_PARAMS, REAL_VR_END,
    STR_PARAMS, STR_VR, Start, VR_DISTANCE, VR_PATCHES, VR_PROFILE_UPDATES, VR_SPEED, VR_STATUS,
    Var, VarType, WEAR_POINTS, WHEEL_OUTPUTS, WHEEL_WEAR_OUTPUTS, WHEELSET_OUTPUTS, WearArray,
    array_vr, patch_vr, variables, wheel_vr,
};
use crate::boundary::variables::{DISTANCE_RANGE, WEAR_DEPTH_RANGE};
use crate::model::{STATUS_CLAMPED, STATUS_NOT_CONVERGED};
use crate::wear::accumulate::update_label;
use crate::wear::{WearGeometry, WearState};

mod derivatives;
mod model_exchange;
mod values;
pub use model_exchange::EventInfo;
pub use values::{IntValue, Wants, fmi3_array, is_array_element};

/// A call's status: the values of fmi2Status and fmi3Status, which are the same.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
#[repr(i32)]
pub enum Status {
    /// OK.
    Ok = 0,
    /// Warning.
    Warning = 1,
    /// Discard.
    Discard = 2,
    /// Error.
    Error = 3,
    /// Fatal.
    Fatal = 4,
}

/// The instance's state.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum State {
    /// After instantiation or Reset.
    Instantiated,
    /// Between EnterInitializationMode and ExitInitializationMode.
    InitializationMode,
    /// Co-simulation, initialised: ready for DoStep (FMI 3.0's Step Mode).
    StepComplete,
    /// After Terminate.
    Terminated,
    /// After an error: only getters, reset, set-state and free.
    Error,
    /// Model exchange: after ExitInitializationMode, EnterEventMode or a completed step that
    /// asked for an event (a profile update is made here, in UpdateDiscreteStates).
    EventMode,
    /// Model exchange: between EnterContinuousTimeMode and the next event; the integrator's
    /// stages set time and inputs, and read the outputs.
    ContinuousTimeMode,
}

/// The interface an instance serves, fixed at instantiation: one library, one variable table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interface {
    /// Co-simulation: DoStep.
    CoSimulation,
    /// Model exchange: the importer's integrator, SetTime, CompletedIntegratorStep, events.
    ModelExchange,
}

impl State {
    /// Every state.
    pub const ALL: [State; 7] = [
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
        State::Terminated,
        State::Error,
        State::EventMode,
        State::ContinuousTimeMode,
    ];
    fn bit(self) -> u8 {
        match self {
            State::Instantiated => 1,
            State::InitializationMode => 2,
            State::StepComplete => 4,
            State::Terminated => 8,
            State::Error => 16,
            State::EventMode => 32,
            State::ContinuousTimeMode => 64,
        }
    }
}

/// The state bits, and the sets of them, that the adapters' tables of allowed states are written
/// in ([`Adapter::allowed`]).
pub mod allowed {
    /// Instantiated.
    pub const INSTANTIATED: u8 = 1;
    /// InitializationMode.
    pub const INIT: u8 = 2;
    /// StepComplete.
    pub const STEP: u8 = 4;
    /// Terminated.
    pub const TERMINATED: u8 = 8;
    /// Error.
    pub const ERROR: u8 = 16;
    /// EventMode (model exchange).
    pub const EVENT: u8 = 32;
    /// ContinuousTimeMode (model exchange).
    pub const CONT: u8 = 64;
    /// Every state.
    pub const ANY: u8 = 127;
    /// The getters.
    pub const GET: u8 = INIT | STEP | EVENT | CONT | TERMINATED | ERROR;
    /// The setters.
    pub const SET: u8 = INSTANTIATED | INIT | STEP | EVENT | CONT;
    /// Initialised and running: a co-simulation step or a model-exchange mode.
    pub const RUNNING: u8 = STEP | EVENT | CONT;
}

/// The logger: (status, category, message).
pub type LogFn = Box<dyn Fn(Status, &str, &str)>;

/// Wheel profile coordinate (m) within which a patch is taken to be the one of the last
/// evaluation; the nearest is matched first.
pub const TRACK_TOLERANCE_M: f64 = 0.005;

/// Which core patch sits in which of the FMU's two patch slots, per wheel.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Tracker {
    /// yWheel (m) of the patch in slot k of wheel s at the last evaluation.
    pub slots: [[Option<f64>; FMU_PATCHES]; 2],
}

impl Tracker {
    /// Assign the wheel's patches to the slots: a patch within [`TRACK_TOLERANCE_M`] of the
    /// yWheel of a slot's patch keeps that slot (the assignment matching the most patches, then
    /// the closest), new patches take the free slots from the field side. With more than two
    /// patches the two with the largest normal force are reported. Returns, per slot, the index
    /// into `w.patches`, and whether patches were left out.
    pub fn assign(&mut self, s: usize, w: &WrwWheel) -> ([Option<usize>; FMU_PATCHES], bool) {
        let n = w.n_patches as usize;
        let mut chosen = [usize::MAX; FMU_PATCHES];
        let m;
        if n <= FMU_PATCHES {
            for (j, c) in chosen.iter_mut().enumerate().take(n) {
                *c = j;
            }
            m = n;
        } else {
            // two largest normal forces, kept in field-side order
            let mut best = [0usize, 1usize];
            for j in 0..n {
                let nj = w.patches[j].normal;
                if j >= 2 {
                    let weakest = if w.patches[best[0]].normal <= w.patches[best[1]].normal {
                        0
                    } else {
                        1
                    };
                    if nj > w.patches[best[weakest]].normal {
                        best[weakest] = j;
                    }
                }
            }
            best.sort_unstable();
            chosen = best;
            m = 2;
        }
        let prev = self.slots[s];
        let y = |j: usize| w.patches[chosen[j]].y_wheel;
        // enumerate the assignments of chosen patches to slots (≤ 2 × 2)
        let mut best: ([Option<usize>; FMU_PATCHES], usize, f64) = ([None; FMU_PATCHES], 0, 0.0);
        let options: &[[Option<usize>; 2]] = &[
            [None, None],
            [Some(0), None],
            [None, Some(0)],
            [Some(1), None],
            [None, Some(1)],
            [Some(0), Some(1)],
            [Some(1), Some(0)],
        ];
        for opt in options {
            let mut ok = true;
            let mut matched = 0;
            let mut dist = 0.0;
            for k in 0..FMU_PATCHES {
                if let Some(j) = opt[k] {
                    match prev[k] {
                        Some(py) if j < m && (y(j) - py).abs() <= TRACK_TOLERANCE_M => {
                            matched += 1;
                            dist += (y(j) - py).abs();
                        }
                        _ => ok = false,
                    }
                }
            }
            if ok && (matched > best.1 || (matched == best.1 && matched > 0 && dist < best.2)) {
                best = (*opt, matched, dist);
            }
        }
        let mut slots = best.0;
        // the rest take the free slots, field side first
        for j in 0..m {
            if slots.contains(&Some(j)) {
                continue;
            }
            if let Some(k) = slots.iter().position(|x| x.is_none()) {
                slots[k] = Some(j);
            }
        }
        let mut out = [None; FMU_PATCHES];
        for k in 0..FMU_PATCHES {
            out[k] = slots[k].map(|j| chosen[j]);
            self.slots[s][k] = slots[k].map(y);
        }
        (out, n > FMU_PATCHES)
    }
}

/// Everything an FMU state saves: the instance's live values are one, a saved state a copy.
#[derive(Debug, PartialEq)]
pub struct Snapshot {
    state: State,
    /// The Real values, by position in the variable table (not by value reference).
    reals: Vec<f64>,
    ints: Vec<i32>,
    strings: Vec<CString>,
    tracker: Tracker,
    guess: Option<Guess>,
    /// Model exchange, continuous-time mode: the warm start the last evaluation leaves, taken
    /// over as `guess` at the next completed integrator step. Between completed steps every
    /// evaluation starts from `guess`, so that its result depends on its inputs and the last
    /// accepted point only, never on the integrator's trial stages.
    stage_guess: Option<Guess>,
    dirty: bool,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    last_status: u32,
    /// The accumulated wear.
    wear: WearState,
    /// Model exchange: the time up to which the wear and distance are accumulated (the last
    /// completed integrator step or event); co-simulation: the time.
    step_start: f64,
    /// Model exchange: the completed step before that (SetTime may go back to it).
    prev_step_start: f64,
    /// Model exchange: the patch tracking of the last accepted point; in continuous-time mode
    /// every evaluation numbers its patches from it (as `guess` for the warm start).
    tracker_accepted: Tracker,
    /// Model exchange: a profile update is due, to be made at the next event.
    update_pending: bool,
    /// Saved by a model-exchange instance (a state restores only into its own interface).
    me: bool,
}

/// Field by field, so that `clone_from` reuses the target's buffers: GetFMUstate into a state the
/// host already holds (FMI 2.0 §2.1.8, FMI 3.0 `fmi3GetFMUState`) and SetFMUstate then allocate
/// nothing, and a host that keeps a ring of states (the vehicle run's rollback saves one per
/// wheelset and step, four to eight) no longer pays an allocation and a free of the ≈ 2 500
/// values for each.
impl Clone for Snapshot {
    fn clone(&self) -> Self {
        Snapshot {
            state: self.state,
            reals: self.reals.clone(),
            ints: self.ints.clone(),
            strings: self.strings.clone(),
            tracker: self.tracker,
            guess: self.guess,
            stage_guess: self.stage_guess,
            dirty: self.dirty,
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            last_status: self.last_status,
            wear: self.wear.clone(),
            step_start: self.step_start,
            prev_step_start: self.prev_step_start,
            tracker_accepted: self.tracker_accepted,
            update_pending: self.update_pending,
            me: self.me,
        }
    }

    fn clone_from(&mut self, o: &Self) {
        // every field named: a new one is a compile error here until it is copied
        let Snapshot {
            state,
            reals,
            ints,
            strings,
            tracker,
            guess,
            stage_guess,
            dirty,
            time,
            start_time,
            stop_time,
            last_status,
            wear,
            step_start,
            prev_step_start,
            tracker_accepted,
            update_pending,
            me,
        } = self;
        *state = o.state;
        reals.clone_from(&o.reals);
        ints.clone_from(&o.ints);
        // a CString's clone_from allocates: the strings (parameters) rarely change
        if *strings != o.strings {
            strings.clone_from(&o.strings);
        }
        *tracker = o.tracker;
        *guess = o.guess;
        *stage_guess = o.stage_guess;
        *dirty = o.dirty;
        *time = o.time;
        *start_time = o.start_time;
        *stop_time = o.stop_time;
        *last_status = o.last_status;
        wear.clone_from(&o.wear);
        *step_start = o.step_start;
        *prev_step_start = o.prev_step_start;
        *tracker_accepted = o.tracker_accepted;
        *update_pending = o.update_pending;
        *me = o.me;
    }
}

const STATE_MAGIC: &[u8; 8] = b"WRWFMU2\0";
/// 3 since the load solves' warm start (the creep forces' vertical parts) is saved; 4 since it
/// keeps the inputs' z and roll of the solve it starts from, the load roots' derivative gains and
/// the loads, stiffnesses and arms that predict the next pose; 5 since it ends with a checksum.
/// 6 since model exchange: the new states, the interface, the times the accumulation reached,
/// the stage warm start and patch tracking, a pending update. 7 since the warm start carries the
/// lateral input and the pose's slope against it; 8 since it follows the rails' vertical
/// displacements instead of the z and roll inputs.
const STATE_VERSION: u32 = 8;

/// FNV-1a (64 bit) of `bytes`: the checksum a serialised state ends with. Every step is a
/// bijection of the hash, so a change of any one byte is always detected; any other corruption
/// passes with a probability of 2⁻⁶⁴.
pub fn checksum(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// `x` within [lo, hi] (NaN is not), or the message naming `what`.
fn in_range(what: &dyn std::fmt::Display, x: f64, lo: f64, hi: f64) -> Result<(), String> {
    if x >= lo && x <= hi {
        Ok(())
    } else {
        Err(format!(
            "{what} = {x} lies outside its range [{lo}, {hi}]: not a state this FMU saved (corrupted?)"
        ))
    }
}

/// Whether every value of `xs` lies in [lo, hi] (NaN does not): a branch-free count of the
/// values outside, which the compiler vectorises.
fn within(xs: &[f64], lo: f64, hi: f64) -> bool {
    xs.iter()
        .map(|&x| !((x >= lo) & (x <= hi)) as usize)
        .sum::<usize>()
        == 0
}

/// The index of each value reference in the variable table, per type. A Real's value lives at
/// its index in [`Snapshot`]'s `reals`.
struct Index {
    real: Vec<u16>,
    int: Vec<u16>,
    string: Vec<u16>,
}

const NONE: u16 = u16::MAX;

impl Index {
    fn new(vars: &[Var]) -> Index {
        let mut ix = Index {
            real: vec![NONE; REAL_VR_END as usize],
            int: vec![NONE; (INT_VR.1 - INT_VR.0) as usize],
            string: vec![NONE; (STR_VR.1 - STR_VR.0) as usize],
        };
        for (i, v) in vars.iter().enumerate() {
            let (tab, off) = match v.ty {
                VarType::Real => (&mut ix.real, v.vr),
                VarType::Integer | VarType::Enumeration(_) => (&mut ix.int, v.vr - INT_VR.0),
                VarType::String => (&mut ix.string, v.vr - STR_VR.0),
            };
            tab[off as usize] = i as u16;
        }
        ix
    }

    /// Where the value of the Real `vr` lives (a value reference of the table).
    #[inline]
    fn slot(&self, vr: u32) -> usize {
        self.real[vr as usize] as usize
    }
}

/// Where the wear arrays' values live: the slot of element 1 of array a of wheel s (the elements
/// are consecutive in the table).
fn array_slots(index: &Index) -> [[usize; 6]; 2] {
    let arrays = WearArray::ALL;
    std::array::from_fn(|s| {
        std::array::from_fn(|a| {
            let first = index.slot(array_vr(s, arrays[a], 1));
            debug_assert!(
                (1..=WEAR_POINTS).all(|i| index.slot(array_vr(s, arrays[a], i)) == first + i - 1),
                "array elements must be consecutive in the table"
            );
            first
        })
    })
}

/// An FMU instance.
pub struct Instance {
    adapter: &'static Adapter,
    interface: Interface,
    /// Scratch copies of the values an evaluation writes, for the directional derivatives
    /// (allocated once).
    probe: (Vec<f64>, Vec<i32>),
    /// While set, evaluations log nothing (the derivatives' evaluations at perturbed inputs).
    quiet: bool,
    name: String,
    logger: LogFn,
    log_on: [bool; LOG_CATEGORIES.len()],
    resources: Option<PathBuf>,
    vars: Vec<Var>,
    index: Index,
    guid: String,
    evaluator: Option<Evaluator>,
    /// The wear grids' geometry of the evaluator's (unworn) wheels.
    wear_geo: Option<WearGeometry>,
    params_dirty: bool,
    /// The evaluator's wheels may not be those the wear state's profile updates made (after
    /// SetFMUState or Reset): set them before the next evaluation.
    wheels_dirty: bool,
    /// [`array_slots`].
    arrays: [[usize; 6]; 2],
    /// The Real outputs and their documented ranges: runs of consecutive slots with one range
    /// and one kind, (slots, min, max, evaluated): `evaluated` runs are written by an evaluation
    /// (direct feedthrough), the others only by a step (the sums over the steps: distance, the
    /// accumulated wear), so each is checked after what writes it.
    ranges: Vec<(std::ops::Range<usize>, f64, f64, bool)>,
    /// Everything an FMU state saves.
    v: Snapshot,
}

/// What went wrong in instantiation.
pub type InstantiateError = String;

impl Instance {
    /// An instance for the adapter's standard: `token` must be its GUID or instantiation token;
    /// `resources` is the resource folder (none: profile files only by absolute path).
    pub fn new(
        adapter: &'static Adapter,
        interface: Interface,
        name: &str,
        token: &str,
        resources: Option<PathBuf>,
        logger: LogFn,
        logging_on: bool,
    ) -> Result<Instance, (LogFn, InstantiateError)> {
        let own = (adapter.token)();
        if token != own {
            let msg = format!(
                "{}: the {} {token:?} is not this FMU's {own}: the model description and the binary do not belong together",
                (adapter.name)(Call::Instantiate(interface)),
                adapter.token_name
            );
            return Err((logger, msg));
        }
        let vars = variables();
        let index = Index::new(&vars);
        let arrays = array_slots(&index);
        let n_vars = vars.len();
        // runs of consecutive outputs with one range (the wear arrays are 201 values each)
        let mut ranges: Vec<(std::ops::Range<usize>, f64, f64, bool)> = Vec::new();
        for (k, v) in vars.iter().enumerate() {
            if v.causality != Causality::Output || v.ty != VarType::Real {
                continue;
            }
            let (lo, hi) = (
                v.min.unwrap_or(f64::NEG_INFINITY),
                v.max.unwrap_or(f64::INFINITY),
            );
            let evaluated = v.dependence.feedthrough();
            match ranges.last_mut() {
                Some((run, a, b, e)) if run.end == k && *a == lo && *b == hi && *e == evaluated => {
                    run.end = k + 1
                }
                _ => ranges.push((k..k + 1, lo, hi, evaluated)),
            }
        }
        let mut inst = Instance {
            adapter,
            interface,
            probe: (vec![0.0; n_vars], vec![0; (INT_VR.1 - INT_VR.0) as usize]),
            quiet: false,
            name: name.to_string(),
            logger,
            log_on: [true, true, logging_on, false],
            resources,
            index,
            guid: own,
            vars,
            evaluator: None,
            wear_geo: None,
            params_dirty: true,
            wheels_dirty: false,
            arrays,
            ranges,
            v: Snapshot {
                state: State::Instantiated,
                reals: vec![0.0; n_vars],
                ints: vec![0; (INT_VR.1 - INT_VR.0) as usize],
                strings: vec![CString::default(); (STR_VR.1 - STR_VR.0) as usize],
                tracker: Tracker::default(),
                guess: None,
                stage_guess: None,
                dirty: true,
                time: 0.0,
                start_time: 0.0,
                stop_time: None,
                last_status: 0,
                wear: WearState::new(WEAR_POINTS),
                step_start: 0.0,
                prev_step_start: 0.0,
                tracker_accepted: Tracker::default(),
                update_pending: false,
                me: interface == Interface::ModelExchange,
            },
        };
        inst.set_start_values();
        if let Some(r) = &inst.resources {
            if !r.is_dir() {
                let msg = format!(
                    "{}: the resource folder {} does not exist: profile files named in parameters cannot be found there",
                    inst.name(Call::Instantiate(interface)),
                    r.display()
                );
                inst.log(Status::Warning, LOG_WARNING, &msg);
            }
        }
        Ok(inst)
    }

    /// The instance name.
    pub fn instance_name(&self) -> &str {
        &self.name
    }

    /// The name of function `f` in the adapter's standard.
    pub fn name(&self, f: impl Func) -> &'static str {
        f.name(self.adapter)
    }

    /// The name of the current state in the adapter's standard.
    pub fn state_name(&self) -> &'static str {
        (self.adapter.state_name)(self.v.state)
    }

    /// The names of the states in `mask`, in the adapter's standard.
    fn state_names(&self, mask: u8) -> String {
        let v: Vec<&str> = State::ALL
            .iter()
            .filter(|s| mask & s.bit() != 0)
            .map(|&s| (self.adapter.state_name)(s))
            .collect();
        v.join(", ")
    }

    /// The state.
    pub fn state(&self) -> State {
        self.v.state
    }

    /// The resource folder, if any.
    pub fn resources(&self) -> Option<&std::path::Path> {
        self.resources.as_deref()
    }

    fn set_start_values(&mut self) {
        for (k, v) in self.vars.iter().enumerate() {
            match (&v.start, v.ty) {
                (Some(Start::Real(x)), VarType::Real) => self.v.reals[k] = *x,
                (Some(Start::Integer(i)), _) => self.v.ints[(v.vr - INT_VR.0) as usize] = *i,
                (Some(Start::String(s)), _) => {
                    self.v.strings[(v.vr - STR_VR.0) as usize] =
                        CString::new(s.as_str()).unwrap_or_default()
                }
                (None, VarType::Real) => self.v.reals[k] = 0.0,
                (None, _) => self.v.ints[(v.vr - INT_VR.0) as usize] = 0,
                _ => {}
            }
        }
        self.clear_wear();
        self.params_dirty = true;
        self.v.dirty = true;
    }

    /// No wear accumulated; the model goes back to the unworn wheels if it ran on worn ones.
    fn clear_wear(&mut self) {
        if self.v.wear.updates > 0 {
            self.wheels_dirty = true;
        }
        self.v.wear.clear();
    }

    /// Log through the importer's logger; category index into [`LOG_CATEGORIES`].
    pub fn log(&self, status: Status, category: usize, msg: &str) {
        if self.log_on[category] {
            (self.logger)(status, LOG_CATEGORIES[category].0, msg);
        }
    }

    /// Log that argument `what` of `f` is a NULL pointer; `Error`.
    pub fn null_arg(&self, f: impl Func, what: &str) -> Status {
        self.error(f, &format!("argument {what} is a NULL pointer"))
    }

    /// Log an error of `f`, prefixed with its name (always reported); `Error`.
    pub fn error(&self, f: impl Func, msg: &str) -> Status {
        self.log(
            Status::Error,
            LOG_ERROR,
            &format!("{}: {msg}", self.name(f)),
        );
        Status::Error
    }

    /// Whether debug-logging a call is on (the caller formats only then).
    pub fn logs_calls(&self) -> bool {
        self.log_on[LOG_CALLS]
    }

    /// Log a call by its function name (category logCalls).
    pub fn log_call(&self, func: &str) {
        self.log(
            Status::Ok,
            LOG_CALLS,
            &format!("{func} (state {})", self.state_name()),
        );
    }

    /// Check that `call` may be called now (in a state the adapter allows it in); logs and
    /// returns `false` if not.
    pub fn allowed(&self, call: Call) -> bool {
        self.allowed_in(call, (self.adapter.allowed)(call))
    }

    /// Check that `f` (a function of the adapter's own) may be called now, in the states
    /// `mask`; logs and returns `false` if not.
    pub fn allowed_in(&self, f: impl Func, mask: u8) -> bool {
        if mask & self.v.state.bit() != 0 {
            return true;
        }
        self.error(
            f,
            &format!(
                "not allowed in state {} (allowed in: {})",
                self.state_name(),
                self.state_names(mask)
            ),
        );
        false
    }

    /// After a panic inside a call: log it and go to the Error state.
    pub fn on_panic(&mut self, func: &'static str, what: &str) {
        self.v.state = State::Error;
        self.quiet = false;
        self.error(
            func,
            &format!(
                "internal error (a Rust panic, caught at the FMI boundary): {what}; the instance is now in state {} ({} recovers)",
                self.state_name(),
                self.name(Call::Reset)
            ),
        );
    }

    /// SetDebugLogging: the debug categories on or off, all of them or those named.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Status {
        const F: Call = Call::SetDebugLogging;
        if !self.allowed(F) {
            return Status::Error;
        }
        if categories.is_empty() {
            self.log_on[LOG_EVENTS] = on;
            self.log_on[LOG_CALLS] = false;
            return Status::Ok;
        }
        for c in categories {
            if *c == "logAll" {
                self.log_on[LOG_EVENTS] = on;
                self.log_on[LOG_CALLS] = on;
                continue;
            }
            match LOG_CATEGORIES.iter().position(|(n, _)| n == c) {
                Some(LOG_ERROR) | Some(LOG_WARNING) => {} // always on
                Some(k) => self.log_on[k] = on,
                None => {
                    let names: Vec<&str> = LOG_CATEGORIES.iter().map(|c| c.0).collect();
                    return self.error(
                        F,
                        &format!(
                            "unknown log category {c:?} (known: {}, logAll)",
                            names.join(", ")
                        ),
                    );
                }
            }
        }
        Status::Ok
    }

    /// SetupExperiment: the start and stop time.
    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Status {
        const F: Call = Call::SetupExperiment;
        if !self.allowed(F) {
            return Status::Error;
        }
        if !start.is_finite() {
            return self.error(F, &format!("startTime = {start} is not finite"));
        }
        if let Some(s) = stop {
            if s.is_nan() || s < start {
                return self.error(F, &format!("stopTime = {s} is before startTime = {start}"));
            }
        }
        self.v.start_time = start;
        self.v.time = start;
        self.v.step_start = start;
        self.v.prev_step_start = start;
        self.v.stop_time = stop;
        Status::Ok
    }

    /// EnterInitializationMode.
    pub fn enter_initialization_mode(&mut self) -> Status {
        if !self.allowed(Call::EnterInitializationMode) {
            return Status::Error;
        }
        self.v.state = State::InitializationMode;
        self.v.time = self.v.start_time;
        Status::Ok
    }

    /// ExitInitializationMode: build the model from the parameters and evaluate the outputs at
    /// the start time.
    pub fn exit_initialization_mode(&mut self) -> Status {
        const F: Call = Call::ExitInitializationMode;
        if !self.allowed(F) {
            return Status::Error;
        }
        let mut status = self.outputs_status();
        if self.v.dirty || self.params_dirty {
            match self.evaluate(F) {
                Ok(s) => status = s,
                Err(s) => return s,
            }
        }
        self.v.state = match self.interface {
            Interface::CoSimulation => State::StepComplete,
            Interface::ModelExchange => State::EventMode,
        };
        self.v.step_start = self.v.time;
        self.v.prev_step_start = self.v.time;
        status
    }

    /// Terminate.
    pub fn terminate(&mut self) -> Status {
        const F: Call = Call::Terminate;
        if !self.allowed(F) {
            return Status::Error;
        }
        // model exchange: the wear and distance of the way since the last completed step
        if self.v.state == State::ContinuousTimeMode {
            if let Err(s) = self.complete_to_now(F) {
                return s;
            }
        }
        self.v.state = State::Terminated;
        Status::Ok
    }

    /// Reset: back to Instantiated with the start values (the model is kept if the
    /// parameters come back the same).
    pub fn reset(&mut self) -> Status {
        if !self.allowed(Call::Reset) {
            return Status::Error;
        }
        self.set_start_values();
        self.v.state = State::Instantiated;
        self.v.tracker = Tracker::default();
        self.v.guess = None;
        self.v.stage_guess = None;
        self.v.time = 0.0;
        self.v.start_time = 0.0;
        self.v.stop_time = None;
        self.v.last_status = 0;
        self.v.step_start = 0.0;
        self.v.prev_step_start = 0.0;
        self.v.update_pending = false;
        self.v.tracker_accepted = Tracker::default();
        self.quiet = false;
        Status::Ok
    }

    fn parameters(&self) -> Result<Parameters, String> {
        let mut p = Parameters::default();
        for d in REAL_PARAMS {
            (d.set)(&mut p, self.v.reals[self.index.slot(d.vr)]);
        }
        for d in INT_PARAMS {
            let v = self.v.ints[(d.vr - INT_VR.0) as usize];
            if !(d.set)(&mut p, v) {
                return Err(format!(
                    "parameter {} = {v} is not one of its items",
                    d.name
                ));
            }
        }
        for d in STR_PARAMS {
            let s = &self.v.strings[(d.vr - STR_VR.0) as usize];
            match s.to_str() {
                Ok(t) => (d.set)(&mut p, t.to_string()),
                Err(_) => return Err(format!("parameter {} is not valid UTF-8", d.name)),
            }
        }
        Ok(p)
    }

    /// The model for the current parameters, on the wheels the wear state's profile updates made.
    fn ensure_model(&mut self, func: Call) -> Result<(), Status> {
        if self.params_dirty || self.evaluator.is_none() {
            self.build_model(func)?;
        }
        if self.wheels_dirty {
            self.set_wheels_from_state(func)?;
        }
        Ok(())
    }

    fn build_model(&mut self, func: Call) -> Result<(), Status> {
        let p = match self.parameters() {
            Ok(p) => p,
            Err(e) => {
                self.v.state = State::Error;
                return Err(self.error(func, &e));
            }
        };
        if !self.evaluator.as_ref().is_some_and(|e| *e.params() == p) {
            match Evaluator::new(&p, self.resources.as_deref()) {
                Ok(e) => {
                    // the tracking and the solves' start stay: they belong to the values (a
                    // restored FMU state brings its own), and setting a parameter clears them
                    self.wear_geo = Some(WearGeometry::new([
                        e.model().wear_grid(0),
                        e.model().wear_grid(1),
                    ]));
                    self.evaluator = Some(e);
                    self.wheels_dirty = self.v.wear.updates > 0;
                }
                Err(e) => {
                    self.evaluator = None;
                    self.wear_geo = None;
                    self.v.state = State::Error;
                    return Err(self.error(func, &e));
                }
            }
        }
        self.params_dirty = false;
        self.write_grid();
        self.write_accumulated();
        Ok(())
    }

    /// Put the model on the wheels of the wear state: the unworn ones before the first profile
    /// update, else those worn by the depth at the last update (as that update made them).
    fn set_wheels_from_state(&mut self, func: Call) -> Result<(), Status> {
        let w = &self.v.wear;
        let r = match (self.evaluator.as_mut(), self.wear_geo.as_mut()) {
            (Some(ev), _) if w.updates == 0 && !ev.is_worn() => Ok(()),
            (Some(ev), _) if w.updates == 0 => {
                let unworn = ev.unworn_wheels().clone();
                ev.set_wheels(unworn)
            }
            (Some(ev), Some(geo)) => {
                let smoothing = ev.params().wear_smoothing * 1e3;
                let label = update_label(w.updates, w.rolled_at_update);
                geo.worn_wheels(ev.unworn_wheels(), &w.depth_at_update, smoothing, &label)
                    .and_then(|wheels| ev.set_wheels(wheels))
            }
            _ => Err("no model".to_string()),
        };
        match r {
            Ok(()) => {
                self.wheels_dirty = false;
                Ok(())
            }
            Err(e) => {
                self.v.state = State::Error;
                let k = self.v.wear.updates;
                Err(self.error(
                    func,
                    &format!(
                        "the wheels of the FMU state (after {k} profile updates) cannot be rebuilt: {e}"
                    ),
                ))
            }
        }
    }

    /// The wear grids (calculated parameters): y_p of each wheel's grid points.
    fn write_grid(&mut self) {
        let Some(geo) = self.wear_geo.as_ref() else {
            return;
        };
        for s in 0..2 {
            let base = self.arrays[s][WearArray::Grid as usize];
            for (o, y) in self.v.reals[base..base + WEAR_POINTS]
                .iter_mut()
                .zip(geo.lateral(s))
            {
                *o = y * 1e-3;
            }
        }
    }

    /// The outputs derived from the accumulated depth: `S.wearDepth[i]`, the worn profile, the
    /// largest depth, the worn area and mass, `profileUpdates`. Allocates nothing.
    fn write_accumulated(&mut self) {
        for s in 0..2 {
            self.write_wear_points(s, (0, WEAR_POINTS));
        }
        self.v.ints[(VR_PROFILE_UPDATES - INT_VR.0) as usize] = self.v.wear.updates as i32;
    }

    /// `S.wearDepth[i]` and the worn profile at the grid points `band` of wheel s, and the
    /// wheel's largest depth, worn area and mass. Allocates nothing.
    #[inline(never)] // measured by function (docs/performance.md)
    fn write_wear_points(&mut self, s: usize, band: (usize, usize)) {
        let (Some(geo), Some(ev)) = (self.wear_geo.as_ref(), self.evaluator.as_ref()) else {
            return;
        };
        let depth = &self.v.wear.depth[s];
        let sum = geo.summary(s, depth, self.v.wear.depth_band[s], ev.params().density);
        for o in WHEEL_WEAR_OUTPUTS {
            self.v.reals[self.index.slot(wheel_vr(s, o.q))] = (o.get)(&sum);
        }
        let [d0, y0, z0] = [WearArray::Depth, WearArray::ProfileY, WearArray::ProfileZ]
            .map(|a| self.arrays[s][a as usize]);
        for (i, &d) in depth.iter().enumerate().take(band.1).skip(band.0) {
            let p = geo.worn_point(s, i, d);
            self.v.reals[d0 + i] = d * 1e-3;
            self.v.reals[y0 + i] = p[0] * 1e-3;
            self.v.reals[z0 + i] = p[1] * 1e-3;
        }
    }

    /// After an evaluation: the depth per revolution and ω it leaves for the next step, and the
    /// rigid slip on the contact trace. Allocates nothing.
    #[inline(never)] // measured by function (docs/performance.md)
    fn write_wear_of_evaluation(&mut self, omega: f64) {
        let Some(ev) = self.evaluator.as_ref() else {
            return;
        };
        let m = ev.model();
        self.v
            .wear
            .set_rate([m.wear_per_revolution(0), m.wear_per_revolution(1)], omega);
        for s in 0..2 {
            let base = self.arrays[s][WearArray::RigidSlip as usize];
            self.v.reals[base..base + WEAR_POINTS].copy_from_slice(m.rigid_slip_trace(s));
        }
    }

    /// A step of `h` s at `speed`: the wear of the revolutions turned added, the increment and
    /// the accumulated outputs written. Allocates nothing.
    #[inline(never)] // measured by function (docs/performance.md)
    fn accumulate_wear(&mut self, speed: f64, h: f64) {
        let scale = self
            .evaluator
            .as_ref()
            .map_or(1.0, |e| e.params().wear_scale);
        let f = self.v.wear.step(h, speed, scale);
        for s in 0..2 {
            let base = self.arrays[s][WearArray::Increment as usize];
            for (o, r) in self.v.reals[base..base + WEAR_POINTS]
                .iter_mut()
                .zip(&self.v.wear.rate[s])
            {
                *o = r * f * 1e-3;
            }
            // the depth changed only in the rate's band
            if f != 0.0 {
                self.write_wear_points(s, self.v.wear.rate_band[s]);
            }
        }
    }

    fn profile_update_due(&self) -> bool {
        let Some(ev) = &self.evaluator else {
            return false;
        };
        let p = ev.params();
        self.v.wear.update_due(
            p.profile_update,
            p.profile_update_distance,
            p.profile_update_depth,
        )
    }

    /// The profile update after a step: the worn wheels from the unworn ones and the total depth,
    /// the model rebuilt on them; the next evaluation runs on them. Allocates.
    fn profile_update(&mut self, func: Call) -> Result<(), Status> {
        let w = &self.v.wear;
        let k = w.updates + 1;
        let label = update_label(k, w.rolled);
        let r = match (self.evaluator.as_mut(), self.wear_geo.as_mut()) {
            (Some(ev), Some(geo)) => {
                let smoothing = ev.params().wear_smoothing * 1e3;
                geo.worn_wheels(ev.unworn_wheels(), &w.depth, smoothing, &label)
                    .and_then(|wheels| ev.set_wheels(wheels))
            }
            _ => Err("no model".to_string()),
        };
        if let Err(e) = r {
            self.v.state = State::Error;
            return Err(self.error(
                func,
                &format!(
                    "at t = {} s: profile update {k} after {} m rolled failed: {e}",
                    self.v.time, self.v.wear.rolled
                ),
            ));
        }
        self.v.wear.mark_update();
        self.v.dirty = true;
        self.v.ints[(VR_PROFILE_UPDATES - INT_VR.0) as usize] = k as i32;
        if self.log_on[LOG_EVENTS] {
            let msg = format!(
                "t = {} s: profile update {k} after {} m rolled: the contact runs on the worn wheels now (largest depth {:.6} m)",
                self.v.time,
                self.v.wear.rolled,
                self.v
                    .wear
                    .depth
                    .iter()
                    .flatten()
                    .fold(0.0f64, |a, &b| a.max(b))
                    * 1e-3
            );
            self.log(Status::Ok, LOG_EVENTS, &msg);
        }
        Ok(())
    }

    /// The inputs as a state (every field of it is an input). Allocates nothing.
    pub fn input_state(&self) -> WrwState {
        let mut st = WrwState::default();
        for d in INPUTS {
            (d.set)(&mut st, self.v.reals[self.index.slot(d.vr)]);
        }
        st
    }

    /// Evaluate the model at the current inputs and write the outputs. Returns the status the
    /// calling function reports: `Warning` when a quasi-static solve did not converge (logged every
    /// time, with how far the loads were missed), else `Ok`. A warm-started solve (from the previous
    /// step's solution) that does not converge is repeated from the inputs' pose, so that the
    /// result does not depend on where the previous step was (the sweep direction).
    fn evaluate(&mut self, func: Call) -> Result<Status, Status> {
        self.ensure_model(func)?;
        let st = self.input_state();
        let Some(ev) = self.evaluator.as_mut() else {
            return Err(self.error(func, "no model"));
        };
        let mut used = self.v.guess;
        let mut res = ev.evaluate(&st, used);
        if used.is_some() && matches!(&res, Ok(r) if r.status & STATUS_NOT_CONVERGED != 0) {
            used = None;
            res = ev.evaluate(&st, None);
        }
        match res {
            Ok(r) => {
                let per_wheel = ev.params().normal_mode;
                let next = ev.guess_after(&st, &r, used.as_ref());
                if self.v.state == State::ContinuousTimeMode {
                    self.v.stage_guess = next;
                } else {
                    self.v.guess = next;
                    self.v.stage_guess = next;
                }
                self.write_outputs(&r);
                self.write_wear_of_evaluation(r.solved_omega);
                self.check_output_ranges(func, true)?;
                self.v.dirty = false;
                if r.status & STATUS_NOT_CONVERGED != 0 {
                    let msg = not_converged_message(self.v.time, &st, &r, per_wheel);
                    self.log(Status::Warning, LOG_WARNING, &msg);
                    return Ok(Status::Warning);
                }
                Ok(Status::Ok)
            }
            Err(e) => {
                self.v.state = State::Error;
                Err(self.error(
                    func,
                    &format!("at t = {} s: {}", self.v.time, e.message(false)),
                ))
            }
        }
    }

    /// Every Real output within its documented range (the model description's min/max): one
    /// outside it (or NaN) means the state lies beyond the model's validity, and it is refused
    /// (state Error) rather than reported. Allocates nothing unless it fails.
    fn check_output_ranges(&mut self, func: Call, evaluated: bool) -> Result<(), Status> {
        // a branch-free pass over each run (vectorised); the value at fault is looked for only
        // when a run fails (NaN fails both comparisons)
        let reals = &self.v.reals;
        let Some((run, lo, hi, _)) = self
            .ranges
            .iter()
            .find(|(run, lo, hi, e)| *e == evaluated && !within(&reals[run.clone()], *lo, *hi))
        else {
            return Ok(());
        };
        let (lo, hi) = (*lo, *hi);
        let k = run
            .clone()
            .find(|&k| !(reals[k] >= lo && reals[k] <= hi))
            .unwrap_or(run.start);
        self.v.state = State::Error;
        Err(self.error(
            func,
            &format!(
                "at t = {} s: output {} = {} lies outside its documented range [{lo}, {hi}]: the inputs describe a state beyond the model's validity (docs/fmu.md, Limits)",
                self.v.time, self.vars[k].name, self.v.reals[k]
            ),
        ))
    }

    fn write_outputs(&mut self, r: &WrwResult) {
        let mut status = r.status;
        for (s, w) in r.wheels.iter().enumerate() {
            for o in WHEEL_OUTPUTS {
                self.v.reals[self.index.slot(wheel_vr(s, o.q))] = (o.get)(w);
            }
            self.v.ints[(VR_PATCHES[s] - INT_VR.0) as usize] = w.n_patches as i32;
            if self.v.state == State::ContinuousTimeMode {
                // numbered from the accepted point, not from the integrator's last trial stage
                self.v.tracker.slots[s] = self.v.tracker_accepted.slots[s];
            }
            let before = self.v.tracker.slots[s];
            let (slots, more) = self.v.tracker.assign(s, w);
            if more {
                status |= STATUS_MORE_PATCHES;
            }
            for (k, slot) in slots.iter().enumerate() {
                for o in PATCH_OUTPUTS {
                    self.v.reals[self.index.slot(patch_vr(s, k + 1, o.q))] =
                        slot.map_or(0.0, |j| (o.get)(&w.patches[j]));
                }
            }
            if self.log_on[LOG_EVENTS] && !self.quiet {
                for k in 0..FMU_PATCHES {
                    let after = self.v.tracker.slots[s][k];
                    if before[k].is_some() != after.is_some() {
                        let side = ["left", "right"][s];
                        let msg = match after {
                            Some(y) => format!(
                                "t = {} s: {side} wheel, patch {} appeared at yWheel = {y:.5} m",
                                self.v.time,
                                k + 1
                            ),
                            None => format!(
                                "t = {} s: {side} wheel, patch {} disappeared",
                                self.v.time,
                                k + 1
                            ),
                        };
                        self.log(Status::Ok, LOG_EVENTS, &msg);
                    }
                }
            }
        }
        for o in WHEELSET_OUTPUTS {
            self.v.reals[self.index.slot(o.vr)] = (o.get)(r);
        }
        let new = status & !self.v.last_status;
        if new & STATUS_CLAMPED != 0 && !self.quiet {
            let msg = format!(
                "t = {} s: a negative wheel load was clamped to 0 N (reported when it first happens; see the output status)",
                self.v.time
            );
            self.log(Status::Warning, LOG_WARNING, &msg);
        }
        self.v.last_status = status;
        self.v.ints[(VR_STATUS - INT_VR.0) as usize] = status as i32;
        if self.v.state != State::ContinuousTimeMode {
            self.v.tracker_accepted = self.v.tracker;
        }
    }

    /// The status of the current outputs: `Warning` while they are those of a quasi-static solve
    /// that did not converge (status bit 4; the warning with the miss was logged when the solve
    /// was made), else `Ok`. Every getter of an output and every step on them returns it.
    fn outputs_status(&self) -> Status {
        if self.v.last_status & STATUS_NOT_CONVERGED != 0 {
            Status::Warning
        } else {
            Status::Ok
        }
    }

    /// DoStep: outputs at t + h for the inputs held over the step; `distance` += speed · h.
    pub fn do_step(&mut self, t: f64, h: f64) -> Status {
        const F: Call = Call::DoStep;
        if self.interface == Interface::ModelExchange {
            return self.error(
                F,
                &format!(
                    "this is a model-exchange instance: the importer's integrator advances it ({}, {})",
                    self.name(Call::SetTime),
                    self.name(Call::CompletedIntegratorStep)
                ),
            );
        }
        if !self.allowed(F) {
            return Status::Error;
        }
        if !(h.is_finite() && h >= 0.0) {
            return self.error(
                F,
                &format!("communicationStepSize = {h} must be ≥ 0 and finite"),
            );
        }
        let tol = 1e-9 * self.v.time.abs().max(1.0);
        if !(t.is_finite() && (t - self.v.time).abs() <= tol) {
            return self.error(
                F,
                &format!(
                    "currentCommunicationPoint = {t} s is not the FMU's time {} s",
                    self.v.time
                ),
            );
        }
        if let Some(stop) = self.v.stop_time {
            if t + h > stop + tol {
                return self.error(
                    F,
                    &format!("the step to {} s goes past stopTime = {stop} s", t + h),
                );
            }
        }
        let status = match self.up_to_date(F) {
            Ok(s) => s,
            Err(s) => return s,
        };
        if let Err(s) = self.advance(F, t, h) {
            return s;
        }
        self.v.time = t + h;
        self.v.step_start = self.v.time;
        self.v.prev_step_start = self.v.time;
        if self.profile_update_due() {
            if let Err(s) = self.profile_update(F) {
                return s;
            }
        }
        status
    }

    /// The outputs evaluated at the current inputs if an input or parameter was set since they
    /// were made, else the model built (a restored state's outputs stand: see `refresh`). The
    /// status of the outputs.
    fn up_to_date(&mut self, func: Call) -> Result<Status, Status> {
        if self.v.dirty {
            self.evaluate(func)
        } else {
            // the accumulation needs the model's parameters (the wear scale, the update policy)
            self.ensure_model(func)?;
            Ok(self.outputs_status())
        }
    }

    /// Accumulate `h` s from time `t` at the current evaluation's wear rate and speed: the
    /// distance and the wear (co-simulation: a communication step on held inputs; model
    /// exchange: a completed integrator step, at its end point's inputs). A step that would take
    /// an accumulated output out of its documented range is refused before anything changes:
    /// time, distance and the accumulated wear stay as they were. Allocates nothing.
    fn advance(&mut self, func: Call, t: f64, h: f64) -> Result<(), Status> {
        let speed = self.v.reals[self.index.slot(VR_SPEED)];
        let distance = self.v.reals[self.index.slot(VR_DISTANCE)] + speed * h;
        let scale = self
            .evaluator
            .as_ref()
            .map_or(1.0, |e| e.params().wear_scale);
        let (d_lo, d_hi) = DISTANCE_RANGE;
        let (w_lo, w_hi) = WEAR_DEPTH_RANGE;
        let (depth, increment) = self
            .v
            .wear
            .largest_after(self.v.wear.factor(h, scale), w_hi * 1e3);
        let refuse = if !(distance >= d_lo && distance <= d_hi) {
            Some(format!(
                "distance would be {distance} m, outside [{d_lo}, {d_hi}]"
            ))
        } else if !(depth * 1e-3 >= w_lo && depth * 1e-3 <= w_hi) {
            Some(format!(
                "the accumulated wear depth would reach {} m, outside [{w_lo}, {w_hi}]",
                depth * 1e-3
            ))
        } else if increment.is_nan() || increment * 1e-3 > w_hi {
            Some(format!(
                "the step's wear increment would be {} m, above {w_hi}",
                increment * 1e-3
            ))
        } else {
            None
        };
        if let Some(why) = refuse {
            self.v.state = State::Error;
            return Err(self.error(
                func,
                &format!(
                    "at t = {t} s: the step of {h} s is refused: {why}; nothing changed (time, distance and the accumulated wear are those before the call)"
                ),
            ));
        }
        self.v.reals[self.index.slot(VR_DISTANCE)] = distance;
        self.accumulate_wear(speed, h);
        self.check_output_ranges(func, false)
    }

    /// The FMU's time (s).
    pub fn time(&self) -> f64 {
        self.v.time
    }

    /// GetFMUState: a copy of the instance's state.
    pub fn get_state(&self) -> Result<Snapshot, Status> {
        if !self.allowed(Call::GetFMUState) {
            return Err(Status::Error);
        }
        Ok(self.v.clone())
    }

    /// GetFMUState into an existing snapshot.
    pub fn get_state_into(&self, s: &mut Snapshot) -> Status {
        if !self.allowed(Call::GetFMUState) {
            return Status::Error;
        }
        s.clone_from(&self.v);
        Status::Ok
    }

    /// SetFMUState.
    pub fn set_state(&mut self, s: &Snapshot) -> Status {
        if !self.allowed(Call::SetFMUState) {
            return Status::Error;
        }
        if let Err(e) = self.validate(s) {
            return self.error(Call::SetFMUState, &e);
        }
        let params_changed = REAL_PARAMS.iter().any(|d| {
            let k = self.index.slot(d.vr);
            self.v.reals[k].to_bits() != s.reals[k].to_bits()
        }) || self.v.ints != s.ints
            || self.v.strings != s.strings;
        if !self.v.wear.same_profiles(&s.wear) {
            self.wheels_dirty = true;
        }
        self.v.clone_from(s);
        if params_changed || self.evaluator.is_none() {
            self.params_dirty = true;
        }
        Status::Ok
    }

    /// SerializeFMUState's bytes.
    pub fn serialize(&self, s: &Snapshot) -> Vec<u8> {
        let mut b = Vec::with_capacity(4096);
        b.extend_from_slice(STATE_MAGIC);
        b.extend_from_slice(&STATE_VERSION.to_le_bytes());
        b.extend_from_slice(&(self.guid.len() as u32).to_le_bytes());
        b.extend_from_slice(self.guid.as_bytes());
        b.push(match s.state {
            State::Instantiated => 0,
            State::InitializationMode => 1,
            State::StepComplete => 2,
            State::Terminated => 3,
            State::Error => 4,
            State::EventMode => 5,
            State::ContinuousTimeMode => 6,
        });
        let f = |b: &mut Vec<u8>, x: f64| b.extend_from_slice(&x.to_bits().to_le_bytes());
        let opt = |b: &mut Vec<u8>, x: Option<f64>| {
            b.push(x.is_some() as u8);
            f(b, x.unwrap_or(0.0));
        };
        f(&mut b, s.time);
        f(&mut b, s.start_time);
        opt(&mut b, s.stop_time);
        f(&mut b, s.step_start);
        f(&mut b, s.prev_step_start);
        b.push(s.update_pending as u8);
        b.push(s.me as u8);
        b.push(s.dirty as u8);
        b.extend_from_slice(&s.last_status.to_le_bytes());
        for g in [&s.guess, &s.stage_guess] {
            write_guess(&mut b, g);
        }
        for t in [&s.tracker, &s.tracker_accepted] {
            for side in t.slots {
                for x in side {
                    opt(&mut b, x);
                }
            }
        }
        for (k, v) in self.vars.iter().enumerate() {
            match v.ty {
                VarType::Real => f(&mut b, s.reals[k]),
                VarType::Integer | VarType::Enumeration(_) => {
                    b.extend_from_slice(&s.ints[(v.vr - INT_VR.0) as usize].to_le_bytes())
                }
                VarType::String => {
                    let t = s.strings[(v.vr - STR_VR.0) as usize].as_bytes();
                    b.extend_from_slice(&(t.len() as u32).to_le_bytes());
                    b.extend_from_slice(t);
                }
            }
        }
        let w = &s.wear;
        for a in w.depth.iter().chain(&w.rate).chain(&w.depth_at_update) {
            b.extend_from_slice(&(a.len() as u32).to_le_bytes());
            for &x in a {
                f(&mut b, x);
            }
        }
        for x in [w.omega, w.rolled, w.rolled_at_update] {
            f(&mut b, x);
        }
        b.extend_from_slice(&w.updates.to_le_bytes());
        let sum = checksum(&b);
        b.extend_from_slice(&sum.to_le_bytes());
        b
    }

    /// Every value of a saved state within its range: each Real and Integer variable within its
    /// declared min/max (finite where none is declared), the times, the warm start and the patch
    /// tracker finite, the wear depths within [0, 1 m] and the rates ≥ 0, the distances within
    /// the range of `distance`. A state that fails is refused (DeserializeFMUState,
    /// SetFMUState): restored, it would give outputs outside their ranges with status OK.
    pub fn validate(&self, s: &Snapshot) -> Result<(), String> {
        let finite = |what: &dyn std::fmt::Display, x: f64| in_range(what, x, -f64::MAX, f64::MAX);
        finite(&"time", s.time)?;
        finite(&"the start time", s.start_time)?;
        if let Some(t) = s.stop_time {
            finite(&"the stop time", t)?;
        }
        // (the time may lie before step_start: an integrator goes back within its last step)
        in_range(
            &"the time the accumulation reached",
            s.step_start,
            s.start_time,
            f64::MAX,
        )?;
        in_range(
            &"the completed step before it",
            s.prev_step_start,
            s.start_time,
            s.step_start.min(s.time),
        )?;
        let me_state = matches!(s.state, State::EventMode | State::ContinuousTimeMode);
        if (s.me && s.state == State::StepComplete) || (!s.me && me_state) {
            return Err(format!(
                "state {} in a state of the other interface: not a state this FMU saved (corrupted?)",
                (self.adapter.state_name)(s.state)
            ));
        }
        if s.me != (self.interface == Interface::ModelExchange) {
            let kind = |me: bool| {
                if me {
                    "model-exchange"
                } else {
                    "co-simulation"
                }
            };
            return Err(format!(
                "the state was saved by a {} instance: this instance is a {} one",
                kind(s.me),
                kind(!s.me)
            ));
        }
        in_range(&"the last status", s.last_status as f64, 0.0, 65535.0)?;
        for g in s.guess.iter().chain(&s.stage_guess) {
            let all = [g.z, g.roll, g.omega, g.rail_z[0], g.rail_z[1], g.lateral]
                .into_iter()
                .chain(g.slope)
                .chain(g.creep_vertical)
                .chain(g.root_gain)
                .chain(g.loads)
                .chain(g.stiffness)
                .chain(g.arms);
            for x in all {
                finite(&"a value of the solver's warm start", x)?;
            }
        }
        for x in s
            .tracker
            .slots
            .iter()
            .chain(&s.tracker_accepted.slots)
            .flatten()
            .flatten()
        {
            finite(&"a patch tracker's yWheel", *x)?;
        }
        for (k, v) in self.vars.iter().enumerate() {
            let (lo, hi) = (v.min.unwrap_or(-f64::MAX), v.max.unwrap_or(f64::MAX));
            match v.ty {
                VarType::Real => in_range(&v.name, s.reals[k], lo, hi)?,
                VarType::Integer | VarType::Enumeration(_) => {
                    in_range(&v.name, s.ints[(v.vr - INT_VR.0) as usize] as f64, lo, hi)?
                }
                VarType::String => {}
            }
        }
        let w = &s.wear;
        let depth_mm = 1e3 * WEAR_DEPTH_RANGE.1;
        for (a, what) in w
            .depth
            .iter()
            .map(|a| (a, "the accumulated wear depth (mm)"))
            .chain(
                w.depth_at_update
                    .iter()
                    .map(|a| (a, "the wear depth at the last update (mm)")),
            )
        {
            for &x in a {
                in_range(&what, x, 0.0, depth_mm)?;
            }
        }
        for a in &w.rate {
            for &x in a {
                in_range(&"the wear rate (mm per revolution)", x, 0.0, depth_mm)?;
            }
        }
        finite(&"the wear state's ω", w.omega)?;
        in_range(&"the distance rolled", w.rolled, 0.0, DISTANCE_RANGE.1)?;
        in_range(
            &"the distance at the last update",
            w.rolled_at_update,
            0.0,
            w.rolled,
        )?;
        Ok(())
    }

    /// DeserializeFMUState: a snapshot from bytes; the message says what is wrong.
    pub fn deserialize(&self, bytes: &[u8]) -> Result<Snapshot, String> {
        let mut r = Reader { b: bytes, at: 0 };
        if r.take(8)? != STATE_MAGIC {
            return Err("not a serialised WheelRailWear FMU state (wrong magic bytes)".into());
        }
        let version = r.u32()?;
        if version == STATE_VERSION {
            let n = bytes.len();
            if n < 8 + 4 + 8 {
                return Err("the serialised state ends early (no checksum)".into());
            }
            let mut stored = [0u8; 8];
            stored.copy_from_slice(&bytes[n - 8..]);
            let (stored, computed) = (u64::from_le_bytes(stored), checksum(&bytes[..n - 8]));
            if stored != computed {
                return Err(format!(
                    "the serialised state is corrupted: its checksum {stored:016x} does not match its {} bytes ({computed:016x})",
                    n - 8
                ));
            }
            r.b = &bytes[..n - 8];
        }
        if version != STATE_VERSION {
            return Err(format!(
                "serialised state version {version}, this FMU reads version {STATE_VERSION}"
            ));
        }
        let n = r.u32()? as usize;
        let g = r.take(n)?;
        if g != self.guid.as_bytes() {
            return Err(format!(
                "the state was saved by an FMU with GUID {}, this one is {}",
                String::from_utf8_lossy(g),
                self.guid
            ));
        }
        let state = match r.u8()? {
            0 => State::Instantiated,
            1 => State::InitializationMode,
            2 => State::StepComplete,
            3 => State::Terminated,
            4 => State::Error,
            5 => State::EventMode,
            6 => State::ContinuousTimeMode,
            k => return Err(format!("invalid state code {k}")),
        };
        let time = r.f64()?;
        let start_time = r.f64()?;
        let stop_time = r.opt()?;
        let step_start = r.f64()?;
        let prev_step_start = r.f64()?;
        let update_pending = r.u8()? != 0;
        let me = r.u8()? != 0;
        let dirty = r.u8()? != 0;
        let last_status = r.u32()?;
        let guess = read_guess(&mut r)?;
        let stage_guess = read_guess(&mut r)?;
        let (mut tracker, mut tracker_accepted) = (Tracker::default(), Tracker::default());
        for t in [&mut tracker, &mut tracker_accepted] {
            for side in t.slots.iter_mut() {
                for x in side.iter_mut() {
                    *x = r.opt()?;
                }
            }
        }
        let mut s = Snapshot {
            state,
            reals: vec![0.0; self.v.reals.len()],
            ints: vec![0; self.v.ints.len()],
            strings: vec![CString::default(); self.v.strings.len()],
            tracker,
            guess,
            stage_guess,
            dirty,
            time,
            start_time,
            stop_time,
            last_status,
            wear: WearState::new(WEAR_POINTS),
            step_start,
            prev_step_start,
            tracker_accepted,
            update_pending,
            me,
        };
        for (k, v) in self.vars.iter().enumerate() {
            match v.ty {
                VarType::Real => s.reals[k] = r.f64()?,
                VarType::Integer | VarType::Enumeration(_) => {
                    s.ints[(v.vr - INT_VR.0) as usize] = r.u32()? as i32
                }
                VarType::String => {
                    let n = r.u32()? as usize;
                    let t = r.take(n)?;
                    s.strings[(v.vr - STR_VR.0) as usize] = CString::new(t)
                        .map_err(|_| format!("string {} contains a NUL byte", v.name))?;
                }
            }
        }
        let w = &mut s.wear;
        for a in w
            .depth
            .iter_mut()
            .chain(w.rate.iter_mut())
            .chain(w.depth_at_update.iter_mut())
        {
            let n = r.u32()? as usize;
            if n != a.len() {
                return Err(format!(
                    "the serialised wear state has {n} grid points, this FMU {}",
                    a.len()
                ));
            }
            for x in a.iter_mut() {
                *x = r.f64()?;
            }
        }
        w.omega = r.f64()?;
        w.rolled = r.f64()?;
        w.rolled_at_update = r.f64()?;
        w.updates = r.u32()?;
        w.rebuild_bands();
        if r.at != r.b.len() {
            return Err(format!(
                "{} bytes left over after the state",
                r.b.len() - r.at
            ));
        }
        self.validate(&s)?;
        Ok(s)
    }

    /// The time of the last successful step (FMI 2.0's fmi2LastSuccessfulTime, FMI 3.0's
    /// `lastSuccessfulTime` of fmi3DoStep).
    pub fn last_successful_time(&self) -> f64 {
        self.v.time
    }
}

/// Reads a serialised state.
struct Reader<'a> {
    b: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        if self.b.len() - self.at < n {
            return Err(format!(
                "the serialised state ends early (at byte {} of {})",
                self.at,
                self.b.len()
            ));
        }
        let s = &self.b[self.at..self.at + n];
        self.at += n;
        Ok(s)
    }
    fn u8(&mut self) -> Result<u8, String> {
        Ok(self.take(1)?[0])
    }
    fn u32(&mut self) -> Result<u32, String> {
        let t = self.take(4)?;
        Ok(u32::from_le_bytes([t[0], t[1], t[2], t[3]]))
    }
    fn f64(&mut self) -> Result<f64, String> {
        let t = self.take(8)?;
        let mut a = [0u8; 8];
        a.copy_from_slice(t);
        Ok(f64::from_bits(u64::from_le_bytes(a)))
    }
    fn opt(&mut self) -> Result<Option<f64>, String> {
        let some = self.u8()? != 0;
        let x = self.f64()?;
        Ok(some.then_some(x))
    }
}

/// A warm start in a serialised state: a flag, then its fields (zeros when absent).
fn write_guess(b: &mut Vec<u8>, g: &Option<Guess>) {
    b.push(g.is_some() as u8);
    let g = g.unwrap_or_default();
    for x in [
        g.z,
        g.roll,
        g.omega,
        g.creep_vertical[0],
        g.creep_vertical[1],
        g.rail_z[0],
        g.rail_z[1],
        g.root_gain[0],
        g.root_gain[1],
        g.loads[0],
        g.loads[1],
        g.stiffness[0],
        g.stiffness[1],
        g.arms[0],
        g.arms[1],
        g.lateral,
        g.slope[0],
        g.slope[1],
    ] {
        b.extend_from_slice(&x.to_bits().to_le_bytes());
    }
}

/// The warm start [`write_guess`] wrote.
fn read_guess(r: &mut Reader) -> Result<Option<Guess>, String> {
    let has = r.u8()? != 0;
    let (z, roll, omega) = (r.f64()?, r.f64()?, r.f64()?);
    let creep_vertical = [r.f64()?, r.f64()?];
    let rail_z = [r.f64()?, r.f64()?];
    let root_gain = [r.f64()?, r.f64()?];
    let loads = [r.f64()?, r.f64()?];
    let stiffness = [r.f64()?, r.f64()?];
    let arms = [r.f64()?, r.f64()?];
    let lateral = r.f64()?;
    let slope = [r.f64()?, r.f64()?];
    Ok(has.then_some(Guess {
        z,
        roll,
        omega,
        creep_vertical,
        rail_z,
        root_gain,
        loads,
        stiffness,
        arms,
        lateral,
        slope,
    }))
}

/// The warning of a quasi-static solve that did not converge: how far each wheel's vertical force
/// is from its load (load modes), or that the free-rolling ω was not found.
fn not_converged_message(
    t: f64,
    st: &WrwState,
    r: &WrwResult,
    mode: crate::model::LoadMode,
) -> String {
    let mut msg = format!("t = {t} s: the quasi-static solve did not converge");
    if mode != crate::model::LoadMode::Penetration {
        for (i, side) in ["left", "right"].iter().enumerate() {
            let fz = r.wheels[i].force[2];
            let load = st.load[i].max(0.0);
            let miss = if load > 0.0 {
                format!(" ({:+.2} %)", 100.0 * (fz - load) / load)
            } else {
                String::new()
            };
            msg.push_str(&format!(
                "; {side} wheel: vertical force {fz:.1} N for its load of {load:.1} N{miss}"
            ));
        }
    } else {
        msg.push_str(" (the free-rolling ω)");
    }
    msg.push_str("; the last iterate is returned (status bit 4)");
    msg
}
