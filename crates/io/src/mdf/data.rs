//! A data group's record stream: the chain of data blocks behind `dg_data`
//! (ASAM MDF 4.2 sections 6.20-6.26): one DT, or a DL list (possibly under
//! an HL header) of DT and DZ blocks. Each block becomes a [`Fragment`] of
//! the logical byte stream, decoded on its own so fragments can be decoded
//! in parallel.
//!
//! DZ (section 6.26): `dz_zip_type` 0 is deflate (zlib format, RFC 1950);
//! 1 is "transposition + deflate": the original bytes, taken as rows of
//! `dz_zip_parameter` bytes, were transposed (column-major) before deflate,
//! and the bytes after the last whole row were left as they were. Every
//! declared length is checked before anything is allocated: a DZ block's
//! original length may not exceed what deflate can expand its compressed
//! bytes to (1032:1, RFC 1951's longest match per shortest code).

use super::blocks::{BlockReader, HEADER};
use crate::error::IoError;
use std::collections::HashSet;

/// Logical bytes decoded per task at most, for uncompressed DT blocks:
/// bounds the buffers a task holds (a DT may be gigabytes).
const RAW_PIECE: u64 = 8 << 20;
/// Deflate's largest expansion ratio (258-byte match coded in 2 bits... in
/// practice 1032:1), with slack for the stream's header.
const MAX_INFLATE_RATIO: u64 = 1032;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Encoding {
    Raw,
    Deflate,
    /// Transposed rows of `columns` bytes, then deflate.
    Transposed {
        columns: u64,
    },
}

/// One piece of the logical record stream.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Fragment {
    /// Offset of the block in the file, for messages.
    pub block: u64,
    /// File offset of the stored bytes.
    pub stored_at: u64,
    pub stored_len: u64,
    /// Position of the decoded bytes in the logical stream.
    pub start: u64,
    pub len: u64,
    pub encoding: Encoding,
}

impl BlockReader<'_> {
    /// The fragments of the data behind `link` (0: no data), in order.
    pub fn fragments(&self, link: u64) -> Result<Vec<Fragment>, IoError> {
        let mut out = Vec::new();
        let mut start = 0u64;
        for block in self.data_blocks(link)? {
            self.fragment(block, &mut start, &mut out)?;
        }
        Ok(out)
    }

    /// The DT/DZ block offsets behind `link`, following HL and DL lists.
    fn data_blocks(&self, link: u64) -> Result<Vec<u64>, IoError> {
        if link == 0 {
            return Ok(Vec::new());
        }
        let (id, _, _) = self.header(
            link,
            &[
                b"##DT", b"##DZ", b"##DL", b"##HL", b"##DV", b"##DI", b"##LD",
            ],
        )?;
        match &id {
            b"##DT" | b"##DZ" => Ok(vec![link]),
            b"##HL" => {
                let hl = self.block(link, &[b"##HL"])?;
                self.list_data(hl.link(0))
            }
            b"##DL" => self.list_data(link),
            _ => Err(self.unsupported(format!(
                "data block {} (column-oriented storage of MDF 4.2) is not read; save the file \
                 row-oriented (asammdf: MDF(...).save(..., compression=2))",
                String::from_utf8_lossy(&id)
            ))),
        }
    }

    fn list_data(&self, first: u64) -> Result<Vec<u64>, IoError> {
        let mut out = Vec::new();
        let mut seen = HashSet::new();
        let mut at = first;
        while at != 0 {
            if !seen.insert(at) {
                return Err(self.corrupt(at, "the DL list loops"));
            }
            let dl = self.block(at, &[b"##DL"])?;
            let count = dl
                .u32(4)
                .ok_or_else(|| self.corrupt(at, "DL data section too short"))?
                as usize;
            if count + 1 > dl.links.len() {
                return Err(self.corrupt(
                    at,
                    format!("DL lists {count} blocks but has {} links", dl.links.len()),
                ));
            }
            out.extend_from_slice(&dl.links[1..=count]);
            at = dl.link(0);
        }
        Ok(out)
    }

    fn fragment(
        &self,
        block: u64,
        start: &mut u64,
        out: &mut Vec<Fragment>,
    ) -> Result<(), IoError> {
        let (id, len, links) = self.header(block, &[b"##DT", b"##DZ"])?;
        let body = block + HEADER + 8 * links;
        if &id == b"##DT" {
            let total = len - HEADER - 8 * links;
            let mut done = 0;
            while done < total {
                let n = RAW_PIECE.min(total - done);
                out.push(Fragment {
                    block,
                    stored_at: body + done,
                    stored_len: n,
                    start: *start,
                    len: n,
                    encoding: Encoding::Raw,
                });
                *start += n;
                done += n;
            }
            return Ok(());
        }
        let h = self
            .src
            .read(body, 24)
            .ok_or_else(|| self.corrupt(block, "DZ header runs past the end of the file"))?;
        let org_type = &h[0..2];
        let zip_type = h[2];
        let param = u32::from_le_bytes(h[4..8].try_into().unwrap_or([0; 4])) as u64;
        let org_len = u64::from_le_bytes(h[8..16].try_into().unwrap_or([0; 8]));
        let stored_len = u64::from_le_bytes(h[16..24].try_into().unwrap_or([0; 8]));
        if org_type != b"DT" {
            return Err(self.corrupt(
                block,
                format!(
                    "DZ block holds a {:?} block where record data (DT) was expected",
                    String::from_utf8_lossy(org_type)
                ),
            ));
        }
        // Checked: a stored length near 2^64 wrapped the sum and passed
        // (then the allocation of the stored bytes panicked).
        let end = (body + 24).checked_add(stored_len);
        if end.is_none_or(|end| end > block + len) {
            return Err(self.corrupt(
                block,
                format!("DZ says {stored_len} compressed bytes, the block holds fewer"),
            ));
        }
        if org_len
            > stored_len
                .saturating_mul(MAX_INFLATE_RATIO)
                .saturating_add(64)
        {
            return Err(self.corrupt(
                block,
                format!("DZ claims {org_len} bytes from {stored_len} compressed bytes, more than deflate can hold"),
            ));
        }
        let encoding = match zip_type {
            0 => Encoding::Deflate,
            1 if param > 0 => Encoding::Transposed { columns: param },
            1 => return Err(self.corrupt(block, "transposed DZ block with 0 columns")),
            t => {
                return Err(self.unsupported(format!(
                    "DZ block at offset {block:#x} uses compression type {t} (derail reads deflate 0 and \
                     transposed deflate 1)"
                )));
            }
        };
        out.push(Fragment {
            block,
            stored_at: body + 24,
            stored_len,
            start: *start,
            len: org_len,
            encoding,
        });
        *start += org_len;
        Ok(())
    }

    /// The decoded bytes of one fragment.
    pub fn decode(&self, f: &Fragment) -> Result<Vec<u8>, IoError> {
        let mut s = Scratch::default();
        self.decode_into(f, &mut s)?;
        Ok(match f.encoding {
            Encoding::Raw => s.stored,
            Encoding::Deflate => s.inflated,
            Encoding::Transposed { .. } => s.plain,
        })
    }

    /// The decoded bytes of one fragment, in `s`'s buffers (reused from
    /// fragment to fragment: fresh multi-megabyte buffers per block cost
    /// more in kernel page clearing than the inflate itself).
    pub fn decode_into<'s>(&self, f: &Fragment, s: &'s mut Scratch) -> Result<&'s [u8], IoError> {
        let n =
            usize::try_from(f.stored_len).map_err(|_| self.corrupt(f.block, "block too large"))?;
        // Growing keeps the old bytes, all of which are overwritten below.
        s.stored.resize(n, 0);
        self.src
            .read_into(f.stored_at, &mut s.stored[..n])
            .ok_or_else(|| {
                self.corrupt(f.block, "data runs past the end of the file (truncated?)")
            })?;
        match f.encoding {
            Encoding::Raw => Ok(&s.stored[..n]),
            Encoding::Deflate => {
                self.inflate(f, &s.stored[..n], &mut s.inflated)?;
                Ok(&s.inflated)
            }
            Encoding::Transposed { columns } => {
                self.inflate(f, &s.stored[..n], &mut s.inflated)?;
                untranspose_into(&s.inflated, columns as usize, &mut s.plain);
                Ok(&s.plain)
            }
        }
    }

    /// The inflated (still transposed) bytes of a DZ fragment, in `s`.
    pub fn inflate_into<'s>(&self, f: &Fragment, s: &'s mut Scratch) -> Result<&'s [u8], IoError> {
        let n =
            usize::try_from(f.stored_len).map_err(|_| self.corrupt(f.block, "block too large"))?;
        s.stored.resize(n, 0);
        self.src
            .read_into(f.stored_at, &mut s.stored[..n])
            .ok_or_else(|| {
                self.corrupt(f.block, "data runs past the end of the file (truncated?)")
            })?;
        self.inflate(f, &s.stored[..n], &mut s.inflated)?;
        Ok(&s.inflated)
    }

    fn inflate(&self, f: &Fragment, stored: &[u8], out: &mut Vec<u8>) -> Result<(), IoError> {
        let len =
            usize::try_from(f.len).map_err(|_| self.corrupt(f.block, "DZ block too large"))?;
        out.clear();
        out.reserve(len);
        let mut z = flate2::Decompress::new(true);
        let bad = |detail: String| {
            self.corrupt(
                f.block,
                format!("bad compressed stream in DZ block: {detail}"),
            )
        };
        let status = z
            .decompress_vec(stored, out, flate2::FlushDecompress::Finish)
            .map_err(|e| bad(e.to_string()))?;
        if status != flate2::Status::StreamEnd || out.len() != len {
            return Err(bad(format!(
                "it decompresses to {} bytes, the block says {len}",
                out.len()
            )));
        }
        Ok(())
    }
}

/// Buffers of one decoding task, reused across fragments.
#[derive(Default)]
pub struct Scratch {
    stored: Vec<u8>,
    inflated: Vec<u8>,
    plain: Vec<u8>,
}

/// Undoes the transposition of `t`: rows of `columns` bytes were stored
/// column by column; the bytes after the last whole row are unchanged.
#[cfg(test)]
pub fn untranspose(t: &[u8], columns: usize) -> Vec<u8> {
    let mut out = Vec::new();
    untranspose_into(t, columns, &mut out);
    out
}

/// [`untranspose`] into a reused buffer (every byte is overwritten).
pub fn untranspose_into(t: &[u8], columns: usize, out: &mut Vec<u8>) {
    let rows = t.len() / columns;
    let body = rows * columns;
    out.resize(t.len(), 0);
    // Blocks of rows keep both the reads (one run per column) and the writes
    // (whole rows) within cache.
    const ROWS: usize = 256;
    for r0 in (0..rows).step_by(ROWS) {
        let r1 = (r0 + ROWS).min(rows);
        for c in 0..columns {
            let src = &t[c * rows + r0..c * rows + r1];
            for (k, &b) in src.iter().enumerate() {
                out[(r0 + k) * columns + c] = b;
            }
        }
    }
    out[body..].copy_from_slice(&t[body..]);
}

/// Transposes `data` as [`untranspose`] undoes it.
#[cfg(test)]
pub fn transpose(data: &[u8], columns: usize) -> Vec<u8> {
    let rows = data.len() / columns;
    let body = rows * columns;
    let mut out = vec![0u8; data.len()];
    for r in 0..rows {
        for c in 0..columns {
            out[c * rows + r] = data[r * columns + c];
        }
    }
    out[body..].copy_from_slice(&data[body..]);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn transposition_round_trips_with_a_ragged_tail() {
        let data: Vec<u8> = (0..1003u32).map(|i| (i * 7 % 251) as u8).collect();
        let t = transpose(&data, 10);
        assert_eq!(t[1], data[10], "column 0, row 1");
        assert_eq!(&t[1000..], &data[1000..]);
        assert_eq!(untranspose(&t, 10), data);
    }
}
