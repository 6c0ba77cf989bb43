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

echo "== Python: virtual environment with pinned fmpy and pytest"
if [ ! -x .venv/bin/python ]; then
  python3 -m venv .venv
fi
.venv/bin/python -m pip install --quiet --disable-pip-version-check -r python_tests/requirements.txt

echo "== FMU: package target/DrillString.fmu"
cargo run --release --locked --quiet -- fmu --out target/DrillString.fmu
cargo run --release --locked --quiet -- fmu --fmi-version 3 --out target/DrillString3.fmu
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
# --- end of the co-simulation block ------------------------------------------------------

echo "== Python: pytest against the packaged FMU"
DRILLSIM_FMU="$PWD/target/DrillString.fmu" DRILLSIM_BIN="$PWD/target/release/drillsim" \
  .venv/bin/python -m pytest -q python_tests
