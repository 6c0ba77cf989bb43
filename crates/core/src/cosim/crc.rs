//! CRC-32 (IEEE 802.3), the checksum of serialized snapshots and of the FMU archive's
//! entries (zip requires this one).

/// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320), as zip requires.
#[inline]
pub fn crc32(data: &[u8]) -> u32 {
    crc32fast::hash(data)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crc32_check_value() {
        assert_eq!(crc32(b"123456789"), 0xCBF4_3926);
    }
}
