//! The zero-phase filters of the evaluation, bit for bit or to rounding
//! those of `formulas/filter.rs`, for many channels at once: a bank that
//! runs eight channels side by side through one design (`bank.rs`), the
//! same streamed in stretches so that filtered channels never exist whole
//! (`stream.rs`), and its recursions for AVX-512 (`avx512.rs`).

#[cfg(target_arch = "x86_64")]
pub(crate) mod avx512;
pub(crate) mod bank;
pub(crate) mod stream;
