//! Parquet records, read with the Apache `parquet` / `arrow` crates.
//!
//! Speed matters here (an hour at 5 kHz on 8 wheels is 18e6 rows x 18
//! columns), so the file is decoded as independent (row group, column) tasks
//! on rayon's pool, only the columns the plan needs are touched, and each task
//! converts, scales and checks its values straight into its slice of the
//! final channel vector: no per-value allocation, no `Option` per value, one
//! pass over the data after decoding.

use crate::error::{DataRow, IoError};
use crate::reader::{ColumnRequest, RecordReader, not_finite, scale_checked};
use arrow_array::cast::AsArray;
use arrow_array::types::{Float32Type, Float64Type, Int32Type, Int64Type};
use arrow_array::{Array, ArrowPrimitiveType};
use arrow_schema::DataType;
use bytes::Bytes;
use parquet::arrow::ProjectionMask;
use parquet::arrow::arrow_reader::{
    ArrowReaderMetadata, ArrowReaderOptions, ParquetRecordBatchReaderBuilder,
};
use rayon::prelude::*;
use std::path::{Path, PathBuf};

/// Parquet has no header line: row 1 is the first sample.
const HEADER_LINES: usize = 0;

pub struct ParquetReader {
    file: PathBuf,
    bytes: Bytes,
    meta: ArrowReaderMetadata,
    columns: Vec<String>,
    kv: Vec<(String, String)>,
}

fn corrupt(file: &Path, e: impl std::fmt::Display) -> IoError {
    IoError::CorruptParquet {
        file: file.to_path_buf(),
        detail: e.to_string(),
    }
}

impl ParquetReader {
    /// Reads the footer; a truncated or corrupt file fails here.
    pub fn open(file: &Path, bytes: Bytes) -> Result<Self, IoError> {
        let meta = ArrowReaderMetadata::load(&bytes, ArrowReaderOptions::new())
            .map_err(|e| corrupt(file, e))?;
        crate::parquet_footer::check_chunks(meta.metadata(), bytes.len() as u64)
            .map_err(|e| corrupt(file, e))?;
        let columns = meta
            .schema()
            .fields()
            .iter()
            .map(|f| f.name().clone())
            .collect();
        let kv = meta
            .metadata()
            .file_metadata()
            .key_value_metadata()
            .map(|kv| {
                kv.iter()
                    .map(|k| (k.key.clone(), k.value.clone().unwrap_or_default()))
                    .collect()
            })
            .unwrap_or_default();
        Ok(Self {
            file: file.to_path_buf(),
            bytes,
            meta,
            columns,
            kv,
        })
    }

    fn check_type(&self, req: &ColumnRequest) -> Result<(), IoError> {
        let field = &self.meta.schema().fields()[req.index];
        match field.data_type() {
            DataType::Float64 | DataType::Float32 | DataType::Int32 | DataType::Int64 => Ok(()),
            other => Err(IoError::UnsupportedColumnType {
                file: self.file.clone(),
                column: req.column.clone(),
                found: other.to_string(),
            }),
        }
    }

    /// Decodes column `req` of row group `rg` into `out` (that row group's rows).
    fn decode(
        &self,
        rg: usize,
        first_row: usize,
        req: &ColumnRequest,
        out: &mut [f64],
    ) -> Result<(), IoError> {
        let mask = ProjectionMask::roots(self.meta.parquet_schema(), [req.index]);
        let batches = ParquetRecordBatchReaderBuilder::new_with_metadata(
            self.bytes.clone(),
            self.meta.clone(),
        )
        .with_row_groups(vec![rg])
        .with_projection(mask)
        .with_batch_size(out.len().max(1))
        .build()
        .map_err(|e| corrupt(&self.file, e))?;
        let mut at = 0;
        for batch in batches {
            let batch = batch.map_err(|e| corrupt(&self.file, e))?;
            let array = batch.column(0);
            let n = array.len();
            if at + n > out.len() {
                return Err(corrupt(
                    &self.file,
                    format!("row group {rg} holds more rows than its metadata says"),
                ));
            }
            let target = &mut out[at..at + n];
            self.convert(array.as_ref(), req, first_row + at, target)?;
            at += n;
        }
        if at != out.len() {
            return Err(corrupt(
                &self.file,
                format!(
                    "row group {rg} of {} ended after {at} of {} rows",
                    req.column,
                    out.len()
                ),
            ));
        }
        Ok(())
    }

    fn convert(
        &self,
        array: &dyn Array,
        req: &ColumnRequest,
        first_row: usize,
        out: &mut [f64],
    ) -> Result<(), IoError> {
        if array.null_count() > 0 {
            let k = (0..array.len()).find(|&i| array.is_null(i)).unwrap_or(0);
            return Err(IoError::EmptyCell {
                file: self.file.clone(),
                column: req.column.clone(),
                row: DataRow::from_index(first_row + k, HEADER_LINES),
            });
        }
        let checked = |src: &[f64], out: &mut [f64]| {
            scale_checked(src, req.scale, out)
                .map_err(|k| not_finite(&self.file, req, first_row + k, HEADER_LINES, src[k]))
        };
        match array.data_type() {
            DataType::Float64 => checked(array.as_primitive::<Float64Type>().values(), out),
            DataType::Float32 => {
                let src = array.as_primitive::<Float32Type>().values();
                if let Some(k) = src.iter().position(|v| !v.is_finite()) {
                    return Err(not_finite(
                        &self.file,
                        req,
                        first_row + k,
                        HEADER_LINES,
                        src[k] as f64,
                    ));
                }
                widen(src, req.scale, out, |v| v as f64);
                Ok(())
            }
            DataType::Int32 => {
                widen_int::<Int32Type>(array, req.scale, out, |v| v as f64);
                Ok(())
            }
            DataType::Int64 => {
                widen_int::<Int64Type>(array, req.scale, out, |v| v as f64);
                Ok(())
            }
            other => Err(IoError::UnsupportedColumnType {
                file: self.file.clone(),
                column: req.column.clone(),
                found: other.to_string(),
            }),
        }
    }
}

fn widen<T: Copy>(src: &[T], scale: f64, out: &mut [f64], to_f64: impl Fn(T) -> f64) {
    for (o, &v) in out.iter_mut().zip(src) {
        *o = to_f64(v) * scale;
    }
}

fn widen_int<T: ArrowPrimitiveType>(
    array: &dyn Array,
    scale: f64,
    out: &mut [f64],
    to_f64: impl Fn(T::Native) -> f64,
) {
    widen(array.as_primitive::<T>().values(), scale, out, to_f64);
}

/// One unit of parallel work: a column of a row group and where it goes.
struct Task<'a> {
    rg: usize,
    first_row: usize,
    request: usize,
    out: &'a mut [f64],
}

impl RecordReader for ParquetReader {
    fn columns(&self) -> &[String] {
        &self.columns
    }

    fn metadata(&self) -> &[(String, String)] {
        &self.kv
    }

    fn header_lines(&self) -> usize {
        HEADER_LINES
    }

    fn read(&mut self, requests: &[ColumnRequest]) -> Result<Vec<Vec<f64>>, IoError> {
        for req in requests {
            self.check_type(req)?;
        }
        let row_groups: Vec<usize> = self
            .meta
            .metadata()
            .row_groups()
            .iter()
            .map(|rg| usize::try_from(rg.num_rows()).unwrap_or(0))
            .collect();
        let total: usize = row_groups.iter().sum();
        // Zeroed allocations of this size come from fresh pages: no memset.
        let mut out: Vec<Vec<f64>> = requests
            .iter()
            .map(|_| {
                let v = vec![0.0; total];
                crate::memory::prefer_huge_pages(&v);
                v
            })
            .collect();
        let mut tasks = Vec::with_capacity(row_groups.len() * requests.len());
        for (request, column) in out.iter_mut().enumerate() {
            let mut rest: &mut [f64] = column;
            let mut first_row = 0;
            for (rg, &n) in row_groups.iter().enumerate() {
                let (head, tail) = rest.split_at_mut(n);
                tasks.push(Task {
                    rg,
                    first_row,
                    request,
                    out: head,
                });
                rest = tail;
                first_row += n;
            }
        }
        let this = &*self;
        let errors: Vec<(usize, usize, IoError)> = tasks
            .into_par_iter()
            .filter_map(|t| {
                this.decode(t.rg, t.first_row, &requests[t.request], t.out)
                    .err()
                    .map(|e| (error_row(&e).unwrap_or(t.first_row), t.request, e))
            })
            .collect();
        match errors.into_iter().min_by_key(|(row, req, _)| (*row, *req)) {
            Some((_, _, e)) => Err(e),
            None => Ok(out),
        }
    }
}

/// The 0-based row an error points at, to report the earliest of several.
fn error_row(e: &IoError) -> Option<usize> {
    match e {
        IoError::EmptyCell { row, .. } | IoError::NotFinite { row, .. } => Some(row.number - 1),
        _ => None,
    }
}
