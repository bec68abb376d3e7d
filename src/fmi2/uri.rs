//! The FMU's resource location: fmi2Instantiate's `fmuResourceLocation` is a URI, and importers
//! write it in several ways. All of these name the folder `/a b/res`:
//!
//! `file:///a%20b/res`, `file:///a%20b/res/`, `file://localhost/a%20b/res`, `file:/a%20b/res`,
//! and (not a URI, but some importers pass it) the plain path `/a b/res`.
//!
//! Percent-escapes (`%20`, `%25`, `%23`, UTF-8 bytes `%C3%A9` …) are decoded in URIs; a `%` not
//! followed by two hex digits is kept as it is, and `#` and `?` are taken literally (a resource
//! location has no fragment or query), so a sloppily encoded path still works. Plain paths are
//! never decoded.
#![deny(unsafe_code)]

use std::path::PathBuf;

fn hex(b: u8) -> Option<u8> {
    match b {
        b'0'..=b'9' => Some(b - b'0'),
        b'a'..=b'f' => Some(b - b'a' + 10),
        b'A'..=b'F' => Some(b - b'A' + 10),
        _ => None,
    }
}

/// Decode `%XX` escapes; others are kept.
pub fn percent_decode(s: &str) -> Vec<u8> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' && i + 2 < b.len() {
            if let (Some(h), Some(l)) = (hex(b[i + 1]), hex(b[i + 2])) {
                out.push(h * 16 + l);
                i += 3;
                continue;
            }
        }
        out.push(b[i]);
        i += 1;
    }
    out
}

/// The local folder a resource location names (without a trailing slash).
pub fn resource_dir(loc: &str) -> Result<PathBuf, String> {
    let bytes = if let Some(rest) = strip_prefix_ci(loc, "file:") {
        let path = if let Some(after) = rest.strip_prefix("//") {
            // authority: empty or localhost
            let (host, path) = match after.find('/') {
                Some(k) => (&after[..k], &after[k..]),
                None => (after, ""),
            };
            if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
                return Err(format!(
                    "the host {host:?} is not this machine: only local file URIs (file:///path) are supported"
                ));
            }
            path
        } else {
            rest
        };
        if !path.starts_with('/') {
            return Err("a file URI must hold an absolute path (file:///path)".to_string());
        }
        percent_decode(path)
    } else if loc.contains("://") {
        return Err("only file URIs (file:///path) are supported".to_string());
    } else if loc.starts_with('/') || is_windows_absolute(loc) {
        loc.as_bytes().to_vec()
    } else {
        return Err("neither a file URI (file:///path) nor an absolute path".to_string());
    };
    let mut bytes = bytes;
    while bytes.len() > 1 && bytes.last() == Some(&b'/') {
        bytes.pop();
    }
    Ok(path_from_bytes(bytes))
}

/// A path from its bytes: as they are on Unix; on Windows as UTF-8 (a URI's path is UTF-8),
/// with a leading `/` before a drive letter dropped (`file:///C:/x` names `C:/x`).
#[cfg(unix)]
fn path_from_bytes(bytes: Vec<u8>) -> PathBuf {
    use std::os::unix::ffi::OsStringExt;
    PathBuf::from(std::ffi::OsString::from_vec(bytes))
}

/// A path from its bytes: as they are on Unix; on Windows as UTF-8 (a URI's path is UTF-8),
/// with a leading `/` before a drive letter dropped (`file:///C:/x` names `C:/x`).
#[cfg(not(unix))]
fn path_from_bytes(bytes: Vec<u8>) -> PathBuf {
    let s = String::from_utf8_lossy(&bytes).into_owned();
    let b = s.as_bytes();
    if b.len() >= 3 && b[0] == b'/' && b[1].is_ascii_alphabetic() && b[2] == b':' {
        PathBuf::from(&s[1..])
    } else {
        PathBuf::from(s)
    }
}

/// `C:\\x` or `C:/x`: an absolute Windows path (only on Windows).
fn is_windows_absolute(loc: &str) -> bool {
    let b = loc.as_bytes();
    cfg!(windows)
        && b.len() >= 3
        && b[0].is_ascii_alphabetic()
        && b[1] == b':'
        && (b[2] == b'\\' || b[2] == b'/')
}

fn strip_prefix_ci<'a>(s: &'a str, p: &str) -> Option<&'a str> {
    (s.len() >= p.len() && s.as_bytes()[..p.len()].eq_ignore_ascii_case(p.as_bytes()))
        .then(|| &s[p.len()..])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_spelling_names_the_same_folder() {
        let want = PathBuf::from("/a b/ré%#/res");
        for loc in [
            "file:///a%20b/r%C3%A9%25%23/res",
            "file:///a%20b/r%C3%A9%25%23/res/",
            "file://localhost/a%20b/r%C3%A9%25%23/res",
            "FILE:/a%20b/r%C3%A9%25%23/res//",
            "file:///a b/ré%#/res",
            "/a b/ré%#/res/",
        ] {
            assert_eq!(resource_dir(loc).unwrap(), want, "{loc}");
        }
        assert_eq!(resource_dir("file:///").unwrap(), PathBuf::from("/"));
    }

    #[test]
    fn foreign_or_relative_locations_are_refused() {
        for loc in [
            "http://x/y",
            "file://server/share",
            "file:relative",
            "relative/path",
        ] {
            assert!(resource_dir(loc).is_err(), "{loc}");
        }
    }
}
