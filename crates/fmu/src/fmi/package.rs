//! The `.fmu` archives: zips with `modelDescription.xml`, the binary
//! (`binaries/linux64/DrillString.so` for FMI 2.0, `binaries/x86_64-linux/DrillString3.so`
//! for FMI 3.0: the same library), an empty `resources/`, the documentation page and the
//! licenses (`documentation/index.html`, `documentation/licenses/`), written uncompressed
//! ("stored") by hand, which needs no compression crate and which every importer reads.

use std::io::Write;

pub use crate::cosim::crc::crc32;
use crate::variables::docs::Fmi;

/// One file of the archive: its path inside the zip, its bytes and whether it is executable.
pub struct Entry<'a> {
    /// Path with `/` separators; a name ending in `/` is a folder (no data).
    pub name: &'a str,
    /// Content.
    pub data: &'a [u8],
    /// Unix mode 0755 instead of 0644.
    pub executable: bool,
}

/// The zip bytes of `entries`, stored uncompressed, dated 1980-01-01 (reproducible).
pub fn zip(entries: &[Entry]) -> std::io::Result<Vec<u8>> {
    const DOS_DATE: u16 = (1 << 5) | 1; // 1980-01-01
    let mut out = Vec::new();
    let mut central = Vec::new();
    for e in entries {
        let size = u32::try_from(e.data.len())
            .map_err(|_| std::io::Error::other(format!("{} is over 4 GiB", e.name)))?;
        let offset =
            u32::try_from(out.len()).map_err(|_| std::io::Error::other("archive is over 4 GiB"))?;
        let crc = crc32(e.data);
        let name = e.name.as_bytes();
        let common = |w: &mut Vec<u8>| -> std::io::Result<()> {
            w.write_all(&20u16.to_le_bytes())?; // version needed: 2.0
            w.write_all(&0u16.to_le_bytes())?; // flags
            w.write_all(&0u16.to_le_bytes())?; // method: stored
            w.write_all(&0u16.to_le_bytes())?; // time
            w.write_all(&DOS_DATE.to_le_bytes())?;
            w.write_all(&crc.to_le_bytes())?;
            w.write_all(&size.to_le_bytes())?; // compressed
            w.write_all(&size.to_le_bytes())?; // uncompressed
            w.write_all(&(name.len() as u16).to_le_bytes())?;
            w.write_all(&0u16.to_le_bytes()) // extra length
        };
        out.write_all(&0x0403_4b50u32.to_le_bytes())?;
        common(&mut out)?;
        out.write_all(name)?;
        out.write_all(e.data)?;

        let mode: u32 = if e.name.ends_with('/') {
            (0o40755 << 16) | 0x10 // Unix folder, and the MS-DOS folder bit
        } else if e.executable {
            0o100755 << 16
        } else {
            0o100644 << 16
        };
        central.write_all(&0x0201_4b50u32.to_le_bytes())?;
        central.write_all(&((3u16 << 8) | 20).to_le_bytes())?; // made by: Unix, 2.0
        common(&mut central)?;
        central.write_all(&0u16.to_le_bytes())?; // comment length
        central.write_all(&0u16.to_le_bytes())?; // disk
        central.write_all(&0u16.to_le_bytes())?; // internal attributes
        central.write_all(&mode.to_le_bytes())?;
        central.write_all(&offset.to_le_bytes())?;
        central.write_all(name)?;
    }
    let cd_offset = out.len() as u32;
    out.write_all(&central)?;
    let n = entries.len() as u16;
    out.write_all(&0x0605_4b50u32.to_le_bytes())?;
    out.write_all(&0u16.to_le_bytes())?; // this disk
    out.write_all(&0u16.to_le_bytes())?; // disk with the central directory
    out.write_all(&n.to_le_bytes())?;
    out.write_all(&n.to_le_bytes())?;
    out.write_all(&(central.len() as u32).to_le_bytes())?;
    out.write_all(&cd_offset.to_le_bytes())?;
    out.write_all(&0u16.to_le_bytes())?; // comment length
    Ok(out)
}

/// The crate's licenses (`license` in both model descriptions: MIT OR Apache-2.0), shipped
/// in `documentation/licenses/` (FMI 3.0 2.5; read by FMI 2.0 importers as documentation).
const LICENSE_MIT: &str = include_str!("../../../../LICENSE-MIT");
const LICENSE_APACHE: &str = include_str!("../../../../LICENSE-APACHE");

/// The `.fmu` archive of a model description, its binary at `binary` inside the zip and
/// the documentation page generated from the variable table.
fn archive(
    xml: &str,
    binary: &str,
    so: &[u8],
    (title, fmi): (&str, Fmi),
) -> std::io::Result<Vec<u8>> {
    let doc = crate::variables::docs::html(title, fmi);
    zip(&[
        Entry {
            name: "modelDescription.xml",
            data: xml.as_bytes(),
            executable: false,
        },
        Entry {
            name: binary,
            data: so,
            executable: true,
        },
        Entry {
            name: "resources/",
            data: &[],
            executable: false,
        },
        Entry {
            name: "documentation/index.html",
            data: doc.as_bytes(),
            executable: false,
        },
        Entry {
            name: "documentation/licenses/",
            data: &[],
            executable: false,
        },
        Entry {
            name: "documentation/licenses/LICENSE-MIT",
            data: LICENSE_MIT.as_bytes(),
            executable: false,
        },
        Entry {
            name: "documentation/licenses/LICENSE-APACHE",
            data: LICENSE_APACHE.as_bytes(),
            executable: false,
        },
    ])
}

/// The FMI 2.0 `DrillString.fmu` bytes for the shared library `so` (the cdylib of this
/// build, which exports both FMI versions).
pub fn fmu(so: &[u8]) -> std::io::Result<Vec<u8>> {
    let binary = format!("binaries/linux64/{}.so", super::xml::MODEL_IDENTIFIER);
    archive(
        &super::xml::model_description(),
        &binary,
        so,
        ("DrillString (FMI 2.0)", Fmi::V2),
    )
}

/// The FMI 3.0 `DrillString3.fmu` bytes for the same shared library.
pub fn fmu3(so: &[u8]) -> std::io::Result<Vec<u8>> {
    use super::fmi3::xml;
    let binary = format!("binaries/{}/{}.so", xml::PLATFORM, xml::MODEL_IDENTIFIER);
    archive(
        &xml::model_description(),
        &binary,
        so,
        ("DrillString3 (FMI 3.0)", Fmi::V3),
    )
}
