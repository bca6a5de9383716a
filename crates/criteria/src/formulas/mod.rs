pub mod duration;
pub mod filter;
pub mod indices;
pub mod limits;
pub mod position;
pub mod statistic;
pub mod unbalance;
pub mod window;
