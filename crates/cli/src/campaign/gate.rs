//! How many records a campaign holds in memory at once: as many as there
//! are workers, and never more than fit in the memory budget
//! (`work_size::memory_budget`). Each record asks for its estimated peak
//! before it is read and gives it back when its results are written; a
//! record waits while the others hold too much. A record that does not fit
//! even alone is refused with the numbers (it fails; the campaign goes on).

use std::sync::{Condvar, Mutex};

/// Peak memory of one record's evaluation per byte of its decoded channels,
/// measured on a 5-minute, 8-wheel, 5 kHz record with the default outputs
/// (228 MB decoded; docs/outputs.md, "What a default run costs"): 464 MB
/// resident for Parquet (2.03x: the memory-mapped file's pages count) and
/// 260 MB for MDF4 (1.14x), rounded up from the larger.
pub const PEAK_PER_DECODED: f64 = 2.1;

/// Bytes a CSV record decodes to per byte of file, at most: a cell is at
/// least one digit and a separator (2 bytes) and decodes to an `f64` (8).
pub const CSV_DECODED_PER_BYTE: f64 = 4.0;

/// The memory budget shared by the workers.
#[derive(Debug)]
pub struct Gate {
    /// Bytes all records together may hold; `None`: unknown, not limited.
    budget: Option<f64>,
    held: Mutex<f64>,
    freed: Condvar,
}

/// Memory held by one record until dropped.
#[derive(Debug)]
pub struct Held<'a> {
    gate: &'a Gate,
    bytes: f64,
}

impl Gate {
    pub fn new(budget: Option<f64>) -> Gate {
        Gate {
            budget,
            held: Mutex::new(0.0),
            freed: Condvar::new(),
        }
    }

    /// Waits until `bytes` fit beside what the other records hold; `Err`
    /// with the budget when they would not fit even alone.
    pub fn take(&self, bytes: f64) -> Result<Held<'_>, f64> {
        let mut held = self.held.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(budget) = self.budget {
            if bytes > budget {
                return Err(budget);
            }
            while *held + bytes > budget {
                held = self.freed.wait(held).unwrap_or_else(|e| e.into_inner());
            }
        }
        *held += bytes;
        Ok(Held { gate: self, bytes })
    }

    /// Bytes held now.
    #[cfg(test)]
    pub fn held(&self) -> f64 {
        *self.held.lock().unwrap_or_else(|e| e.into_inner())
    }
}

impl Drop for Held<'_> {
    fn drop(&mut self) {
        let mut held = self.gate.held.lock().unwrap_or_else(|e| e.into_inner());
        *held -= self.bytes;
        self.gate.freed.notify_all();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::atomic::{AtomicUsize, Ordering};

    #[test]
    fn never_more_held_than_the_budget() {
        let gate = Gate::new(Some(100.0));
        assert_eq!(gate.take(101.0).unwrap_err(), 100.0);
        let most = AtomicUsize::new(0);
        let now = AtomicUsize::new(0);
        std::thread::scope(|s| {
            for _ in 0..6 {
                s.spawn(|| {
                    for _ in 0..20 {
                        let _h = gate.take(40.0).unwrap();
                        let n = now.fetch_add(1, Ordering::SeqCst) + 1;
                        most.fetch_max(n, Ordering::SeqCst);
                        assert!(gate.held() <= 100.0);
                        std::thread::yield_now();
                        now.fetch_sub(1, Ordering::SeqCst);
                    }
                });
            }
        });
        // 40 + 40 fit in 100, a third does not.
        assert!(most.load(Ordering::SeqCst) <= 2);
        assert_eq!(gate.held(), 0.0);
    }
}
