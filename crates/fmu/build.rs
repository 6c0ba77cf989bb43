//! Build script: gives the cdylib the RPATH `$ORIGIN`, and runs cbindgen on `src/fmi` (the FMI 2.0 and FMI 3.0 types and the files
//! of exported functions) and writes the C header to `OUT_DIR/drillsim.h`
//! (exposed as `drillsim::fmi::GENERATED_HEADER`). It never touches `include/`: the
//! committed `include/drillsim.h` is compared with this output by `tests/header.rs`, and
//! refreshed with `cargo run --release -- fmu --write-generated`.

use std::path::PathBuf;

fn main() {
    for p in ["build.rs", "cbindgen.toml", "src/fmi"] {
        println!("cargo:rerun-if-changed={p}");
    }
    // The shared library looks for its own dependencies beside itself first (FMI 3.0
    // 2.5: binaries "should" carry `$ORIGIN` in their RPATH), wherever an importer
    // unpacked the FMU. `$ORIGIN` reaches the linker literally (no shell in between).
    println!("cargo:rustc-cdylib-link-arg=-Wl,-rpath,$ORIGIN");
    let root = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").expect("set by cargo"));
    let out = PathBuf::from(std::env::var("OUT_DIR").expect("set by cargo")).join("drillsim.h");
    let generated = cbindgen::Config::from_file(root.join("cbindgen.toml"))
        .map_err(|e| e.to_string())
        .and_then(|config| {
            cbindgen::Builder::new()
                .with_config(config)
                .with_src(root.join("src/fmi/types.rs"))
                .with_src(root.join("src/fmi/api_lifecycle.rs"))
                .with_src(root.join("src/fmi/api_values.rs"))
                .with_src(root.join("src/fmi/api_state.rs"))
                .with_src(root.join("src/fmi/api_step.rs"))
                .with_src(root.join("src/fmi/fmi3/types.rs"))
                .with_src(root.join("src/fmi/fmi3/api_lifecycle.rs"))
                .with_src(root.join("src/fmi/fmi3/api_values.rs"))
                .with_src(root.join("src/fmi/fmi3/api_strings.rs"))
                .with_src(root.join("src/fmi/fmi3/api_state.rs"))
                .with_src(root.join("src/fmi/fmi3/api_step.rs"))
                .with_src(root.join("src/fmi/fmi3/unsupported.rs"))
                .with_src(root.join("src/fmi/fmi3/unsupported_me.rs"))
                .with_src(root.join("src/fmi/fmi3/unsupported_types.rs"))
                .generate()
                .map_err(|e| e.to_string())
        });
    match generated {
        Ok(bindings) => {
            bindings.write_to_file(&out);
        }
        Err(e) => {
            // Keep the crate building; the header test then fails with this message.
            println!("cargo:warning=cbindgen failed: {e}");
            std::fs::write(&out, format!("#error \"cbindgen failed: {e}\"\n"))
                .expect("OUT_DIR is writable");
        }
    }
}
