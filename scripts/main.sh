#!/usr/bin/env bash
# The main job: build the native FMUs (this machine's Linux x86-64 library, release) and run the
# paper's quasi-static study through them with fmpy (examples/paper_study.py: the rigid slip and the
# wear per revolution of the standard and a simulated worn LMA on CHN60, plane vs curved; CSV in
# results/paper/, PNG in docs/img/paper/, the page docs/paper-study.md), then print a summary.
# Installs what it needs: a Python venv in .venv with the packages of scripts/requirements.txt.
# The portable FMUs (glibc 2.17 Linux + Windows DLL): bash fmu_build/build.sh --portable.
# Usage: bash scripts/main.sh
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
cd "$ROOT"
command -v cargo >/dev/null || { echo "error: cargo not found: install Rust from https://rustup.rs" >&2; exit 1; }
start=$(date +%s)
echo "== building the library, wrw and the packer (release), packing the FMUs (target/fmu/)" >&2
cargo build --release --lib --bin wrw
cargo build --release -p fmu_build
bash fmu_build/build.sh
bash scripts/venv.sh
echo "== the paper's study through the FMU" >&2
.venv/bin/python examples/paper_study.py --fmu target/fmu/WheelRailWear.fmu --out results/paper --docs docs
echo "== main job done in $(( $(date +%s) - start )) s" >&2
