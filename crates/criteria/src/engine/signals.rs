//! Derived channels: quantities computed per sample from the Y and Q of
//! several wheels, each a linear combination over a denominator,
//! `value = (offset + sum_k c_k x_k) / den`:
//!
//! | quantity | numerator | denominator | source |
//! |---|---|---|---|
//! | track shift force `sum Y` | `Y_L - Y_R` (track axes, [`crate::convention`]) | 1 | EN 14363; GB/T 5599 `H` |
//! | net axle L/V | `Y_L - Y_R` | static axle load P0 | 49 CFR 238 App. C (a)(2) |
//! | truck-side L/V | sum of Y on one side of a bogie | sum of Q there | App. C (a)(5) |
//! | truck-side vertical | sum of Q on one side of a bogie | mean static axle load of the bogie | App. C (a)(4) |
//! | wheel vertical load ratio | Q | static wheel load | App. C (a)(3) |
//! | wheel load reduction dQ/Q0 | `Q0 - Q` | Q0 | paper index (2), windowed for GB/T 5599 |
//!
//! The same signed lateral forces of one side add up: each wheel's `Y` is
//! positive toward its own rail, so the two wheels on one rail push the same
//! way. The truck-side L/V is a ratio of sums, unloaded (explicitly, never
//! divided) when the whole side is lifted.

use crate::error::{CriteriaError, Result};
use crate::evaluation::SignalSubject;
use crate::formulas::indices::checked_q0;
use crate::record::{Record, Side, WheelId};
use crate::sets::quantity::Quantity;
use crate::vehicle::{Bogie, StaticLoads};

/// One term `c x` of a numerator: the Y (lateral) or Q of a wheel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Term {
    /// Index into `record.wheels`.
    pub wheel: usize,
    pub lateral: bool,
    pub coef: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Denominator {
    Constant(f64),
    /// The sum of the wheels' Q; the ratio is unloaded at or below `eps`.
    SumQ {
        wheels: Vec<usize>,
        eps: f64,
    },
}

/// A derived channel of one subject.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Signal {
    pub quantity: Quantity,
    pub subject: SignalSubject,
    pub offset: f64,
    pub terms: Vec<Term>,
    pub den: Denominator,
    /// Wheels of the subject (for the limit's flange angles and axle load).
    pub wheels: Vec<usize>,
    pub wheel_ids: Vec<WheelId>,
    /// The static axle load P0 \[N\] of an axle or bogie subject, when known.
    pub p0: Option<f64>,
}

/// What the signals of one record need to know.
pub(crate) struct SignalInputs<'a> {
    pub record: &'a Record,
    pub loads: StaticLoads<'a>,
    pub bogies: &'a [Bogie],
    /// Unloaded threshold per wheel \[N\], in record order.
    pub q_eps: &'a [f64],
}

impl SignalInputs<'_> {
    fn index(&self, id: WheelId) -> Option<usize> {
        self.record.wheels.iter().position(|w| w.id == id)
    }

    /// The subjects of `quantity` in the record, in order.
    pub(crate) fn subjects(
        &self,
        quantity: Quantity,
        criterion: &str,
    ) -> Result<Vec<SignalSubject>> {
        use crate::sets::quantity::Scope;
        Ok(match quantity.scope() {
            Scope::Wheel => self
                .record
                .wheels
                .iter()
                .map(|w| SignalSubject::Wheel(w.id))
                .collect(),
            Scope::Axle => self
                .record
                .axles()
                .into_iter()
                .map(SignalSubject::Axle)
                .collect(),
            Scope::TruckSide => {
                if self.bogies.is_empty() {
                    return Err(CriteriaError::InvalidConfig(format!(
                        "criterion `{criterion}`: no bogie holds an axle of the record"
                    )));
                }
                self.bogies
                    .iter()
                    .flat_map(|b| {
                        [Side::Left, Side::Right]
                            .map(|side| SignalSubject::TruckSide { bogie: b.id, side })
                    })
                    .collect()
            }
        })
    }

    /// The wheels (indices) of an axle, left then right; both must exist.
    fn axle_pair(&self, axle: u32, criterion: &str) -> Result<(usize, usize)> {
        let (l, r) = (
            self.index(WheelId::new(axle, Side::Left)),
            self.index(WheelId::new(axle, Side::Right)),
        );
        match (l, r) {
            (Some(l), Some(r)) => Ok((l, r)),
            _ => Err(CriteriaError::AxleIncomplete {
                axle,
                criterion: criterion.to_string(),
                present: if l.is_some() { "left" } else { "right" },
            }),
        }
    }

    /// The signal of `quantity` for `subject`.
    pub(crate) fn signal(
        &self,
        quantity: Quantity,
        subject: SignalSubject,
        criterion: &str,
    ) -> Result<Signal> {
        let lateral = |wheel, coef| Term {
            wheel,
            lateral: true,
            coef,
        };
        let vertical = |wheel, coef| Term {
            wheel,
            lateral: false,
            coef,
        };
        let axle_load = |axle: u32| {
            self.loads
                .axle(axle)
                .ok_or_else(|| CriteriaError::StaticAxleLoadUnknown {
                    axle,
                    criterion: criterion.to_string(),
                })
        };
        let mut s = Signal {
            quantity,
            subject,
            offset: 0.0,
            terms: Vec::new(),
            den: Denominator::Constant(1.0),
            wheels: Vec::new(),
            wheel_ids: Vec::new(),
            p0: None,
        };
        match (quantity, subject) {
            (Quantity::TrackShiftForce | Quantity::NetAxleLv, SignalSubject::Axle(axle)) => {
                let (l, r) = self.axle_pair(axle, criterion)?;
                // sum Y in track axes = Y_L - Y_R (convention.rs).
                s.terms = vec![lateral(l, 1.0), lateral(r, -1.0)];
                s.wheels = vec![l, r];
                s.p0 = self.loads.axle(axle);
                if quantity == Quantity::NetAxleLv {
                    s.den = Denominator::Constant(axle_load(axle)?);
                }
            }
            (
                Quantity::TruckSideLv | Quantity::TruckSideVertical,
                SignalSubject::TruckSide { bogie, side },
            ) => {
                let b = self
                    .bogies
                    .iter()
                    .find(|b| b.id == bogie)
                    .expect("subject from the bogie list");
                s.wheels = b
                    .axles
                    .iter()
                    .filter_map(|&a| self.index(WheelId::new(a, side)))
                    .collect();
                if s.wheels.is_empty() {
                    return Err(CriteriaError::InvalidConfig(format!(
                        "criterion `{criterion}`: bogie {bogie} has no {} wheel in the record",
                        side.word()
                    )));
                }
                if quantity == Quantity::TruckSideLv {
                    s.terms = s.wheels.iter().map(|&w| lateral(w, 1.0)).collect();
                    let eps = s.wheels.iter().map(|&w| self.q_eps[w]).sum();
                    s.den = Denominator::SumQ {
                        wheels: s.wheels.clone(),
                        eps,
                    };
                } else {
                    s.terms = s.wheels.iter().map(|&w| vertical(w, 1.0)).collect();
                    let p0 = self.loads.bogie(b).ok_or_else(|| {
                        CriteriaError::StaticAxleLoadUnknown {
                            axle: b.axles.first().copied().unwrap_or(0),
                            criterion: criterion.to_string(),
                        }
                    })?;
                    s.den = Denominator::Constant(p0);
                    s.p0 = Some(p0);
                }
            }
            (Quantity::WheelVerticalLoadRatio, SignalSubject::Wheel(id)) => {
                let w = self.index(id).expect("subject from the record");
                let q_static = self
                    .loads
                    .wheel(id)
                    .ok_or_else(|| CriteriaError::Q0Unknown {
                        wheel: id,
                        needed_for: format!("criterion `{criterion}` (vertical load ratio)"),
                    })?;
                s.terms = vec![vertical(w, 1.0)];
                s.den = Denominator::Constant(q_static);
                s.wheels = vec![w];
            }
            (Quantity::DqQ0, SignalSubject::Wheel(id)) => {
                let w = self.index(id).expect("subject from the record");
                let q0 = checked_q0(
                    id,
                    self.record.wheels[w].q0,
                    &format!("criterion `{criterion}` (dQ/Q0)"),
                )?;
                // (Q0 - Q) / Q0, paper index (2).
                s.offset = q0;
                s.terms = vec![vertical(w, -1.0)];
                s.den = Denominator::Constant(q0);
                s.wheels = vec![w];
            }
            (q, subject) => {
                return Err(CriteriaError::InvalidConfig(format!(
                    "criterion `{criterion}`: `{}` is not a derived quantity of {subject}",
                    q.name()
                )));
            }
        }
        s.wheel_ids = s.wheels.iter().map(|&w| self.record.wheels[w].id).collect();
        Ok(s)
    }
}
