//! Campaigns: many records evaluated in one `derail evaluate` (issue #13
//! §3). The command itself is `cmd/campaign.rs`; these are its parts, each
//! usable without the terminal (the rows are built from a record's results
//! alone, so that another caller, such as the Python package, can build the
//! same table).

pub mod gate;
pub mod glob;
pub mod inputs;
pub mod names;
pub mod page;
pub mod rows;
pub mod state;
pub mod tables;
pub mod worst;
