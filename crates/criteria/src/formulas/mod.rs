//! The paper's and the standards' definitions, each written out plainly
//! over whole channels and citing its source: what a number in
//! `summary.json` means. The engine (`engine/`) computes the same numbers
//! faster; `tests/engine_equals_formulas.rs` checks that it computes these.
//!
//! * `indices.rs`: Y/Q with its unloaded state, dQ/Q0, the axle sum
//!   (paper indices (1) to (3)), unloaded time;
//! * `limits.rs`: Nadal (eq. 1), eq. (2), Weinstock (eq. 3);
//! * `comparison.rs`: how a value is compared with its limit;
//! * `duration.rs`: exceedance runs of Y/Q and `t0` (section 4.2.2);
//! * `margin.rs`: runs of a derived quantity beyond a limit;
//! * `derived.rs`: the other standards' quantities (track shift force,
//!   L/V of an axle and a truck side, vertical load ratios);
//! * `window.rs`: sliding means over distance or time (section 2);
//! * `filter.rs`: the Butterworth design and the reference zero-phase
//!   filter (section 4.2.3);
//! * `unbalance.rs`: the static wheel load unbalance K (section 3.2);
//! * `rise.rs`: the wheel rise, climb start, climb distance and mean rise
//!   velocity (section 3.2.2, Figs. 5 to 7);
//! * `statistic.rs`: percentiles and the zone statistics of EN 14363;
//! * `position.rs`: the time base, running distance and sampling rate.

pub(crate) mod comparison;
pub(crate) mod derived;
pub(crate) mod duration;
pub(crate) mod filter;
pub(crate) mod indices;
pub(crate) mod limits;
pub(crate) mod margin;
pub(crate) mod position;
pub(crate) mod rise;
pub(crate) mod statistic;
pub(crate) mod unbalance;
pub(crate) mod window;
