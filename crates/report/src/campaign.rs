//! The campaign page (`campaign/index.html`, issue #13 §3): a table of the
//! records against the criteria with a PASS / FAIL / NOT JUDGED cell each,
//! worst records first, sortable by any column and filterable by text and
//! result, each record linked to its own report; and one chart per
//! criterion of the governing value against the record (or against the
//! running speed when every judged record has one). Self-contained like
//! the run report: inline CSS, inline SVG, a few lines of inline script
//! (the sorting, the filter and the chart checks; the page reads the same
//! without it).

use crate::chart::{Level, Line, Mark, Panel, RGBColor, TimeChart, Ys, chart_svg};
use crate::error::ReportError;
use crate::format::{esc, num};
use crate::html::{CSS, SCRIPT};
use crate::views::palette;
use std::fmt::Write as _;
use std::path::Path;

/// What a cell says.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CellResult {
    Pass,
    Fail,
    /// The criterion could not be evaluated on the record.
    NotJudged,
    /// The record has no such criterion (or could not be read).
    Absent,
}

/// A record's governing verdict on one criterion.
#[derive(Debug, Clone, PartialEq)]
pub struct Cell {
    pub result: CellResult,
    /// The governing value and its limit, in the criterion's unit.
    pub value: Option<f64>,
    pub limit: Option<f64>,
    /// Where: "1L", "axle 2".
    pub subject: String,
    /// 1 at the limit, larger is worse (value / limit for a maximum).
    pub utilisation: Option<f64>,
    /// Why it was not judged, or the verdict's note.
    pub note: String,
}

/// One criterion of one set: a column of the table and a chart.
#[derive(Debug, Clone, PartialEq)]
pub struct CriterionColumn {
    pub set: String,
    pub criterion: String,
    /// Unit of its values ("" for ratios).
    pub unit: String,
}

/// One record: a row of the table.
#[derive(Debug, Clone, PartialEq)]
pub struct CampaignRecord {
    pub name: String,
    /// The page to open for it, relative to the campaign page
    /// (`NAME/report.html`, or `NAME/summary.json` without a report).
    pub link: Option<String>,
    /// Why it could not be read (then it has no cells).
    pub error: Option<String>,
    /// Mean running speed [km/h], when known.
    pub speed_kmh: Option<f64>,
    /// One per [`CampaignInput::columns`].
    pub cells: Vec<Cell>,
}

/// Everything the campaign page shows.
#[derive(Debug, Clone, PartialEq)]
pub struct CampaignInput {
    pub title: String,
    /// The sets' names, comma separated.
    pub sets: String,
    pub columns: Vec<CriterionColumn>,
    pub records: Vec<CampaignRecord>,
}

const CHART_SIZE: (u32, u32) = (1100, 360);
const LIMIT_COLOUR: RGBColor = RGBColor(214, 39, 40);
const WORST_COLOUR: RGBColor = RGBColor(150, 0, 0);

const CAMPAIGN_CSS: &str = "\
td.pass{background:#dcefdc;color:#1b5e20}td.fail{background:#f6c5c5;color:#b71c1c;font-weight:bold}\
td.nj{background:#eee;color:#555;font-style:italic}th.sort{cursor:pointer}\
.controls{margin:.6em 0}.controls input,.controls select{margin-right:1em}\
";

/// Sorting by a header (numbers by `data-sort`, else text) and filtering
/// the rows by text and by result.
const TABLE_SCRIPT: &str = "\
(function(){var t=document.getElementById('records');if(!t){return;}\
var body=t.tBodies[0],q=document.getElementById('filter'),r=document.getElementById('result');\
function key(row,i){var c=row.cells[i];var s=c.getAttribute('data-sort');return s===null?c.textContent:+s;}\
t.querySelectorAll('th.sort').forEach(function(h,i){h.addEventListener('click',function(){\
var up=h.dataset.dir!=='up';h.dataset.dir=up?'up':'down';var rows=Array.prototype.slice.call(body.rows);\
rows.sort(function(a,b){var x=key(a,i),y=key(b,i);var c=(typeof x==='number'&&typeof y==='number')?x-y:String(x).localeCompare(String(y));return up?-c:c;});\
rows.forEach(function(row){body.appendChild(row);});});});\
function apply(){var text=q.value.toLowerCase(),want=r.value;Array.prototype.forEach.call(body.rows,function(row){\
var ok=row.textContent.toLowerCase().indexOf(text)>=0&&(want===''||row.dataset.results.indexOf(want)>=0);\
row.style.display=ok?'':'none';});}q.addEventListener('input',apply);r.addEventListener('change',apply);})();";

/// The page as HTML text.
pub fn campaign_html(input: &CampaignInput) -> Result<String, ReportError> {
    let mut h = String::with_capacity(256 * 1024);
    let failed = input
        .records
        .iter()
        .any(|r| r.error.is_some() || r.cells.iter().any(|c| c.result == CellResult::Fail));
    let (class, word) = if failed {
        ("fail", "FAIL")
    } else {
        ("pass", "PASS")
    };
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\
         <meta name=\"viewport\" content=\"width=device-width,initial-scale=1\">\
         <title>derail campaign: {title}</title><style>{CSS}{CAMPAIGN_CSS}</style></head>\n<body><main>\n\
         <h1>{title} <span class=\"verdict {class}\">{word}</span></h1>\n",
        title = esc(&input.title),
    );
    let _ = writeln!(
        h,
        "<p class=\"facts\">{n} records, criteria sets {sets}; {unread} could not be read. \
         Each cell is the record's governing verdict on the criterion (its worst subject): \
         value / limit and where.</p>",
        n = input.records.len(),
        sets = esc(&input.sets),
        unread = input.records.iter().filter(|r| r.error.is_some()).count(),
    );
    table(&mut h, input);
    unreadable(&mut h, input);
    h.push_str("<section id=\"charts\"><h2>Values across the campaign</h2>\n");
    for (i, col) in input.columns.iter().enumerate() {
        chart(&mut h, input, i, col)?;
    }
    let _ = write!(
        h,
        "</section>\n</main><script>{SCRIPT}</script><script>{TABLE_SCRIPT}</script></body></html>\n"
    );
    Ok(h)
}

/// Writes the page; returns its size [bytes].
pub fn write_campaign_page(input: &CampaignInput, path: &Path) -> Result<u64, ReportError> {
    let html = campaign_html(input)?;
    std::fs::write(path, &html).map_err(|e| ReportError::io(path, e))?;
    Ok(html.len() as u64)
}

fn table(h: &mut String, input: &CampaignInput) {
    h.push_str(
        "<section id=\"table\"><h2>Records and criteria</h2>\n<div class=\"controls\">\
         <label>Filter <input id=\"filter\" type=\"search\" placeholder=\"record, subject...\"></label>\
         <label>Result <select id=\"result\"><option value=\"\">any</option>\
         <option value=\"FAIL\">FAIL</option><option value=\"NOT JUDGED\">NOT JUDGED</option>\
         <option value=\"PASS\">PASS</option></select></label> (click a header to sort)</div>\n\
         <table id=\"records\"><thead><tr><th class=\"sort\">record</th><th class=\"sort\">speed [km/h]</th>",
    );
    for c in &input.columns {
        let _ = write!(
            h,
            "<th class=\"sort\">{}<br>{}{}</th>",
            esc(&c.set),
            esc(&c.criterion),
            unit_suffix(&c.unit)
        );
    }
    h.push_str("</tr></thead><tbody>\n");
    for r in input.records.iter().filter(|r| r.error.is_none()) {
        let results: Vec<&str> = r.cells.iter().map(|c| word(c.result)).collect();
        let _ = write!(
            h,
            "<tr data-results=\"{}\"><td>{}</td><td class=\"num\" data-sort=\"{}\">{}</td>",
            esc(&results.join(",")),
            record_link(r),
            r.speed_kmh.unwrap_or(-1.0),
            r.speed_kmh.map(num).unwrap_or_default()
        );
        for c in &r.cells {
            cell(h, c);
        }
        h.push_str("</tr>\n");
    }
    h.push_str("</tbody></table></section>\n");
}

fn record_link(r: &CampaignRecord) -> String {
    match &r.link {
        Some(l) => format!("<a href=\"{}\">{}</a>", esc(l), esc(&r.name)),
        None => esc(&r.name),
    }
}

fn unit_suffix(unit: &str) -> String {
    if unit.is_empty() {
        String::new()
    } else {
        format!(" [{}]", esc(unit))
    }
}

fn word(r: CellResult) -> &'static str {
    match r {
        CellResult::Pass => "PASS",
        CellResult::Fail => "FAIL",
        CellResult::NotJudged => "NOT JUDGED",
        CellResult::Absent => "",
    }
}

/// A cell's sort key: failures above passes, each by utilisation; not
/// judged and absent below.
pub fn sort_key(c: &Cell) -> f64 {
    match c.result {
        CellResult::Fail => 1e6 + c.utilisation.unwrap_or(0.0),
        CellResult::Pass => c.utilisation.unwrap_or(0.0),
        CellResult::NotJudged => -1.0,
        CellResult::Absent => -2.0,
    }
}

fn cell(h: &mut String, c: &Cell) {
    let class = match c.result {
        CellResult::Pass => "pass",
        CellResult::Fail => "fail",
        CellResult::NotJudged => "nj",
        CellResult::Absent => "",
    };
    let detail = match (c.value, c.limit) {
        (Some(v), Some(l)) => format!("<br>{} / {} {}", num(v), num(l), esc(&c.subject)),
        _ => String::new(),
    };
    let _ = write!(
        h,
        "<td class=\"{class}\" data-sort=\"{}\" title=\"{}\">{}{detail}</td>",
        sort_key(c),
        esc(&c.note),
        word(c.result)
    );
}

fn unreadable(h: &mut String, input: &CampaignInput) {
    let bad: Vec<&CampaignRecord> = input.records.iter().filter(|r| r.error.is_some()).collect();
    if bad.is_empty() {
        return;
    }
    h.push_str(
        "<section id=\"unread\"><h2>Records that could not be read</h2>\n<table><tr><th>record</th><th>error</th></tr>\n",
    );
    for r in bad {
        let _ = writeln!(
            h,
            "<tr class=\"fail\"><td>{}</td><td>{}</td></tr>",
            esc(&r.name),
            esc(r.error.as_deref().unwrap_or_default())
        );
    }
    h.push_str("</table></section>\n");
}

/// A record on a criterion's chart: abscissa, value, limit, name, utilisation.
type Point<'a> = (f64, Option<f64>, Option<f64>, &'a str, Option<f64>);

/// One criterion's values against the record (its place in the table) or
/// against speed; criteria judged on no record get a sentence instead.
fn chart(
    h: &mut String,
    input: &CampaignInput,
    i: usize,
    col: &CriterionColumn,
) -> Result<(), ReportError> {
    let mut points: Vec<Point> = Vec::new();
    let judged: Vec<&CampaignRecord> = input
        .records
        .iter()
        .filter(|r| r.cells.get(i).is_some_and(|c| c.value.is_some()))
        .collect();
    let by_speed = !judged.is_empty() && judged.iter().all(|r| r.speed_kmh.is_some());
    let id = format!("criterion-{}-{}", slug(&col.set), slug(&col.criterion));
    if judged.is_empty() {
        let _ = writeln!(
            h,
            "<p id=\"{id}\">{} {}: judged on no record.</p>",
            esc(&col.set),
            esc(&col.criterion)
        );
        return Ok(());
    }
    for (k, r) in input
        .records
        .iter()
        .filter(|r| r.error.is_none())
        .enumerate()
    {
        let c = &r.cells[i];
        let x = if by_speed {
            match r.speed_kmh {
                Some(v) if c.value.is_some() => v,
                _ => continue,
            }
        } else {
            (k + 1) as f64
        };
        points.push((x, c.value, c.limit, &r.name, c.utilisation));
    }
    points.sort_by(|a, b| a.0.total_cmp(&b.0));
    let x: Vec<f64> = points.iter().map(|p| p.0).collect();
    let values: Vec<Option<f64>> = points.iter().map(|p| p.1).collect();
    let limits: Vec<Option<f64>> = points.iter().map(|p| p.2).collect();
    let (lo, hi) = (x[0], x[x.len() - 1]);
    let pad = ((hi - lo) * 0.05).max(0.5);
    let unit = unit_suffix(&col.unit).replace("&#39;", "'");
    let same_limit = limits
        .iter()
        .flatten()
        .all(|l| Some(*l) == limits.iter().flatten().next().copied());
    let mut panel = Panel {
        y_label: format!("{}{}", col.criterion, unit),
        lines: vec![Line {
            label: "governing value".into(),
            x: None,
            y: Ys::OptF64(&values),
            colour: palette::YQ,
            width: 2,
        }],
        ..Panel::default()
    };
    match limits.iter().flatten().next() {
        Some(&l) if same_limit => panel.levels.push(Level {
            label: format!("limit {}", num(l)),
            value: l,
            colour: LIMIT_COLOUR,
        }),
        Some(_) => panel.lines.push(Line {
            label: "limit".into(),
            x: None,
            y: Ys::OptF64(&limits),
            colour: LIMIT_COLOUR,
            width: 1,
        }),
        None => {}
    }
    if let Some(w) = points
        .iter()
        .filter(|p| p.1.is_some())
        .max_by(|a, b| a.4.unwrap_or(f64::MIN).total_cmp(&b.4.unwrap_or(f64::MIN)))
    {
        panel.marks.push(Mark {
            label: format!("worst: {}", w.3),
            x: w.0,
            y: w.1.unwrap_or_default(),
            colour: WORST_COLOUR,
        });
    }
    let chart = TimeChart {
        title: format!("{} {}", col.set, col.criterion),
        x_label: if by_speed {
            "mean speed [km/h]".into()
        } else {
            "record (its row in the table above, worst first)".into()
        },
        x: &x,
        x_range: lo - pad..hi + pad,
        size: CHART_SIZE,
        panels: vec![panel],
    };
    let (svg, drawn) = chart_svg(&chart)?;
    let _ = writeln!(
        h,
        "<figure id=\"{id}\" data-chart=\"{id}\" data-points=\"{}\">{svg}<figcaption>{} {}: the governing value of each record{}.</figcaption></figure>",
        drawn.points,
        esc(&col.set),
        esc(&col.criterion),
        if by_speed {
            " against its mean speed"
        } else {
            ""
        }
    );
    Ok(())
}

/// Letters, digits and `-` only (an HTML id).
fn slug(s: &str) -> String {
    s.chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '-' })
        .collect()
}
