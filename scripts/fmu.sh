#!/usr/bin/env bash
# The portable FMUs: builds libdrillsim.so for glibc 2.17 (it then loads on RHEL 7-9,
# Ubuntu 18.04+, Debian 9+) with cargo-zigbuild (crates.io) and zig (PyPI's ziglang, in a
# virtual environment in .venv), installing both when missing, checks that the library
# needs no GLIBC_ symbol version above 2.17, and packages DrillString.fmu (FMI 2.0) and
# DrillString3.fmu (FMI 3.0) with it into the current folder (or into OUT_DIR if given):
#
#   bash scripts/fmu.sh [OUT_DIR]
#
# `cargo build --release && cargo run --release -- fmu` packages the development build
# instead, which needs the glibc of the machine that built it (it says which; `cargo run`
# alone does not build the library's shared object, crates/fmu). No -C target-cpu: the x86-64
# baseline, whatever RUSTFLAGS says. scripts/test-all.sh runs the README's own line of this.
set -euo pipefail
OUT_DIR=$(realpath "${1:-.}")
cd "$(dirname "$0")/.."

GLIBC_TARGET=2.17
ZIGBUILD_VERSION=0.24.1
ZIG_VERSION=0.15.2
echo "== FMU binary for glibc $GLIBC_TARGET: cargo-zigbuild $ZIGBUILD_VERSION, zig $ZIG_VERSION from PyPI"
if ! cargo zigbuild --version 2>/dev/null | grep -qF "$ZIGBUILD_VERSION"; then
  cargo install --locked --quiet cargo-zigbuild --version "$ZIGBUILD_VERSION"
fi
if [ ! -x .venv/bin/python ]; then
  python3 -m venv .venv
fi
.venv/bin/python -m pip install --quiet --disable-pip-version-check "ziglang==$ZIG_VERSION"
env -u RUSTFLAGS -u CARGO_BUILD_RUSTFLAGS CARGO_ZIGBUILD_PYTHON_PATH="$PWD/.venv/bin/python" \
  cargo zigbuild --release --locked --quiet -p drillsim-fmu --lib --target "x86_64-unknown-linux-gnu.$GLIBC_TARGET"
PORTABLE_SO=target/x86_64-unknown-linux-gnu/release/libdrillsim.so

newest=$(objdump -T "$PORTABLE_SO" | grep -o 'GLIBC_[0-9][0-9.]*' | sed 's/^GLIBC_//' | sort -Vu | tail -n 1)
if [ -z "$newest" ] || [ "$(printf '%s\n%s\n' "$newest" "$GLIBC_TARGET" | sort -V | tail -n 1)" != "$GLIBC_TARGET" ]; then
  echo "error: $PORTABLE_SO needs GLIBC_$newest, above the target $GLIBC_TARGET" >&2
  exit 1
fi
echo "$PORTABLE_SO: newest symbol version GLIBC_$newest (target $GLIBC_TARGET)"

mkdir -p "$OUT_DIR"
cargo run --release --locked --quiet -- fmu --out "$OUT_DIR/DrillString.fmu" --library "$PORTABLE_SO"
cargo run --release --locked --quiet -- fmu --fmi-version 3 --out "$OUT_DIR/DrillString3.fmu" --library "$PORTABLE_SO"
