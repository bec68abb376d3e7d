//! The instance's value API, FMI 3.0's superset of FMI 2.0's: get and set by value reference
//! with a count of values (FMI 2.0's adapter passes the number of value references), Float64,
//! Int32 and Int64 (one generic pair for both widths), String, and the types without variables.
//!
//! One lookup serves every getter and setter: it finds a value reference in the terms of the
//! adapter's model description ([`View`]: whether an array is one variable or its elements are,
//! which type the Enumerations are read as, the types' names), counts the values it holds, and
//! tells whether outputs or calculated parameters are among them (the getters evaluate or build
//! the model first). Nothing here allocates unless a call fails.
#![deny(unsafe_code)]

use std::ffi::{CStr, CString, c_char};

use super::{Instance, NONE, State, Status, Tracker};
use crate::boundary::config::Parameters;
use crate::boundary::variables::{
    Causality, INT_PARAMS, INT_VR, REAL_VR_END, STR_VR, Var, VarType, Variability, WEAR_POINTS,
    WearArray,
};
use crate::fmu::adapter::{Call, Func, ValueType, View};

/// What a getter's value references ask for: outputs (the model must be evaluated at the current
/// inputs) or calculated parameters (the model must be built from the parameters).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Wants {
    /// An output among them.
    pub output: bool,
    /// A calculated parameter among them.
    pub calculated: bool,
}

/// The integer widths of the value API: Int32 (FMI 2.0's Integer) and Int64 (FMI 3.0's
/// Enumerations). The values live as i32.
pub trait IntValue: Copy + std::fmt::Display {
    /// The value type.
    const TYPE: ValueType;
    /// The getter.
    const GET: Call;
    /// The setter.
    const SET: Call;
    /// A value of the instance in this width.
    fn widen(x: i32) -> Self;
    /// A value of this width as the instance holds it, if it fits.
    fn narrow(self) -> Option<i32>;
}

impl IntValue for i32 {
    const TYPE: ValueType = ValueType::Int32;
    const GET: Call = Call::GetInt32;
    const SET: Call = Call::SetInt32;
    fn widen(x: i32) -> i32 {
        x
    }
    fn narrow(self) -> Option<i32> {
        Some(self)
    }
}

impl IntValue for i64 {
    const TYPE: ValueType = ValueType::Int64;
    const GET: Call = Call::GetInt64;
    const SET: Call = Call::SetInt64;
    fn widen(x: i32) -> i64 {
        x as i64
    }
    fn narrow(self) -> Option<i32> {
        i32::try_from(self).ok()
    }
}

/// The array variable a value reference names, as FMI 3.0's description declares the wear
/// arrays: wheel s and array a. An array is one variable with the value reference of its
/// (unused) element 0 in the table's block, `10000 + 10000·s + 1000·a`.
pub fn fmi3_array(vr: u32) -> Option<(usize, u32)> {
    if !(10000..REAL_VR_END).contains(&vr) || vr % 1000 != 0 {
        return None;
    }
    let s = (vr / 10000 - 1) as usize;
    let a = (vr % 10000) / 1000;
    (s < 2 && (a as usize) < WearArray::ALL.len()).then_some((s, a))
}

/// Whether `vr` is an element of an array (the table's scalar `S.wearDepth[i]`), not a variable
/// of a description whose arrays are variables.
pub fn is_array_element(vr: u32) -> bool {
    (10000..REAL_VR_END).contains(&vr) && vr % 1000 != 0
}

impl Instance {
    /// The variable `vr` of type `ty` names in `view`: its position in the table (an array's
    /// first element) and the number of values it holds; `None` if it is none of that type.
    pub(super) fn find(&self, view: &View, vr: u32, ty: ValueType) -> Option<(usize, usize)> {
        let at = |table: &[u16], first: u32| {
            let i = *table.get(vr.checked_sub(first)? as usize)?;
            (i != NONE).then_some(i as usize)
        };
        match ty {
            ValueType::Float64 => match fmi3_array(vr) {
                Some((s, a)) if view.arrays => Some((self.arrays[s][a as usize], WEAR_POINTS)),
                _ if view.arrays && is_array_element(vr) => None,
                _ => at(&self.index.real, 0).map(|i| (i, 1)),
            },
            ValueType::Int32 | ValueType::Int64 => {
                let i = at(&self.index.int, INT_VR.0)?;
                let read_as = match self.vars[i].ty {
                    VarType::Enumeration(_) => view.enumerations,
                    _ => ValueType::Int32,
                };
                (read_as == ty).then_some((i, 1))
            }
            ValueType::String => at(&self.index.string, STR_VR.0).map(|i| (i, 1)),
            ValueType::None => None,
        }
    }

    /// Log that `vr` is not a variable of type `ty` in `view`; `Error`.
    pub(super) fn not_of_type(&self, f: impl Func, view: &View, vr: u32, ty: ValueType) -> Status {
        match ty {
            ValueType::None => self.error(
                f,
                &format!("value reference {vr}{}", self.adapter.no_variable),
            ),
            _ => self.error(
                f,
                &format!(
                    "value reference {vr} is not a variable of type {} of this FMU",
                    (view.type_name)(ty)
                ),
            ),
        }
    }

    /// The value references `vrs` of type `ty` in the adapter's view, with `n_values` values
    /// for them: what they ask for. Logs and fails on one that is not a variable of that type,
    /// or on a count that is not the number of values they hold (an array holds
    /// [`WEAR_POINTS`], a scalar one).
    fn values(
        &self,
        f: impl Func,
        vrs: &[u32],
        ty: ValueType,
        n_values: usize,
    ) -> Result<Wants, Status> {
        let view = &self.adapter.view;
        let (mut n, mut wants) = (0, Wants::default());
        for &vr in vrs {
            let Some((i, len)) = self.find(view, vr, ty) else {
                return Err(self.not_of_type(f, view, vr, ty));
            };
            n += len;
            wants.output |= self.vars[i].causality == Causality::Output;
            wants.calculated |= self.vars[i].causality == Causality::CalculatedParameter;
        }
        if n != n_values {
            return Err(self.error(
                f,
                &format!(
                    "nValues = {n_values}, but the {} value references hold {n} values (an array variable holds {WEAR_POINTS})",
                    vrs.len()
                ),
            ));
        }
        Ok(wants)
    }

    /// A getter or setter of a type this FMU has no variable of (FMI 2.0's Boolean, FMI 3.0's
    /// Float32, Int8 … Binary, Clock): `Ok` for no value references, else an error naming the
    /// first; the adapter checks the state.
    pub fn no_variables(&self, f: impl Func, vrs: &[u32], n_values: usize) -> Status {
        match self.values(f, vrs, ValueType::None, n_values) {
            Ok(_) => Status::Ok,
            Err(s) => s,
        }
    }

    /// Before a getter: bring the outputs up to date with the inputs (direct feedthrough) if
    /// any requested variable is an output, build the model if a calculated parameter is.
    pub(super) fn refresh(&mut self, func: Call, wants: Wants) -> Result<Status, Status> {
        let live = matches!(
            self.v.state,
            State::InitializationMode
                | State::StepComplete
                | State::EventMode
                | State::ContinuousTimeMode
        );
        // the outputs are evaluated again only when an input or parameter was set since they were
        // made: a restored state's outputs belong to its inputs, even in an instance whose model
        // is still to be built (fmusim's restart), and an evaluation from the state's warm start
        // need not repeat them bit for bit
        if wants.output && live && self.v.dirty {
            return self.evaluate(func);
        }
        if wants.output && live {
            // outputs of an evaluation whose solve did not converge (warned when it was made)
            return Ok(self.outputs_status());
        }
        // a calculated parameter (the wear grid) follows from the parameters alone: build the model
        // (or report why it cannot be) before it is read
        if wants.calculated && live && (self.params_dirty || self.evaluator.is_none()) {
            self.ensure_model(func)?;
        }
        Ok(Status::Ok)
    }

    /// A getter's or setter's checks: the state allows it, the value references and their
    /// count; what they ask for.
    fn checked(
        &self,
        call: Call,
        vrs: &[u32],
        ty: ValueType,
        n_values: usize,
    ) -> Result<Wants, Status> {
        if !self.allowed(call) {
            return Err(Status::Error);
        }
        self.values(call, vrs, ty, n_values)
    }

    /// A getter's checks ([`Instance::checked`]), then the outputs up to date if any is
    /// requested; the status of the values.
    fn prepare_get(
        &mut self,
        call: Call,
        vrs: &[u32],
        ty: ValueType,
        n_values: usize,
    ) -> Result<Status, Status> {
        let wants = self.checked(call, vrs, ty, n_values)?;
        self.refresh(call, wants)
    }

    /// Whether variable `v` may be set now; logs why not.
    fn check_settable(&self, func: Call, v: &Var) -> Result<(), Status> {
        let ok = match v.causality {
            Causality::Input => true,
            Causality::Parameter => match self.v.state {
                State::Instantiated | State::InitializationMode => true,
                // a tunable parameter changes at an event in model exchange
                State::ContinuousTimeMode => false,
                _ => v.variability != Variability::Fixed,
            },
            _ => false,
        };
        if ok {
            return Ok(());
        }
        let why = match v.causality {
            Causality::Parameter if v.variability != Variability::Fixed => {
                "a tunable parameter is set in event mode (model exchange), not in continuous-time mode".to_string()
            }
            Causality::Parameter => format!(
                "it is a fixed parameter, which can be set only before {}",
                self.name(Call::ExitInitializationMode)
            ),
            Causality::Output => "it is an output".to_string(),
            Causality::CalculatedParameter => {
                "it is a calculated parameter, computed from the parameters".to_string()
            }
            _ => "it is a constant".to_string(),
        };
        Err(self.error(
            func,
            &format!(
                "variable {} (value reference {}) cannot be set in state {}: {why}",
                v.name,
                v.vr,
                self.state_name()
            ),
        ))
    }

    fn mark_set(&mut self, causality: Causality) {
        match causality {
            Causality::Parameter => {
                self.params_dirty = true;
                self.v.dirty = true;
                self.v.tracker = Tracker::default();
                self.v.tracker_accepted = Tracker::default();
                self.v.guess = None;
                self.v.stage_guess = None;
                self.clear_wear();
            }
            _ => self.v.dirty = true,
        }
    }

    /// Float64 (FMI 2.0: Real) values: scalars, and an array (in a view whose arrays are
    /// variables) as all its elements; `out.len()` the count.
    pub fn get_float64(&mut self, vrs: &[u32], out: &mut [f64]) -> Status {
        let status = match self.prepare_get(Call::GetFloat64, vrs, ValueType::Float64, out.len()) {
            Ok(s) => s,
            Err(s) => return s,
        };
        let mut k = 0;
        for &vr in vrs {
            // (the lookup let an array's value reference through only in a view of arrays)
            let (first, len) = match fmi3_array(vr) {
                Some((s, a)) => (self.arrays[s][a as usize], WEAR_POINTS),
                None => (self.index.slot(vr), 1),
            };
            out[k..k + len].copy_from_slice(&self.v.reals[first..first + len]);
            k += len;
        }
        status
    }

    /// Set Float64 (FMI 2.0: Real) parameters and inputs (no array is settable: they are outputs
    /// and calculated parameters).
    pub fn set_float64(&mut self, vrs: &[u32], values: &[f64]) -> Status {
        const F: Call = Call::SetFloat64;
        if let Err(s) = self.checked(F, vrs, ValueType::Float64, values.len()) {
            return s;
        }
        for &vr in vrs {
            if let Some((s, a)) = fmi3_array(vr) {
                let v = &self.vars[self.arrays[s][a as usize]];
                let what = if v.causality == Causality::Output {
                    "an output"
                } else {
                    "a calculated parameter"
                };
                let name = v.name.trim_end_matches("[1]").to_string();
                return self.error(
                    F,
                    &format!(
                        "array variable {name} (value reference {vr}) cannot be set: it is {what}"
                    ),
                );
            }
        }
        for &vr in vrs {
            if let Err(s) = self.check_settable(F, &self.vars[self.index.slot(vr)]) {
                return s;
            }
        }
        for (&vr, &x) in vrs.iter().zip(values) {
            let k = self.index.slot(vr);
            let c = self.vars[k].causality;
            if self.v.reals[k].to_bits() != x.to_bits() {
                self.v.reals[k] = x;
                self.mark_set(c);
            }
        }
        Status::Ok
    }

    /// Int32 (FMI 2.0: Integer, with the Enumerations) or Int64 (FMI 3.0's Enumerations) values.
    pub fn get_int<T: IntValue>(&mut self, vrs: &[u32], out: &mut [T]) -> Status {
        let status = match self.prepare_get(T::GET, vrs, T::TYPE, out.len()) {
            Ok(s) => s,
            Err(s) => return s,
        };
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = T::widen(self.v.ints[(vr - INT_VR.0) as usize]);
        }
        status
    }

    /// Set Int32 or Int64 parameters: a value beyond the 32-bit range is refused, and an
    /// Enumeration's value must be one of its items.
    pub fn set_int<T: IntValue>(&mut self, vrs: &[u32], values: &[T]) -> Status {
        let f = T::SET;
        if let Err(s) = self.checked(f, vrs, T::TYPE, values.len()) {
            return s;
        }
        let var = |inst: &Instance, vr: u32| inst.index.int[(vr - INT_VR.0) as usize] as usize;
        for (&vr, &x) in vrs.iter().zip(values) {
            if x.narrow().is_none() {
                let v = &self.vars[var(self, vr)];
                return self.error(f, &format!("{} = {x} lies outside its valid range", v.name));
            }
        }
        for (&vr, &x) in vrs.iter().zip(values) {
            if let Err(s) = self.check_settable(f, &self.vars[var(self, vr)]) {
                return s;
            }
            let x = x.narrow().unwrap_or_default();
            if let Some(d) = INT_PARAMS.iter().find(|d| d.vr == vr) {
                let mut p = Parameters::default();
                if !(d.set)(&mut p, x) {
                    let list = match d.kind {
                        Some(k) => {
                            let (_, _, items) = k.describe();
                            let v: Vec<String> = items
                                .iter()
                                .enumerate()
                                .map(|(i, it)| format!("{} = {}", i + 1, it.0))
                                .collect();
                            v.join(", ")
                        }
                        None => String::new(),
                    };
                    return self.error(
                        f,
                        &format!("{} = {x} is not one of its items ({list})", d.name),
                    );
                }
            }
        }
        for (&vr, &x) in vrs.iter().zip(values) {
            let c = self.vars[var(self, vr)].causality;
            self.v.ints[(vr - INT_VR.0) as usize] = x.narrow().unwrap_or_default();
            self.mark_set(c);
        }
        Status::Ok
    }

    /// String values: pointers valid until the value is set again or the instance is freed.
    pub fn get_string(&mut self, vrs: &[u32], out: &mut [*const c_char]) -> Status {
        if let Err(s) = self.checked(Call::GetString, vrs, ValueType::String, out.len()) {
            return s;
        }
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = self.v.strings[(vr - STR_VR.0) as usize].as_ptr();
        }
        Status::Ok
    }

    /// Set String parameters (copied); `None` is a NULL pointer.
    pub fn set_string(&mut self, vrs: &[u32], values: &[Option<&CStr>]) -> Status {
        const F: Call = Call::SetString;
        if let Err(s) = self.checked(F, vrs, ValueType::String, values.len()) {
            return s;
        }
        for (&vr, x) in vrs.iter().zip(values) {
            let v = &self.vars[self.index.string[(vr - STR_VR.0) as usize] as usize];
            if let Err(s) = self.check_settable(F, v) {
                return s;
            }
            if x.is_none() {
                return self.error(F, &format!("value for {} is a NULL pointer", v.name));
            }
        }
        for (&vr, x) in vrs.iter().zip(values) {
            if let Some(s) = x {
                self.v.strings[(vr - STR_VR.0) as usize] = CString::from(*s);
                self.mark_set(Causality::Parameter);
            }
        }
        Status::Ok
    }
}
