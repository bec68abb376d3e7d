//! FMI 3.0's words for the instance's messages (written in FMI 2.0's), and the adapter's
//! description for its instances.
#![deny(unsafe_code)]

use crate::fmu::instance::{Adapter, Api};

/// The FMI 3.0 adapter: its token, its words.
pub static ADAPTER: Adapter = Adapter {
    api: Api::Fmi3,
    token: super::description::instantiation_token,
    token_name: "instantiation token",
    instantiate: [
        "fmi3InstantiateCoSimulation",
        "fmi3InstantiateModelExchange",
    ],
    words: fmi3_words,
};

/// FMI 2.0 names in messages whose FMI 3.0 counterparts are not the name with `fmi3` for `fmi2`.
const FMI3_NAMES: &[(&str, &str)] = &[
    ("fmi2GetReal", "fmi3GetFloat64"),
    ("fmi2SetReal", "fmi3SetFloat64"),
    ("fmi2GetInteger", "fmi3GetInt32/fmi3GetInt64"),
    ("fmi2SetInteger", "fmi3SetInt32/fmi3SetInt64"),
    ("fmi2SetupExperiment", "fmi3EnterInitializationMode"),
    ("fmi2Instantiate", "fmi3InstantiateCoSimulation"),
    ("fmi2DeSerializeFMUstate", "fmi3DeserializeFMUState"),
    ("fmi2SerializedFMUstateSize", "fmi3SerializedFMUStateSize"),
    ("fmi2SerializeFMUstate", "fmi3SerializeFMUState"),
    ("fmi2GetFMUstate", "fmi3GetFMUState"),
    ("fmi2SetFMUstate", "fmi3SetFMUState"),
    ("fmi2FreeFMUstate", "fmi3FreeFMUState"),
    ("fmi2NewDiscreteStates", "fmi3UpdateDiscreteStates"),
    ("fmi2GetDerivatives", "fmi3GetContinuousStateDerivatives"),
    (
        "fmi2GetDirectionalDerivative",
        "fmi3GetDirectionalDerivative",
    ),
    ("StepComplete", "StepMode"),
];

/// A message of the FMI 2.0 layer in FMI 3.0's words: each FMI 2.0 identifier — a word
/// `fmi2` + capital (`fmi2DoStep`, `fmi2OK`, `fmi2Component`) or `StepComplete` — becomes its FMI
/// 3.0 counterpart. Text in double quotes (a value, such as a profile path) and words that are
/// part of a path or file name (next to `/`, `\` or `.`) are left as they are.
pub fn fmi3_words(msg: &str) -> String {
    let b = msg.as_bytes();
    let ident = |c: u8| c.is_ascii_alphanumeric() || c == b'_';
    let path = |c: u8| c == b'/' || c == b'\\' || c == b'.';
    let mut out = String::with_capacity(msg.len() + 16);
    let (mut i, mut quoted) = (0, false);
    while i < b.len() {
        let c = b[i];
        if c == b'"' {
            quoted = !quoted;
        }
        if !quoted && (i == 0 || !(ident(b[i - 1]) || path(b[i - 1]))) && (c == b'f' || c == b'S') {
            let mut j = i;
            while j < b.len() && ident(b[j]) {
                j += 1;
            }
            let word = &msg[i..j];
            let next_is_path = j < b.len() && path(b[j]) && j + 1 < b.len() && ident(b[j + 1]);
            let fmi2 = word.len() > 4
                && word.starts_with("fmi2")
                && word.as_bytes()[4].is_ascii_uppercase();
            if !next_is_path && (fmi2 || word == "StepComplete") {
                match FMI3_NAMES.iter().find(|(a, _)| *a == word) {
                    Some((_, to)) => out.push_str(to),
                    None => {
                        out.push_str("fmi3");
                        out.push_str(&word[4..]);
                    }
                }
                i = j;
                continue;
            }
        }
        let ch = msg[i..].chars().next().unwrap_or(' ');
        out.push(ch);
        i += ch.len_utf8();
    }
    out
}

#[cfg(test)]
mod fmi3_words_tests {
    use super::fmi3_words;

    #[test]
    fn names_are_translated_and_paths_are_not() {
        let m = "fmi2DoStep: parameter wheelProfile = \"/data/fmi2Wheels/fmi2Worn.txt\": no file at /data/fmi2Wheels/fmi2Worn.txt (fmi2Error; state StepComplete, fmi2GetReal)";
        assert_eq!(
            fmi3_words(m),
            "fmi3DoStep: parameter wheelProfile = \"/data/fmi2Wheels/fmi2Worn.txt\": no file at /data/fmi2Wheels/fmi2Worn.txt (fmi3Error; state StepMode, fmi3GetFloat64)"
        );
        assert_eq!(fmi3_words("ünïcode fmi2OK"), "ünïcode fmi3OK");
    }
}
