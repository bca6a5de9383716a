pub mod check;
pub mod criteria_set;
pub mod criterion_toml;
pub mod limit_rule;
pub mod quantity;
pub mod sections;
pub mod zones;
