#!/usr/bin/env bash
# Builds the library and packs both FMUs: target/fmu/WheelRailWear.fmu (FMI 2.0) and
# target/fmu/WheelRailWear_fmi3.fmu (FMI 3.0).
#
#   bash fmu_build/build.sh              the native FMUs: this machine's Linux x86-64 library
#                                        (cargo build --release); nothing is installed
#   bash fmu_build/build.sh --portable   the portable FMUs: the Linux x86-64 library linked for
#                                        glibc 2.17 with cargo-zigbuild (it loads on RHEL 8, Ubuntu
#                                        20.04 and newer) and the Windows x86-64 DLL (Rust target
#                                        x86_64-pc-windows-gnu, MinGW-w64)
#
# --portable installs what it needs when it is missing: cargo-zigbuild (crates.io, into
# ~/.cargo/bin; a 4-minute compile), zig (PyPI's ziglang, into the project's .venv), the Rust
# target (rustup) and MinGW-w64 (apt, as root). Other arguments go to fmu_build (fmu_build/main.rs).
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT="$PWD"
command -v cargo >/dev/null || { echo "error: cargo not found: install Rust from https://rustup.rs" >&2; exit 1; }
fail() { echo "error: $*" >&2; exit 1; }
portable=0
args=()
for a in "$@"; do
  if [ "$a" = --portable ]; then portable=1; else args+=("$a"); fi
done

# the native build: the packer, and the library the Rust tests and the C API examples use
cargo build --release --lib
cargo build --release -p fmu_build
if [ "$portable" = 0 ]; then
  target/release/fmu_build --lib target/release/libwheel_rail_wear.so ${args[@]+"${args[@]}"}
  exit 0
fi

# --- Linux: the release library for glibc >= 2.17 ---------------------------------------------
bash scripts/venv.sh   # the project's venv
export PATH="$ROOT/.venv/bin:$HOME/.cargo/bin:$PATH"   # zig (python -m ziglang), cargo-zigbuild
if ! "$ROOT/.venv/bin/python" -m ziglang version >/dev/null 2>&1; then
  echo "== installing zig (PyPI's ziglang) into .venv" >&2
  "$ROOT/.venv/bin/python" -m pip install --quiet --disable-pip-version-check ziglang==0.17.1 \
    || fail "pip could not install ziglang into .venv (is PyPI reachable?)"
fi
if ! command -v cargo-zigbuild >/dev/null; then
  echo "== installing cargo-zigbuild (crates.io) into ~/.cargo/bin" >&2
  cargo install --locked cargo-zigbuild --version 0.24.1 \
    || fail "cargo install cargo-zigbuild failed (is crates.io reachable?)"
fi
GLIBC_TARGET=x86_64-unknown-linux-gnu
cargo zigbuild --release --lib --target "$GLIBC_TARGET.2.17"
SO="target/$GLIBC_TARGET/release/libwheel_rail_wear.so"

# --- Windows: the DLL ------------------------------------------------------------------------
WIN_TARGET=x86_64-pc-windows-gnu
if ! rustup target list --installed 2>/dev/null | grep -qx "$WIN_TARGET"; then
  echo "== installing the Rust target $WIN_TARGET (rustup)" >&2
  rustup target add "$WIN_TARGET" || fail "rustup target add $WIN_TARGET failed"
fi
if ! command -v x86_64-w64-mingw32-gcc >/dev/null; then
  [ "$(id -u)" = 0 ] || fail "x86_64-w64-mingw32-gcc not found: apt-get install gcc-mingw-w64-x86-64 (as root)"
  echo "== installing gcc-mingw-w64-x86-64 (apt)" >&2
  { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq gcc-mingw-w64-x86-64 >/dev/null; } \
    || fail "apt-get install gcc-mingw-w64-x86-64 failed"
fi
cargo build --release --lib --target "$WIN_TARGET"
DLL="target/$WIN_TARGET/release/wheel_rail_wear.dll"

target/release/fmu_build --lib "$SO" --dll "$DLL" ${args[@]+"${args[@]}"}
