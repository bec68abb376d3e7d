//! The model description (FMI 2.0 `modelDescription.xml`), the FMU's HTML documentation and the
//! variable list of `docs/fmu.md`, all generated from the variable table
//! ([`crate::boundary::variables`]) and the enumeration tables ([`crate::boundary::config`]).
//!
//! # GUID
//! The GUID is the token of the description's text with the GUID left out
//! ([`crate::fmu::description`], "Token"): it changes when, and only when, the description does.
//! It is computed once per process ([`guid`]). The ModelStructure lists the dependencies of
//! `Dependencies` by index.
#![deny(unsafe_code)]

use std::fmt::Write;

use crate::boundary::config::EnumKind;
use crate::boundary::variables::{Causality, Start, Var, VarType, grid_point_text, variables};
use crate::fmu::description::{
    Dependencies, MODEL_IDENTIFIER, TOKEN_SLOT, esc, log_categories_and_experiment, token_of,
    unit_definitions, value_attributes,
};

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
    value_attributes(&mut attrs, v, true);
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
    unit_definitions(&mut x, &[]);
    x.push_str("  <TypeDefinitions>\n");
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
    x.push_str("  </TypeDefinitions>\n");
    log_categories_and_experiment(&mut x);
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

/// The GUID of the current description. Computed once per process (hashing the ~1.4 MB text
/// takes milliseconds, and every fmi2Instantiate needs it): a constant computed lazily, shared
/// read-only, not mutable state.
pub fn guid() -> String {
    static GUID: std::sync::OnceLock<String> = std::sync::OnceLock::new();
    GUID.get_or_init(|| token_of(&description_text(TOKEN_SLOT)))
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
/// (passed in by the packer: neither adapter imports the other).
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
    use crate::boundary::variables::Acts;

    #[test]
    fn guid_is_stable_and_depends_on_the_text() {
        assert_eq!(guid(), guid());
        assert_eq!(guid().len(), 38);
        assert!(model_description().contains(&guid()));
        assert!(!model_description().contains(TOKEN_SLOT));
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
