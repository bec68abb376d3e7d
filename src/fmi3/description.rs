//! The FMI 3.0 model description, made from the same variable table as the FMI 2.0 one
//! ([`crate::boundary::variables`]): every scalar keeps its name, value reference, unit, start and
//! range; each wear array (201 scalars `left.wearDepth[1]` … in FMI 2.0) is one `Float64`
//! variable `left.wearDepth` with `<Dimension start="201"/>` and the value reference of its
//! (unused) element 0, `10000 + 10000·s + 1000·a`. The ModelStructure has the same dependencies
//! as FMI 2.0's (`crate::fmu::description::Dependencies`), by value reference.
//!
//! The instantiation token is the token of the text with the token left out
//! ([`crate::fmu::description`], "Token"), as the FMI 2.0 GUID: it changes exactly when the
//! description does.
#![deny(unsafe_code)]

use std::fmt::Write;

use crate::boundary::config::EnumKind;
use crate::boundary::variables::{
    Causality, Start, Var, VarType, WEAR_POINTS, grid_point_text, variables,
};
use crate::fmu::description::{
    Dependencies, MODEL_IDENTIFIER, TOKEN_SLOT, esc, log_categories_and_experiment, token_of,
    unit_definitions, value_attributes,
};
use crate::fmu::instance::is_array_element;

/// The capabilities both interfaces of the FMI 3.0 description share: (attribute, value). Each
/// `true` is a promise that a test exercises (`tests/fmi_capabilities.rs`, `tests/fmi_me.rs`).
pub const COMMON_CAPABILITIES: &[(&str, &str)] = &[
    ("needsExecutionTool", "false"),
    ("canBeInstantiatedOnlyOncePerProcess", "false"),
    ("canGetAndSetFMUState", "true"),
    ("canSerializeFMUState", "true"),
    ("providesDirectionalDerivatives", "true"),
    ("providesAdjointDerivatives", "false"),
    ("providesPerElementDependencies", "false"),
];

/// The ModelExchange capabilities beyond [`COMMON_CAPABILITIES`]: the wear accumulates in
/// fmi3CompletedIntegratorStep.
pub const ME_CAPABILITIES: &[(&str, &str)] = &[
    ("needsCompletedIntegratorStep", "true"),
    ("providesEvaluateDiscreteStates", "false"),
];

/// The CoSimulation capabilities beyond [`COMMON_CAPABILITIES`].
pub const CAPABILITIES: &[(&str, &str)] = &[
    ("canHandleVariableCommunicationStepSize", "true"),
    ("maxOutputDerivativeOrder", "0"),
    ("providesIntermediateUpdate", "false"),
    ("mightReturnEarlyFromDoStep", "false"),
    ("canReturnEarlyAfterIntermediateUpdate", "false"),
    ("hasEventMode", "false"),
    ("providesEvaluateDiscreteStates", "false"),
];

/// Value reference of the independent variable `time` (FMI 3.0 requires one; no variable of
/// the table has 0).
pub const VR_TIME: u32 = 0;

/// The variable of the FMI 3.0 description that a table row stands for: a scalar as it is, the
/// first element of an array as the whole array (`None` for the other elements).
fn fmi3_variable(v: &Var) -> Option<(Var, bool)> {
    if !is_array_element(v.vr) {
        return Some((v.clone(), false));
    }
    let base = v.name.strip_suffix("[1]")?;
    let mut a = v.clone();
    a.name = base.to_string();
    a.vr = v.vr - 1;
    a.description = v
        .description
        .replace(&format!(" {}", grid_point_text(1)), "")
        .to_string();
    a.description.push_str(&format!(
        " (an array over the {WEAR_POINTS} wear grid points)"
    ));
    Some((a, true))
}

/// The variables of the FMI 3.0 description, with whether each is an array.
pub fn fmi3_variables() -> Vec<(Var, bool)> {
    variables().iter().filter_map(fmi3_variable).collect()
}

fn variable_xml(out: &mut String, v: &Var, array: bool) {
    let tag = match v.ty {
        VarType::Real => "Float64",
        VarType::Integer => "Int32",
        VarType::Enumeration(_) => "Enumeration",
        VarType::String => "String",
    };
    let _ = write!(
        out,
        "    <{tag} name=\"{}\" valueReference=\"{}\" description=\"{}\" causality=\"{}\" variability=\"{}\"",
        esc(&v.name),
        v.vr,
        esc(&v.description),
        v.causality.as_str(),
        v.variability.as_str()
    );
    value_attributes(out, v, false);
    match (&v.start, array) {
        (Some(Start::String(s)), _) => {
            let _ = writeln!(out, ">\n      <Start value=\"{}\"/>\n    </{tag}>", esc(s));
        }
        (_, true) => {
            let _ = writeln!(
                out,
                ">\n      <Dimension start=\"{WEAR_POINTS}\"/>\n    </{tag}>"
            );
        }
        _ => out.push_str("/>\n"),
    }
}

fn description_text(token: &str) -> String {
    let table = variables();
    let deps = Dependencies::new(&table);
    let vars = fmi3_variables();
    let mut x = String::with_capacity(400_000);
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        x,
        "<fmiModelDescription fmiVersion=\"3.0\" modelName=\"{MODEL_IDENTIFIER}\" instantiationToken=\"{token}\" description=\"{}\" author=\"WheelRailWear developers\" version=\"{}\" license=\"Apache-2.0\" generationTool=\"wheel_rail_wear {} (src/fmi3/description.rs)\" variableNamingConvention=\"structured\">",
        esc(
            "Wheel-rail contact and wheel wear of one railway wheelset: kinematics in, contact forces and wear of both wheels out (SI units, track frame x forward, y left, z up)"
        ),
        env!("CARGO_PKG_VERSION"),
        env!("CARGO_PKG_VERSION"),
    );
    let caps = |own: &[(&str, &str)]| {
        let mut c = String::new();
        for (name, val) in COMMON_CAPABILITIES.iter().chain(own) {
            let _ = write!(c, " {name}=\"{val}\"");
        }
        c
    };
    let _ = writeln!(
        x,
        "  <ModelExchange modelIdentifier=\"{MODEL_IDENTIFIER}\"{}/>",
        caps(ME_CAPABILITIES)
    );
    let _ = writeln!(
        x,
        "  <CoSimulation modelIdentifier=\"{MODEL_IDENTIFIER}\"{}/>",
        caps(CAPABILITIES)
    );
    // FMI 2.0's units and the independent variable's second
    unit_definitions(&mut x, &[("s", [0, 0, 1, 0])]);
    x.push_str("  <TypeDefinitions>\n");
    for k in EnumKind::ALL {
        // no description attribute: fmpy (0.3) refuses it on type definitions; the
        // enumeration's meaning is in each variable's description and the items'
        let (name, _, items) = k.describe();
        let _ = writeln!(x, "    <EnumerationType name=\"{name}\">");
        for (i, (n, d)) in items.iter().enumerate() {
            let _ = writeln!(
                x,
                "      <Item name=\"{n}\" value=\"{}\" description=\"{}\"/>",
                i + 1,
                esc(d)
            );
        }
        x.push_str("    </EnumerationType>\n");
    }
    x.push_str("  </TypeDefinitions>\n");
    log_categories_and_experiment(&mut x);
    x.push_str("  <ModelVariables>\n");
    let _ = writeln!(
        x,
        "    <Float64 name=\"time\" valueReference=\"{VR_TIME}\" description=\"Simulation time (the independent variable; fmi3DoStep's lastSuccessfulTime reports it)\" causality=\"independent\" variability=\"continuous\" unit=\"s\"/>"
    );
    for (v, array) in &vars {
        variable_xml(&mut x, v, *array);
    }
    x.push_str("  </ModelVariables>\n  <ModelStructure>\n");
    let by_vr = |d: &[usize]| {
        let v: Vec<String> = d.iter().map(|&i| table[i].vr.to_string()).collect();
        v.join(" ")
    };
    for (v, _) in &vars {
        if v.causality == Causality::Output {
            let _ = writeln!(
                x,
                "    <Output valueReference=\"{}\" dependencies=\"{}\"/>",
                v.vr,
                by_vr(deps.at_step(v))
            );
        }
    }
    for (v, _) in &vars {
        if matches!(
            v.causality,
            Causality::Output | Causality::CalculatedParameter
        ) {
            let _ = writeln!(
                x,
                "    <InitialUnknown valueReference=\"{}\" dependencies=\"{}\"/>",
                v.vr,
                by_vr(deps.initially(v))
            );
        }
    }
    x.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    x
}

/// The instantiation token of the current FMI 3.0 description (computed once per process).
pub fn instantiation_token() -> String {
    static TOKEN: std::sync::OnceLock<String> = std::sync::OnceLock::new();
    TOKEN
        .get_or_init(|| token_of(&description_text(TOKEN_SLOT)))
        .clone()
}

/// The complete FMI 3.0 `modelDescription.xml`.
pub fn model_description() -> String {
    description_text(&instantiation_token())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::boundary::variables::{SIDES, WEAR_ARRAYS};

    #[test]
    fn token_is_stable() {
        let t = instantiation_token();
        assert_eq!(t, instantiation_token());
        assert_eq!(t.len(), 38);
        let xml = model_description();
        assert!(xml.contains(&t) && !xml.contains(TOKEN_SLOT));
    }

    /// Each wear array is one variable with a fixed dimension; every other variable is the
    /// table's scalar with the same value reference.
    #[test]
    fn arrays_are_single_variables() {
        let vars = fmi3_variables();
        let arrays: Vec<&Var> = vars.iter().filter(|v| v.1).map(|v| &v.0).collect();
        assert_eq!(arrays.len(), 2 + 2 * WEAR_ARRAYS.len());
        for (s, side) in SIDES.iter().enumerate() {
            for a in WEAR_ARRAYS {
                let name = format!("{side}.{}", a.suffix);
                let v = arrays.iter().find(|v| v.name == name).expect(&name);
                assert_eq!(v.vr, 10000 + 10000 * s as u32 + 1000 * a.array as u32);
            }
        }
        let table = variables();
        let scalars = table.iter().filter(|v| !is_array_element(v.vr)).count();
        assert_eq!(vars.len(), scalars + arrays.len());
        let xml = model_description();
        assert_eq!(
            xml.matches("<Dimension start=\"201\"/>").count(),
            arrays.len()
        );
        assert!(!xml.contains("wearDepth[1]"));
        let mut vrs: Vec<u32> = vars.iter().map(|v| v.0.vr).collect();
        vrs.sort_unstable();
        vrs.dedup();
        assert_eq!(vrs.len(), vars.len(), "value references are unique");
    }
}
