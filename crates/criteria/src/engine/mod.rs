//! How a record is run fast: the plan of the work (`plan*.rs`), the sets'
//! chains merged by filter setting (`merge.rs`), the chains run over the
//! record task by task (`chain.rs`, `chain_task.rs`), the fused block pass
//! over a task's axles (`kernel.rs`) with its streaming trackers
//! (`run_tracker.rs`, `sliding.rs`), the derived channels (`signals.rs`,
//! `signal_pass.rs`, `margin_tracker.rs`), the vector reductions
//! (`lanes/`), the streamed filters (`filter/`), and the checks of the time
//! base and the static loads (`time_base.rs`, `static_loads.rs`).
//!
//! Every number the engine produces is defined in `formulas/`; the engine
//! only changes how it is computed (blocks, lanes, streaming, skipping what
//! cannot exceed), and `tests/engine_equals_formulas.rs` checks that the
//! results are the formulas'.

pub(crate) mod chain;
pub(crate) mod chain_task;
pub(crate) mod filter;
pub(crate) mod kernel;
pub(crate) mod lanes;
pub(crate) mod margin_tracker;
pub(crate) mod merge;
pub(crate) mod plan;
pub(crate) mod plan_criteria;
pub(crate) mod plan_signals;
pub(crate) mod run_tracker;
pub(crate) mod signal_pass;
pub(crate) mod signals;
pub(crate) mod sliding;
pub(crate) mod static_loads;
pub(crate) mod time_base;
