//! `drillsim fmu`: packages `DrillString.fmu` (or with `--fmi-version 3`
//! `DrillString3.fmu`: the in-process model description and the `libdrillsim.so` next to
//! this executable), and `--write-generated` refreshes the committed generated files
//! `include/drillsim.h`, `modelDescription/modelDescription.xml`,
//! `modelDescription/modelDescription3.xml` and `docs/variables.md` that `tests/header.rs`
//! and `tests/model_description.rs` compare against.

use crate::fmi::{header, package, xml};
use clap::Args;
use std::path::{Path, PathBuf};

/// Flags of `drillsim fmu`.
#[derive(Args, Debug)]
pub struct FmuArgs {
    /// Where to write the FMU (default DrillString.fmu unless only --write-generated).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// The shared library to package (default: libdrillsim.so beside this executable).
    #[arg(long)]
    pub library: Option<PathBuf>,
    /// FMI version of the FMU: 2 (DrillString.fmu) or 3 (DrillString3.fmu).
    #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u8).range(2..=3))]
    pub fmi_version: u8,
    /// Rewrite include/drillsim.h and modelDescription/modelDescription.xml in the source
    /// tree this binary was built from.
    #[arg(long)]
    pub write_generated: bool,
}

fn write(path: &Path, bytes: &[u8]) -> Result<(), String> {
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    std::fs::write(path, bytes).map_err(|e| format!("{}: {e}", path.display()))
}

fn library_beside_exe() -> Result<PathBuf, String> {
    let exe = std::env::current_exe().map_err(|e| format!("cannot locate this executable: {e}"))?;
    let dir = exe.parent().ok_or("the executable has no folder")?;
    Ok(dir.join("libdrillsim.so"))
}

/// Runs the subcommand; returns the exit code.
pub fn run(args: FmuArgs) -> i32 {
    match run_inner(args) {
        Ok(()) => 0,
        Err(e) => {
            super::complain(&e);
            2
        }
    }
}

fn run_inner(args: FmuArgs) -> Result<(), String> {
    if args.write_generated {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        let files = [
            ("include/drillsim.h", header()),
            (
                "modelDescription/modelDescription.xml",
                xml::model_description(),
            ),
            (
                "modelDescription/modelDescription3.xml",
                crate::fmi::fmi3::xml::model_description(),
            ),
            ("docs/variables.md", crate::variables::docs::markdown()),
        ];
        for (path, text) in files {
            write(&root.join(path), text.as_bytes())?;
            super::print(&format!("wrote {}\n", root.join(path).display()))
                .map_err(|e| e.to_string())?;
        }
        if args.out.is_none() {
            return Ok(());
        }
    }
    let v3 = args.fmi_version == 3;
    let default = if v3 {
        "DrillString3.fmu"
    } else {
        "DrillString.fmu"
    };
    let out = args.out.unwrap_or_else(|| PathBuf::from(default));
    let lib = match args.library {
        Some(p) => p,
        None => library_beside_exe()?,
    };
    let so = crate::limits::read_bytes(&lib, crate::limits::MAX_LIBRARY_BYTES)
        .map_err(|e| format!("{e} (build it with `cargo build --release`, or pass --library)"))?;
    let bytes = if v3 {
        package::fmu3(&so)
    } else {
        package::fmu(&so)
    };
    let bytes = bytes.map_err(|e| e.to_string())?;
    write(&out, &bytes)?;
    super::print(&format!(
        "wrote {} ({} bytes, GUID {})\n",
        out.display(),
        bytes.len(),
        if v3 {
            crate::fmi::fmi3::xml::instantiation_token()
        } else {
            xml::guid()
        }
    ))
    .map_err(|e| e.to_string())?;
    let note = match newest_glibc(&so) {
        Some(v) if version_above(&v, PORTABLE_GLIBC) => format!(
            "its binary {} needs GLIBC_{v}: it loads only where glibc is {v} or newer \
             (for the glibc {PORTABLE_GLIBC} FMUs of the README: bash scripts/fmu.sh)\n",
            lib.display()
        ),
        Some(v) => format!(
            "its binary {} needs GLIBC_{v} (at most {PORTABLE_GLIBC}: portable)\n",
            lib.display()
        ),
        None => String::new(),
    };
    super::print(&note).map_err(|e| e.to_string())
}

/// The glibc the README's FMUs are built for (`scripts/fmu.sh`).
const PORTABLE_GLIBC: &str = "2.17";

/// The newest `GLIBC_x.y[.z]` symbol version named in a shared library's bytes (its
/// version-needed strings), if any.
fn newest_glibc(so: &[u8]) -> Option<String> {
    let tag = b"GLIBC_";
    let mut newest: Option<String> = None;
    for (i, _) in so.windows(tag.len()).enumerate().filter(|(_, w)| *w == tag) {
        let rest = &so[i + tag.len()..];
        let n = rest
            .iter()
            .take_while(|b| b.is_ascii_digit() || **b == b'.')
            .count();
        let v = String::from_utf8_lossy(&rest[..n])
            .trim_end_matches('.')
            .to_string();
        if v.contains('.') && newest.as_deref().is_none_or(|old| version_above(&v, old)) {
            newest = Some(v);
        }
    }
    newest
}

/// Whether dotted version `a` is above `b` (numerically, part by part).
fn version_above(a: &str, b: &str) -> bool {
    let parts = |s: &str| -> Vec<u64> { s.split('.').filter_map(|p| p.parse().ok()).collect() };
    parts(a) > parts(b)
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_newest_glibc_version_is_found_numerically() {
        let so = b"\0GLIBC_2.2.5\0GLIBC_2.17\0GLIBC_2.9\0GLIBC_PRIVATE\0";
        assert_eq!(super::newest_glibc(so).as_deref(), Some("2.17"));
        assert!(super::version_above("2.35", "2.17") && !super::version_above("2.9", "2.17"));
    }
}
