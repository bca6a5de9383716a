//! Records on disk: CSV and Parquet readers and writers, TOML channel maps,
//! conversion of units and signs to derail's convention
//! (`derail_criteria::convention`), and synthetic records with known
//! features ([`synth`]).
//!
//! * [`read_record`] reads a `.csv`, `.parquet` or `.pq` file into a
//!   [`Record`](derail_criteria::Record) in SI units, checking every cell, and tells where everything
//!   came from ([`Provenance`]).
//! * [`write_record`] writes a record with the default channel names;
//!   [`write_table`] writes any named series.
//! * [`ChannelMap`] maps other column names, units and signs
//!   (`docs/channel-map.md`).

mod assemble;
mod channel_map;
mod csv_reader;
mod csv_writer;
mod error;
mod file_source;
mod file_units;
mod format;
mod mat;
mod mdf;
mod memory;
mod metadata;
pub mod names;
mod parquet_footer;
mod parquet_reader;
mod parquet_writer;
mod plan;
mod provenance;
mod raster;
mod reader;
mod resolve;
mod source;
pub mod synth;
pub mod table_reader;
mod tdms;
pub mod units;
mod validate;
mod write;

pub use channel_map::ChannelMap;
pub use error::{ColumnRef, DataRow, IoError};
pub use file_source::sha256_streamed as sha256_file;
pub use format::Format;
pub use mdf::writer::{MdfChannel, write as write_mdf};
pub use metadata::FileMetadata;
pub use provenance::{
    LoadedRecord, ParameterSource, Provenance, ResolvedChannel, Sourced, WheelParameters,
};
pub use raster::Resampling;
pub use reader::{ColumnInfo, ColumnRequest, GroupRef, RecordReader};
pub use source::sha256_hex;
pub use write::{WriteOptions, write_record, write_table};

use assemble::{FileFacts, assemble};
use bytes::Bytes;
use derail_criteria::WheelId;
use plan::{Binding, Plan, PlanSource};
use std::path::Path;
use units::Unit;

/// Options of [`read_record`].
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ReadOptions {
    /// How columns become channels; `None` for the default channel names.
    pub channel_map: Option<ChannelMap>,
    /// Static wheel load Q0 [N] of every wheel (`--q0`), overriding the map
    /// and the file's metadata.
    pub q0: Option<f64>,
    /// Flange angle [rad] of every wheel (`--flange-angle`, given in degrees
    /// at the CLI), overriding the map and the file's metadata.
    pub flange_angle: Option<f64>,
    /// The wheels to load; `None` loads all.
    pub wheels: Option<Vec<WheelId>>,
    /// Leaves out the SHA-256 of the file ([`Provenance::sha256`] is then
    /// `None`). Hashing runs beside decoding but is sequential: for a
    /// multi-gigabyte Parquet file it takes longer than the decoding itself.
    pub skip_sha256: bool,
}

impl ReadOptions {
    fn check(&self) -> Result<(), IoError> {
        if let Some(q0) = self.q0
            && !(q0.is_finite() && q0 > 0.0)
        {
            return Err(IoError::InvalidOption {
                option: "q0",
                detail: format!(
                    "{} N: the static wheel load must be a positive number of newtons",
                    error::number(q0)
                ),
            });
        }
        if let Some(a) = self.flange_angle
            && !(a > 0.0 && a < std::f64::consts::FRAC_PI_2)
        {
            return Err(IoError::InvalidOption {
                option: "flange-angle",
                detail: format!(
                    "{} deg: the flange angle must be between 0 and 90 deg",
                    error::number(a.to_degrees())
                ),
            });
        }
        Ok(())
    }
}

/// Reads a record file into SI channels signed by the convention.
///
/// The format follows from the extension ([`Format::from_path`]). Columns
/// are found by the channel map of `options`, or by the default names
/// ([`names`]). Every cell of the columns used is checked, and so are the time
/// base (strictly increasing), the speed (>= 0) and the distance (not
/// decreasing); the first problem is returned as an error naming the file,
/// the column and the row. The file's SHA-256 is computed while it is decoded.
///
/// The file is memory-mapped: it must not be modified while it is read.
pub fn read_record(path: &Path, options: &ReadOptions) -> Result<LoadedRecord, IoError> {
    options.check()?;
    if path.is_dir() {
        return Err(IoError::IsDirectory {
            file: path.to_path_buf(),
        });
    }
    let format = Format::from_path(path)?;
    let (sha256, decoded, size) = if format.is_mapped() {
        let bytes = source::map(path)?;
        let size = bytes.len() as u64;
        let hash = || (!options.skip_sha256).then(|| source::sha256_hex(&bytes));
        let (sha256, decoded) =
            rayon::join(hash, || decode(format, path, Some(bytes.clone()), options));
        (sha256, decoded, size)
    } else {
        // Block formats are read by offset, so the file's pages never count
        // in the process's memory (file_source.rs); the hash streams too.
        let size = std::fs::metadata(path)
            .map_err(|e| IoError::from_io(path, "read the size of", e))?
            .len();
        let hash = || {
            (!options.skip_sha256)
                .then(|| file_source::sha256_streamed(path))
                .transpose()
        };
        let (sha256, decoded) = rayon::join(hash, || decode(format, path, None, options));
        (sha256?, decoded, size)
    };
    let (plan, columns, meta, origins) = decoded?;
    let facts = FileFacts {
        file: path,
        format: format.name(),
        sha256,
        bytes: size,
    };
    let (record, provenance) = assemble(facts, &plan, columns, &meta, &origins, options);
    Ok(LoadedRecord { record, provenance })
}

/// What [`estimate`] finds before decoding: enough for a caller (a campaign
/// of many records) to bound the memory of the records it reads at once.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ReadEstimate {
    /// Samples of the record's time base [-], when the format tells before
    /// decoding (MDF4, TDMS, MAT, Parquet; not CSV).
    pub samples: Option<u64>,
    /// Bytes the decoded channels take in memory [bytes]: one `f64` per
    /// sample of each channel the read needs (a resampled channel counts on
    /// the forces' time base and its own, since both are held at once).
    pub decoded_bytes: Option<u64>,
}

/// Opens `path`, finds the channels that [`read_record`] with `options`
/// would read, and tells their decoded size, without decoding any data.
pub fn estimate(path: &Path, options: &ReadOptions) -> Result<ReadEstimate, IoError> {
    options.check()?;
    let format = Format::from_path(path)?;
    let bytes = if format.is_mapped() {
        Some(source::map(path)?)
    } else {
        None
    };
    let reader = format.open(path, bytes)?;
    let (_, _, requests, infos) = plan_requests(path, reader.as_ref(), options)?;
    let base = infos.get(1..).and_then(|rest| {
        rest.iter()
            .zip(&requests[1..])
            .find(|(_, r)| names::parse_channel_name(&r.column.channel).is_some())
            .map(|(i, _)| i.samples)
    });
    let samples = base.flatten().or(infos.first().and_then(|i| i.samples));
    let decoded_bytes = samples.map(|n| {
        infos
            .iter()
            .map(|i| {
                let own = i.samples.unwrap_or(n);
                8 * if own == n { n } else { n + own }
            })
            .sum()
    });
    Ok(ReadEstimate {
        samples,
        decoded_bytes,
    })
}

type Decoded = (Plan, Vec<Vec<f64>>, FileMetadata, Vec<assemble::Origin>);
type Planned = (FileMetadata, Plan, Vec<ColumnRequest>, Vec<ColumnInfo>);

/// The plan and column requests of a read (units from the file applied).
fn plan_requests(
    path: &Path,
    reader: &dyn RecordReader,
    options: &ReadOptions,
) -> Result<Planned, IoError> {
    let meta = FileMetadata::parse(path, reader.metadata())?;
    let mut plan = match &options.channel_map {
        Some(map) => map.plan.clone(),
        None => {
            let mut plan = default_plan(path, &distinct_names(reader), &meta)?;
            plan.aux.extend(default_rises(reader, &plan));
            plan
        }
    };
    plan.select_wheels(path, options.wheels.as_deref())?;
    let (mut requests, infos) = resolve::resolve(path, &plan, reader)?;
    file_units::apply(path, &mut plan, &mut requests, &infos)?;
    Ok((meta, plan, requests, infos))
}

/// The default rise columns `Z1L` of the plan's wheels whose unit the file
/// gives (MDF4, TDMS: checked to be a length by `file_units`), unless the
/// file's metadata already declares them. Where the file gives no unit (CSV,
/// Parquet without derail's metadata) the column is not read: a rise in mm
/// read as m would be a factor of 1000, so it needs a channel map
/// (`docs/channel-map.md`; the CLI warns about such a column).
fn default_rises(reader: &dyn RecordReader, plan: &Plan) -> Vec<Binding> {
    let columns = reader.columns();
    let has_unit = |name: &str| {
        (0..columns.len()).any(|i| {
            columns[i] == name
                && reader
                    .column_info(i)
                    .unit
                    .is_some_and(|u| !u.trim().is_empty())
        })
    };
    plan.wheels
        .iter()
        .map(|w| derail_criteria::rise_channel(w.id))
        .filter(|name| !plan.aux.iter().any(|a| a.channel == *name) && has_unit(name))
        .map(|name| Binding {
            unit_from_file: true,
            ..Binding::si(&name, &name, units::Quantity::Length)
        })
        .collect()
}

/// Column names; in block formats each name once (a name may occur in
/// several groups: the resolution tells them apart, not the default plan).
fn distinct_names(reader: &dyn RecordReader) -> Vec<String> {
    let columns = reader.columns();
    if (0..columns.len()).all(|i| reader.column_info(i).group.is_none()) {
        return columns.to_vec();
    }
    let mut seen = std::collections::HashSet::new();
    columns
        .iter()
        .filter(|c| seen.insert(c.as_str()))
        .cloned()
        .collect()
}

fn decode(
    format: Format,
    path: &Path,
    bytes: Option<Bytes>,
    options: &ReadOptions,
) -> Result<Decoded, IoError> {
    let mut reader = format.open(path, bytes)?;
    let (meta, plan, requests, infos) = plan_requests(path, reader.as_ref(), options)?;
    let mut columns = reader.read(&requests)?;
    if columns.first().is_none_or(Vec::is_empty) {
        return Err(IoError::EmptyRecord {
            file: path.to_path_buf(),
        });
    }
    let resampled = raster::align(path, &requests, &infos, &mut columns, reader.as_mut())?;
    let header = reader.header_lines();
    // The checks count rows; the reader knows their lines in the file.
    let at_line = |mut e: IoError| {
        if let Some(row) = e.row_mut() {
            *row = reader.row(row.number - 1);
        }
        e
    };
    validate::time(path, &requests[0].column, header, &columns[0]).map_err(at_line)?;
    if let Some((kind, _)) = &plan.position {
        validate::position(path, *kind, &requests[1].column, header, &columns[1])
            .map_err(at_line)?;
    }
    let origins = infos
        .into_iter()
        .zip(resampled)
        .map(|(info, resampled)| assemble::Origin {
            group: info.group.map(|g| g.to_string()),
            resampled,
        })
        .collect();
    Ok((plan, columns, meta, origins))
}

/// Default names, plus the auxiliary columns the file's metadata declares.
fn default_plan(path: &Path, columns: &[String], meta: &FileMetadata) -> Result<Plan, IoError> {
    let mut plan = Plan::from_default_names(path, columns)?;
    debug_assert_eq!(plan.source, PlanSource::DefaultNames);
    for (name, unit) in &meta.aux_units {
        let unit = Unit::parse_any(unit).ok_or_else(|| IoError::InvalidMetadata {
            file: path.to_path_buf(),
            key: format!("derail.aux_unit.{name}"),
            value: unit.clone(),
            detail: "unknown unit".into(),
        })?;
        plan.aux.push(Binding {
            channel: name.clone(),
            column: name.clone(),
            unit,
            sign: 1.0,
            unit_from_file: false,
        });
    }
    Ok(plan)
}
