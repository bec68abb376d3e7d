//! What both standards' model descriptions share, generated from the variable table
//! ([`crate::boundary::variables`]): the model identifier, the units, the XML pieces that are
//! written alike (unit definitions, log categories, a variable's unit, start and range
//! attributes), the dependency lists of the ModelStructure, and the hash that makes the FMI 2.0
//! GUID and the FMI 3.0 instantiation token. Each adapter's `description` writes its own
//! document from these ([`crate::fmi2::description`], [`crate::fmi3::description`]); neither
//! imports the other.
//!
//! # Token
//! The GUID (FMI 2.0) and the instantiation token (FMI 3.0) are the 128-bit FNV-1a hash of the
//! description's text with the token left out (`TOKEN_SLOT`), written as `{8-4-4-4-12}` hex
//! digits (`token_of`): a token changes when, and only when, its description does (a new
//! variable, unit, start value, description text, or crate version). There is no generation time
//! stamp in a description, so two builds of the same source give the same file.
//!
//! # ModelStructure
//! Each unknown has a [`Dependence`] class:
//!
//! * **Inputs** (the forces, moments, patch quantities, `solved.*`, `status`, the patch extents
//!   `S.pk.yWheelMin/Max`) and **InputsAndGrid** (`S.rigidSlipLong[i]`): evaluated from the inputs
//!   at the communication point (direct feedthrough), so at a communication point they depend on
//!   every input. The normal problem couples everything in the quasi-static modes — the rigid
//!   wheelset's z and roll are solved with the vertical parts of the creep forces, which depend on
//!   the speed, ω, the velocities, the curvature, the friction and the rail velocities, and they
//!   move every contact point; the ModelStructure must hold for every value of the (fixed)
//!   parameter `normalMode`, so the geometric outputs too depend on all inputs. As initial
//!   unknowns they also depend on every parameter of the contact: each parameter row of the table
//!   says what it acts on ([`Acts`]): not `maxPenetration` (which refuses states, but does not
//!   change an accepted one, [`Acts::Nothing`]) nor the wear parameters ([`Acts::Wear`]: at the
//!   start the contact runs on the unworn wheels whatever they are; only a later profile update
//!   makes it depend on them); InputsAndGrid also on the grid's placement ([`Acts::grid`]).
//! * **Steps** (`distance`, `S.wearIncrement[i]`, `S.wearDepth[i]`, `S.wearDepthMax`,
//!   `S.wornArea`, `S.wornMass`, `profileUpdates`): they change only in a co-simulation step
//!   (model exchange: completed integrator steps, events), summing over the steps already taken
//!   (the step's increment uses the inputs held over it, set before the step); setting an input
//!   changes none of them until the next step, so they depend on no input at a communication
//!   point, and they are zero at the start (no initial dependency).
//! * **StepsFromGrid** (`S.wornProfileY[i]`, `S.wornProfileZ[i]`): as Steps, but starting from
//!   the unworn grid points: initially they depend on the grid parameters.
//! * **Grid** (`wearGrid[i]`, `wearGridRight[i]`, calculated parameters): initially on the grid
//!   parameters; they are listed among the initial unknowns (as FMI 2.0 requires of calculated
//!   parameters), not among the outputs.
#![deny(unsafe_code)]

use std::fmt::Write;

use super::log::LOG_CATEGORIES;
use crate::boundary::variables::{Acts, Causality, Dependence, Start, Var, VarType};

/// The FMI model identifier: the name of the shared library in the FMUs' `binaries/`.
pub const MODEL_IDENTIFIER: &str = "WheelRailWear";

/// Units: (name, [kg, m, s, rad] exponents).
pub(crate) const UNITS: &[(&str, [i32; 4])] = &[
    ("1", [0, 0, 0, 0]),
    ("1/m", [0, -1, 0, 0]),
    ("N", [1, 1, -2, 0]),
    ("N.m", [1, 2, -2, 0]),
    ("Pa", [1, -1, -2, 0]),
    ("kg", [1, 0, 0, 0]),
    ("kg/m3", [1, -3, 0, 0]),
    ("m", [0, 1, 0, 0]),
    ("m/s", [0, 1, -1, 0]),
    ("m2", [0, 2, 0, 0]),
    ("rad", [0, 0, 0, 1]),
    ("rad/s", [0, 0, -1, 1]),
];

/// `s` with the XML special characters escaped.
pub(crate) fn esc(s: &str) -> std::borrow::Cow<'_, str> {
    quick_xml::escape::escape(s)
}

/// A Real in the shortest form that reads back to the same f64.
pub(crate) fn real(v: f64) -> String {
    format!("{v:?}")
}

/// 128-bit FNV-1a.
fn fnv1a_128(bytes: &[u8]) -> u128 {
    const OFFSET: u128 = 0x6c62272e07bb014262b821756295c58d;
    const PRIME: u128 = 0x0000000001000000000000000000013B;
    bytes
        .iter()
        .fold(OFFSET, |h, &b| (h ^ b as u128).wrapping_mul(PRIME))
}

/// The token of a description's text (written with [`TOKEN_SLOT`] for the token).
pub(crate) fn token_of(text: &str) -> String {
    let h = fnv1a_128(text.as_bytes());
    let x = format!("{h:032x}");
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &x[0..8],
        &x[8..12],
        &x[12..16],
        &x[16..20],
        &x[20..32]
    )
}

/// What stands for the token in the text that is hashed.
pub(crate) const TOKEN_SLOT: &str = "@GUID@";

/// `<UnitDefinitions>` with [`UNITS`] and `extra`.
pub(crate) fn unit_definitions(x: &mut String, extra: &[(&str, [i32; 4])]) {
    x.push_str("  <UnitDefinitions>\n");
    for (name, e) in UNITS.iter().chain(extra) {
        let mut b = String::new();
        for (k, sym) in ["kg", "m", "s", "rad"].iter().enumerate() {
            if e[k] != 0 {
                let _ = write!(b, " {sym}=\"{}\"", e[k]);
            }
        }
        let _ = writeln!(
            x,
            "    <Unit name=\"{}\">\n      <BaseUnit{b}/>\n    </Unit>",
            esc(name)
        );
    }
    x.push_str("  </UnitDefinitions>\n");
}

/// `<LogCategories>` and the `<DefaultExperiment>` after it.
pub(crate) fn log_categories_and_experiment(x: &mut String) {
    x.push_str("  <LogCategories>\n");
    for (n, d) in LOG_CATEGORIES {
        let _ = writeln!(x, "    <Category name=\"{n}\" description=\"{}\"/>", esc(d));
    }
    x.push_str("  </LogCategories>\n");
    x.push_str("  <DefaultExperiment startTime=\"0.0\" stopTime=\"1.0\" stepSize=\"0.001\"/>\n");
}

/// A variable's attributes after its causality and variability: its declared type (an
/// Enumeration) or unit, its start value (a String's only with `string_start`: FMI 3.0 writes it
/// as an element), its range.
pub(crate) fn value_attributes(out: &mut String, v: &Var, string_start: bool) {
    match v.ty {
        VarType::Enumeration(k) => {
            let _ = write!(out, " declaredType=\"{}\"", k.describe().0);
        }
        _ => {
            if let Some(u) = v.unit {
                let _ = write!(out, " unit=\"{}\"", esc(u));
            }
        }
    }
    match &v.start {
        Some(Start::Real(x)) => {
            let _ = write!(out, " start=\"{}\"", real(*x));
        }
        Some(Start::Integer(i)) => {
            let _ = write!(out, " start=\"{i}\"");
        }
        Some(Start::String(s)) if string_start => {
            let _ = write!(out, " start=\"{}\"", esc(s));
        }
        Some(Start::String(_)) | None => {}
    }
    let bound = |x: f64| match v.ty {
        VarType::Real => real(x),
        _ => format!("{}", x as i64),
    };
    if let Some(m) = v.min {
        let _ = write!(out, " min=\"{}\"", bound(m));
    }
    if let Some(m) = v.max {
        let _ = write!(out, " max=\"{}\"", bound(m));
    }
}

/// The knowns each class of unknown depends on, as positions in the variable table (see the
/// module docs): FMI 2.0 lists them by index, FMI 3.0 by value reference.
pub(crate) struct Dependencies {
    /// Every input: what the evaluated outputs depend on at a communication point.
    pub inputs: Vec<usize>,
    /// The inputs and the contact's parameters (initially, [`Dependence::Inputs`]).
    pub contact: Vec<usize>,
    /// As `contact`, and the grid's placement ([`Dependence::InputsAndGrid`]).
    pub contact_grid: Vec<usize>,
    /// The grid's placement ([`Dependence::Grid`], [`Dependence::StepsFromGrid`]).
    pub grid: Vec<usize>,
    none: Vec<usize>,
}

impl Dependencies {
    /// The lists for the table `vars`.
    pub fn new(vars: &[Var]) -> Dependencies {
        let pick = |f: &dyn Fn(&Var) -> bool| -> Vec<usize> {
            vars.iter()
                .enumerate()
                .filter(|(_, v)| f(v))
                .map(|(i, _)| i)
                .collect()
        };
        let input = |v: &Var| v.causality == Causality::Input;
        let acts = |v: &Var, f: fn(Acts) -> bool| v.acts.is_some_and(f);
        Dependencies {
            inputs: pick(&|v| input(v)),
            contact: pick(&|v| input(v) || acts(v, Acts::contact)),
            contact_grid: pick(&|v| input(v) || acts(v, |a| a.contact() || a.grid())),
            grid: pick(&|v| acts(v, Acts::grid)),
            none: Vec::new(),
        }
    }

    /// What output `v` depends on at a communication point.
    pub fn at_step(&self, v: &Var) -> &[usize] {
        if v.dependence.feedthrough() {
            &self.inputs
        } else {
            &self.none
        }
    }

    /// What unknown `v` depends on initially.
    pub fn initially(&self, v: &Var) -> &[usize] {
        match v.dependence {
            Dependence::Inputs => &self.contact,
            Dependence::InputsAndGrid => &self.contact_grid,
            Dependence::StepsFromGrid | Dependence::Grid => &self.grid,
            Dependence::Steps | Dependence::Known => &self.none,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_token_depends_on_the_text() {
        assert_eq!(token_of("a"), token_of("a"));
        assert_ne!(token_of("a"), token_of("b"));
        assert_eq!(token_of("a").len(), 38);
    }
}
