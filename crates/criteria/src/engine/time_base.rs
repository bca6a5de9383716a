//! The checks of a record's time base and distance over whole channels, in
//! vector lanes and parallel chunks (`lanes/`): on a one-hour record they
//! read 18e6 samples each, so they are one pass that only asks "all
//! fine?"; what is wrong, when something is, comes from the plain
//! definitions of `formulas/position.rs`.

use std::borrow::Cow;

use crate::engine::lanes;
use crate::error::Result;
use crate::formulas::position::{
    PositionSource, distance_error, distance_from_speed, length_matches, time_error,
};
use crate::record::{Position, Record};

/// Checks that the time base \[s\] is finite and strictly increasing.
pub(crate) fn validate_time(t: &[f64]) -> Result<()> {
    let (finite, step) = lanes::finite_and_min_step(t);
    if finite && step > 0.0 {
        return Ok(());
    }
    match time_error(t) {
        Some(e) => Err(e),
        None => Ok(()),
    }
}

/// The running distance of a record, borrowed from its distance channel or
/// integrated from its speed channel; `None` when it has neither. Checks the
/// time base on the way.
pub fn running_distance(record: &Record) -> Result<(PositionSource, Option<Cow<'_, [f64]>>)> {
    let n = record.len();
    if !matches!(record.position, Position::Speed(_)) {
        validate_time(&record.time)?;
    }
    match &record.position {
        Position::Distance(s) => {
            length_matches(s, n, "distance")?;
            let (finite, step) = lanes::finite_and_min_step(s);
            if !(finite && step >= 0.0)
                && let Some(e) = distance_error(s)
            {
                return Err(e);
            }
            Ok((PositionSource::DistanceChannel, Some(Cow::Borrowed(s))))
        }
        Position::Speed(v) => {
            let s = distance_from_speed(&record.time, v)?;
            Ok((PositionSource::SpeedIntegrated, Some(Cow::Owned(s))))
        }
        Position::None => Ok((PositionSource::Unavailable, None)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::CriteriaError;

    #[test]
    fn time_must_increase() {
        let err = validate_time(&[0.0, 0.1, 0.1]).unwrap_err();
        assert_eq!(
            err,
            CriteriaError::TimeNotIncreasing {
                index: 2,
                prev: 0.1,
                t: 0.1
            }
        );
    }
}
