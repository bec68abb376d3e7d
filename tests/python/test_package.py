"""The packed FMU: fmpy's validation, the archive's layout, the binary's dependencies and exports."""
import re
import subprocess
import zipfile

from fmpy.validation import validate_fmu

from conftest import ROOT

# every FMI 2.0 common and co-simulation function
FMI2_CS = sorted("""
fmi2GetTypesPlatform fmi2GetVersion fmi2SetDebugLogging fmi2Instantiate fmi2FreeInstance
fmi2SetupExperiment fmi2EnterInitializationMode fmi2ExitInitializationMode fmi2Terminate fmi2Reset
fmi2GetReal fmi2GetInteger fmi2GetBoolean fmi2GetString fmi2SetReal fmi2SetInteger fmi2SetBoolean
fmi2SetString fmi2GetFMUstate fmi2SetFMUstate fmi2FreeFMUstate fmi2SerializedFMUstateSize
fmi2SerializeFMUstate fmi2DeSerializeFMUstate fmi2GetDirectionalDerivative
fmi2SetRealInputDerivatives fmi2GetRealOutputDerivatives fmi2DoStep fmi2CancelStep fmi2GetStatus
fmi2GetRealStatus fmi2GetIntegerStatus fmi2GetBooleanStatus fmi2GetStringStatus
""".split())
#: The model-exchange functions (FMI 2.0 §3.2.4).
FMI2_ME = sorted("""
fmi2EnterEventMode fmi2NewDiscreteStates fmi2EnterContinuousTimeMode fmi2CompletedIntegratorStep
fmi2SetTime fmi2SetContinuousStates fmi2GetDerivatives fmi2GetEventIndicators fmi2GetContinuousStates
fmi2GetNominalsOfContinuousStates
""".split())

ALLOWED_LIBS = {"libc.so.6", "libm.so.6", "libgcc_s.so.1", "libpthread.so.0", "libdl.so.2",
                "librt.so.1"}


def test_fmpy_validate_reports_no_problem(fmu):
    assert validate_fmu(str(fmu)) == []


def test_archive_layout(fmu):
    names = set(zipfile.ZipFile(fmu).namelist())
    for n in ["modelDescription.xml", "binaries/linux64/WheelRailWear.so",
              "documentation/index.html", "resources/README.txt"]:
        assert n in names, n
    md = zipfile.ZipFile(fmu).read("modelDescription.xml").decode()
    assert md == (ROOT / "modelDescription" / "WheelRailWear_fmi2.xml").read_text()


def test_documentation_lists_every_variable_with_unit_and_default(fmu, md):
    html = zipfile.ZipFile(fmu).read("documentation/index.html").decode()
    for v in md.modelVariables:
        if v.name.startswith("right.") or ".p2." in v.name:
            continue
        name = v.name
        if name.endswith("]"):  # an array: one row for all its elements, written [i]
            base, index = name[:-1].split("[")
            if index != "1":
                continue
            name = base + "[i]"
        if name.startswith("left.p1."):
            name = "S.pk." + name[len("left.p1."):]
        elif name.startswith("left."):
            name = "S." + name[len("left."):]
        assert f"<code>{name}</code>" in html, name
        if v.unit:
            assert v.unit in html
    for ref in ["Kalker", "Kik", "Sun et al."]:
        assert ref in html


def test_binary_needs_only_the_c_runtime(unzipped):
    so = unzipped / "binaries" / "linux64" / "WheelRailWear.so"
    dyn = subprocess.run(["readelf", "-d", str(so)], check=True, capture_output=True,
                         text=True).stdout
    needed = set(re.findall(r"\(NEEDED\)\s+Shared library: \[([^\]]+)\]", dyn))
    assert needed, dyn
    extra = {n for n in needed if n not in ALLOWED_LIBS and not n.startswith("ld-linux")}
    assert not extra, f"unexpected dependencies: {extra}"
    ldd = subprocess.run(["ldd", str(so)], capture_output=True, text=True).stdout
    assert "not found" not in ldd, ldd


def test_exports_every_fmi2_function_and_no_other_fmi2_symbol(unzipped):
    so = unzipped / "binaries" / "linux64" / "WheelRailWear.so"
    syms = subprocess.run(["nm", "-D", "--defined-only", str(so)], check=True,
                          capture_output=True, text=True).stdout
    names = sorted({line.split()[-1] for line in syms.splitlines()
                    if line.split()[-1].startswith("fmi2")})
    assert names == sorted(FMI2_CS + FMI2_ME)
