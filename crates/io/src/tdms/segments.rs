//! The segment layer of NI TDMS files ("TDMS File Format Internal
//! Structure", NI white paper, tdms format version 4713): each segment has a
//! 28-byte lead-in (tag "TDSm", table-of-contents mask, version, offset of
//! the next segment and of the raw data), optional metadata (objects with
//! their raw data index and properties) and raw data in chunks.
//!
//! Metadata is incremental: a segment without the "new object list" bit
//! keeps the previous segment's objects and updates those it names; a raw
//! data index of 0 repeats the object's previous index. Raw data is
//! contiguous (each object's values of a chunk together) or interleaved
//! (one value of each object in turn). This module turns the segments
//! into, per channel, the list of pieces of the file that hold its values.

use crate::error::IoError;
use crate::file_source::FileSource;
use std::collections::HashMap;

const TOC_META: u32 = 1 << 1;
const TOC_NEW_LIST: u32 = 1 << 2;
const TOC_RAW: u32 = 1 << 3;
const TOC_INTERLEAVED: u32 = 1 << 5;
const TOC_BIG_ENDIAN: u32 = 1 << 6;
const TOC_DAQMX: u32 = 1 << 7;
const LEAD_IN: u64 = 28;

/// A property value, as far as derail uses it.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Number(f64),
    Text(String),
    Other,
}

/// Where some of a channel's values lie in the file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Piece {
    pub offset: u64,
    pub count: u64,
    /// Bytes from one value to the next (the type size when contiguous).
    pub stride: u64,
}

#[derive(Debug, Clone, Default)]
pub struct Object {
    pub path: String,
    pub properties: Vec<(String, Value)>,
    /// TDMS data type code of its raw data, once known.
    pub data_type: Option<u32>,
    pub pieces: Vec<Piece>,
    /// DAQmx raw data was found for it.
    pub daqmx: bool,
    /// Its last raw data index (type, values per chunk), which an index of
    /// 0 repeats.
    last: Option<(u32, u64)>,
}

impl Object {
    pub fn property(&self, name: &str) -> Option<&Value> {
        self.properties
            .iter()
            .rev()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v)
    }

    pub fn samples(&self) -> u64 {
        self.pieces.iter().map(|p| p.count).sum()
    }
}

/// Size in bytes of a numeric TDMS data type, `None` for others.
pub fn type_size(t: u32) -> Option<u64> {
    match t {
        1 | 5 | 0x21 => Some(1),
        2 | 6 => Some(2),
        3 | 7 | 9 | 0x19 => Some(4),
        4 | 8 | 10 | 0x1A => Some(8),
        _ => None,
    }
}

pub fn type_name(t: u32) -> String {
    match t {
        0x20 => "string".into(),
        0x44 => "timestamp".into(),
        0x08000c | 0x10000d => "complex".into(),
        0xFFFF_FFFF => "DAQmx raw data".into(),
        0x0B => "extended float (80-bit)".into(),
        t => format!("type 0x{t:x}"),
    }
}

struct Cursor<'a> {
    b: &'a [u8],
    at: usize,
}

impl Cursor<'_> {
    fn take(&mut self, n: usize) -> Option<&[u8]> {
        let s = self.b.get(self.at..self.at.checked_add(n)?)?;
        self.at += n;
        Some(s)
    }
    fn u32(&mut self) -> Option<u32> {
        self.take(4)
            .map(|s| u32::from_le_bytes(s.try_into().unwrap_or([0; 4])))
    }
    fn u64(&mut self) -> Option<u64> {
        self.take(8)
            .map(|s| u64::from_le_bytes(s.try_into().unwrap_or([0; 8])))
    }
    fn string(&mut self) -> Option<String> {
        let n = self.u32()? as usize;
        self.take(n)
            .map(|s| String::from_utf8_lossy(s).into_owned())
    }
    fn value(&mut self, t: u32) -> Option<Value> {
        let num =
            |c: &mut Self, n: usize, f: fn(&[u8]) -> f64| c.take(n).map(|s| Value::Number(f(s)));
        match t {
            1 => num(self, 1, |s| s[0] as i8 as f64),
            5 | 0x21 => num(self, 1, |s| s[0] as f64),
            2 => num(self, 2, |s| i16::from_le_bytes([s[0], s[1]]) as f64),
            6 => num(self, 2, |s| u16::from_le_bytes([s[0], s[1]]) as f64),
            3 => num(self, 4, |s| {
                i32::from_le_bytes(s.try_into().unwrap_or([0; 4])) as f64
            }),
            7 => num(self, 4, |s| {
                u32::from_le_bytes(s.try_into().unwrap_or([0; 4])) as f64
            }),
            9 | 0x19 => num(self, 4, |s| {
                f32::from_le_bytes(s.try_into().unwrap_or([0; 4])) as f64
            }),
            4 => num(self, 8, |s| {
                i64::from_le_bytes(s.try_into().unwrap_or([0; 8])) as f64
            }),
            8 => num(self, 8, |s| {
                u64::from_le_bytes(s.try_into().unwrap_or([0; 8])) as f64
            }),
            10 | 0x1A => num(self, 8, |s| {
                f64::from_le_bytes(s.try_into().unwrap_or([0; 8]))
            }),
            0x20 => self.string().map(Value::Text),
            0x44 => self.take(16).map(|_| Value::Other),
            0x0B => self.take(16).map(|_| Value::Other),
            0x08000c => self.take(8).map(|_| Value::Other),
            0x10000d => self.take(16).map(|_| Value::Other),
            _ => None,
        }
    }
}

/// The raw-data index of an object in the current segment.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Index {
    data_type: u32,
    count: u64,
}

/// Reads every segment; returns the objects in order of first appearance.
pub fn read(src: &FileSource) -> Result<Vec<Object>, IoError> {
    let corrupt = |at: u64, d: String| IoError::Corrupt {
        file: src.path().to_path_buf(),
        format: "TDMS",
        detail: format!("segment at offset {at:#x}: {d}"),
    };
    let unsupported = |d: String| IoError::Unsupported {
        file: src.path().to_path_buf(),
        detail: d,
    };
    let mut objects: Vec<Object> = Vec::new();
    let mut by_path: HashMap<String, usize> = HashMap::new();
    // Objects of the current list, in order, with their index (None: no data).
    let mut list: Vec<(usize, Option<Index>)> = Vec::new();
    let mut at = 0u64;
    while src.contains(at, 1) {
        let lead = src
            .read(at, LEAD_IN)
            .ok_or_else(|| corrupt(at, "lead-in cut short (truncated?)".into()))?;
        if &lead[0..4] != b"TDSm" {
            return Err(corrupt(
                at,
                format!(
                    "expected the tag \"TDSm\", found {:?}",
                    String::from_utf8_lossy(&lead[0..4])
                ),
            ));
        }
        let toc = u32::from_le_bytes(lead[4..8].try_into().unwrap_or([0; 4]));
        let next = u64::from_le_bytes(lead[12..20].try_into().unwrap_or([0; 8]));
        let raw_offset = u64::from_le_bytes(lead[20..28].try_into().unwrap_or([0; 8]));
        if toc & TOC_BIG_ENDIAN != 0 {
            return Err(unsupported(format!(
                "segment at offset {at:#x} is big-endian; derail reads little-endian TDMS (LabVIEW's default)"
            )));
        }
        let data_start = at + LEAD_IN;
        let end = if next == u64::MAX {
            // Not closed properly: the segment runs to the end of the file.
            src.len()
        } else {
            data_start
                .checked_add(next)
                .ok_or_else(|| corrupt(at, "next-segment offset overflows".into()))?
        };
        if !src.contains(data_start, end.saturating_sub(data_start))
            || raw_offset > end - data_start
        {
            return Err(corrupt(
                at,
                format!("segment claims {next} bytes, past the end of the file (truncated?)"),
            ));
        }
        if toc & TOC_META != 0 {
            let meta = src
                .read(data_start, raw_offset)
                .ok_or_else(|| corrupt(at, "metadata cut short".into()))?;
            if toc & TOC_NEW_LIST != 0 {
                list.clear();
            }
            parse_meta(
                &meta,
                &mut objects,
                &mut by_path,
                &mut list,
                toc & TOC_DAQMX != 0,
            )
            .map_err(|d| corrupt(at, d))?;
        }
        if toc & TOC_RAW != 0 {
            if let Some(&(k, _)) = list.iter().find(|(k, _)| objects[*k].daqmx) {
                return Err(unsupported(format!(
                    "channel {} holds NI DAQmx raw data, which derail does not read (no maintained Rust \
                     crate decodes DAQmx scaling); save the channels scaled from NI's software, or \
                     convert them with npTDMS",
                    objects[k].path
                )));
            }
            place_raw(
                &mut objects,
                &list,
                data_start + raw_offset,
                end,
                toc & TOC_INTERLEAVED != 0,
            )
            .map_err(|d| corrupt(at, d))?;
        }
        at = end;
    }
    Ok(objects)
}

fn parse_meta(
    meta: &[u8],
    objects: &mut Vec<Object>,
    by_path: &mut HashMap<String, usize>,
    list: &mut Vec<(usize, Option<Index>)>,
    daqmx_segment: bool,
) -> Result<(), String> {
    let short = || "metadata cut short".to_string();
    let mut c = Cursor { b: meta, at: 0 };
    let n = c.u32().ok_or_else(short)?;
    for _ in 0..n {
        let path = c.string().ok_or_else(short)?;
        let k = *by_path.entry(path.clone()).or_insert_with(|| {
            objects.push(Object {
                path: path.clone(),
                ..Object::default()
            });
            objects.len() - 1
        });
        let raw = c.u32().ok_or_else(short)?;
        let previous = list.iter().position(|(o, _)| *o == k);
        let index = match raw {
            0xFFFF_FFFF => None,
            0 => objects[k]
                .last
                .map(|(data_type, count)| Index { data_type, count }),
            // DAQmx raw data index (format-changing or digital-line scaler;
            // NI writes the bytes 69 12 00 00): skipped, the object is
            // refused when its raw data is met.
            0x1269 | 0x126A => {
                objects[k].daqmx = true;
                let _type_dims = c.take(8).ok_or_else(short)?;
                let _chunk = c.u64().ok_or_else(short)?;
                let scalers = c.u32().ok_or_else(short)? as usize;
                c.take(scalers.checked_mul(20).ok_or_else(short)?)
                    .ok_or_else(short)?;
                let widths = c.u32().ok_or_else(short)? as usize;
                c.take(widths.checked_mul(4).ok_or_else(short)?)
                    .ok_or_else(short)?;
                None
            }
            len => {
                let start = c.at;
                let data_type = c.u32().ok_or_else(short)?;
                let _dims = c.u32().ok_or_else(short)?;
                let count = c.u64().ok_or_else(short)?;
                c.at = start + (len as usize).saturating_sub(4).max(16);
                if data_type == 0xFFFF_FFFF || daqmx_segment {
                    objects[k].daqmx = true;
                }
                objects[k].data_type = Some(data_type);
                objects[k].last = Some((data_type, count));
                Some(Index { data_type, count })
            }
        };
        match previous {
            Some(p) => list[p].1 = index,
            None => list.push((k, index)),
        }
        let props = c.u32().ok_or_else(short)?;
        for _ in 0..props {
            let name = c.string().ok_or_else(short)?;
            let t = c.u32().ok_or_else(short)?;
            let v = c
                .value(t)
                .ok_or_else(|| format!("property {name:?} of {path}: unknown type 0x{t:x}"))?;
            objects[k].properties.push((name, v));
        }
    }
    Ok(())
}

fn place_raw(
    objects: &mut [Object],
    list: &[(usize, Option<Index>)],
    start: u64,
    end: u64,
    interleaved: bool,
) -> Result<(), String> {
    let with_data: Vec<(usize, Index, u64)> = list
        .iter()
        .filter_map(|&(k, i)| i.filter(|i| i.count > 0).map(|i| (k, i)))
        .map(|(k, i)| {
            type_size(i.data_type).map(|s| (k, i, s)).ok_or_else(|| {
                format!(
                    "channel {} has data of {}, not a number",
                    objects[k].path,
                    type_name(i.data_type)
                )
            })
        })
        .collect::<Result<_, _>>()?;
    if with_data.is_empty() {
        return Ok(());
    }
    // Checked: a count near 2^61 wrapped the chunk size, passed the check
    // below and made a channel of 2^61 samples (its allocation panicked).
    let chunk = with_data
        .iter()
        .try_fold(0u64, |sum, (_, i, s)| {
            i.count.checked_mul(*s)?.checked_add(sum)
        })
        .ok_or_else(|| "the raw data index gives more values than any file can hold".to_string())?;
    let total = end - start;
    let chunks = total / chunk;
    if chunks == 0 {
        return Err(format!(
            "raw data of {total} bytes hold less than one chunk of {chunk} bytes (truncated?)"
        ));
    }
    if interleaved {
        let count = with_data[0].1.count;
        if with_data.iter().any(|(_, i, _)| i.count != count) {
            return Err("interleaved channels of different lengths".into());
        }
        let stride: u64 = with_data.iter().map(|(_, _, s)| s).sum();
        for c in 0..chunks {
            let mut off = start + c * chunk;
            for &(k, i, s) in &with_data {
                objects[k].pieces.push(Piece {
                    offset: off,
                    count: i.count,
                    stride,
                });
                off += s;
            }
        }
    } else {
        for c in 0..chunks {
            let mut off = start + c * chunk;
            for &(k, i, s) in &with_data {
                objects[k].pieces.push(Piece {
                    offset: off,
                    count: i.count,
                    stride: s,
                });
                off += i.count * s;
            }
        }
    }
    Ok(())
}
