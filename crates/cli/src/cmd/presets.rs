//! `derail presets`: the criteria sets shipped with derail, what each one
//! judges and how sure its values are (`docs/presets-sources.md` §0);
//! `derail presets show NAME` prints one set's full definition: an
//! explanation of every criterion, then the TOML itself, which is what
//! `derail evaluate --criteria NAME` runs and what a user file may
//! `extends`.

use super::Outcome;
use super::evaluate::load_set;
use crate::output::text::Table;
use anyhow::{Context, Result};
use derail_criteria::{CriteriaSet, Criterion, builtin_names};
use std::fmt::Write;

#[derive(clap::Args)]
pub struct PresetsArgs {
    #[command(subcommand)]
    action: Option<Action>,
}

#[derive(clap::Subcommand)]
enum Action {
    /// List the built-in sets (the default)
    List,
    /// Print one set's full definition: its criteria explained, then its TOML
    Show {
        /// A built-in set's name, or a criteria set TOML file
        name: String,
        /// Only the TOML (as shipped, or the file as given)
        #[arg(long)]
        toml: bool,
    },
}

pub fn run(args: PresetsArgs) -> Result<Outcome> {
    let text = match args.action.unwrap_or(Action::List) {
        Action::List => list()?,
        Action::Show { name, toml } => show(&name, toml)?,
    };
    print!("{text}");
    Ok(Outcome::Pass)
}

fn list() -> Result<String> {
    let mut t = Table::new(&["name", "tag", "standard", "edition", "criteria", "title"]);
    for name in builtin_names() {
        let set = CriteriaSet::builtin(name)?;
        t.row(vec![
            set.name.clone(),
            set.confidence.letter().into(),
            set.standard.as_deref().map(short).unwrap_or_default(),
            set.edition.clone().unwrap_or_default(),
            set.criteria.len().to_string(),
            set.title.clone().unwrap_or_default(),
        ]);
    }
    let mut s = t.render();
    s.push_str(
        "\ntags (docs/presets-sources.md): C confirmed in the source cited; \
         B from the founding paper (Ishida & Matsuo 1999);\n\
         S secondary source, standard not seen; U unconfirmed, check before relying on it; \
         I inference or implementation advice.\n\
         Every output that uses an S, U or I value marks it.\n\n\
         derail presets show NAME      the full definition of one set\n\
         derail evaluate REC --criteria all | NAME,NAME | FILE.toml\n",
    );
    Ok(s)
}

/// The standard's title up to its first " - ", at most 48 characters (the
/// full one is in `show`).
fn short(standard: &str) -> String {
    let s = standard.split(" - ").next().unwrap_or(standard);
    if s.chars().count() > 48 {
        format!("{}...", s.chars().take(45).collect::<String>())
    } else {
        s.to_string()
    }
}

/// A limit rule as written in TOML, compactly: `nadal(mu=0.5)`,
/// `prudhomme(alpha=1)`, `0.8`; unset fields left out.
fn limit_text(v: &serde_json::Value) -> String {
    use serde_json::Value;
    match v {
        Value::Object(m) => {
            let fields: Vec<String> = m
                .iter()
                .filter(|(_, x)| !x.is_null())
                .map(|(k, x)| match x {
                    Value::Object(_) | Value::Array(_) => format!("{k}({})", limit_text(x)),
                    _ => format!("{k}={}", limit_text(x)),
                })
                .collect();
            fields.join(", ")
        }
        Value::Array(a) => a.iter().map(limit_text).collect::<Vec<_>>().join("; "),
        Value::String(s) => s.clone(),
        x => x.to_string(),
    }
}

fn show(name: &str, toml_only: bool) -> Result<String> {
    let source = match CriteriaSet::builtin_source(name) {
        Ok(text) => text.to_string(),
        Err(_) => std::fs::read_to_string(name).with_context(|| {
            format!(
                "unknown criteria set `{name}` (built-in: {}; or give a .toml file)",
                builtin_names().join(", ")
            )
        })?,
    };
    if toml_only {
        return Ok(source);
    }
    let set = load_set(name)?;
    let mut s = header(&set);
    for c in &set.criteria {
        s.push_str(&criterion(&set, c));
    }
    let origin = if CriteriaSet::builtin_source(name).is_ok() {
        format!("crates/criteria/src/sets/presets/{name}.toml, built in")
    } else {
        name.to_string()
    };
    let _ = write!(s, "\ndefinition ({origin}):\n\n{source}");
    Ok(s)
}

fn header(set: &CriteriaSet) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "{}", set.name);
    let fields = [
        ("title", set.title.as_deref()),
        ("standard", set.standard.as_deref()),
        ("edition", set.edition.as_deref()),
        ("clause", set.clause.as_deref()),
    ];
    for (k, v) in fields {
        if let Some(v) = v {
            let _ = writeln!(s, "  {k:<12}{v}");
        }
    }
    let c = set.confidence;
    let _ = writeln!(s, "  {:<12}{} ({})", "confidence", c.letter(), c.meaning());
    let labels = serde_json::to_value(set.labels).ok();
    let labels = labels.as_ref().and_then(|v| v.as_str()).unwrap_or("eu");
    let _ = writeln!(s, "  {:<12}{labels} (how outputs letter Y/Q)", "labels");
    if let Some(u) = &set.unconfirmed {
        let _ = writeln!(s, "  {:<12}{u}", "unconfirmed");
    }
    for z in &set.zones {
        let _ = writeln!(
            s,
            "  zone {:<6}{}{}{}",
            z.name,
            z.condition,
            z.description
                .as_deref()
                .map(|d| format!(": {d}"))
                .unwrap_or_default(),
            z.section_length
                .map(|l| format!(" (sections of {l} m)"))
                .unwrap_or_default()
        );
    }
    s
}

fn criterion(set: &CriteriaSet, c: &Criterion) -> String {
    let mut s = String::new();
    let conf = c.confidence_in(set);
    let _ = writeln!(
        s,
        "\n  {} [{}] {}",
        c.id,
        conf.letter(),
        c.description.as_deref().unwrap_or("")
    );
    let limit = serde_json::to_value(&c.limit)
        .map(|v| limit_text(&v))
        .unwrap_or_default();
    let lines = [
        (
            "quantity",
            Some(format!(
                "{} ({})",
                c.quantity.symbol(set.labels),
                c.quantity.describe()
            )),
        ),
        ("processing", Some(c.statistic_label())),
        (
            "limit",
            Some(format!("{} {limit}", c.sense.symbol(c.comparison))),
        ),
        (
            "unloaded",
            Some(format!("{:?}", c.on_unloaded).to_lowercase()),
        ),
        ("clause", c.clause.clone()),
        ("unconfirmed", c.unconfirmed.clone()),
        (
            "optional",
            c.optional
                .then(|| "skipped when its inputs are missing".into()),
        ),
    ];
    for (k, v) in lines {
        if let Some(v) = v {
            let _ = writeln!(s, "    {k:<12}{v}");
        }
    }
    s
}
