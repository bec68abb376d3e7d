//! `wrw_vehicle SPEC.json OUT_DIR`: the vehicle run's compiled host (docs/vehicle-run.md §8).
//!
//! The Python side (`examples/vehicle/cosim.py`, `run_compiled`) assembles the car, generates the
//! track and writes SPEC.json; this program opens the FMU's binary, runs the co-simulation of
//! `cosim.CoSimulation` with the car integrated here, and writes OUT_DIR/result.json (timing,
//! bookkeeping, columns, checkpoints' distances and Tγ sums), rows.bin (the recorded rows, f64
//! little-endian, row-major), checkpoints.bin (each checkpoint's wear depth of the drive and
//! shadow FMUs, m) and final_wear.bin. Progress goes to stderr. Exit status 0, or 3 when the run
//! stopped early (a refused step it could not refine away: the state before that step is restored,
//! and its last checkpoint and final_wear.bin are of that state, with distance_m up to it), 2 on a
//! setup error.

// Index loops over the wheelsets, sides and coordinates read as the equations do.
#![allow(clippy::needless_range_loop)]

mod cosim;
mod fmi2;
mod spec;
mod track;
mod vehicle;

use serde::Serialize;
use std::io::Write;
use std::path::Path;

#[derive(Serialize)]
struct RefinementOut {
    t: f64,
    x_m: f64,
    back_to_t: f64,
    substeps: usize,
    reason: String,
}

#[derive(Serialize)]
struct CheckpointOut {
    run_m: f64,
    settle: bool,
    tgamma: [[f64; 2]; 4],
    tgamma_shadow: [[f64; 2]; 4],
}

#[derive(Serialize)]
struct ResultOut {
    columns: Vec<String>,
    n_rows: usize,
    timing: serde_json::Value,
    status_or: i32,
    failure: Option<String>,
    failed_inputs: Option<Vec<f64>>,
    distance_m: f64,
    refinements: Vec<RefinementOut>,
    flange_episodes: usize,
    substeps: usize,
    checkpoints: Vec<CheckpointOut>,
    wear_points: usize,
    wear_grid: Vec<f64>,
    has_final_wear: bool,
}

fn write_f64(path: &Path, vals: impl Iterator<Item = f64>) -> Result<(), String> {
    let f = std::fs::File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut w = std::io::BufWriter::new(f);
    for v in vals {
        w.write_all(&v.to_le_bytes()).map_err(|e| e.to_string())?;
    }
    w.flush().map_err(|e| e.to_string())
}

fn run(spec_path: &str, out: &Path) -> Result<i32, String> {
    let text = std::fs::read_to_string(spec_path).map_err(|e| format!("{spec_path}: {e}"))?;
    let spec: spec::Spec = serde_json::from_str(&text).map_err(|e| format!("{spec_path}: {e}"))?;
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let lib = fmi2::Library::open(&spec.fmu.library, &spec.fmu.guid, &spec.fmu.resources_uri)?;
    let mut sim = cosim::CoSim::new(&spec, &lib)?;
    let mut log = |m: &str| eprintln!("{m}");
    let r = sim.run(&mut log)?;
    let cols = cosim::columns();
    let ncol = cols.len();
    write_f64(
        &out.join("rows.bin"),
        r.rows.iter().flat_map(|row| {
            debug_assert_eq!(row.len(), ncol);
            row.iter().copied()
        }),
    )?;
    write_f64(
        &out.join("checkpoints.bin"),
        r.checkpoints
            .iter()
            .flat_map(|c| c.drive.iter().chain(&c.shadow).copied()),
    )?;
    if let Some(w) = &r.final_wear {
        write_f64(&out.join("final_wear.bin"), w.iter().copied())?;
    }
    let t = &r.timing;
    let other = t.wall_s - t.contact_s - t.shadow_s - t.vehicle_ode_s - t.checkpoint_s;
    let timing = serde_json::json!({
        "wall_s": t.wall_s, "contact_s": t.contact_s, "shadow_s": t.shadow_s,
        "vehicle_ode_s": t.vehicle_ode_s, "checkpoint_s": t.checkpoint_s, "other_s": other,
        "steps": t.steps, "steps_planned": t.steps_planned, "rhs_evaluations": t.rhs_evaluations,
        "contact_calls": t.contact_calls, "shadow_calls": t.shadow_calls, "host": "compiled"
    });
    let res = ResultOut {
        columns: cols,
        n_rows: r.rows.len(),
        timing,
        status_or: r.status_or,
        failure: r.failure.clone(),
        failed_inputs: r.failed_inputs.clone(),
        distance_m: r.distance_m,
        refinements: r
            .refinements
            .iter()
            .map(|f| RefinementOut {
                t: f.t,
                x_m: f.x_m,
                back_to_t: f.back_to_t,
                substeps: f.substeps,
                reason: f.reason.clone(),
            })
            .collect(),
        flange_episodes: r.flange_episodes,
        substeps: r.substeps,
        checkpoints: r
            .checkpoints
            .iter()
            .map(|c| CheckpointOut {
                run_m: c.run_m,
                settle: c.settle,
                tgamma: c.tgamma,
                tgamma_shadow: c.tgamma_shadow,
            })
            .collect(),
        wear_points: spec.vr.wear_grid.len() / 2,
        wear_grid: r.wear_grid.clone(),
        has_final_wear: r.final_wear.is_some(),
    };
    let json = serde_json::to_string(&res).map_err(|e| e.to_string())?;
    std::fs::write(out.join("result.json"), json).map_err(|e| e.to_string())?;
    Ok(if r.failure.is_some() { 3 } else { 0 })
}

/// Ends this host with the process that started it. A campaign's Dask worker that is killed in
/// the middle of a case (a cluster closed, a campaign interrupted) would otherwise leave its host
/// running, orphaned, to the end of the case. Linux's parent-death signal does it (it follows the
/// thread that started the host, which waits for it); the second `getppid` catches a parent that
/// died while the signal was being armed.
fn end_with_parent() {
    #[cfg(target_os = "linux")]
    // SAFETY: getppid and prctl(PR_SET_PDEATHSIG) take no pointers and cannot fail in a way that
    // matters here (a failed prctl leaves the host as it was before this change).
    unsafe {
        let parent = libc::getppid();
        libc::prctl(libc::PR_SET_PDEATHSIG, libc::SIGTERM);
        if libc::getppid() != parent {
            std::process::exit(2);
        }
    }
}

fn main() {
    end_with_parent();
    let a: Vec<String> = std::env::args().collect();
    if a.len() != 3 {
        eprintln!("usage: wrw_vehicle SPEC.json OUT_DIR");
        std::process::exit(2);
    }
    match run(&a[1], Path::new(&a[2])) {
        Ok(code) => std::process::exit(code),
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(2);
        }
    }
}
