//! The rise of a wheel above its rail and what the paper reads from it
//! (Ishida & Matsuo 1999, section 3.2.2, Figs. 5 to 7): the largest rise,
//! where climbing starts, the distance and time the wheel took to rise to
//! its maximum and the mean velocity of rise z / t. The one definition shared
//! by the simulation's summary (`derail-sim`) and `derail evaluate`.
//!
//! * `max_rise_m`: the largest rise z \[m\] (vertical displacement between
//!   the wheel tread and the rail), with its time and running distance; the
//!   first sample of the largest value when it repeats.
//! * climb start: where the rise last passed the threshold (default 1 mm,
//!   [`DEFAULT_CLIMB_RISE`]) upward before its maximum, interpolated
//!   linearly between the samples on either side; the first sample when
//!   the rise is at or above the threshold from the start; none when the
//!   maximum stays below the threshold.
//! * `climb_distance_m`, `climb_time_s`: from the climb start to the
//!   maximum (the abscissa of Fig. 5 and the t of Fig. 6's z / t).
//! * `mean_rise_velocity_m_s`: `(max_rise - threshold) / climb_time`, the
//!   rise gained over the time it took (Fig. 6's z / t, see
//!   `docs/paper.md`); none when the climb takes no time (the maximum is the
//!   first sample above the threshold, or the start).

use crate::record::WheelId;

/// The paper's climb threshold \[m\]: a rise of 1 mm.
pub const DEFAULT_CLIMB_RISE: f64 = 1e-3;

/// The default name of the rise channel of `wheel`: `Z1L`, `Z2R`, ...
pub fn rise_channel(wheel: WheelId) -> String {
    format!("Z{wheel}")
}

/// What one wheel's rise amounts to (module documentation).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct RiseStatistics {
    /// The climb threshold the start was taken at \[m\].
    pub threshold_m: f64,
    /// The largest rise \[m\].
    pub max_rise_m: f64,
    /// Its time \[s\].
    pub max_rise_t_s: f64,
    /// Its running distance \[m\] (none without a position channel).
    pub max_rise_s_m: Option<f64>,
    /// Time of the climb start \[s\].
    pub climb_start_t_s: Option<f64>,
    /// Running distance of the climb start \[m\].
    pub climb_start_s_m: Option<f64>,
    /// Running distance from the climb start to the maximum \[m\].
    pub climb_distance_m: Option<f64>,
    /// Time from the climb start to the maximum \[s\].
    pub climb_time_s: Option<f64>,
    /// Mean velocity of rise z / t \[m/s\].
    pub mean_rise_velocity_m_s: Option<f64>,
}

/// The statistics of the rise `rise` \[m\] sampled at `time` \[s\] with the
/// running distance `distance` \[m\], for the climb threshold `threshold`
/// \[m\]; `None` for an empty series or one without a finite sample. The
/// slices have one length (the shortest one bounds the samples used).
pub fn rise_statistics(
    time: &[f64],
    distance: Option<&[f64]>,
    rise: &[f64],
    threshold: f64,
) -> Option<RiseStatistics> {
    let n = time
        .len()
        .min(rise.len())
        .min(distance.map_or(usize::MAX, <[f64]>::len));
    let rise = &rise[..n];
    let (i_max, max) = rise
        .iter()
        .enumerate()
        .filter(|(_, z)| z.is_finite())
        .fold(None, |best: Option<(usize, f64)>, (i, &z)| match best {
            Some((_, b)) if b >= z => best,
            _ => Some((i, z)),
        })?;
    let s_at = |i: usize| distance.map(|s| s[i]);
    let start = (max >= threshold).then(|| {
        // The last sample below the threshold before the maximum; the
        // crossing lies between it and the next one.
        match rise[..=i_max].iter().rposition(|&z| z < threshold) {
            Some(j) => {
                let u = (threshold - rise[j]) / (rise[j + 1] - rise[j]);
                let lerp = |x: &[f64]| x[j] + u * (x[j + 1] - x[j]);
                (lerp(time), distance.map(lerp))
            }
            None => (time[0], s_at(0)),
        }
    });
    let (t_max, s_max) = (time[i_max], s_at(i_max));
    let climb_time = start.map(|(t, _)| t_max - t);
    Some(RiseStatistics {
        threshold_m: threshold,
        max_rise_m: max,
        max_rise_t_s: t_max,
        max_rise_s_m: s_max,
        climb_start_t_s: start.map(|(t, _)| t),
        climb_start_s_m: start.and_then(|(_, s)| s),
        climb_distance_m: start.and_then(|(_, s)| Some(s_max? - s?)),
        climb_time_s: climb_time,
        mean_rise_velocity_m_s: climb_time
            .filter(|&dt| dt > 0.0)
            .map(|dt| (max - threshold) / dt),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn by_hand() {
        // 1 s samples at 2 m/s from s = -3 m; the rise in mm.
        let t: Vec<f64> = (0..8).map(f64::from).collect();
        let s: Vec<f64> = t.iter().map(|t| -3.0 + 2.0 * t).collect();
        let z: Vec<f64> = [0.0, 0.5, 0.8, 2.0, 4.0, 6.0, 5.0, 0.2]
            .iter()
            .map(|mm| mm * 1e-3)
            .collect();
        let r = rise_statistics(&t, Some(&s), &z, 1e-3).unwrap();
        // 1 mm is passed between 0.8 mm at 2 s and 2.0 mm at 3 s: at
        // 2 + 0.2 / 1.2 s; the maximum, 6 mm, at 5 s (s = 7 m).
        let start = 2.0 + 0.2 / 1.2;
        assert!((r.climb_start_t_s.unwrap() - start).abs() < 1e-12);
        assert!((r.climb_start_s_m.unwrap() - (-3.0 + 2.0 * start)).abs() < 1e-12);
        assert!((r.max_rise_m - 6e-3).abs() < 1e-15);
        assert_eq!((r.max_rise_t_s, r.max_rise_s_m), (5.0, Some(7.0)));
        assert!((r.climb_time_s.unwrap() - (5.0 - start)).abs() < 1e-12);
        assert!((r.climb_distance_m.unwrap() - 2.0 * (5.0 - start)).abs() < 1e-12);
        // z / t: 5 mm gained over 2.8333 s.
        let v = 5e-3 / (5.0 - start);
        assert!((r.mean_rise_velocity_m_s.unwrap() - v).abs() < 1e-15);
        // Without a position the distances are unknown, the rest is not.
        let no_s = rise_statistics(&t, None, &z, 1e-3).unwrap();
        assert_eq!(no_s.climb_distance_m, None);
        assert_eq!(no_s.max_rise_s_m, None);
        assert_eq!(no_s.mean_rise_velocity_m_s, r.mean_rise_velocity_m_s);
    }

    #[test]
    fn below_above_and_empty() {
        let t = [0.0, 1.0, 2.0];
        let low = rise_statistics(&t, Some(&t), &[0.9e-3; 3], 1e-3).unwrap();
        assert!(low.climb_start_t_s.is_none() && low.mean_rise_velocity_m_s.is_none());
        // At or above the threshold from the first sample: the climb starts there.
        let high = rise_statistics(&t, Some(&t), &[1.5e-3, 2.5e-3, 3.5e-3], 1e-3).unwrap();
        assert_eq!(high.climb_start_t_s, Some(0.0));
        assert!((high.mean_rise_velocity_m_s.unwrap() - 2.5e-3 / 2.0).abs() < 1e-15);
        // The maximum at the climb start: no velocity (no time elapsed).
        let flat = rise_statistics(&t, Some(&t), &[2e-3, 1e-3, 0.0], 1e-3).unwrap();
        assert_eq!(flat.climb_time_s, Some(0.0));
        assert_eq!(flat.mean_rise_velocity_m_s, None);
        assert_eq!(rise_statistics(&[], None, &[], 1e-3), None);
        assert_eq!(rise_statistics(&t, None, &[f64::NAN; 3], 1e-3), None);
    }
}
