//! Where a channel's raw value sits in a record and how to read it
//! (ASAM MDF 4.2 section 6.16: `cn_data_type`, `cn_byte_offset`,
//! `cn_bit_offset`, `cn_bit_count`; invalidation bit `cn_inval_bit_pos`
//! in the invalidation bytes after the data bytes, a set bit meaning
//! "invalid").
//!
//! Offsets here are from the start of the record's data bytes (after the
//! record id, which the caller strips).

/// The numeric encodings derail reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    F64Le,
    F32Le,
    F64Be,
    F32Be,
    /// Little-endian integer of `bits` bits at a bit offset, in up to 8 bytes.
    IntLe {
        signed: bool,
    },
    /// Big-endian byte-aligned integer of 1, 2, 4 or 8 bytes.
    IntBe {
        signed: bool,
    },
    /// Virtual master (`cn_type` 3): the raw value is the record index.
    RecordIndex,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Layout {
    pub kind: Kind,
    /// Byte offset in the data bytes.
    pub byte: usize,
    /// Bytes to read from `byte` (1..=8).
    pub width: usize,
    pub bit_offset: u32,
    pub bits: u32,
    /// Invalidation: (byte offset in the data+invalidation bytes, bit mask),
    /// or `AlwaysInvalid`.
    pub invalid: Invalidation,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Invalidation {
    None,
    Bit {
        byte: usize,
        mask: u8,
    },
    /// `cn_flags` bit 0: every value of the channel is invalid.
    All,
}

const DATA_TYPE_NAMES: [&str; 17] = [
    "unsigned integer LE",
    "unsigned integer BE",
    "signed integer LE",
    "signed integer BE",
    "float LE",
    "float BE",
    "string (Latin-1)",
    "string (UTF-8)",
    "string (UTF-16 LE)",
    "string (UTF-16 BE)",
    "byte array",
    "MIME sample",
    "MIME stream",
    "CANopen date",
    "CANopen time",
    "complex LE",
    "complex BE",
];

impl Layout {
    /// The layout of a channel, or why it is not a number derail reads.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        cn_type: u8,
        data_type: u8,
        bit_offset: u8,
        byte_offset: u32,
        bit_count: u32,
        flags: u32,
        inval_bit: u32,
        data_bytes: u32,
        inval_bytes: u32,
    ) -> Result<Layout, String> {
        let invalid = if flags & 1 != 0 {
            Invalidation::All
        } else if flags & 2 != 0 {
            if inval_bit / 8 >= inval_bytes {
                return Err(format!(
                    "invalidation bit {inval_bit} lies outside the {inval_bytes} invalidation bytes"
                ));
            }
            Invalidation::Bit {
                // In usize: two u32 fields from the file may sum past u32.
                byte: data_bytes as usize + (inval_bit / 8) as usize,
                mask: 1 << (inval_bit % 8),
            }
        } else {
            Invalidation::None
        };
        if cn_type == 3 {
            return Ok(Layout {
                kind: Kind::RecordIndex,
                byte: 0,
                width: 0,
                bit_offset: 0,
                bits: 64,
                invalid,
            });
        }
        match cn_type {
            0 | 2 => {}
            1 => return Err("variable-length signal data (VLSD), not a number per sample".into()),
            t => {
                return Err(format!(
                    "channel type {t} (only fixed-length and master channels are read)"
                ));
            }
        }
        let name = DATA_TYPE_NAMES
            .get(data_type as usize)
            .copied()
            .unwrap_or("unknown data type");
        let kind = match (data_type, bit_count) {
            (4, 64) => Kind::F64Le,
            (4, 32) => Kind::F32Le,
            (5, 64) => Kind::F64Be,
            (5, 32) => Kind::F32Be,
            (4 | 5, b) => {
                return Err(format!(
                    "{b}-bit {name} (derail reads 32- and 64-bit floats)"
                ));
            }
            (0 | 2, 1..=64) => Kind::IntLe {
                signed: data_type == 2,
            },
            (1 | 3, 8 | 16 | 32 | 64) if bit_offset == 0 => Kind::IntBe {
                signed: data_type == 3,
            },
            (0..=3, b) => return Err(format!("{b}-bit {name} at bit offset {bit_offset}")),
            _ => return Err(format!("data type {name}, not a number")),
        };
        if matches!(kind, Kind::F64Le | Kind::F32Le | Kind::F64Be | Kind::F32Be) && bit_offset != 0
        {
            return Err(format!("{name} at bit offset {bit_offset}"));
        }
        let width = (bit_offset as usize + bit_count as usize).div_ceil(8);
        if width > 8 {
            return Err(format!(
                "{bit_count} bits at bit offset {bit_offset} span more than 8 bytes"
            ));
        }
        if byte_offset as u64 + width as u64 > u64::from(data_bytes) {
            return Err(format!(
                "value at byte {byte_offset} ({width} bytes) lies outside the record's {data_bytes} data bytes"
            ));
        }
        Ok(Layout {
            kind,
            byte: byte_offset as usize,
            width,
            bit_offset: bit_offset as u32,
            bits: bit_count,
            invalid,
        })
    }

    /// The raw value in `rec` (the record's data and invalidation bytes);
    /// `index` is the record's index, for virtual masters.
    #[inline]
    pub fn raw(&self, rec: &[u8], index: u64) -> f64 {
        let b = &rec[self.byte..self.byte + self.width];
        match self.kind {
            Kind::F64Le => f64::from_le_bytes(b.try_into().unwrap_or([0; 8])),
            Kind::F32Le => f32::from_le_bytes(b.try_into().unwrap_or([0; 4])) as f64,
            Kind::F64Be => f64::from_be_bytes(b.try_into().unwrap_or([0; 8])),
            Kind::F32Be => f32::from_be_bytes(b.try_into().unwrap_or([0; 4])) as f64,
            Kind::IntLe { signed } => {
                let mut w = [0u8; 8];
                w[..self.width].copy_from_slice(b);
                let v = u64::from_le_bytes(w) >> self.bit_offset;
                int(v, self.bits, signed)
            }
            Kind::IntBe { signed } => {
                let mut w = [0u8; 8];
                w[8 - self.width..].copy_from_slice(b);
                int(u64::from_be_bytes(w), self.bits, signed)
            }
            Kind::RecordIndex => index as f64,
        }
    }

    /// Whether the sample in `rec` is flagged invalid.
    #[inline]
    pub fn is_invalid(&self, rec: &[u8]) -> bool {
        match self.invalid {
            Invalidation::None => false,
            Invalidation::All => true,
            Invalidation::Bit { byte, mask } => rec[byte] & mask != 0,
        }
    }
}

#[inline]
fn int(v: u64, bits: u32, signed: bool) -> f64 {
    if bits >= 64 {
        return if signed { v as i64 as f64 } else { v as f64 };
    }
    let v = v & ((1u64 << bits) - 1);
    if signed && v >> (bits - 1) & 1 == 1 {
        (v as i64 - (1i64 << bits)) as f64
    } else {
        v as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integers_at_bit_offsets_and_signs() {
        // 12-bit signed value -5 at bit offset 4 of byte 1.
        let raw: u16 = ((-5i16 as u16) & 0x0fff) << 4;
        let mut rec = vec![0u8; 4];
        rec[1..3].copy_from_slice(&raw.to_le_bytes());
        let l = Layout::new(0, 2, 4, 1, 12, 0, 0, 4, 0).unwrap();
        assert_eq!(l.raw(&rec, 0), -5.0);
        let l = Layout::new(0, 3, 0, 0, 16, 0, 0, 4, 0).unwrap();
        rec[0..2].copy_from_slice(&(-300i16).to_be_bytes());
        assert_eq!(l.raw(&rec, 0), -300.0);
        assert!(
            Layout::new(0, 6, 0, 0, 8, 0, 0, 4, 0).is_err(),
            "strings are not numbers"
        );
        assert!(
            Layout::new(0, 4, 0, 2, 64, 0, 0, 4, 0).is_err(),
            "outside the record"
        );
    }

    #[test]
    fn invalidation_bits_follow_the_data_bytes() {
        // 8 data bytes, 1 invalidation byte, bit 3.
        let l = Layout::new(0, 4, 0, 0, 64, 2, 3, 8, 1).unwrap();
        let mut rec = vec![0u8; 9];
        assert!(!l.is_invalid(&rec));
        rec[8] = 1 << 3;
        assert!(l.is_invalid(&rec));
        assert!(Layout::new(0, 4, 0, 0, 64, 2, 9, 8, 1).is_err());
        // The invalidation byte past 2^32: data bytes and bit position are
        // u32 in the file, their sum is not (it overflowed u32 before).
        let l = Layout::new(0, 4, 0, 0, 64, 2, 8 * 16, u32::MAX - 8, 17).unwrap();
        assert_eq!(
            l.invalid,
            Invalidation::Bit {
                byte: u32::MAX as usize + 8,
                mask: 1
            }
        );
    }
}
