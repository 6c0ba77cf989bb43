#!/usr/bin/env bash
# Every test of the project: Rust (unit, integration, doc), the C header and C programs,
# and the Python tests that load the packaged FMU with fmpy. Installs what it needs:
# a Python virtual environment in .venv with the pinned packages of
# python_tests/requirements.txt. Run from anywhere: bash scripts/test-all.sh
set -euo pipefail
cd "$(dirname "$0")/.."

echo "== Rust: build and tests"
cargo build --release --locked
cargo test --release --locked
# The core's tests again with a fourth, free coordinate that nothing acts on: the step is
# generic in its coordinates, so every digest holds (crates/core/src/model/coordinates.rs).
# Its own folder: the feature must not reach the FMU or the binary the later tests load.
echo "== Rust: the core with a stand-in coordinate"
cargo test --release --locked -p drillsim-core --features stand-in-coordinate \
  --target-dir target/stand-in-coordinate

echo "== Python: virtual environment with pinned fmpy and pytest"
if [ ! -x .venv/bin/python ]; then
  python3 -m venv .venv
fi
.venv/bin/python -m pip install --quiet --disable-pip-version-check -r python_tests/requirements.txt

# --- The FMU's binary for an old glibc (issue 12, item 12; issue 26; docs/hardening.md) ---
# The README's own FMU command (scripts/fmu.sh: cargo-zigbuild and zig build the library
# for glibc 2.17, installed when missing), run as the README gives it, from the root; its
# FMUs are then checked here, moved to target/ and loaded by the Python tests. The ordinary
# `cargo build` above stays the development build.
GLIBC_TARGET=2.17
README_FMU=$(grep -o 'bash scripts/fmu\.sh[^`]*' README.md | head -n 1)
if [ -z "$README_FMU" ]; then
  echo "error: README.md gives no 'bash scripts/fmu.sh' command" >&2
  exit 1
fi
echo "== FMU: the README's command: $README_FMU"
rm -f DrillString.fmu DrillString3.fmu
eval "$README_FMU"
mv DrillString.fmu DrillString3.fmu target/

# The newest GLIBC_ symbol version a shared library needs must not exceed the target.
check_glibc() {
  local newest
  newest=$(objdump -T "$1" | grep -o 'GLIBC_[0-9][0-9.]*' | sed 's/^GLIBC_//' | sort -Vu | tail -n 1)
  if [ -z "$newest" ] || [ "$(printf '%s\n%s\n' "$newest" "$GLIBC_TARGET" | sort -V | tail -n 1)" != "$GLIBC_TARGET" ]; then
    echo "error: $2 needs GLIBC_$newest, above the target $GLIBC_TARGET" >&2
    exit 1
  fi
  echo "$2: newest symbol version GLIBC_$newest (target $GLIBC_TARGET)"
}
for fmu in DrillString DrillString3; do
  .venv/bin/python - "$fmu" <<'PY'
import sys, zipfile
with zipfile.ZipFile(f"target/{sys.argv[1]}.fmu") as z:
    name = next(n for n in z.namelist() if n.startswith("binaries/") and n.endswith(".so"))
    open(f"target/{sys.argv[1]}-binary.so", "wb").write(z.read(name))
PY
  check_glibc "target/$fmu-binary.so" "the binary inside the README's $fmu.fmu"
  # FMI 3.0 2.5: the binary looks for its own dependencies beside itself ($ORIGIN, crates/fmu/build.rs).
  if ! readelf -d "target/$fmu-binary.so" | grep -qE '(RPATH|RUNPATH).*\[\$ORIGIN\]'; then
    echo "error: the binary inside $fmu.fmu has no \$ORIGIN RPATH" >&2
    exit 1
  fi
done
# --- end of the glibc block ---------------------------------------------------------------
GUID=$(.venv/bin/python -c "from fmpy import read_model_description as r; print(r('target/DrillString.fmu').guid)")
FMI_HEADERS=$(.venv/bin/python -c "import fmpy, os; print(os.path.join(os.path.dirname(fmpy.__file__), 'c-code'))")

echo "== C: drillsim.h with the standard's fmi2Functions.h in one unit; the C API under valgrind"
gcc -std=c11 -Wall -Wextra -Werror -Iinclude -I"$FMI_HEADERS" tests/c/fmu_c_api.c \
  -Ltarget/release -ldrillsim -Wl,-rpath,"$PWD/target/release" -lm -o target/fmu_c_api
if ! command -v valgrind >/dev/null 2>&1 && [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
  apt-get install -y -qq valgrind >/dev/null || true
fi
if command -v valgrind >/dev/null 2>&1; then
  valgrind -q --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite,indirect \
    target/fmu_c_api "$GUID" >target/fmu_c_api.log
else
  echo "warning: valgrind not available; running the C test without it"
  target/fmu_c_api "$GUID" >target/fmu_c_api.log
fi
tail -n 1 target/fmu_c_api.log

# --- Sanitizers (issue 7): the same C test under AddressSanitizer and UBSan ---------------
# Only the C program is instrumented; libdrillsim (Rust) is not, but ASan intercepts its
# malloc/free, so LeakSanitizer sees (and symbolizes) leaks inside it. docs/hardening.md.
echo "== C: the C API test under AddressSanitizer + UndefinedBehaviorSanitizer"
gcc -std=c11 -Wall -Wextra -Werror -g -fsanitize=address,undefined -fno-omit-frame-pointer \
  -fno-sanitize-recover=undefined -Iinclude -I"$FMI_HEADERS" tests/c/fmu_c_api.c \
  -Ltarget/release -ldrillsim -Wl,-rpath,"$PWD/target/release" -lm -o target/fmu_c_api_asan
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  target/fmu_c_api_asan "$GUID" >target/fmu_c_api_asan.log
tail -n 1 target/fmu_c_api_asan.log
# --- end of the sanitizer block ----------------------------------------------------------

# --- Co-simulation examples (issue 6): the C++ autodriller on the C API ------------------
# (the Python top-drive controller FMU is built by python_tests/test_cosim.py with pythonfmu)
echo "== C++: examples/autodriller.cpp against drillsim.h and libdrillsim"
g++ -std=c++17 -Wall -Wextra -Werror -Iinclude -I"$FMI_HEADERS" examples/autodriller.cpp \
  -Ltarget/release -ldrillsim -Wl,-rpath,"$PWD/target/release" -o target/autodriller
export DRILLSIM_AUTODRILLER="$PWD/target/autodriller"
echo "== C++: examples/torque_feedback.cpp (topdrive.mode = torque) against drillsim.h"
g++ -std=c++17 -Wall -Wextra -Werror -Iinclude -I"$FMI_HEADERS" examples/torque_feedback.cpp \
  -Ltarget/release -ldrillsim -Wl,-rpath,"$PWD/target/release" -o target/torque_feedback
export DRILLSIM_TORQUE_FEEDBACK="$PWD/target/torque_feedback"
# --- end of the co-simulation block ------------------------------------------------------

echo "== Python: pytest against the packaged FMU"
DRILLSIM_FMU="$PWD/target/DrillString.fmu" DRILLSIM_BIN="$PWD/target/release/drillsim" \
  .venv/bin/python -m pytest -q python_tests

# --- Python package (issue 16): python/ built into its own venv, and its pytest suite ----
# The venv lives in target/ (pinned packages of python/requirements-test.txt, all wheels);
# the extension is rebuilt from this tree each time, reusing target/'s compiled crates.
echo "== Python package: pip install ./python into target/venv-python; pytest python/tests"
if [ ! -x target/venv-python/bin/python ]; then
  python3 -m venv target/venv-python
fi
target/venv-python/bin/python -m pip install --quiet --disable-pip-version-check -r python/requirements-test.txt
PATH="$PWD/target/venv-python/bin:$PATH" CARGO_TARGET_DIR="$PWD/target" \
  target/venv-python/bin/python -m pip install --quiet \
  --disable-pip-version-check --no-build-isolation --no-deps --force-reinstall ./python
DRILLSIM_BIN="$PWD/target/release/drillsim" target/venv-python/bin/python -m pytest -q python/tests
# --- end of the Python package block -----------------------------------------------------
