//! `derail report DIR DIR...`: the paper's field-test figures over several
//! result directories of `derail evaluate` (Ishida & Matsuo 1999, section
//! 3.2.2): Fig. 7, the largest rise of each record and wheel against its
//! maxima of Y/Q, the (Y/Q) sliding mean, t0 over Y/Q 0.8 and the axle sum
//! |Y/Q|; Fig. 5, the rise against the running distance from the climb
//! start. The numbers come from each directory's `summary.json` (`rise`,
//! `wheels`, `axles`, `sets`) and, for Fig. 5, its series (`distance_m`,
//! `Z_<wheel>_m`).

use anyhow::{Context, Result, bail};
use derail_io::table_reader::{ColumnKind, read_table, table_columns};
use derail_report::field_plot::{Fig5Curve, Fig7Point};
use serde_json::Value;
use std::path::{Path, PathBuf};

/// What the figures are drawn from, and what was left out and why.
pub struct Campaign {
    pub fig7: Vec<Fig7Point>,
    pub fig5: Vec<Fig5Curve>,
    pub notes: Vec<String>,
}

/// The t0 of Fig. 7 is the time Y/Q stays above 0.8 (`rtri-turnout`).
const T0_LIMIT: f64 = 0.8;

/// Reads every directory; a directory without `summary.json` is an error.
pub fn read(dirs: &[PathBuf]) -> Result<Campaign> {
    let mut c = Campaign {
        fig7: Vec::new(),
        fig5: Vec::new(),
        notes: Vec::new(),
    };
    let mut no_climb = 0;
    for dir in dirs {
        let path = dir.join("summary.json");
        let text = std::fs::read_to_string(&path).with_context(|| {
            format!(
                "{}: cannot read the summary of `derail evaluate`",
                path.display()
            )
        })?;
        let summary: Value = serde_json::from_str(&text)
            .with_context(|| format!("{}: not valid JSON", path.display()))?;
        let name = dir.display().to_string();
        let rises = summary["rise"].as_array().cloned().unwrap_or_default();
        if rises.is_empty() {
            c.notes.push(format!(
                "{name}: no rise channel (Z1L, ...): not in the figures"
            ));
        }
        for r in &rises {
            let wheel = r["wheel"]
                .as_str()
                .with_context(|| format!("{}: a rise without \"wheel\"", path.display()))?;
            let rise_m = r["max_rise_m"]
                .as_f64()
                .with_context(|| format!("{}: rise of {wheel}: no max_rise_m", path.display()))?;
            let point = fig7_point(&summary, &name, wheel, rise_m);
            if point.t0_s.is_none() {
                c.notes.push(format!(
                    "{name} {wheel}: no t0 over Y/Q {T0_LIMIT} (evaluate with --criteria rtri-turnout): left out of the t0 panel"
                ));
            }
            c.fig7.push(point);
            match fig5_curve(dir, &name, wheel, r)? {
                Some(curve) => c.fig5.push(curve),
                None => no_climb += 1,
            }
        }
    }
    if no_climb > 0 {
        c.notes.push(format!(
            "{no_climb} of the {} wheels with a rise did not climb past the threshold (or have no running distance): not in Fig. 5",
            c.fig7.len()
        ));
    }
    if c.fig7.is_empty() {
        bail!(
            "none of the {} directories has a rise channel (summary.json \"rise\" is empty): nothing to draw",
            dirs.len()
        );
    }
    Ok(c)
}

/// The entries of list `list` (`wheels`, `axles`) of every set of the
/// summary that `hit` selects, in the sets' order.
fn in_sets<'a>(summary: &'a Value, list: &'a str, hit: impl Fn(&Value) -> bool) -> Vec<&'a Value> {
    summary["sets"]
        .as_array()
        .into_iter()
        .flatten()
        .flat_map(|s| s[list].as_array().into_iter().flatten())
        .filter(|v| hit(v))
        .collect()
}

fn fig7_point(summary: &Value, record: &str, wheel: &str, rise_m: f64) -> Fig7Point {
    let wheels = in_sets(summary, "wheels", |w| w["id"] == wheel);
    let first = |key: &str| wheels.iter().find_map(|w| w[key].as_f64());
    let axle = derail_io::names::parse_wheel_id(wheel).map(|w| w.axle);
    let axles = in_sets(summary, "axles", |a| {
        axle.is_some_and(|n| a["axle"].as_u64() == Some(u64::from(n)))
    });
    Fig7Point {
        record: record.to_string(),
        wheel: wheel.to_string(),
        rise_mm: rise_m * 1e3,
        yq_max: first("yq_max"),
        yq_smv_max: first("yq_smv_max"),
        t0_s: wheels
            .iter()
            .filter(|w| w["t0_limit"].as_f64() == Some(T0_LIMIT))
            .find_map(|w| w["t0_s"].as_f64()),
        axle_sum_max: axles.iter().find_map(|a| a["sum_abs_yq_max"].as_f64()),
    }
}

/// The rise from the climb start to its maximum against the distance from
/// the climb start: the interpolated start (0 m, the threshold), then the
/// samples after it up to the maximum. `None` without a climb or a
/// running distance.
fn fig5_curve(dir: &Path, record: &str, wheel: &str, r: &Value) -> Result<Option<Fig5Curve>> {
    let (Some(start), Some(end), Some(threshold)) = (
        r["climb_start_s_m"].as_f64(),
        r["max_rise_s_m"].as_f64(),
        r["threshold_m"].as_f64(),
    ) else {
        return Ok(None);
    };
    let Some(series) = ["series.parquet", "series.csv"]
        .iter()
        .map(|n| dir.join(n))
        .find(|p| p.is_file())
    else {
        return Ok(None);
    };
    let z_name = format!("Z_{wheel}_m");
    let columns = table_columns(&series)?;
    if !columns.iter().any(|c| c == "distance_m") || !columns.contains(&z_name) {
        return Ok(None);
    }
    let n = ColumnKind::Number;
    let t = read_table(&series, &[("distance_m", n), (&z_name, n)])?;
    let (s, z) = (
        t.numbers("distance_m").unwrap_or_default(),
        t.numbers(&z_name).unwrap_or_default(),
    );
    let mut curve = Fig5Curve {
        record: record.to_string(),
        wheel: wheel.to_string(),
        distance_m: vec![0.0],
        rise_mm: vec![threshold * 1e3],
    };
    for (s, z) in s.iter().zip(z.iter()) {
        if let (Some(s), Some(z)) = (s, z)
            && *s > start
            && *s <= end
        {
            curve.distance_m.push(s - start);
            curve.rise_mm.push(z * 1e3);
        }
    }
    Ok(Some(curve))
}

/// The page of the figures: each SVG inline, the points as a table, the
/// notes. Self-contained, nothing fetched.
pub fn page(title: &str, c: &Campaign, fig7_svg: &str, fig5_svg: Option<&str>) -> String {
    let cell = |v: Option<f64>, f: f64, d: usize| {
        v.map(|x| format!("{:.d$}", x * f))
            .unwrap_or_else(|| "-".into())
    };
    let mut rows = String::new();
    for p in &c.fig7 {
        rows.push_str(&format!(
            "<tr><td>{}</td><td>{}</td><td>{:.2}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            esc(&p.record),
            esc(&p.wheel),
            p.rise_mm,
            cell(p.yq_max, 1.0, 3),
            cell(p.yq_smv_max, 1.0, 3),
            cell(p.t0_s, 1e3, 1),
            cell(p.axle_sum_max, 1.0, 3),
        ));
    }
    let notes: String = c
        .notes
        .iter()
        .map(|n| format!("<li>{}</li>\n", esc(n)))
        .collect();
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{t}</title>\
         <style>body{{font-family:sans-serif;margin:2em}}table{{border-collapse:collapse}}\
         td,th{{border:1px solid #999;padding:2px 8px;text-align:right}}</style></head><body>\n\
         <h1>{t}</h1>\n<p>Ishida &amp; Matsuo 1999, section 3.2.2: one point per record and wheel \
         with a rise channel.</p>\n<h2>Fig. 7: height of wheel rise against the maxima of the indices</h2>\n\
         {fig7_svg}\n<h2>Fig. 5: rise against running distance from the climb start</h2>\n{fig5}\n\
         <h2>The points</h2>\n<table><tr><th>record</th><th>wheel</th><th>max rise (mm)</th>\
         <th>max Y/Q</th><th>max (Y/Q) sliding mean</th><th>t0 over 0.8 (ms)</th>\
         <th>max axle sum |Y/Q|</th></tr>\n{rows}</table>\n<ul>\n{notes}</ul>\n</body></html>\n",
        t = esc(title),
        fig5 = fig5_svg.unwrap_or("<p>No wheel climbed with a running distance.</p>"),
    )
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}
