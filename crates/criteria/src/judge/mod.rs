//! From results to verdicts: each planned criterion against the indices of
//! its chain (`verdict.rs`), the runs against a duration or inverse-time
//! rule (`runs.rs`), window values per test zone and section (`zones.rs`),
//! and the parts every verdict shares (`judgement.rs`).

pub(crate) mod judgement;
pub(crate) mod runs;
pub(crate) mod verdict;
pub(crate) mod zones;
