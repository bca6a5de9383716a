//! The TOML channel map: how the columns a DAQ or a simulation wrote become
//! derail's channels (documented with a complete example in
//! `docs/channel-map.md`).
//!
//! Every table rejects unknown keys, so a typo (`colum = ...`, `sing = -1`)
//! is an error rather than a silently ignored line. Every force, load and
//! angle is written with its unit (`"58.8 kN"`, `"70 deg"`).

use crate::error::IoError;
use crate::names::parse_wheel_id;
use crate::plan::{Binding, Plan, PlanSource, PositionKind, WheelParams, WheelPlan};
use crate::units::{Quantity, QuantityError, Unit, parse_quantity};
use derail_criteria::{Bogie, Side, WheelId};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::Path;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawMap {
    time: RawColumn,
    distance: Option<RawColumn>,
    speed: Option<RawColumn>,
    defaults: Option<RawDefaults>,
    #[serde(default)]
    wheel: Vec<RawWheel>,
    #[serde(default)]
    aux: Vec<RawAux>,
    #[serde(default)]
    bogie: Vec<RawBogie>,
}

/// `[[bogie]] id = 1, axles = [1, 2]`: which axles share a bogie (truck),
/// for the truck-side quantities of 49 CFR 238 App. C and AAR Chapter XI.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawBogie {
    id: u32,
    axles: Vec<u32>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawColumn {
    column: String,
    /// Left out: the unit the file gives (MDF4, TDMS).
    unit: Option<String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawForce {
    column: String,
    unit: Option<String>,
    sign: Option<i64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawDefaults {
    q0: Option<RawQuantity>,
    flange_angle: Option<RawQuantity>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawWheel {
    id: Option<String>,
    axle: Option<u32>,
    side: Option<String>,
    y: RawForce,
    q: RawForce,
    x: Option<RawForce>,
    /// The wheel's rise above its rail, a length (`Z1L` in the record).
    rise: Option<RawColumn>,
    q0: Option<RawQuantity>,
    flange_angle: Option<RawQuantity>,
    static_load: Option<RawQuantity>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawAux {
    name: String,
    column: String,
    unit: Option<String>,
}

/// A value with its unit; a bare number is kept only to say what to write.
#[derive(Debug, Deserialize)]
#[serde(untagged)]
enum RawQuantity {
    Text(String),
    Number(f64),
}

/// A validated channel map.
#[derive(Debug, Clone, PartialEq)]
pub struct ChannelMap {
    pub(crate) plan: Plan,
}

impl ChannelMap {
    /// Reads and validates a channel map file.
    pub fn from_file(path: &Path) -> Result<ChannelMap, IoError> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| IoError::from_io(path, "read the channel map", e))?;
        Self::from_toml_str(&text, path)
    }

    /// Validates a channel map given as text; `origin` names it in messages.
    pub fn from_toml_str(text: &str, origin: &Path) -> Result<ChannelMap, IoError> {
        let raw: RawMap = toml::from_str(text).map_err(|e| invalid(origin, e.to_string()))?;
        Validator { file: origin }
            .plan(raw)
            .map(|plan| ChannelMap { plan })
    }

    /// The file the map was read from.
    pub fn path(&self) -> &Path {
        match &self.plan.source {
            PlanSource::ChannelMap(p) => p,
            PlanSource::DefaultNames => Path::new(""),
        }
    }

    /// The wheels the map defines, ascending.
    pub fn wheels(&self) -> Vec<WheelId> {
        self.plan.wheels.iter().map(|w| w.id).collect()
    }
}

fn invalid(file: &Path, detail: impl Into<String>) -> IoError {
    IoError::InvalidMap {
        file: file.to_path_buf(),
        detail: detail.into(),
    }
}

struct Validator<'a> {
    file: &'a Path,
}

impl Validator<'_> {
    fn plan(&self, raw: RawMap) -> Result<Plan, IoError> {
        let time = self.column("time", "time", &raw.time, Quantity::Time)?;
        let position = match (&raw.distance, &raw.speed) {
            (Some(_), Some(_)) => {
                return Err(invalid(
                    self.file,
                    "give either [distance] or [speed], not both",
                ));
            }
            (Some(d), None) => Some((
                PositionKind::Distance,
                self.column("distance", "distance", d, Quantity::Length)?,
            )),
            (None, Some(s)) => Some((
                PositionKind::Speed,
                self.column("speed", "speed", s, Quantity::Speed)?,
            )),
            (None, None) => None,
        };
        let defaults = self.defaults(raw.defaults.as_ref())?;
        let wheels = self.wheels(&raw.wheel)?;
        let mut aux = self.rises(&raw.wheel)?;
        for a in &raw.aux {
            aux.push(self.aux(a)?);
        }
        let bogies = self.bogies(&raw.bogie, &wheels)?;
        let plan = Plan {
            source: PlanSource::ChannelMap(self.file.to_path_buf()),
            time,
            position,
            wheels,
            aux,
            defaults,
            bogies,
        };
        self.check_unique(&plan)?;
        Ok(plan)
    }

    fn column(
        &self,
        channel: &str,
        what: &str,
        raw: &RawColumn,
        q: Quantity,
    ) -> Result<Binding, IoError> {
        Ok(Binding {
            channel: channel.to_string(),
            column: self.column_name(what, &raw.column)?,
            unit: self.unit(what, raw.unit.as_deref(), q)?,
            sign: 1.0,
            unit_from_file: raw.unit.is_none(),
        })
    }

    fn column_name(&self, what: &str, column: &str) -> Result<String, IoError> {
        if column.is_empty() {
            return Err(invalid(
                self.file,
                format!("{what}: column must not be empty"),
            ));
        }
        Ok(column.to_string())
    }

    /// The unit written in the map; SI until the file gives it when left out.
    fn unit(&self, what: &str, unit: Option<&str>, q: Quantity) -> Result<Unit, IoError> {
        let Some(unit) = unit else {
            return Ok(Unit::si(q));
        };
        Unit::parse(unit, q).ok_or_else(|| IoError::UnknownUnit {
            file: self.file.to_path_buf(),
            channel: what.to_string(),
            unit: unit.to_string(),
            quantity: q.name(),
            allowed: q.allowed(),
        })
    }

    fn force(&self, channel: String, what: &str, raw: &RawForce) -> Result<Binding, IoError> {
        let sign = match raw.sign {
            None | Some(1) => 1.0,
            Some(-1) => -1.0,
            Some(s) => {
                return Err(invalid(
                    self.file,
                    format!("{what}: sign must be 1 or -1, not {s}"),
                ));
            }
        };
        Ok(Binding {
            channel,
            column: self.column_name(what, &raw.column)?,
            unit: self.unit(what, raw.unit.as_deref(), Quantity::Force)?,
            sign,
            unit_from_file: raw.unit.is_none(),
        })
    }

    /// A positive quantity written with its unit, e.g. `q0 = "58.8 kN"`.
    fn quantity(
        &self,
        what: &str,
        raw: Option<&RawQuantity>,
        q: Quantity,
    ) -> Result<Option<f64>, IoError> {
        let text = match raw {
            None => return Ok(None),
            Some(RawQuantity::Text(t)) => t,
            Some(RawQuantity::Number(n)) => {
                let example = if q == Quantity::Angle { "deg" } else { "kN" };
                return Err(invalid(
                    self.file,
                    format!(
                        "{what} = {n}: write the value with its unit, e.g. {what} = \"{n} {example}\""
                    ),
                ));
            }
        };
        let value = parse_quantity(text, q).map_err(|e| match e {
            QuantityError::Unit(u) => IoError::UnknownUnit {
                file: self.file.to_path_buf(),
                channel: what.to_string(),
                unit: u,
                quantity: q.name(),
                allowed: q.allowed(),
            },
            QuantityError::Form | QuantityError::Number(_) => invalid(
                self.file,
                format!("{what} = {text:?}: expected \"<number> <unit>\", e.g. \"58.8 kN\" or \"70 deg\""),
            ),
        })?;
        let in_range = match q {
            // A flange angle is between the tread (0) and a vertical flange (90 deg).
            Quantity::Angle => value > 0.0 && value < std::f64::consts::FRAC_PI_2,
            _ => value > 0.0,
        };
        if !in_range {
            let range = if q == Quantity::Angle {
                "between 0 and 90 deg"
            } else {
                "positive"
            };
            return Err(invalid(
                self.file,
                format!("{what} = {text:?} must be {range}"),
            ));
        }
        Ok(Some(value))
    }

    fn defaults(&self, raw: Option<&RawDefaults>) -> Result<WheelParams, IoError> {
        let Some(d) = raw else {
            return Ok(WheelParams::default());
        };
        Ok(WheelParams {
            q0: self.quantity("defaults.q0", d.q0.as_ref(), Quantity::Force)?,
            flange_angle: self.quantity(
                "defaults.flange_angle",
                d.flange_angle.as_ref(),
                Quantity::Angle,
            )?,
            static_load: None,
        })
    }

    fn wheels(&self, raw: &[RawWheel]) -> Result<Vec<WheelPlan>, IoError> {
        if raw.is_empty() {
            return Err(invalid(
                self.file,
                "no [[wheel]] tables: map at least one wheel",
            ));
        }
        let mut wheels: BTreeMap<WheelId, WheelPlan> = BTreeMap::new();
        for (i, w) in raw.iter().enumerate() {
            let plan = self.wheel(i, w)?;
            if wheels.contains_key(&plan.id) {
                return Err(IoError::WheelMappedTwice {
                    file: self.file.to_path_buf(),
                    wheel: plan.id.to_string(),
                });
            }
            wheels.insert(plan.id, plan);
        }
        Ok(wheels.into_values().collect())
    }

    fn wheel(&self, index: usize, w: &RawWheel) -> Result<WheelPlan, IoError> {
        let id = self.wheel_id(index, w)?;
        let what = |c: &str| format!("wheel {id} {c}");
        Ok(WheelPlan {
            id,
            y: self.force(format!("Y{id}"), &what("y"), &w.y)?,
            q: self.force(format!("Q{id}"), &what("q"), &w.q)?,
            x: w.x
                .as_ref()
                .map(|x| self.force(format!("X{id}"), &what("x"), x))
                .transpose()?,
            params: WheelParams {
                q0: self.quantity(&what("q0"), w.q0.as_ref(), Quantity::Force)?,
                flange_angle: self.quantity(
                    &what("flange_angle"),
                    w.flange_angle.as_ref(),
                    Quantity::Angle,
                )?,
                static_load: self.quantity(
                    &what("static_load"),
                    w.static_load.as_ref(),
                    Quantity::Force,
                )?,
            },
        })
    }

    /// `id = "1L"`, or `axle = 1` with `side = "left"` (or `"L"`); not both.
    fn wheel_id(&self, index: usize, w: &RawWheel) -> Result<WheelId, IoError> {
        let n = index + 1;
        match (&w.id, w.axle, &w.side) {
            (Some(id), None, None) => parse_wheel_id(id).ok_or_else(|| {
                invalid(
                    self.file,
                    format!("wheel #{n}: id {id:?} is not of the form \"1L\" / \"2R\""),
                )
            }),
            (None, Some(axle), Some(side)) => {
                if axle == 0 {
                    return Err(invalid(
                        self.file,
                        format!("wheel #{n}: axles are numbered from 1"),
                    ));
                }
                let side = match side.as_str() {
                    "left" | "L" => Side::Left,
                    "right" | "R" => Side::Right,
                    s => {
                        return Err(invalid(
                            self.file,
                            format!("wheel #{n}: side {s:?} must be \"left\" or \"right\""),
                        ));
                    }
                };
                Ok(WheelId::new(axle, side))
            }
            _ => Err(invalid(
                self.file,
                format!("wheel #{n}: give either id = \"1L\" or both axle = 1 and side = \"left\""),
            )),
        }
    }

    /// The `rise` of each wheel table, as the auxiliary channel `Z1L` (m)
    /// that the evaluation reads as the wheel's rise.
    fn rises(&self, raw: &[RawWheel]) -> Result<Vec<Binding>, IoError> {
        let mut out = Vec::new();
        for (i, w) in raw.iter().enumerate() {
            if let Some(r) = &w.rise {
                let id = self.wheel_id(i, w)?;
                let channel = derail_criteria::rise_channel(id);
                let what = format!("wheel {id} rise");
                out.push(Binding {
                    column: self.column_name(&what, &r.column)?,
                    unit: self.unit(&what, r.unit.as_deref(), Quantity::Length)?,
                    sign: 1.0,
                    unit_from_file: r.unit.is_none(),
                    channel,
                });
            }
        }
        Ok(out)
    }

    fn aux(&self, a: &RawAux) -> Result<Binding, IoError> {
        let what = format!("aux {}", a.name);
        if a.name.trim().is_empty() {
            return Err(invalid(self.file, "aux: name must not be empty"));
        }
        let unit = match &a.unit {
            None => Unit::si(Quantity::Dimensionless),
            Some(u) => Unit::parse_any(u).ok_or_else(|| IoError::UnknownUnit {
                file: self.file.to_path_buf(),
                channel: what.clone(),
                unit: u.clone(),
                quantity: "auxiliary channel",
                allowed: Unit::all_symbols(),
            })?,
        };
        Ok(Binding {
            channel: a.name.clone(),
            column: self.column_name(&what, &a.column)?,
            unit,
            sign: 1.0,
            unit_from_file: a.unit.is_none(),
        })
    }

    /// No column feeds two channels, and no auxiliary name is used twice.
    /// The `[[bogie]]` tables: unique ids, each axle of the map on at most
    /// one bogie, every axle named one that has wheels in the map.
    fn bogies(&self, raw: &[RawBogie], wheels: &[WheelPlan]) -> Result<Vec<Bogie>, IoError> {
        let mut out: Vec<Bogie> = Vec::new();
        for b in raw {
            let what = format!("[[bogie]] id = {}", b.id);
            if out.iter().any(|o| o.id == b.id) {
                return Err(invalid(self.file, format!("{what} is defined twice")));
            }
            if b.axles.is_empty() {
                return Err(invalid(self.file, format!("{what}: axles is empty")));
            }
            for &a in &b.axles {
                if !wheels.iter().any(|w| w.id.axle == a) {
                    return Err(invalid(
                        self.file,
                        format!("{what}: axle {a} has no wheel in the map"),
                    ));
                }
                if let Some(o) = out.iter().find(|o| o.axles.contains(&a)) {
                    return Err(invalid(
                        self.file,
                        format!("{what}: axle {a} is already on bogie {}", o.id),
                    ));
                }
            }
            out.push(Bogie {
                id: b.id,
                axles: b.axles.clone(),
            });
        }
        Ok(out)
    }

    fn check_unique(&self, plan: &Plan) -> Result<(), IoError> {
        let mut seen: BTreeMap<&str, &str> = BTreeMap::new();
        for b in plan.bindings() {
            if let Some(first) = seen.insert(&b.column, &b.channel) {
                return Err(IoError::ColumnMappedTwice {
                    file: self.file.to_path_buf(),
                    column: b.column.clone(),
                    first: first.to_string(),
                    second: b.channel.clone(),
                });
            }
        }
        let mut names: Vec<&str> = plan.aux.iter().map(|a| a.channel.as_str()).collect();
        names.sort_unstable();
        if let Some(w) = names.windows(2).find(|w| w[0] == w[1]) {
            return Err(invalid(
                self.file,
                format!("aux channel {:?} is defined twice", w[0]),
            ));
        }
        Ok(())
    }
}
