//! Files and documents a face reads, capped: only regular files (a FIFO or a device such
//! as `/dev/zero` is refused before it is opened, so it can neither block nor stream
//! without end), read up to a size limit without reading more than that; and the JSON
//! documents a string parameter carries (a formation, a profile table), capped at the
//! size of a scenario file whichever face sets them.

use crate::error::{io_err, Error};
use std::io::Read;
use std::path::Path;

/// The largest scenario file read, bytes (16 MiB: a formation of many thousand layers fits).
pub const MAX_SCENARIO_BYTES: u64 = 16 << 20;
/// The largest input file read, bytes.
pub const MAX_INPUT_FILE_BYTES: u64 = 256 << 20;
/// The largest shared library packaged into an FMU, bytes (the release build is ~3 MB).
pub const MAX_LIBRARY_BYTES: u64 = 256 << 20;
/// The largest document a string parameter may hold, bytes: what fits a scenario file.
pub const MAX_DOCUMENT_BYTES: usize = MAX_SCENARIO_BYTES as usize;

/// Reads the regular file `path`, refusing anything else (a folder, a FIFO, a device) and
/// a file longer than `max_bytes`, without reading more than that.
pub fn read_bytes(path: &Path, max_bytes: u64) -> Result<Vec<u8>, Error> {
    let io = |e: &dyn std::fmt::Display| io_err(path, e);
    // Checked before the open: opening a FIFO blocks until a writer comes.
    let regular = |m: &std::fs::Metadata| {
        if m.is_file() {
            Ok(())
        } else {
            Err(io(
                &"not a regular file (a folder, a FIFO or a device is refused)",
            ))
        }
    };
    regular(&std::fs::metadata(path).map_err(|e| io(&e))?)?;
    let file = std::fs::File::open(path).map_err(|e| io(&e))?;
    // And after it: the path may have been replaced in between.
    regular(&file.metadata().map_err(|e| io(&e))?)?;
    let mut bytes = Vec::new();
    file.take(max_bytes + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| io(&e))?;
    if bytes.len() as u64 > max_bytes {
        return Err(io(&format!(
            "larger than the limit of {max_bytes} bytes (is it the right file?)"
        )));
    }
    Ok(bytes)
}

/// [`read_bytes`] of a UTF-8 text file.
pub fn read_text(path: &Path, max_bytes: u64) -> Result<String, Error> {
    let bytes = read_bytes(path, max_bytes)?;
    String::from_utf8(bytes).map_err(|e| io_err(path, format!("not UTF-8 text: {e}")))
}

/// Refuses a document (the value of string parameter `name`) longer than
/// [`MAX_DOCUMENT_BYTES`], before anything parses it.
pub fn check_document(name: &str, text: &str) -> Result<(), Error> {
    if text.len() > MAX_DOCUMENT_BYTES {
        return Err(Error::Scenario {
            field: name.to_string(),
            message: format!(
                "{} bytes, over the limit of {MAX_DOCUMENT_BYTES} bytes (what a scenario file may hold)",
                text.len()
            ),
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A folder and a device are refused before they are read; a FIFO without a writer
    /// is refused without blocking (the test would hang otherwise).
    #[test]
    fn only_regular_files_are_read() {
        let dir = std::env::temp_dir().join(format!("drillsim-files-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let fifo = dir.join("fifo");
        let _ = std::fs::remove_file(&fifo);
        let made = std::process::Command::new("mkfifo").arg(&fifo).status();
        let mut refused = vec![dir.clone(), "/dev/zero".into(), "/dev/null".into()];
        if made.is_ok_and(|s| s.success()) {
            refused.push(fifo.clone());
        }
        for path in &refused {
            let e = read_text(path, 100).unwrap_err().to_string();
            assert!(e.contains("not a regular file"), "{}: {e}", path.display());
        }
        let file = dir.join("ok.json");
        std::fs::write(&file, "{}").unwrap();
        assert_eq!(read_text(&file, 2).unwrap(), "{}");
        assert!(read_text(&file, 1)
            .unwrap_err()
            .to_string()
            .contains("limit of 1 bytes"));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
