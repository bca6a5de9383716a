//! Units given by the file (MDF4 `cn_md_unit`, TDMS `unit_string`), against
//! the units of the plan:
//! * a channel map that leaves a unit out takes the file's; the file must
//!   then give one that derail knows for the channel's quantity;
//! * a channel map that writes a unit wins over the file's only if the
//!   two agree or the file's is not one derail knows; two known units that
//!   differ are an error (a factor of 1000 is not guessed away);
//! * without a channel map (default names), a known file unit is used
//!   (forces in kN are converted), an unknown one is an error.
//!
//! CSV and Parquet give no units: nothing changes for them.

use crate::error::IoError;
use crate::plan::{Plan, PlanSource};
use crate::reader::{ColumnInfo, ColumnRequest};
use crate::units::{Quantity, Unit};
use std::path::Path;

pub fn apply(
    file: &Path,
    plan: &mut Plan,
    requests: &mut [ColumnRequest],
    infos: &[ColumnInfo],
) -> Result<(), IoError> {
    let default_names = plan.source == PlanSource::DefaultNames;
    let first_aux = plan.bindings().len() - plan.aux.len();
    for (k, b) in plan.bindings_mut().into_iter().enumerate() {
        let req = &mut requests[k];
        let is_aux = k >= first_aux;
        let text = infos[k]
            .unit
            .as_deref()
            .map(str::trim)
            .filter(|u| !u.is_empty());
        let parsed = text.and_then(|u| {
            // An auxiliary channel of the map without a quantity takes any
            // unit; a wheel rise only a length.
            if is_aux && b.unit_from_file && b.unit.quantity == Quantity::Dimensionless {
                Unit::parse_any(u)
            } else {
                Unit::parse(u, b.unit.quantity)
            }
        });
        let err = |detail: String| IoError::FileUnit {
            file: file.to_path_buf(),
            column: req.column.clone(),
            detail,
        };
        let what = if is_aux {
            "auxiliary channel".to_string()
        } else {
            format!("a {}", b.unit.quantity.name())
        };
        match (b.unit_from_file, text, parsed) {
            (true, None, _) => {
                return Err(err(
                    "the channel map leaves the unit to the file, and the file gives none; write unit = \"...\" in the map".to_string(),
                ));
            }
            (true, Some(u), None) | (false, Some(u), None) if b.unit_from_file || default_names => {
                return Err(err(format!(
                    "the file gives unit {u:?}, which derail does not know for {what}; write the unit in \
                     a channel map (--channels), e.g. unit = \"{}\"",
                    b.unit.quantity.si_symbol()
                )));
            }
            (_, Some(_), Some(u)) if b.unit_from_file || default_names => b.unit = u,
            (false, Some(u), Some(f))
                if (f.to_si - b.unit.to_si).abs() > 1e-12 * b.unit.to_si.abs() =>
            {
                return Err(err(format!(
                    "the channel map says {} but the file says {u:?}; correct the map, or leave its unit out \
                     to take the file's",
                    b.unit.symbol
                )));
            }
            _ => {}
        }
        b.unit_from_file = false;
        req.scale = b.scale();
    }
    Ok(())
}
