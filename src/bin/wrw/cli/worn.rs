//! `wrw worn`: a worn wheel profile from an accumulated wear depth on the FMU's wear grid.
//!
//! The depth file gives the depth (mm, normal to the unworn profile) at each point of the grid
//! that the FMU lays on the unworn wheel ([`ProfileWearGrid::new`]: the points uniform in arc
//! length from `--grid-from` to `--grid-to`, [`WEAR_POINTS`] of them). The worn profile is made by
//! the FMU's own profile update, [`worn_profile`] (Gaussian smoothing `--smoothing`, the depth
//! removed along the normal, the profile outside the grid kept), and written as `y_mm,z_mm` rows:
//! the points the worn profile is interpolated through, in the shortest form that reads back to
//! the same number, so that the text reader (smoothing 0) rebuilds exactly the same curve.
//! `--radius` is the grid's r₀ (the FMU's `nominalRadius`, for the worn mass): it does not change
//! the profile. The CSV has no place for `--name`: it names the profile in messages only.

use std::io::Write;
use std::path::Path;
use std::sync::Arc;

use super::{Opts, Result, failed, load_profile, usage};
use wheel_rail_wear::boundary::config::{MIN_WEAR_GRID_M, Parameters};
use wheel_rail_wear::boundary::variables::WEAR_POINTS;
use wheel_rail_wear::profile::ProfileKind;
use wheel_rail_wear::wear::ProfileWearGrid;
use wheel_rail_wear::wear::update::worn_profile;

pub fn cmd_worn(args: &[String], out: &mut dyn Write) -> Result<()> {
    let o = Opts::parse(
        "worn",
        args,
        &[
            "wheel",
            "depth",
            "grid-from",
            "grid-to",
            "smoothing",
            "radius",
            "name",
        ],
        &[],
        0,
    )?;
    // the FMU's defaults (its parameters are in m)
    let fmu = Parameters::default();
    let wheel_spec = o
        .str("wheel")
        .ok_or_else(|| usage("worn: --wheel is required (the unworn wheel profile)"))?;
    let depth_file = o
        .str("depth")
        .ok_or_else(|| usage("worn: --depth FILE is required"))?;
    let from = o.f64_or("grid-from", fmu.wear_grid_from * 1e3)?;
    let to = o.f64_or("grid-to", fmu.wear_grid_to * 1e3)?;
    if to - from < MIN_WEAR_GRID_M * 1e3 {
        return Err(usage(format!(
            "worn: --grid-from {from} and --grid-to {to}: the grid needs FROM < TO by at least {} mm",
            MIN_WEAR_GRID_M * 1e3
        )));
    }
    let smoothing = o.f64_or("smoothing", fmu.wear_smoothing * 1e3)?;
    if smoothing < 0.0 {
        return Err(usage("worn: --smoothing must not be negative"));
    }
    let r0 = o.f64_or("radius", fmu.nominal_radius * 1e3)?;
    if r0 <= 0.0 {
        return Err(usage("worn: --radius must be positive"));
    }
    let wheel = load_profile(wheel_spec, ProfileKind::Wheel)?;
    let name = match o.str("name") {
        Some(n) => n.to_string(),
        None => format!("{} worn", wheel.name()),
    };
    let depth = read_depth(Path::new(depth_file))?;
    if depth.len() != WEAR_POINTS {
        return Err(failed(format!(
            "worn: {depth_file}: {} depth value(s), the wear grid has {WEAR_POINTS} points",
            depth.len()
        )));
    }
    let mut grid = ProfileWearGrid::new(Arc::clone(&wheel), from, to, WEAR_POINTS, r0);
    grid.depth_mut().copy_from_slice(&depth);
    let worn = worn_profile(&wheel, &grid, smoothing, &name)
        .map_err(|e| failed(format!("worn: the worn profile cannot be built: {e}")))?;
    let w = |e: std::io::Error| failed(e);
    writeln!(out, "y_mm,z_mm").map_err(w)?;
    for p in worn.points() {
        writeln!(out, "{},{}", p[0], p[1]).map_err(w)?;
    }
    Ok(())
}

/// The depth values (mm) of `path`: numbers separated by commas, semicolons, blanks, tabs or
/// newlines; `#` starts a comment; the first line with content may be a header of words.
fn read_depth(path: &Path) -> Result<Vec<f64>> {
    let shown = path.display();
    let text = std::fs::read_to_string(path)
        .map_err(|e| failed(format!("worn: {shown}: cannot read the depth file: {e}")))?;
    let mut v = Vec::new();
    let mut first = true;
    for (ln, line) in text.lines().enumerate() {
        let line = line.split('#').next().unwrap_or("");
        let tokens: Vec<&str> = line
            .split(|c: char| c == ',' || c == ';' || c.is_whitespace())
            .filter(|t| !t.is_empty())
            .collect();
        if tokens.is_empty() {
            continue;
        }
        let numbers: Vec<Option<f64>> = tokens.iter().map(|t| t.parse::<f64>().ok()).collect();
        if std::mem::take(&mut first) && numbers.iter().all(Option::is_none) {
            continue; // header
        }
        for (t, x) in tokens.iter().zip(numbers) {
            match x {
                Some(x) if x.is_finite() => v.push(x),
                _ => {
                    return Err(failed(format!(
                        "worn: {shown}:{}: '{t}' is not a finite depth in mm",
                        ln + 1
                    )));
                }
            }
        }
    }
    Ok(v)
}
