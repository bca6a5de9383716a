//! NI TDMS records (`.tdms`), read by derail's own decoder of the segment
//! layout ([`segments`]).
//!
//! Why our own: `tdms-rs` 2.0 ignores the interleaved bit and returns wrong
//! values without an error, and `tdms` 0.3 tried to allocate 4 GiB on a
//! small interleaved file (measured here, `docs/formats.md`). TDMS's layout
//! is short and documented by NI, so the reader is small.
//!
//! Groups and channels: a column is a channel (`/'group'/'channel'`), its
//! group tells same-named channels apart (`name@group`). Each group is a
//! raster; its time is a channel named `time` of the group, or else the
//! waveform properties `wf_start_offset + i * wf_increment` [s] (relative
//! to `wf_start_time`), offered as a column named `time` of the group.
//! Units: the `unit_string` property.

mod segments;

use crate::error::IoError;
use crate::file_source::FileSource;
use crate::reader::{ColumnInfo, ColumnRequest, GroupRef, RecordReader, not_finite};
use rayon::prelude::*;
use segments::{Object, Value, type_name, type_size};
use std::path::Path;

/// Bytes read per piece at most, so a reader never holds a whole segment.
const READ_PIECE: u64 = 8 << 20;

enum Column {
    /// Index into `objects`.
    Channel(usize),
    /// The waveform time of the group whose channels are these objects.
    WaveformTime {
        increment: f64,
        offset: f64,
        samples: u64,
    },
}

pub struct TdmsReader {
    src: FileSource,
    objects: Vec<Object>,
    names: Vec<String>,
    columns: Vec<Column>,
    /// (group index, group name) of each column.
    groups: Vec<(usize, String)>,
}

/// `/'group'/'channel'` into its parts ('' inside a name is a quote).
fn split_path(path: &str) -> Vec<String> {
    let mut parts = Vec::new();
    let mut cur = String::new();
    let mut chars = path.chars().peekable();
    let mut inside = false;
    while let Some(c) = chars.next() {
        match (inside, c) {
            (false, '\'') => inside = true,
            (true, '\'') if chars.peek() == Some(&'\'') => {
                chars.next();
                cur.push('\'');
            }
            (true, '\'') => {
                inside = false;
                parts.push(std::mem::take(&mut cur));
            }
            (true, c) => cur.push(c),
            _ => {}
        }
    }
    parts
}

fn number(o: &Object, name: &str) -> Option<f64> {
    match o.property(name) {
        Some(Value::Number(v)) => Some(*v),
        _ => None,
    }
}

impl TdmsReader {
    pub fn open(path: &Path) -> Result<Self, IoError> {
        let src = FileSource::open(path)?;
        let objects = segments::read(&src)?;
        let mut group_names: Vec<String> = Vec::new();
        let (mut names, mut columns, mut groups) = (Vec::new(), Vec::new(), Vec::new());
        for (k, o) in objects.iter().enumerate() {
            let parts = split_path(&o.path);
            let [group, channel] = &parts[..] else {
                continue;
            };
            let g = match group_names.iter().position(|n| n == group) {
                Some(g) => g,
                None => {
                    group_names.push(group.clone());
                    group_names.len() - 1
                }
            };
            names.push(channel.clone());
            columns.push(Column::Channel(k));
            groups.push((g, group.clone()));
        }
        // A waveform time column for each group without a `time` channel.
        for (g, group) in group_names.iter().enumerate() {
            let has_time = names
                .iter()
                .zip(&groups)
                .any(|(n, (gg, _))| *gg == g && n == "time");
            let first = columns
                .iter()
                .zip(&groups)
                .find_map(|(c, (gg, _))| match c {
                    Column::Channel(k) if *gg == g => Some(&objects[*k]),
                    _ => None,
                });
            if let (false, Some(o)) = (has_time, first)
                && let Some(increment) = number(o, "wf_increment")
            {
                names.push("time".into());
                columns.push(Column::WaveformTime {
                    increment,
                    offset: number(o, "wf_start_offset").unwrap_or(0.0),
                    samples: o.samples(),
                });
                groups.push((g, group.clone()));
            }
        }
        Ok(Self {
            src,
            objects,
            names,
            columns,
            groups,
        })
    }

    fn corrupt(&self, detail: String) -> IoError {
        IoError::Corrupt {
            file: self.src.path().to_path_buf(),
            format: "TDMS",
            detail,
        }
    }

    /// The values of column `index` times `scale`; the first non-finite
    /// one is an error.
    fn values(&self, req: &ColumnRequest) -> Result<Vec<f64>, IoError> {
        let o = match &self.columns[req.index] {
            Column::WaveformTime {
                increment,
                offset,
                samples,
            } => {
                if !(increment.is_finite() && *increment > 0.0) {
                    return Err(self.corrupt(format!(
                        "wf_increment {increment} of {} is not a positive time",
                        self.groups[req.index].1
                    )));
                }
                return Ok((0..*samples)
                    .map(|i| (offset + i as f64 * increment) * req.scale)
                    .collect());
            }
            Column::Channel(k) => &self.objects[*k],
        };
        let t = o.data_type.unwrap_or(0);
        let size = type_size(t).ok_or_else(|| IoError::UnsupportedColumnType {
            file: self.src.path().to_path_buf(),
            column: req.column.clone(),
            found: type_name(t),
        })?;
        let n =
            usize::try_from(o.samples()).map_err(|_| self.corrupt("too many samples".into()))?;
        let mut out = vec![0.0; n];
        crate::memory::prefer_huge_pages(&out);
        if t == TDMS_F64 && cfg!(target_endian = "little") && o.pieces.iter().all(|p| p.stride == 8)
        {
            return self.contiguous_f64(o, req, out);
        }
        let mut at = 0usize;
        let mut buf: Vec<u8> = Vec::new();
        for p in &o.pieces {
            let per_read = (READ_PIECE / p.stride).max(1);
            let mut done = 0;
            while done < p.count {
                let m = per_read.min(p.count - done);
                // One buffer per channel, reused: fresh buffers per piece
                // cost more in page clearing than the conversion.
                buf.resize(((m - 1) * p.stride + size) as usize, 0);
                self.src
                    .read_into(p.offset + done * p.stride, &mut buf)
                    .ok_or_else(|| {
                        self.corrupt(format!(
                            "raw data of {} runs past the end of the file (truncated?)",
                            o.path
                        ))
                    })?;
                let target = &mut out[at..at + m as usize];
                convert(t, &buf, p.stride as usize, size as usize, req.scale, target);
                if let Some(i) = target.iter().position(|v| !v.is_finite()) {
                    let raw = target[i] / req.scale;
                    return Err(not_finite(self.src.path(), req, at + i, 0, raw));
                }
                at += m as usize;
                done += m;
            }
        }
        Ok(out)
    }

    /// A channel of contiguous little-endian float64 pieces (what DAQ
    /// software writes by default): each piece is read straight into the
    /// channel's memory, with no buffer between (the copy through a buffer
    /// was a third of the read's CPU time), then scaled and checked in place.
    fn contiguous_f64(
        &self,
        o: &Object,
        req: &ColumnRequest,
        mut out: Vec<f64>,
    ) -> Result<Vec<f64>, IoError> {
        let mut at = 0usize;
        for p in &o.pieces {
            let n = p.count as usize;
            let target = &mut out[at..at + n];
            // Every bit pattern is a valid f64 and the host is little-endian
            // (checked by the caller), so the file's bytes are the values.
            let bytes =
                unsafe { std::slice::from_raw_parts_mut(target.as_mut_ptr().cast::<u8>(), n * 8) };
            for (k, chunk) in bytes.chunks_mut(READ_PIECE as usize).enumerate() {
                let offset = p.offset + (k as u64) * READ_PIECE;
                self.src.read_into(offset, chunk).ok_or_else(|| {
                    self.corrupt(format!(
                        "raw data of {} runs past the end of the file (truncated?)",
                        o.path
                    ))
                })?;
            }
            if req.scale != 1.0 {
                target.iter_mut().for_each(|v| *v *= req.scale);
            }
            if let Some(i) = target.iter().position(|v| !v.is_finite()) {
                let raw = target[i] / req.scale;
                return Err(not_finite(self.src.path(), req, at + i, 0, raw));
            }
            at += n;
        }
        Ok(out)
    }
}

/// TDMS's data type code of float64 (`tdsTypeDoubleFloat`).
const TDMS_F64: u32 = 10;

/// Values of TDMS type `t` at `stride` in `bytes`, times `scale`.
fn convert(t: u32, bytes: &[u8], stride: usize, size: usize, scale: f64, out: &mut [f64]) {
    let at = |i: usize| &bytes[i * stride..i * stride + size];
    macro_rules! each {
        ($f:expr) => {
            out.iter_mut()
                .enumerate()
                .for_each(|(i, o)| *o = $f(at(i)) * scale)
        };
    }
    match t {
        1 => each!(|s: &[u8]| s[0] as i8 as f64),
        5 | 0x21 => each!(|s: &[u8]| s[0] as f64),
        2 => each!(|s: &[u8]| i16::from_le_bytes([s[0], s[1]]) as f64),
        6 => each!(|s: &[u8]| u16::from_le_bytes([s[0], s[1]]) as f64),
        3 => each!(|s: &[u8]| i32::from_le_bytes(s.try_into().unwrap_or([0; 4])) as f64),
        7 => each!(|s: &[u8]| u32::from_le_bytes(s.try_into().unwrap_or([0; 4])) as f64),
        9 | 0x19 => each!(|s: &[u8]| f32::from_le_bytes(s.try_into().unwrap_or([0; 4])) as f64),
        4 => each!(|s: &[u8]| i64::from_le_bytes(s.try_into().unwrap_or([0; 8])) as f64),
        8 => each!(|s: &[u8]| u64::from_le_bytes(s.try_into().unwrap_or([0; 8])) as f64),
        _ => each!(|s: &[u8]| f64::from_le_bytes(s.try_into().unwrap_or([0; 8]))),
    }
}

impl RecordReader for TdmsReader {
    fn columns(&self) -> &[String] {
        &self.names
    }

    fn header_lines(&self) -> usize {
        0
    }

    fn column_info(&self, index: usize) -> ColumnInfo {
        let (g, name) = &self.groups[index];
        let (unit, samples) = match &self.columns[index] {
            Column::Channel(k) => {
                let o = &self.objects[*k];
                let unit = match o.property("unit_string") {
                    Some(Value::Text(u)) => Some(u.clone()),
                    _ => None,
                };
                (unit, o.samples())
            }
            Column::WaveformTime { samples, .. } => (Some("s".into()), *samples),
        };
        ColumnInfo {
            unit,
            group: Some(GroupRef {
                index: *g,
                name: Some(name.clone()),
            }),
            source: None,
            raster: Some(*g),
            is_time: self.names[index] == "time",
            samples: Some(samples),
        }
    }

    fn raster_time(&mut self, raster: usize) -> Result<Vec<f64>, IoError> {
        let k = (0..self.names.len())
            .find(|&i| self.groups[i].0 == raster && self.names[i] == "time")
            .ok_or_else(|| IoError::Unsupported {
                file: self.src.path().to_path_buf(),
                detail: format!(
                    "group {raster} \"{}\" has neither a time channel nor wf_increment: its channels \
                     cannot be put on the forces' time base",
                    self.groups.iter().find(|g| g.0 == raster).map_or("", |g| g.1.as_str())
                ),
            })?;
        let info = self.column_info(k);
        let scale = info
            .unit
            .as_deref()
            .and_then(|u| crate::units::Unit::parse(u, crate::units::Quantity::Time))
            .map_or(1.0, |u| u.to_si);
        let req = ColumnRequest {
            index: k,
            column: crate::error::ColumnRef {
                column: "time".into(),
                channel: "time".into(),
            },
            scale,
        };
        self.values(&req)
    }

    fn read(&mut self, requests: &[ColumnRequest]) -> Result<Vec<Vec<f64>>, IoError> {
        let results: Vec<Result<Vec<f64>, IoError>> =
            requests.par_iter().map(|r| self.values(r)).collect();
        // The earliest bad sample, then request order.
        let mut first: Option<(usize, IoError)> = None;
        let mut out = Vec::with_capacity(requests.len());
        for r in results {
            match r {
                Ok(v) => out.push(v),
                Err(e) => {
                    let row = match &e {
                        IoError::NotFinite { row, .. } => row.number,
                        _ => 0,
                    };
                    if first.as_ref().is_none_or(|(r0, _)| row < *r0) {
                        first = Some((row, e));
                    }
                }
            }
        }
        match first {
            Some((_, e)) => Err(e),
            None => Ok(out),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_split_with_doubled_quotes() {
        assert_eq!(split_path("/'forces'/'Y1L'"), ["forces", "Y1L"]);
        assert_eq!(split_path("/'it''s'/'a b'"), ["it's", "a b"]);
        assert_eq!(split_path("/"), Vec::<String>::new());
    }
}
