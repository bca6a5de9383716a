//! What the derived quantities need to know about the vehicle: which axles
//! form a bogie (truck), and the static loads that normalise the forces.

use crate::record::{Record, Side, WheelId};

/// One bogie (truck) and its axles.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize)]
pub struct Bogie {
    /// The bogie's number.
    pub id: u32,
    /// Its axles' numbers.
    pub axles: Vec<u32>,
}

impl Bogie {
    /// The default layout: axles 1-2 on bogie 1, 3-4 on bogie 2, and so on
    /// (two-axle bogies numbered from the leading end), for the axles of the
    /// record.
    pub fn pairs(axles: &[u32]) -> Vec<Bogie> {
        let mut out: Vec<Bogie> = Vec::new();
        for &a in axles {
            let id = a.div_ceil(2);
            match out.iter_mut().find(|b| b.id == id) {
                Some(b) => b.axles.push(a),
                None => out.push(Bogie { id, axles: vec![a] }),
            }
        }
        out
    }
}

/// Static loads per wheel: the measured one (a weighing) if given, else Q0.
pub(crate) struct StaticLoads<'a> {
    pub record: &'a Record,
    pub measured: &'a [(WheelId, f64)],
}

impl StaticLoads<'_> {
    /// Static load of a wheel \[N\] (49 CFR 238 App. C's "static vertical
    /// wheel load").
    pub(crate) fn wheel(&self, id: WheelId) -> Option<f64> {
        self.measured
            .iter()
            .find(|(w, _)| *w == id)
            .map(|(_, v)| *v)
            .or_else(|| self.record.wheel(id).and_then(|w| w.q0))
            .filter(|v| v.is_finite() && *v > 0.0)
    }

    /// Static axle load P0 \[N\]: the sum of its two static wheel loads
    /// (Prud'homme's P0, FRA's "static vertical axle load").
    pub(crate) fn axle(&self, axle: u32) -> Option<f64> {
        Some(
            self.wheel(WheelId::new(axle, Side::Left))?
                + self.wheel(WheelId::new(axle, Side::Right))?,
        )
    }

    /// The mean static axle load of a bogie's axles \[N\] (FRA truck-side
    /// vertical: "20 percent of the static vertical axle load").
    pub(crate) fn bogie(&self, bogie: &Bogie) -> Option<f64> {
        let loads: Option<Vec<f64>> = bogie.axles.iter().map(|&a| self.axle(a)).collect();
        let loads = loads?;
        (!loads.is_empty()).then(|| loads.iter().sum::<f64>() / loads.len() as f64)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_bogies_pair_the_axles() {
        let b = Bogie::pairs(&[1, 2, 3, 4, 5]);
        let ids: Vec<(u32, Vec<u32>)> = b.into_iter().map(|b| (b.id, b.axles)).collect();
        assert_eq!(ids, [(1, vec![1, 2]), (2, vec![3, 4]), (3, vec![5])]);
    }
}
