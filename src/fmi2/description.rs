//! The model description (FMI 2.0 `modelDescription.xml`), the FMU's HTML documentation and the
//! variable list of `docs/fmu.md`, all generated from the variable table
//! ([`crate::boundary::variables`]) and the enumeration tables ([`crate::boundary::config`]).
//!
//! # GUID
//! The GUID is a 128-bit FNV-1a hash of the description's text with the GUID left out, written as
//! `{8-4-4-4-12}` hex digits: it changes when, and only when, the description does (a new
//! variable, unit, start value, description text, or crate version). There is no generation
//! time stamp in the description, so two builds of the same source give the same file. It is
//! computed once per process ([`guid`]).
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
//!   `S.wornArea`, `S.wornMass`, `profileUpdates`): they change only in `fmi2DoStep` (model exchange: `fmi2CompletedIntegratorStep`, events), summing over
//!   the steps already taken (the step's increment uses the inputs held over it, set before the
//!   step); setting an input changes none of them until the next step, so they depend on no input
//!   at a communication point, and they are zero at the start (no initial dependency).
//! * **StepsFromGrid** (`S.wornProfileY[i]`, `S.wornProfileZ[i]`): as Steps, but starting from
//!   the unworn grid points: initially they depend on the grid parameters.
//! * **Grid** (`wearGrid[i]`, `wearGridRight[i]`, calculated parameters): initially on the grid
//!   parameters; they are listed among the InitialUnknowns (as FMI 2.0 requires of calculated
//!   parameters), not among the Outputs.
#![deny(unsafe_code)]

use std::fmt::Write;

use crate::boundary::config::EnumKind;
use crate::boundary::variables::{
    Acts, Causality, Dependence, Start, Var, VarType, grid_point_text, variables,
};

/// The FMI model identifier: the name of the shared library in `binaries/linux64/`.
pub const MODEL_IDENTIFIER: &str = "WheelRailWear";

pub use crate::fmu::log::{LOG_CALLS, LOG_CATEGORIES, LOG_ERROR, LOG_EVENTS, LOG_WARNING};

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

pub(crate) fn guid_of(text: &str) -> String {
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

pub(crate) const GUID_SLOT: &str = "@GUID@";

fn variable_xml(out: &mut String, index: usize, v: &Var) {
    let _ = writeln!(out, "    <!-- {index} -->");
    let _ = write!(
        out,
        "    <ScalarVariable name=\"{}\" valueReference=\"{}\" description=\"{}\" causality=\"{}\" variability=\"{}\">\n      ",
        esc(&v.name),
        v.vr,
        esc(&v.description),
        v.causality.as_str(),
        v.variability.as_str()
    );
    let mut attrs = String::new();
    match v.ty {
        VarType::Enumeration(k) => {
            let _ = write!(attrs, " declaredType=\"{}\"", k.describe().0);
        }
        _ => {
            if let Some(u) = v.unit {
                let _ = write!(attrs, " unit=\"{}\"", esc(u));
            }
        }
    }
    match &v.start {
        Some(Start::Real(x)) => {
            let _ = write!(attrs, " start=\"{}\"", real(*x));
        }
        Some(Start::Integer(i)) => {
            let _ = write!(attrs, " start=\"{i}\"");
        }
        Some(Start::String(s)) => {
            let _ = write!(attrs, " start=\"{}\"", esc(s));
        }
        None => {}
    }
    let bound = |x: f64| match v.ty {
        VarType::Real => real(x),
        _ => format!("{}", x as i64),
    };
    if let Some(m) = v.min {
        let _ = write!(attrs, " min=\"{}\"", bound(m));
    }
    if let Some(m) = v.max {
        let _ = write!(attrs, " max=\"{}\"", bound(m));
    }
    let tag = match v.ty {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Enumeration(_) => "Enumeration",
        VarType::String => "String",
    };
    let _ = writeln!(out, "<{tag}{attrs}/>\n    </ScalarVariable>");
}

fn description_text(guid: &str) -> String {
    let vars = variables();
    let mut x = String::with_capacity(2_000_000);
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        x,
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"{MODEL_IDENTIFIER}\" guid=\"{guid}\" description=\"{}\" author=\"WheelRailWear developers\" version=\"{}\" license=\"Apache-2.0\" generationTool=\"wheel_rail_wear {} (src/fmi2/description.rs)\" variableNamingConvention=\"structured\" numberOfEventIndicators=\"0\">",
        esc(
            "Wheel-rail contact of one railway wheelset: kinematics in, contact forces of both wheels out (Hertz + FASTSIM; SI units, track frame x forward, y left, z up)"
        ),
        env!("CARGO_PKG_VERSION"),
        env!("CARGO_PKG_VERSION"),
    );
    let _ = writeln!(
        x,
        "  <ModelExchange modelIdentifier=\"{MODEL_IDENTIFIER}\" needsExecutionTool=\"false\" completedIntegratorStepNotNeeded=\"false\" canBeInstantiatedOnlyOncePerProcess=\"false\" canNotUseMemoryManagementFunctions=\"true\" canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\" providesDirectionalDerivative=\"true\"/>"
    );
    let _ = writeln!(
        x,
        "  <CoSimulation modelIdentifier=\"{MODEL_IDENTIFIER}\" needsExecutionTool=\"false\" canHandleVariableCommunicationStepSize=\"true\" canInterpolateInputs=\"false\" maxOutputDerivativeOrder=\"0\" canRunAsynchronuously=\"false\" canBeInstantiatedOnlyOncePerProcess=\"false\" canNotUseMemoryManagementFunctions=\"true\" canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\" providesDirectionalDerivative=\"true\"/>"
    );
    x.push_str("  <UnitDefinitions>\n");
    for (name, e) in UNITS {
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
    x.push_str("  </UnitDefinitions>\n  <TypeDefinitions>\n");
    for k in EnumKind::ALL {
        let (name, desc, items) = k.describe();
        let _ = writeln!(
            x,
            "    <SimpleType name=\"{name}\" description=\"{}\">\n      <Enumeration>",
            esc(desc)
        );
        for (i, (n, d)) in items.iter().enumerate() {
            let _ = writeln!(
                x,
                "        <Item name=\"{n}\" value=\"{}\" description=\"{}\"/>",
                i + 1,
                esc(d)
            );
        }
        x.push_str("      </Enumeration>\n    </SimpleType>\n");
    }
    x.push_str("  </TypeDefinitions>\n  <LogCategories>\n");
    for (n, d) in LOG_CATEGORIES {
        let _ = writeln!(x, "    <Category name=\"{n}\" description=\"{}\"/>", esc(d));
    }
    x.push_str("  </LogCategories>\n");
    x.push_str("  <DefaultExperiment startTime=\"0.0\" stopTime=\"1.0\" stepSize=\"0.001\"/>\n");
    x.push_str("  <ModelVariables>\n");
    for (i, v) in vars.iter().enumerate() {
        variable_xml(&mut x, i + 1, v);
    }
    x.push_str("  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n");
    let deps = Dependencies::new(&vars);
    let list = |d: &[usize]| {
        let v: Vec<String> = d.iter().map(|i| (i + 1).to_string()).collect();
        v.join(" ")
    };
    for (i, v) in vars.iter().enumerate() {
        if v.causality == Causality::Output {
            let _ = writeln!(
                x,
                "      <Unknown index=\"{}\" dependencies=\"{}\"/>",
                i + 1,
                list(deps.at_step(v))
            );
        }
    }
    x.push_str("    </Outputs>\n    <InitialUnknowns>\n");
    for (i, v) in vars.iter().enumerate() {
        if matches!(
            v.causality,
            Causality::Output | Causality::CalculatedParameter
        ) {
            let _ = writeln!(
                x,
                "      <Unknown index=\"{}\" dependencies=\"{}\"/>",
                i + 1,
                list(deps.initially(v))
            );
        }
    }
    x.push_str("    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n");
    x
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

/// The GUID of the current description. Computed once per process (hashing the ~1.4 MB text
/// takes milliseconds, and every fmi2Instantiate needs it): a constant computed lazily, shared
/// read-only, not mutable state.
pub fn guid() -> String {
    static GUID: std::sync::OnceLock<String> = std::sync::OnceLock::new();
    GUID.get_or_init(|| guid_of(&description_text(GUID_SLOT)))
        .clone()
}

/// The complete `modelDescription.xml`.
pub fn model_description() -> String {
    let g = guid();
    description_text(&g)
}

fn start_text(v: &Var) -> String {
    match (&v.start, v.ty) {
        (Some(Start::Integer(i)), VarType::Enumeration(k)) => {
            let (_, _, items) = k.describe();
            items
                .get((*i - 1) as usize)
                .map(|it| it.0.to_string())
                .unwrap_or_default()
        }
        (Some(Start::Integer(i)), _) => i.to_string(),
        (Some(Start::Real(r)), _) => format!("{r}"),
        (Some(Start::String(s)), _) if s.is_empty() => "(empty)".to_string(),
        (Some(Start::String(s)), _) => s.clone(),
        (None, _) => "—".to_string(),
    }
}

fn type_text(v: &Var) -> String {
    match v.ty {
        VarType::Real => "Real".to_string(),
        VarType::Integer => "Integer".to_string(),
        VarType::Enumeration(k) => {
            let (name, _, items) = k.describe();
            let list: Vec<String> = items
                .iter()
                .enumerate()
                .map(|(i, it)| format!("{} {}", i + 1, it.0))
                .collect();
            format!("{name} ({})", list.join(", "))
        }
        VarType::String => "String".to_string(),
    }
}

fn range_text(v: &Var) -> String {
    match (v.min, v.max) {
        (Some(a), Some(b)) => format!("{a} … {b}"),
        _ => String::new(),
    }
}

/// Rows for the documentation: per-patch and per-wheel variables of the right wheel and of
/// patch 2 are folded into their left / patch-1 row (written `S.` and `S.pk.`).
/// Arrays are folded into the row of their first element (written `[i]`).
fn doc_rows() -> Vec<Var> {
    let first = "[1]";
    variables()
        .into_iter()
        .filter(|v| !v.name.starts_with("right.") && !v.name.contains(".p2."))
        .filter(|v| !v.name.ends_with(']') || v.name.ends_with(first))
        .map(|mut v| {
            if let Some(base) = v.name.strip_suffix(first) {
                v.name = format!("{base}[i]");
                v.description =
                    v.description
                        .replacen(&grid_point_text(1), &grid_point_text("i"), 1);
            }
            if let Some(rest) = v.name.strip_prefix("left.") {
                v.name = match rest.strip_prefix("p1.") {
                    Some(q) => format!("S.pk.{q}"),
                    None => format!("S.{rest}"),
                };
                v.description = v
                    .description
                    .replacen("left wheel, patch 1", "wheel S, patch k", 1)
                    .replacen("left wheel", "wheel S", 1);
            }
            v
        })
        .collect()
}

/// The variable list of `docs/fmu.md` (Markdown; `S` = left/right, k = 1, 2).
pub fn markdown_variables() -> String {
    let mut s = String::from(
        "| name | causality | type | unit | default | range | value ref. | meaning |\n|---|---|---|---|---|---|---|---|\n",
    );
    for v in doc_rows() {
        let vr = if v.name.starts_with("S.") {
            "see above".to_string()
        } else if v.name.ends_with("[i]") {
            format!("{} + i", v.vr - 1)
        } else {
            v.vr.to_string()
        };
        let _ = writeln!(
            s,
            "| `{}` | {} | {} | {} | {} | {} | {} | {} |",
            v.name,
            v.causality.as_str(),
            type_text(&v),
            v.unit.unwrap_or(""),
            start_text(&v),
            range_text(&v),
            vr,
            v.description.replace('|', "\\|")
        );
    }
    s
}

/// Marker before the generated variable list in `docs/fmu.md`.
pub const DOC_BEGIN: &str = "<!-- BEGIN GENERATED VARIABLES (fmu_build --write-sources) -->";
/// Marker after it.
pub const DOC_END: &str = "<!-- END GENERATED VARIABLES -->";

/// `docs/fmu.md` with its generated variable list replaced by the current one.
pub fn docs_with_variables(md: &str) -> Result<String, String> {
    let (Some(a), Some(b)) = (md.find(DOC_BEGIN), md.find(DOC_END)) else {
        return Err(format!(
            "docs/fmu.md lacks the markers {DOC_BEGIN} … {DOC_END}"
        ));
    };
    Ok(format!(
        "{}{DOC_BEGIN}\n\n{}\n{}",
        &md[..a],
        markdown_variables(),
        &md[b..]
    ))
}

/// The FMU's `documentation/index.html`: every variable with unit, default and meaning, the
/// models and their references. `models_html` is the hand-written part (the models, frames,
/// state machine), inserted before the variable list; `token` the FMI 3.0 instantiation token
/// (`crate::fmi3::description::instantiation_token`: passed in, so that the FMI 2.0 description
/// does not import the FMI 3.0 one, which builds on it).
pub fn documentation_html(models_html: &str, fmi: &str, token: &str) -> String {
    let mut h = String::new();
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>WheelRailWear FMU</title>\n<style>body{{font-family:sans-serif;max-width:80em;margin:auto;padding:1em}}table{{border-collapse:collapse}}td,th{{border:1px solid #aaa;padding:2px 6px;vertical-align:top}}code{{white-space:nowrap}}</style>\n</head>\n<body>\n<h1>WheelRailWear {} — {fmi} co-simulation</h1>\n<p>modelIdentifier <code>{MODEL_IDENTIFIER}</code>, FMI 2.0 GUID <code>{}</code>, FMI 3.0 instantiation token <code>{}</code>.</p>\n",
        env!("CARGO_PKG_VERSION"),
        guid(),
        token
    );
    h.push_str(models_html);
    h.push_str("<h2 id=\"variables\">Variables</h2>\n<p><code>S</code> stands for <code>left</code> and <code>right</code>, <code>k</code> for the patch number 1 or 2. Units are SI.</p>\n<table>\n<tr><th>name</th><th>causality</th><th>type</th><th>unit</th><th>default</th><th>range</th><th>meaning</th></tr>\n");
    for v in doc_rows() {
        let _ = writeln!(
            h,
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            esc(&v.name),
            v.causality.as_str(),
            esc(&type_text(&v)),
            esc(v.unit.unwrap_or("")),
            esc(&start_text(&v)),
            esc(&range_text(&v)),
            esc(&v.description)
        );
    }
    h.push_str("</table>\n<h2>Enumerations</h2>\n");
    for k in EnumKind::ALL {
        let (name, desc, items) = k.describe();
        let _ = writeln!(h, "<h3>{name}</h3>\n<p>{}</p>\n<ul>", esc(desc));
        for (i, (n, d)) in items.iter().enumerate() {
            let _ = writeln!(h, "<li>{} <code>{n}</code>: {}</li>", i + 1, esc(d));
        }
        h.push_str("</ul>\n");
    }
    h.push_str("</body>\n</html>\n");
    h
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn guid_is_stable_and_depends_on_the_text() {
        assert_eq!(guid(), guid());
        assert_ne!(guid_of("a"), guid_of("b"));
        assert_eq!(guid().len(), 38);
        assert!(model_description().contains(&guid()));
        assert!(!model_description().contains(GUID_SLOT));
    }

    /// The parameter groups name parameters; the ModelStructure lists every output, then every
    /// output and calculated parameter, each with ascending indices of knowns only, and the
    /// classes as the module docs say.
    #[test]
    fn model_structure_by_dependence() {
        let vars = variables();
        let acting = |f: fn(Acts) -> bool| -> Vec<String> {
            vars.iter()
                .filter(|v| v.acts.is_some_and(f))
                .map(|v| v.name.clone())
                .collect()
        };
        let wear = acting(|a| a == Acts::Wear);
        // every parameter acts on something, and only parameters do
        assert!(
            vars.iter()
                .all(|v| v.acts.is_some() == (v.causality == Causality::Parameter))
        );
        assert_eq!(acting(|a| a == Acts::Nothing), ["maxPenetration"]);
        assert!(wear.contains(&"wearLaw".to_string()) && wear.contains(&"density".to_string()));
        let xml = model_description();
        let ms = &xml[xml.find("<ModelStructure>").unwrap()..];
        let (outputs, initial) = ms.split_once("<InitialUnknowns>").unwrap();
        let parse = |part: &str| -> Vec<(usize, Vec<usize>)> {
            part.lines()
                .filter_map(|l| {
                    let l = l.trim().strip_prefix("<Unknown index=\"")?;
                    let (i, rest) = l.split_once('"')?;
                    let deps = rest.split_once("dependencies=\"")?.1.split_once('"')?.0;
                    Some((
                        i.parse().unwrap(),
                        deps.split_whitespace()
                            .map(|d| d.parse().unwrap())
                            .collect(),
                    ))
                })
                .collect()
        };
        let (outputs, initial) = (parse(outputs), parse(initial));
        let name = |i: usize| vars[i - 1].name.as_str();
        let n_out = vars
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .count();
        assert_eq!(outputs.len(), n_out);
        for (list, knowns_ok) in [
            (&outputs, &[Causality::Input][..]),
            (&initial, &[Causality::Input, Causality::Parameter][..]),
        ] {
            assert!(list.windows(2).all(|w| w[0].0 < w[1].0));
            for (i, deps) in list.iter() {
                assert!(deps.windows(2).all(|w| w[0] < w[1]), "{}", name(*i));
                for &d in deps {
                    assert!(
                        knowns_ok.contains(&vars[d - 1].causality),
                        "{} on {}",
                        name(*i),
                        name(d)
                    );
                }
            }
        }
        let deps_of = |list: &[(usize, Vec<usize>)], n: &str| -> Vec<String> {
            let i = vars.iter().position(|v| v.name == n).unwrap() + 1;
            let d = &list
                .iter()
                .find(|(k, _)| *k == i)
                .unwrap_or_else(|| panic!("{n}"))
                .1;
            d.iter().map(|&k| name(k).to_string()).collect()
        };
        let n_inputs = vars
            .iter()
            .filter(|v| v.causality == Causality::Input)
            .count();
        for n in [
            "left.Fz",
            "status",
            "left.p1.yWheelMax",
            "right.rigidSlipLong[7]",
        ] {
            assert_eq!(deps_of(&outputs, n).len(), n_inputs, "{n}");
        }
        for n in [
            "distance",
            "left.wearDepth[3]",
            "right.wearIncrement[9]",
            "left.wornMass",
            "left.wornProfileZ[1]",
            "profileUpdates",
        ] {
            assert!(deps_of(&outputs, n).is_empty(), "{n}");
        }
        let fz = deps_of(&initial, "left.Fz");
        assert!(fz.contains(&"gauge".to_string()) && fz.contains(&"speed".to_string()));
        assert!(!fz.iter().any(|d| wear.contains(d) || d == "maxPenetration"));
        let slip = deps_of(&initial, "left.rigidSlipLong[1]");
        assert!(
            slip.contains(&"wearGridFrom".to_string()) && !slip.contains(&"wearLaw".to_string())
        );
        assert!(deps_of(&initial, "left.wearDepth[1]").is_empty());
        let grid = acting(Acts::grid);
        assert_eq!(
            grid,
            [
                "wheelProfile",
                "wheelProfileRight",
                "wearGridFrom",
                "wearGridTo"
            ]
        );
        assert_eq!(deps_of(&initial, "wearGridRight[5]"), grid);
        assert_eq!(deps_of(&initial, "left.wornProfileY[5]"), grid);
        assert!(
            !outputs
                .iter()
                .any(|(i, _)| name(*i).starts_with("wearGrid"))
        );
    }
}

#[cfg(test)]
mod log_category_tests {
    use super::*;

    #[test]
    fn the_named_indices_name_their_categories() {
        assert_eq!(LOG_CATEGORIES[LOG_ERROR].0, "logStatusError");
        assert_eq!(LOG_CATEGORIES[LOG_WARNING].0, "logStatusWarning");
        assert_eq!(LOG_CATEGORIES[LOG_EVENTS].0, "logEvents");
        assert_eq!(LOG_CATEGORIES[LOG_CALLS].0, "logCalls");
        assert_eq!(LOG_CATEGORIES.len(), 4);
    }
}
