//! MATLAB records (`.mat`): level 5 / v7 files by our own reader ([`v5`];
//! `matfile`, the crate that reads scipy's files, returns whole arrays and
//! cannot skip the variables a record does not need, and the layout is
//! short), v7.3 files (HDF5 with a 512-byte user block) through the
//! pure-Rust `hdf5-pure` crate, so no C HDF5 library is needed.
//!
//! A column is a numeric vector: a variable, or a field of a 1x1 struct
//! variable (the struct's name is then its group: `Y1L@run`). All columns
//! of a record share one time base (a `time` vector), so they must have one
//! length. MAT files carry no units: the channel map gives them (SI when
//! there is none).

mod v5;

use crate::error::IoError;
use crate::file_source::FileSource;
use crate::reader::{ColumnInfo, ColumnRequest, GroupRef, RecordReader, not_finite};
use std::path::Path;
use v5::{Array, MI_COMPRESSED, MI_MATRIX, MX_STRUCT};

/// Bytes of a compressed variable inflated to read its header.
const HEADER_BYTES: usize = 1 << 16;
/// A v7.3 file is HDF5 after this user block.
const HDF5_SIGNATURE: &[u8; 8] = b"\x89HDF\r\n\x1a\n";

struct Column {
    name: String,
    /// The top-level variable (element offset, length, compressed) or
    /// v7.3 path.
    var: usize,
    /// Field of a struct variable.
    field: Option<String>,
    samples: u64,
}

enum Backend {
    /// Top-level elements: (offset of the data, length, type).
    V5(Vec<(u64, u64, u32)>),
    V73(hdf5_pure::File),
}

pub struct MatReader {
    src: FileSource,
    backend: Backend,
    names: Vec<String>,
    columns: Vec<Column>,
    /// Names of the variables (groups of struct fields).
    vars: Vec<String>,
}

fn corrupt(src: &FileSource, detail: impl Into<String>) -> IoError {
    IoError::Corrupt {
        file: src.path().to_path_buf(),
        format: "MAT",
        detail: detail.into(),
    }
}

impl MatReader {
    pub fn open(path: &Path) -> Result<Self, IoError> {
        let src = FileSource::open(path)?;
        let head = src
            .read(0, 128)
            .ok_or_else(|| corrupt(&src, "shorter than the 128-byte MAT header"))?;
        if src.read(512, 8).is_some_and(|s| s == HDF5_SIGNATURE) {
            return Self::open_v73(src);
        }
        if &head[126..128] != b"IM" {
            let detail = if &head[126..128] == b"MI" {
                "big-endian MAT files are not read; save it on a little-endian machine"
            } else {
                "no MAT-file header (a level 5, v7 or v7.3 .mat file was expected; MATLAB v4 files are not read)"
            };
            return Err(corrupt(&src, detail));
        }
        let mut elements = Vec::new();
        let mut at = 128u64;
        while at + 8 <= src.len() {
            let tag = src
                .read(at, 8)
                .ok_or_else(|| corrupt(&src, "element tag cut short"))?;
            let t = u32::from_le_bytes(tag[0..4].try_into().unwrap_or([0; 4]));
            let n = u32::from_le_bytes(tag[4..8].try_into().unwrap_or([0; 4])) as u64;
            if !src.contains(at + 8, n) {
                return Err(corrupt(
                    &src,
                    format!(
                        "variable at offset {at:#x} of {n} bytes runs past the end (truncated?)"
                    ),
                ));
            }
            elements.push((at + 8, n, t));
            at += 8 + if t == MI_COMPRESSED {
                n
            } else {
                n.div_ceil(8) * 8
            };
        }
        let mut r = Self {
            src,
            backend: Backend::V5(elements),
            names: Vec::new(),
            columns: Vec::new(),
            vars: Vec::new(),
        };
        let n = match &r.backend {
            Backend::V5(e) => e.len(),
            Backend::V73(_) => 0,
        };
        for var in 0..n {
            let a = r.v5_array(var, true)?;
            r.add_array(var, &a);
        }
        Ok(r)
    }

    fn add_array(&mut self, var: usize, a: &Array) {
        self.vars.push(a.name.clone());
        let numeric = |a: &Array| (6..=15).contains(&a.class) && !a.complex && a.is_vector();
        if a.class == MX_STRUCT {
            for f in a.fields.iter().filter(|f| numeric(f)) {
                self.names.push(f.name.clone());
                self.columns.push(Column {
                    name: f.name.clone(),
                    var,
                    field: Some(f.name.clone()),
                    samples: f.len(),
                });
            }
        } else if numeric(a) {
            self.names.push(a.name.clone());
            self.columns.push(Column {
                name: a.name.clone(),
                var,
                field: None,
                samples: a.len(),
            });
        }
    }

    /// Parses top-level variable `var` (its header only, or whole).
    fn v5_array(&self, var: usize, header_only: bool) -> Result<Array, IoError> {
        let Backend::V5(elements) = &self.backend else {
            return Err(corrupt(&self.src, "not a v5 file"));
        };
        let (at, n, t) = elements[var];
        let bytes = self
            .src
            .read(at, n)
            .ok_or_else(|| corrupt(&self.src, "variable cut short (truncated?)"))?;
        let bad = |d: String| {
            corrupt(
                &self.src,
                format!("variable #{} at offset {:#x}: {d}", var + 1, at - 8),
            )
        };
        let inner;
        let matrix: &[u8] = match t {
            MI_MATRIX => &bytes,
            MI_COMPRESSED => {
                // Deflate cannot expand more than 1032:1 (RFC 1951).
                let limit = if header_only {
                    HEADER_BYTES
                } else {
                    (n as usize).saturating_mul(1032) + 64
                };
                inner = v5::inflate(&bytes, limit, !header_only).map_err(bad)?;
                let mut c = v5::Cursor { b: &inner, at: 0 };
                match c.element() {
                    Ok((MI_MATRIX, d)) => d,
                    // A header read of a large variable stops inside it.
                    Err(_) if header_only && inner.len() >= 16 => &inner[8..],
                    Ok((t, _)) => {
                        return Ok(Array {
                            class: t as u8 | 0x80,
                            ..Array::default()
                        });
                    }
                    Err(e) => return Err(bad(e)),
                }
            }
            _ => {
                return Ok(Array {
                    class: 0x80,
                    ..Array::default()
                });
            }
        };
        v5::matrix(matrix, header_only).map_err(bad)
    }

    fn open_v73(src: FileSource) -> Result<Self, IoError> {
        let h5 = |e: hdf5_pure::Error| corrupt(&src, format!("v7.3 (HDF5): {e}"));
        let file = hdf5_pure::File::open_streaming(src.path()).map_err(h5)?;
        let root = file.root();
        let mut r = Self {
            src: FileSource::open(src.path())?,
            backend: Backend::V73(file.clone()),
            names: Vec::new(),
            columns: Vec::new(),
            vars: Vec::new(),
        };
        let mut var = 0;
        for name in root.datasets().map_err(h5)? {
            let d = root.dataset(&name).map_err(h5)?;
            if let Some((n, bytes)) = v73_vector(&d) {
                check_v73_length(&src, &format!("/{name}"), n, bytes)?;
                r.vars.push(name.clone());
                r.names.push(name.clone());
                r.columns.push(Column {
                    name: name.clone(),
                    var,
                    field: None,
                    samples: n,
                });
                var += 1;
            }
        }
        for g in root.groups().map_err(h5)? {
            let group = root.group(&g).map_err(h5)?;
            let class = group
                .attrs()
                .ok()
                .and_then(|a| a.get("MATLAB_class").and_then(attr_text));
            if class.as_deref() != Some("struct") {
                continue;
            }
            r.vars.push(g.clone());
            for f in group.datasets().map_err(h5)? {
                if let Some((n, bytes)) = group.dataset(&f).ok().as_ref().and_then(v73_vector) {
                    check_v73_length(&src, &format!("/{g}/{f}"), n, bytes)?;
                    r.names.push(f.clone());
                    r.columns.push(Column {
                        name: f.clone(),
                        var,
                        field: Some(f.clone()),
                        samples: n,
                    });
                }
            }
            var += 1;
        }
        Ok(r)
    }

    fn values(&self, req: &ColumnRequest) -> Result<Vec<f64>, IoError> {
        let c = &self.columns[req.index];
        let mut v = match &self.backend {
            Backend::V5(_) => {
                let a = self.v5_array(c.var, false)?;
                let a = match &c.field {
                    Some(f) => a
                        .fields
                        .into_iter()
                        .find(|x| &x.name == f)
                        .unwrap_or_default(),
                    None => a,
                };
                a.values.ok_or_else(|| {
                    corrupt(&self.src, format!("{}: no numeric values", req.column))
                })?
            }
            Backend::V73(file) => {
                let path = match &c.field {
                    Some(f) => format!("/{}/{f}", self.vars[c.var]),
                    None => format!("/{}", c.name),
                };
                file.dataset(&path)
                    .and_then(|d| d.read_f64())
                    .map_err(|e| corrupt(&self.src, format!("v7.3 (HDF5) {path}: {e}")))?
            }
        };
        for (i, x) in v.iter_mut().enumerate() {
            if !x.is_finite() {
                return Err(not_finite(self.src.path(), req, i, 0, *x));
            }
            *x *= req.scale;
        }
        Ok(v)
    }
}

fn attr_text(v: &hdf5_pure::AttrValue) -> Option<String> {
    match v {
        hdf5_pure::AttrValue::String(s) | hdf5_pure::AttrValue::AsciiString(s) => Some(s.clone()),
        hdf5_pure::AttrValue::StringSized { value, .. } => Some(value.clone()),
        hdf5_pure::AttrValue::AsciiStringSized { value, .. } => Some(value.clone()),
        _ => None,
    }
}

/// The length of a numeric vector dataset (MATLAB class of a number) and
/// the bytes of one of its values.
fn v73_vector(d: &hdf5_pure::Dataset) -> Option<(u64, u64)> {
    let class = d.attrs().ok()?.get("MATLAB_class").and_then(attr_text)?;
    let bytes = match class.as_str() {
        "double" | "int64" | "uint64" => 8,
        "single" | "int32" | "uint32" => 4,
        "int16" | "uint16" => 2,
        "int8" | "uint8" => 1,
        _ => return None,
    };
    let shape = d.shape().ok()?;
    (shape.iter().filter(|&&s| s > 1).count() <= 1)
        .then(|| (shape.iter().fold(1u64, |n, &s| n.saturating_mul(s)), bytes))
}

/// Deflate's largest expansion, 1032:1 (RFC 1951), as for v5 variables.
const MAX_INFLATE_RATIO: u64 = 1032;

/// A v7.3 vector claims no more values than the file can hold, even
/// deflated: `hdf5-pure` allocates the claimed shape before it reads, and
/// a dataspace of 2^40 values aborted the run out of memory (found by
/// fuzzing, `docs/validation.md`, "Fuzzing").
fn check_v73_length(src: &FileSource, path: &str, n: u64, bytes: u64) -> Result<(), IoError> {
    let most = src.len().saturating_mul(MAX_INFLATE_RATIO);
    if n.saturating_mul(bytes) > most {
        return Err(corrupt(
            src,
            format!(
                "v7.3 (HDF5) {path}: {n} values of {bytes} bytes, more than the file of {} bytes \
                 can hold even compressed",
                src.len()
            ),
        ));
    }
    Ok(())
}

impl RecordReader for MatReader {
    fn columns(&self) -> &[String] {
        &self.names
    }

    fn header_lines(&self) -> usize {
        0
    }

    fn column_info(&self, index: usize) -> ColumnInfo {
        let c = &self.columns[index];
        ColumnInfo {
            group: c.field.as_ref().map(|_| GroupRef {
                index: c.var,
                name: Some(self.vars[c.var].clone()),
            }),
            samples: Some(c.samples),
            is_time: c.name == "time",
            ..ColumnInfo::default()
        }
    }

    fn read(&mut self, requests: &[ColumnRequest]) -> Result<Vec<Vec<f64>>, IoError> {
        requests.iter().map(|r| self.values(r)).collect()
    }
}
