//! A generic table reader for derived files (series, sliding means, events:
//! the results `derail evaluate` writes), as opposed to records: named
//! columns of numbers or text. An empty CSV cell, a Parquet null and a NaN
//! (the writers' in-memory mark of an undefined cell) all read as an explicit
//! missing value (`None`), never as NaN; an infinity is an error.
//!
//! Only the selected columns are decoded (a Parquet projection), so a large
//! series file can be read a few columns at a time.

use crate::error::{ColumnRef, DataRow, IoError};
use crate::format::Format;
use arrow_array::cast::AsArray;
use arrow_array::types::{Float32Type, Float64Type, Int32Type, Int64Type};
use arrow_array::{Array, ArrayRef};
use arrow_schema::DataType;
use parquet::arrow::ProjectionMask;
use parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder;
use std::path::{Path, PathBuf};

/// What a selected column holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ColumnKind {
    /// Numbers (floats, integers; booleans as 0 and 1).
    Number,
    /// Text, as written.
    Text,
}

/// The values of one column; `None` is a missing value.
#[derive(Debug, Clone, PartialEq)]
pub enum ColumnValues {
    Numbers(Vec<Option<f64>>),
    Texts(Vec<Option<String>>),
}

/// The selected columns of a table file, in selection order.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    pub file: PathBuf,
    pub columns: Vec<(String, ColumnValues)>,
}

impl Table {
    pub fn numbers(&self, name: &str) -> Option<&[Option<f64>]> {
        self.columns
            .iter()
            .find(|c| c.0 == name)
            .and_then(|c| match &c.1 {
                ColumnValues::Numbers(v) => Some(&v[..]),
                ColumnValues::Texts(_) => None,
            })
    }

    pub fn texts(&self, name: &str) -> Option<&[Option<String>]> {
        self.columns
            .iter()
            .find(|c| c.0 == name)
            .and_then(|c| match &c.1 {
                ColumnValues::Texts(v) => Some(&v[..]),
                ColumnValues::Numbers(_) => None,
            })
    }

    /// Number of rows (0 without columns).
    pub fn rows(&self) -> usize {
        self.columns.first().map_or(0, |c| match &c.1 {
            ColumnValues::Numbers(v) => v.len(),
            ColumnValues::Texts(v) => v.len(),
        })
    }
}

/// The column names of a `.csv`, `.parquet` or `.pq` table, in file order.
pub fn table_columns(path: &Path) -> Result<Vec<String>, IoError> {
    match Format::from_path(path)? {
        Format::Csv => {
            let mut reader = csv_reader(path)?;
            let header = reader.headers().map_err(|e| malformed(path, 0, &e))?;
            Ok(header.iter().map(str::to_string).collect())
        }
        Format::Parquet => {
            let builder = parquet_builder(path)?;
            Ok(builder
                .schema()
                .fields()
                .iter()
                .map(|f| f.name().clone())
                .collect())
        }
        _ => Err(not_a_table(path)),
    }
}

/// Reads the `select`ed columns of a `.csv`, `.parquet` or `.pq` table.
/// A missing column, a duplicate header, a cell that is not a number in a
/// number column, or a NaN is an error naming the file, column and row.
pub fn read_table(path: &Path, select: &[(&str, ColumnKind)]) -> Result<Table, IoError> {
    let columns = match Format::from_path(path)? {
        Format::Csv => read_csv(path, select)?,
        Format::Parquet => read_parquet(path, select)?,
        _ => return Err(not_a_table(path)),
    };
    Ok(Table {
        file: path.to_path_buf(),
        columns: select
            .iter()
            .map(|s| s.0.to_string())
            .zip(columns)
            .collect(),
    })
}

/// Derived tables are CSV or Parquet only.
fn not_a_table(path: &Path) -> IoError {
    IoError::Unsupported {
        file: path.into(),
        detail: "tables of results are read from .csv, .parquet or .pq files".into(),
    }
}

fn column_ref(name: &str) -> ColumnRef {
    ColumnRef {
        column: name.into(),
        channel: name.into(),
    }
}

/// Positions of the selected columns in `header`.
fn positions(
    path: &Path,
    header: &[String],
    select: &[(&str, ColumnKind)],
) -> Result<Vec<usize>, IoError> {
    select
        .iter()
        .map(|(name, _)| {
            let found: Vec<usize> = header
                .iter()
                .enumerate()
                .filter(|(_, h)| h == name)
                .map(|(i, _)| i)
                .collect();
            match found[..] {
                [i] => Ok(i),
                [] => Err(IoError::MissingColumn {
                    file: path.into(),
                    column: column_ref(name),
                    available: header.to_vec(),
                }),
                _ => Err(IoError::DuplicateColumn {
                    file: path.into(),
                    column: name.to_string(),
                    count: found.len(),
                    positions: found.iter().map(|p| p + 1).collect(),
                }),
            }
        })
        .collect()
}

fn empty_columns(select: &[(&str, ColumnKind)]) -> Vec<ColumnValues> {
    select
        .iter()
        .map(|(_, k)| match k {
            ColumnKind::Number => ColumnValues::Numbers(Vec::new()),
            ColumnKind::Text => ColumnValues::Texts(Vec::new()),
        })
        .collect()
}

fn csv_reader(path: &Path) -> Result<csv::Reader<std::fs::File>, IoError> {
    let file = std::fs::File::open(path).map_err(|e| IoError::from_io(path, "open", e))?;
    Ok(csv::ReaderBuilder::new()
        .has_headers(true)
        .from_reader(file))
}

fn malformed(path: &Path, index: usize, e: &csv::Error) -> IoError {
    IoError::MalformedCsv {
        file: path.into(),
        row: DataRow::from_index(index, 1),
        detail: e.to_string(),
    }
}

fn read_csv(path: &Path, select: &[(&str, ColumnKind)]) -> Result<Vec<ColumnValues>, IoError> {
    let mut reader = csv_reader(path)?;
    let header: Vec<String> = reader
        .headers()
        .map_err(|e| malformed(path, 0, &e))?
        .iter()
        .map(str::to_string)
        .collect();
    let at = positions(path, &header, select)?;
    let mut out = empty_columns(select);
    let mut record = csv::StringRecord::new();
    let mut index = 0;
    while reader
        .read_record(&mut record)
        .map_err(|e| malformed(path, index, &e))?
    {
        for ((col, &i), (name, _)) in out.iter_mut().zip(&at).zip(select) {
            let cell = record.get(i).unwrap_or("").trim();
            match col {
                ColumnValues::Texts(v) => v.push((!cell.is_empty()).then(|| cell.to_string())),
                ColumnValues::Numbers(v) => v.push(number(path, name, index, cell)?),
            }
        }
        index += 1;
    }
    Ok(out)
}

/// A CSV cell as a number: empty is missing; "true"/"false" are 1 and 0.
fn number(path: &Path, name: &str, index: usize, cell: &str) -> Result<Option<f64>, IoError> {
    let row = || DataRow::from_index(index, 1);
    let v = match cell {
        "" => return Ok(None),
        "true" => 1.0,
        "false" => 0.0,
        c => c.parse::<f64>().map_err(|_| IoError::NonNumeric {
            file: path.into(),
            column: column_ref(name),
            row: row(),
            value: c.to_string(),
        })?,
    };
    defined(path, name, row(), v)
}

/// A number, missing when NaN; an infinity is an error.
fn defined(path: &Path, name: &str, row: DataRow, v: f64) -> Result<Option<f64>, IoError> {
    match v {
        v if v.is_nan() => Ok(None),
        v if v.is_infinite() => Err(IoError::NotFinite {
            file: path.into(),
            column: column_ref(name),
            row,
            value: v,
        }),
        v => Ok(Some(v)),
    }
}

fn parquet_builder(path: &Path) -> Result<ParquetRecordBatchReaderBuilder<std::fs::File>, IoError> {
    let file = std::fs::File::open(path).map_err(|e| IoError::from_io(path, "open", e))?;
    let corrupt = |detail: String| IoError::CorruptParquet {
        file: path.into(),
        detail,
    };
    let len = file
        .metadata()
        .map_err(|e| IoError::from_io(path, "open", e))?
        .len();
    let builder =
        ParquetRecordBatchReaderBuilder::try_new(file).map_err(|e| corrupt(e.to_string()))?;
    crate::parquet_footer::check_chunks(builder.metadata(), len).map_err(corrupt)?;
    Ok(builder)
}

fn read_parquet(path: &Path, select: &[(&str, ColumnKind)]) -> Result<Vec<ColumnValues>, IoError> {
    let corrupt = |e: &dyn std::fmt::Display| IoError::CorruptParquet {
        file: path.into(),
        detail: e.to_string(),
    };
    let builder = parquet_builder(path)?;
    let header: Vec<String> = builder
        .schema()
        .fields()
        .iter()
        .map(|f| f.name().clone())
        .collect();
    let at = positions(path, &header, select)?;
    let mut order: Vec<usize> = at.clone();
    order.sort_unstable();
    let mask = ProjectionMask::roots(builder.parquet_schema(), order.iter().copied());
    let reader = builder
        .with_projection(mask)
        .build()
        .map_err(|e| corrupt(&e))?;
    let mut out = empty_columns(select);
    let mut rows = 0;
    for batch in reader {
        let batch = batch.map_err(|e| corrupt(&e))?;
        for ((col, i), (name, _)) in out.iter_mut().zip(&at).zip(select) {
            // Projected columns keep file order.
            let array = batch.column(order.binary_search(i).unwrap_or(0));
            append(path, name, rows, array, col)?;
        }
        rows += batch.num_rows();
    }
    Ok(out)
}

fn append(
    path: &Path,
    name: &str,
    first_row: usize,
    array: &ArrayRef,
    col: &mut ColumnValues,
) -> Result<(), IoError> {
    let unsupported = || IoError::UnsupportedColumnType {
        file: path.into(),
        column: column_ref(name),
        found: array.data_type().to_string(),
    };
    match col {
        ColumnValues::Numbers(v) => {
            let start = v.len();
            match array.data_type() {
                DataType::Float64 => v.extend(array.as_primitive::<Float64Type>().iter()),
                DataType::Float32 => v.extend(
                    array
                        .as_primitive::<Float32Type>()
                        .iter()
                        .map(|x| x.map(f64::from)),
                ),
                DataType::Int64 => v.extend(
                    array
                        .as_primitive::<Int64Type>()
                        .iter()
                        .map(|x| x.map(|x| x as f64)),
                ),
                DataType::Int32 => v.extend(
                    array
                        .as_primitive::<Int32Type>()
                        .iter()
                        .map(|x| x.map(f64::from)),
                ),
                DataType::Boolean => v.extend(
                    array
                        .as_boolean()
                        .iter()
                        .map(|x| x.map(|b| f64::from(u8::from(b)))),
                ),
                _ => return Err(unsupported()),
            }
            for (k, x) in v[start..].iter_mut().enumerate() {
                if let Some(value) = *x {
                    *x = defined(path, name, DataRow::from_index(first_row + k, 0), value)?;
                }
            }
        }
        ColumnValues::Texts(v) => match array.data_type() {
            DataType::Utf8 => v.extend(
                array
                    .as_string::<i32>()
                    .iter()
                    .map(|s| s.map(str::to_string)),
            ),
            DataType::LargeUtf8 => v.extend(
                array
                    .as_string::<i64>()
                    .iter()
                    .map(|s| s.map(str::to_string)),
            ),
            DataType::Boolean => {
                v.extend(array.as_boolean().iter().map(|b| b.map(|b| b.to_string())))
            }
            _ => return Err(unsupported()),
        },
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_cells_empty_are_missing_and_text_stays_text() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("events.csv");
        std::fs::write(
            &path,
            "wheel,limit,peak_yq,censored\n1L,1.0,1.2,false\n2R,0.8,,true\n",
        )
        .unwrap();
        assert_eq!(
            table_columns(&path).unwrap(),
            ["wheel", "limit", "peak_yq", "censored"]
        );
        let t = read_table(
            &path,
            &[
                ("peak_yq", ColumnKind::Number),
                ("wheel", ColumnKind::Text),
                ("censored", ColumnKind::Number),
            ],
        )
        .unwrap();
        assert_eq!(t.rows(), 2);
        assert_eq!(t.numbers("peak_yq").unwrap(), [Some(1.2), None]);
        assert_eq!(
            t.texts("wheel").unwrap(),
            [Some("1L".to_string()), Some("2R".to_string())]
        );
        assert_eq!(t.numbers("censored").unwrap(), [Some(0.0), Some(1.0)]);
    }

    #[test]
    fn bad_cells_and_missing_columns_are_named() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("s.csv");
        std::fs::write(&path, "time_s,YQ_1L\n0,0.5\n0.001,abc\n").unwrap();
        let e = read_table(&path, &[("YQ_1L", ColumnKind::Number)])
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("YQ_1L") && e.contains("row 2") && e.contains("abc"),
            "{e}"
        );
        let e = read_table(&path, &[("YQ_2R", ColumnKind::Number)])
            .unwrap_err()
            .to_string();
        assert!(e.contains("YQ_2R") && e.contains("missing"), "{e}");
        std::fs::write(&path, "time_s,YQ_1L\n0,inf\n").unwrap();
        let e = read_table(&path, &[("YQ_1L", ColumnKind::Number)])
            .unwrap_err()
            .to_string();
        assert!(e.contains("not finite"), "{e}");
        std::fs::write(&path, "time_s,YQ_1L\n0,NaN\n").unwrap();
        let t = read_table(&path, &[("YQ_1L", ColumnKind::Number)]).unwrap();
        assert_eq!(t.numbers("YQ_1L").unwrap(), [None], "NaN reads as missing");
    }

    #[test]
    fn parquet_nulls_are_missing() {
        use arrow_array::{Float64Array, RecordBatch, StringArray};
        use std::sync::Arc;
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("s.parquet");
        let schema = Arc::new(arrow_schema::Schema::new(vec![
            arrow_schema::Field::new("time_s", DataType::Float64, false),
            arrow_schema::Field::new("YQ_1L", DataType::Float64, true),
            arrow_schema::Field::new("wheel", DataType::Utf8, true),
        ]));
        let batch = RecordBatch::try_new(
            schema.clone(),
            vec![
                Arc::new(Float64Array::from(vec![0.0, 0.5, 1.0])),
                Arc::new(Float64Array::from(vec![Some(0.3), None, Some(f64::NAN)])),
                Arc::new(StringArray::from(vec![Some("1L"), None, Some("1R")])),
            ],
        )
        .unwrap();
        let file = std::fs::File::create(&path).unwrap();
        let mut w = parquet::arrow::ArrowWriter::try_new(file, schema, None).unwrap();
        w.write(&batch).unwrap();
        w.close().unwrap();
        let t = read_table(
            &path,
            &[
                ("YQ_1L", ColumnKind::Number),
                ("time_s", ColumnKind::Number),
                ("wheel", ColumnKind::Text),
            ],
        )
        .unwrap();
        assert_eq!(t.numbers("YQ_1L").unwrap(), [Some(0.3), None, None]);
        assert_eq!(
            t.numbers("time_s").unwrap(),
            [Some(0.0), Some(0.5), Some(1.0)]
        );
        assert_eq!(t.texts("wheel").unwrap()[1], None);
    }
}
