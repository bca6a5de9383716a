//! `campaign.csv` and `campaign.parquet`: the rows of every record
//! (`rows.rs`), columns `record, set, criterion, subject, value, limit,
//! result, where` (`docs/outputs.md`, "Campaigns"). Undefined numbers are
//! empty cells in CSV and nulls in Parquet, never NaN.

use super::rows::Row;
use anyhow::{Context, Result};
use arrow_array::{ArrayRef, Float64Array, RecordBatch, StringArray};
use arrow_schema::{DataType, Field, Schema};
use parquet::arrow::ArrowWriter;
use parquet::basic::{Compression, ZstdLevel};
use parquet::file::properties::WriterProperties;
use std::path::Path;
use std::sync::Arc;

/// The columns, in order (a contract: issue #13 §3).
pub const COLUMNS: [&str; 8] = [
    "record",
    "set",
    "criterion",
    "subject",
    "value",
    "limit",
    "result",
    "where",
];

/// Writes `campaign.csv` (atomically).
pub fn write_csv(path: &Path, rows: &[Row]) -> Result<()> {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record(COLUMNS)?;
    for r in rows {
        w.write_record([
            r.record.as_str(),
            &r.set,
            &r.criterion,
            &r.subject,
            &number(r.value),
            &number(r.limit),
            r.result.word(),
            &r.place(),
        ])?;
    }
    let bytes = w.into_inner().context("writing campaign.csv")?;
    crate::output::atomic::write(path, &bytes)
}

/// The shortest text that reads back as the same `f64`; empty when undefined.
fn number(v: Option<f64>) -> String {
    v.filter(|x| x.is_finite())
        .map(|x| x.to_string())
        .unwrap_or_default()
}

/// Writes `campaign.parquet` (value and limit as nullable doubles, the
/// rest as strings; zstd).
pub fn write_parquet(path: &Path, rows: &[Row]) -> Result<()> {
    let text = |f: &dyn Fn(&Row) -> String| -> ArrayRef {
        Arc::new(StringArray::from(rows.iter().map(f).collect::<Vec<_>>()))
    };
    let num = |f: &dyn Fn(&Row) -> Option<f64>| -> ArrayRef {
        Arc::new(Float64Array::from(
            rows.iter()
                .map(|r| f(r).filter(|x| x.is_finite()))
                .collect::<Vec<_>>(),
        ))
    };
    let columns: Vec<ArrayRef> = vec![
        text(&|r| r.record.clone()),
        text(&|r| r.set.clone()),
        text(&|r| r.criterion.clone()),
        text(&|r| r.subject.clone()),
        num(&|r| r.value),
        num(&|r| r.limit),
        text(&|r| r.result.word().to_string()),
        text(&Row::place),
    ];
    let fields: Vec<Field> = COLUMNS
        .iter()
        .map(|&c| {
            let numeric = matches!(c, "value" | "limit");
            Field::new(
                c,
                if numeric {
                    DataType::Float64
                } else {
                    DataType::Utf8
                },
                numeric,
            )
        })
        .collect();
    let schema = Arc::new(Schema::new(fields));
    let batch = RecordBatch::try_new(schema.clone(), columns).context("campaign.parquet")?;
    let props = WriterProperties::builder()
        .set_compression(Compression::ZSTD(ZstdLevel::default()))
        .build();
    let mut bytes = Vec::new();
    let mut w =
        ArrowWriter::try_new(&mut bytes, schema, Some(props)).context("campaign.parquet")?;
    w.write(&batch).context("writing campaign.parquet")?;
    w.close().context("writing campaign.parquet")?;
    crate::output::atomic::write(path, &bytes)
}
