//! Packs the FMUs: `target/fmu/WheelRailWear.fmu` (FMI 2.0: `binaries/linux64/WheelRailWear.so`,
//! `binaries/win64/WheelRailWear.dll`) and `target/fmu/WheelRailWear_fmi3.fmu` (FMI 3.0:
//! `binaries/x86_64-linux/`, `binaries/x86_64-windows/`), each with its `modelDescription.xml`,
//! `resources/` and `documentation/index.html`, all but the libraries generated from the variable
//! table. Both FMUs carry the same library (it exports the `fmi2*` and the `fmi3*` functions).
//! Run through `bash fmu_build/build.sh`, which builds the libraries first.
//!
//! ```text
//! fmu_build [--lib SO] [--dll DLL] [--out FMU2] [--out3 FMU3]
//!                          pack both FMUs (defaults: target/release/libwheel_rail_wear.so, no
//!                          Windows binary, target/fmu/WheelRailWear.fmu, target/fmu/WheelRailWear_fmi3.fmu)
//! fmu_build --write-sources
//!                          rewrite modelDescription/WheelRailWear_fmi2.xml, …_fmi3.xml and the
//!                          generated variable list in docs/fmu.md
//! ```
//! The archives are reproducible: fixed time stamps, entries in a fixed order.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use wheel_rail_wear::fmi2::description::{
    docs_with_variables, documentation_html, model_description,
};
use wheel_rail_wear::fmi3::description::{
    instantiation_token, model_description as model_description_fmi3,
};
use wheel_rail_wear::fmu::description::MODEL_IDENTIFIER;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

/// The hand-written part of the documentation: the models, frames, state machine.
const MODELS_HTML: &str = include_str!("documentation.html");
/// What `resources/` holds.
const RESOURCES_README: &str = include_str!("resources_README.txt");

/// The repository's root (this crate lives in its `fmu_build/`).
fn root() -> PathBuf {
    let here = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    here.parent().map(Path::to_path_buf).unwrap_or(here)
}

/// Which FMU: its model description, platform folders and documentation title.
#[derive(Clone, Copy)]
enum Fmi {
    V2,
    V3,
}

impl Fmi {
    fn description(self) -> String {
        match self {
            Fmi::V2 => model_description(),
            Fmi::V3 => model_description_fmi3(),
        }
    }
    /// The platform folders (Linux x86-64, Windows x86-64).
    fn platforms(self) -> (&'static str, &'static str) {
        match self {
            Fmi::V2 => ("linux64", "win64"),
            Fmi::V3 => ("x86_64-linux", "x86_64-windows"),
        }
    }
    fn title(self) -> &'static str {
        match self {
            Fmi::V2 => "FMI 2.0",
            Fmi::V3 => "FMI 3.0",
        }
    }
}

fn read(path: &Path, what: &str) -> Result<Vec<u8>, String> {
    fs::read(path).map_err(|e| format!("cannot read the {what} {}: {e}", path.display()))
}

fn pack(fmi: Fmi, so: &[u8], dll: Option<&[u8]>, out: &Path) -> Result<(), String> {
    if let Some(d) = out.parent() {
        fs::create_dir_all(d).map_err(|e| format!("cannot create {}: {e}", d.display()))?;
    }
    let tmp = out.with_extension("fmu.tmp");
    let file =
        fs::File::create(&tmp).map_err(|e| format!("cannot create {}: {e}", tmp.display()))?;
    let mut z = ZipWriter::new(file);
    let opts = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .last_modified_time(DateTime::default())
        .unix_permissions(0o644);
    let exe = opts.unix_permissions(0o755);
    let err = |e: zip::result::ZipError| format!("writing {}: {e}", tmp.display());
    let ioerr = |e: std::io::Error| format!("writing {}: {e}", tmp.display());
    let entry = |z: &mut ZipWriter<fs::File>, name: &str, o, data: &[u8]| {
        z.start_file(name, o).map_err(err)?;
        z.write_all(data).map_err(ioerr)
    };
    entry(
        &mut z,
        "modelDescription.xml",
        opts,
        fmi.description().as_bytes(),
    )?;
    let (linux, windows) = fmi.platforms();
    z.add_directory("binaries/", exe).map_err(err)?;
    z.add_directory(format!("binaries/{linux}/"), exe)
        .map_err(err)?;
    entry(
        &mut z,
        &format!("binaries/{linux}/{MODEL_IDENTIFIER}.so"),
        exe,
        so,
    )?;
    if let Some(dll) = dll {
        z.add_directory(format!("binaries/{windows}/"), exe)
            .map_err(err)?;
        entry(
            &mut z,
            &format!("binaries/{windows}/{MODEL_IDENTIFIER}.dll"),
            exe,
            dll,
        )?;
    }
    z.add_directory("resources/", exe).map_err(err)?;
    entry(
        &mut z,
        "resources/README.txt",
        opts,
        RESOURCES_README.as_bytes(),
    )?;
    z.add_directory("documentation/", exe).map_err(err)?;
    entry(
        &mut z,
        "documentation/index.html",
        opts,
        documentation_html(MODELS_HTML, fmi.title(), &instantiation_token()).as_bytes(),
    )?;
    z.finish().map_err(err)?;
    fs::rename(&tmp, out).map_err(|e| format!("cannot move the FMU to {}: {e}", out.display()))?;
    Ok(())
}

fn write_sources() -> Result<(), String> {
    let xml = root().join("modelDescription/WheelRailWear_fmi2.xml");
    fs::create_dir_all(xml.parent().unwrap_or(Path::new(".")))
        .map_err(|e| format!("cannot create modelDescription/: {e}"))?;
    fs::write(&xml, model_description())
        .map_err(|e| format!("cannot write {}: {e}", xml.display()))?;
    let xml3 = root().join("modelDescription/WheelRailWear_fmi3.xml");
    fs::write(&xml3, model_description_fmi3())
        .map_err(|e| format!("cannot write {}: {e}", xml3.display()))?;
    let md_path = root().join("docs/fmu.md");
    let md = fs::read_to_string(&md_path)
        .map_err(|e| format!("cannot read {}: {e}", md_path.display()))?;
    fs::write(&md_path, docs_with_variables(&md)?)
        .map_err(|e| format!("cannot write {}: {e}", md_path.display()))?;
    eprintln!(
        "wrote {}, {} and {}",
        xml.display(),
        xml3.display(),
        md_path.display()
    );
    Ok(())
}

fn run() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut lib = root().join("target/release/libwheel_rail_wear.so");
    let mut dll: Option<PathBuf> = None;
    let mut out = root().join("target/fmu/WheelRailWear.fmu");
    let mut out3 = root().join("target/fmu/WheelRailWear_fmi3.fmu");
    let mut i = 0;
    while i < args.len() {
        match args[i].as_str() {
            "--write-sources" => return write_sources(),
            "--lib" | "--dll" | "--out" | "--out3" if i + 1 < args.len() => {
                let p = PathBuf::from(&args[i + 1]);
                match args[i].as_str() {
                    "--lib" => lib = p,
                    "--dll" => dll = Some(p),
                    "--out" => out = p,
                    _ => out3 = p,
                }
                i += 2;
            }
            "-h" | "--help" => {
                println!(
                    "usage: fmu_build [--lib LIB.so] [--dll LIB.dll] [--out FMI2.fmu] [--out3 FMI3.fmu] | fmu_build --write-sources"
                );
                return Ok(());
            }
            a => return Err(format!("unknown argument {a:?} (try --help)")),
        }
    }
    let so = read(&lib, "library (run `cargo build --release` first)")?;
    let dll = dll.map(|p| read(&p, "Windows library")).transpose()?;
    pack(Fmi::V2, &so, dll.as_deref(), &out)?;
    eprintln!("wrote {}", out.display());
    pack(Fmi::V3, &so, dll.as_deref(), &out3)?;
    eprintln!("wrote {}", out3.display());
    Ok(())
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("fmu_build: error: {e}");
            ExitCode::FAILURE
        }
    }
}
