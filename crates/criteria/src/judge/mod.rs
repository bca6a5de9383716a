pub mod runs;
pub mod verdict;
pub mod zones;
