//! Output files written safely. Each file is written to a new temporary file beside its
//! target (same folder, so the rename cannot cross file systems) and renamed over the
//! target only once the whole run has succeeded: a failed or interrupted run leaves the
//! previous outputs as they were, never a truncated time series beside an old summary.
//! A target that is a symbolic link or a folder is refused (nothing is written through a
//! link), and numbers are written through one buffer without allocating per value.

use crate::error::{io_err, Error};
use std::fs::{File, OpenOptions};
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Mutex;

/// Distinguishes temporary files of one process.
static SERIAL: AtomicU64 = AtomicU64::new(0);

/// The temporary files not yet committed or removed, for [`remove_pending`] on a signal.
/// [`commit`] holds the lock while it renames, so a signal never splits a commit.
static PENDING: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

fn pending() -> std::sync::MutexGuard<'static, Vec<PathBuf>> {
    // A panic while holding the lock leaves the list as it was: still usable.
    PENDING.lock().unwrap_or_else(|e| e.into_inner())
}

/// Removes every temporary file not yet committed (the signal thread's last act before
/// the process exits: SIGINT and SIGTERM leave no `.timeseries.csv.PID.N.tmp` behind).
pub fn remove_pending() {
    for temp in pending().drain(..) {
        let _ = std::fs::remove_file(temp);
    }
}

/// Starts the thread that, on SIGINT or SIGTERM, removes the temporary files
/// ([`remove_pending`]), says so and exits with 128 + the signal's number (130, 143), as
/// a shell reports a process killed by it. Once per process; an error starting it is
/// not fatal (the outputs are still never left half-written, only the temporary files).
pub fn clean_up_on_signals() {
    use signal_hook::consts::{SIGINT, SIGTERM};
    let Ok(mut signals) = signal_hook::iterator::Signals::new([SIGINT, SIGTERM]) else {
        return;
    };
    let _ = std::thread::Builder::new()
        .name("signals".into())
        .spawn(move || {
            if let Some(signal) = signals.forever().next() {
                remove_pending();
                let name = if signal == SIGINT {
                    "SIGINT"
                } else {
                    "SIGTERM"
                };
                super::complain(&format!("interrupted by {name}; temporary files removed"));
                std::process::exit(128 + signal);
            }
        });
}

/// Refuses `target` if it is a symbolic link or a folder; a missing target is fine.
pub fn check_target(target: &Path) -> Result<(), Error> {
    match std::fs::symlink_metadata(target) {
        Ok(m) if m.file_type().is_symlink() => Err(io_err(
            target,
            "is a symbolic link: refusing to write through it (remove it or choose another --out)",
        )),
        Ok(m) if m.is_dir() => Err(io_err(target, "is a folder, not a file")),
        _ => Ok(()),
    }
}

/// One output file being written: a temporary file until [`commit`] renames it.
pub struct Staged {
    target: PathBuf,
    temp: PathBuf,
    writer: Option<BufWriter<File>>,
}

impl Staged {
    /// Creates the temporary file for `target` (the folder must exist). `create_new`
    /// refuses an existing path, a planted symbolic link included.
    pub fn create(target: &Path) -> Result<Staged, Error> {
        check_target(target)?;
        let dir = target.parent().filter(|d| !d.as_os_str().is_empty());
        let name = target
            .file_name()
            .ok_or_else(|| io_err(target, "has no file name"))?
            .to_string_lossy();
        let temp_name = format!(
            ".{name}.{}.{}.tmp",
            std::process::id(),
            SERIAL.fetch_add(1, Ordering::Relaxed)
        );
        let temp = dir.map_or_else(|| PathBuf::from(&temp_name), |d| d.join(&temp_name));
        let mut list = pending();
        let file = OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(&temp)
            .map_err(|e| io_err(&temp, e))?;
        list.push(temp.clone());
        drop(list);
        Ok(Staged {
            target: target.to_path_buf(),
            temp,
            writer: Some(BufWriter::with_capacity(1 << 16, file)),
        })
    }

    /// The buffered writer of the temporary file.
    pub fn writer(&mut self) -> &mut BufWriter<File> {
        self.writer.as_mut().expect("open until committed")
    }

    /// The final path.
    pub fn target(&self) -> &Path {
        &self.target
    }

    /// An [`Error::Io`] naming the final path.
    pub fn err(&self, e: impl std::fmt::Display) -> Error {
        io_err(&self.target, e)
    }

    fn finish(&mut self) -> Result<(), Error> {
        let w = self.writer.take().expect("finished once");
        let file = w
            .into_inner()
            .map_err(|e| io_err(&self.target, e.error()))?;
        file.sync_all().map_err(|e| io_err(&self.target, e))
    }
}

impl Drop for Staged {
    /// A file that was not committed is removed: nothing half-written stays behind.
    fn drop(&mut self) {
        let mut list = pending();
        let _ = std::fs::remove_file(&self.temp);
        list.retain(|t| t != &self.temp);
    }
}

/// Flushes every file to disk, then renames each over its target: the previous outputs
/// are replaced only when all the new ones are complete.
pub fn commit(mut files: Vec<Staged>) -> Result<(), Error> {
    for f in &mut files {
        f.finish()?;
    }
    // Held over the renames (and released before the files drop, which takes it too).
    let list = pending();
    for f in &files {
        check_target(&f.target)?;
        std::fs::rename(&f.temp, &f.target).map_err(|e| io_err(&f.target, e))?;
    }
    drop(list);
    Ok(())
}

/// Writes `x` in the shortest form that reads back as the same `f64`: plain decimals for
/// ordinary magnitudes, exponent notation outside `[1e-5, 1e16)` (where the plain form
/// would spell out hundreds of zeros). No allocation.
///
/// The digits come from `zmij` (Schubfach), several times faster than std's `{}` and the
/// same shortest round-trip digits. Its spelling differs in two places, both mended here
/// so the files stay byte for byte what std's `{}` / `{:e}` wrote: integers end in `.0`
/// (`1.0`, std `1`) and positive exponents carry a sign (`1e+16`, std `1e16`).
#[inline]
pub fn write_f64(w: &mut impl Write, x: f64) -> std::io::Result<()> {
    let mut buffer = zmij::Buffer::new();
    let text = buffer.format(x).as_bytes();
    if let Some(integer) = text.strip_suffix(b".0") {
        return w.write_all(integer);
    }
    // Only a finite value of 1e16 or more has a positive exponent: no scan for the rest.
    let plus = if x.abs() >= 1e16 && x.is_finite() {
        text.iter().position(|&b| b == b'+')
    } else {
        None
    };
    match plus {
        Some(plus) => {
            w.write_all(&text[..plus])?;
            w.write_all(&text[plus + 1..])
        }
        None => w.write_all(text),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn floats_read_back_exactly_and_stay_short() {
        let values = [
            0.0,
            -0.0,
            1.0,
            0.1,
            -2.5e-7,
            1e-300,
            5e-324,
            f64::MAX,
            123456.789,
            1e16,
            9.999999999999998e15,
            std::f64::consts::PI,
        ];
        for x in values {
            let mut buf = Vec::new();
            write_f64(&mut buf, x).unwrap();
            let text = String::from_utf8(buf).unwrap();
            let back: f64 = text.parse().unwrap();
            assert_eq!(back.to_bits(), x.to_bits(), "{x} written as {text}");
            assert!(text.len() <= 24, "{x} written as {text}");
        }
    }

    /// std's formatting, which wrote the CSV files before `zmij` did.
    fn std_form(x: f64) -> String {
        let a = x.abs();
        if a == 0.0 || (1e-5..1e16).contains(&a) || !a.is_finite() {
            format!("{x}")
        } else {
            format!("{x:e}")
        }
    }

    /// The written text parses back to the same bits and is std's, byte for byte, but for
    /// ties: where two shortest forms are equally near (a 17-digit value exactly halfway,
    /// e.g. 1658206780088562.25 with a last step of 0.25), std rounds the last digit up
    /// and zmij to even; both read back exactly and have the same length. Over random bit
    /// patterns (every exponent, subnormals, NaN and infinities) and over values of a few
    /// digits at every power of ten from 1e-30 to 1e30, both signs.
    #[test]
    fn same_text_as_std_and_same_bits_back() {
        let mut seed = 0x9e37_79b9_7f4a_7c15_u64;
        let mut random = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            seed
        };
        let patterns = (0..200_000).map(|_| f64::from_bits(random()));
        let short = (-30..=30).flat_map(|e| {
            [1.0, 1.5, 2.0, 9.99, 123.0, 0.1]
                .into_iter()
                .flat_map(move |m| [m * 10f64.powi(e), -m * 10f64.powi(e)])
        });
        let edges = [f64::INFINITY, f64::NEG_INFINITY, f64::NAN, 1e-5, 1e16, -0.0];
        let mut ties = 0;
        for x in patterns.chain(short).chain(edges) {
            let mut buf = Vec::new();
            write_f64(&mut buf, x).unwrap();
            let text = String::from_utf8(buf).unwrap();
            let back: f64 = text.parse().unwrap();
            assert!(
                back.to_bits() == x.to_bits() || (x.is_nan() && back.is_nan()),
                "{x:e} written as {text}"
            );
            let std = std_form(x);
            if text != std {
                let std_back: f64 = std.parse().unwrap();
                assert!(
                    text.len() == std.len() && std_back.to_bits() == x.to_bits(),
                    "{text} against std's {std}"
                );
                ties += 1;
            }
        }
        // Ties are rare: 65 of the 200,000 random patterns.
        assert!(ties < 1_000, "{ties} ties");
    }
}
