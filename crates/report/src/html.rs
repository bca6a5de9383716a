//! The self-contained HTML page: inline CSS, inline SVG charts, a few lines
//! of inline JavaScript that only check the charts (the page reads the same
//! without it). No external resource of any kind.

use crate::format::{esc, ms, num, secs};
use crate::input::{ReportInput, SetDescription, WheelData};
use crate::tables::{settings_table, skipped_table, verdict_table};
use crate::views::ChartInfo;
use std::fmt::Write as _;

/// One rendered chart: where it belongs, its SVG, how many points it drew.
pub(crate) struct RenderedChart {
    pub info: ChartInfo,
    pub svg: String,
    pub points: usize,
}

pub(crate) const CSS: &str = "\
body{font-family:'DejaVu Sans',Arial,sans-serif;margin:0;color:#222;background:#fafafa}\
main{max-width:1140px;margin:0 auto;padding:12px 18px 40px;background:#fff}\
h1{font-size:1.5em;margin:.4em 0}h2{font-size:1.2em;border-bottom:1px solid #ccc;margin-top:1.6em}\
.verdict{display:inline-block;padding:.15em .6em;border-radius:4px;font-weight:bold;color:#fff}\
.verdict.pass{background:#2e7d32}.verdict.fail{background:#c62828}\
table{border-collapse:collapse;font-size:.88em;margin:.5em 0}\
th,td{border:1px solid #ccc;padding:3px 7px;text-align:left;vertical-align:top}\
th{background:#eee}td.num{text-align:right;font-variant-numeric:tabular-nums}\
tr.pass td.res{background:#dcefdc;color:#1b5e20;font-weight:bold}\
tr.fail td{background:#fdecec}tr.fail td.res{background:#f6c5c5;color:#b71c1c;font-weight:bold}\
nav{font-size:.9em;line-height:1.7}nav a{margin-right:.8em}\
figure{margin:10px 0;display:block}figure.half{display:inline-block;width:49.5%;vertical-align:top;margin:6px 0}\
figure svg{width:100%;height:auto;display:block;border:1px solid #e3e3e3}\
figcaption{font-size:.85em;color:#555;margin-top:2px}\
.facts{font-size:.9em;color:#444}.key span{display:inline-block;width:14px;height:10px;margin:0 4px 0 12px}\
";

/// Chart checks for automated viewing (the browser test reads the results
/// from the DOM): each chart's data points, counted back from its SVG (the
/// polylines not in the axis colour `#3C3C3C`, [`crate::chart::AXIS`]), must
/// equal what the report drew, and the SVG must have an area on the page.
pub(crate) const SCRIPT: &str = "\
(function(){var f=document.querySelectorAll('figure[data-chart]'),bad=0;\
f.forEach(function(c){var n=0;c.querySelectorAll('polyline').forEach(function(p){\
if(p.getAttribute('stroke')!=='#3C3C3C'){n+=p.points.numberOfItems;}});\
var s=c.querySelector('svg'),r=s?s.getBoundingClientRect():null;\
var ok=!!r&&n>0&&n==+c.dataset.points&&r.width>0&&r.height>0;\
c.dataset.drawn=n;c.dataset.status=ok?'ok':'blank';if(!ok){bad++;}\
if(r){c.dataset.rect=[r.left+window.scrollX,r.top+window.scrollY,r.width,r.height].map(Math.round).join(',');}});\
var b=document.body;b.dataset.charts=f.length;b.dataset.blank=bad;\
b.dataset.height=document.documentElement.scrollHeight;})();";

/// The whole page.
pub(crate) fn page(input: &ReportInput, charts: &[RenderedChart]) -> String {
    let mut h =
        String::with_capacity(charts.iter().map(|c| c.svg.len()).sum::<usize>() + 64 * 1024);
    // PASS or FAIL over the judged verdicts; the criteria not judged are
    // counted beside it, never in it.
    let verdict = if input.verdicts.is_empty() {
        ("fail", "NOT JUDGED".to_string())
    } else if input.passes() {
        ("pass", "PASS".to_string())
    } else {
        ("fail", "FAIL".to_string())
    };
    let verdict = match input.skipped.len() {
        0 => verdict,
        n => (verdict.0, format!("{} ({n} not judged)", verdict.1)),
    };
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\
         <meta name=\"viewport\" content=\"width=device-width,initial-scale=1\">\
         <title>derail report: {title}</title><style>{CSS}</style></head>\n<body><main>\n\
         <h1>{title} <span class=\"verdict {}\">{}</span></h1>\n",
        verdict.0,
        verdict.1,
        title = esc(&input.title)
    );
    facts(&mut h, input);
    navigation(&mut h, input);
    h.push_str("<section id=\"verdicts\"><h2>Verdicts</h2>\n");
    h.push_str(&verdict_table(&input.verdicts));
    if !input.skipped.is_empty() {
        let _ = writeln!(
            h,
            "<p>Not judged ({}: neither PASS nor FAIL; the result above is over the judged verdicts only):</p>",
            input.skipped.len()
        );
        h.push_str(&skipped_table(&input.skipped));
    }
    h.push_str("</section>\n<section id=\"config\"><h2>Configuration used</h2>\n");
    for set in &input.sets {
        set_description(&mut h, set);
    }
    h.push_str("</section>\n");
    key(&mut h);
    for w in &input.wheels {
        let _ = writeln!(
            h,
            "<section id=\"wheel-{id}\"><h2>Wheel {id}</h2>",
            id = esc(&w.id)
        );
        wheel_summary(&mut h, w);
        figures(&mut h, charts, &format!("wheel {}", w.id));
        h.push_str("</section>\n");
    }
    for a in &input.axles {
        let _ = writeln!(h, "<section id=\"axle-{0}\"><h2>Axle {0}</h2>", a.axle);
        if let Some(p) = a.peak {
            let _ = writeln!(
                h,
                "<p class=\"facts\">Highest axle sum {} at {} s.</p>",
                num(p.value),
                secs(p.t)
            );
        }
        figures(&mut h, charts, &format!("axle {}", a.axle));
        h.push_str("</section>\n");
    }
    let _ = write!(
        h,
        "<p class=\"facts\">Written by {}. Charts drawn from min/max-per-pixel decimated data: \
         every peak of the record is in them.</p>\n</main><script>{SCRIPT}</script></body></html>\n",
        esc(&input.source.generator)
    );
    h
}

fn facts(h: &mut String, input: &ReportInput) {
    let s = &input.source;
    let _ = write!(
        h,
        "<p class=\"facts\">Record <b>{}</b>: {} samples, {} s",
        esc(&s.file),
        s.samples,
        num(s.duration_s)
    );
    if let Some(sha) = &s.sha256 {
        let _ = write!(h, "; SHA-256 <code>{}</code>", esc(sha));
    }
    let failed = input.verdicts.iter().filter(|v| !v.pass).count();
    let _ = writeln!(
        h,
        ". {} verdicts, {} failed.</p>",
        input.verdicts.len(),
        failed
    );
}

fn navigation(h: &mut String, input: &ReportInput) {
    h.push_str("<nav><a href=\"#verdicts\">Verdicts</a><a href=\"#config\">Configuration</a>");
    for w in &input.wheels {
        let _ = write!(h, "<a href=\"#wheel-{0}\">Wheel {0}</a>", esc(&w.id));
    }
    for a in &input.axles {
        let _ = write!(h, "<a href=\"#axle-{0}\">Axle {0}</a>", a.axle);
    }
    h.push_str("</nav>\n");
}

fn set_description(h: &mut String, set: &SetDescription) {
    let _ = write!(h, "<h3>{}", esc(&set.name));
    if let Some(t) = &set.title {
        let _ = write!(h, ": {}", esc(t));
    }
    h.push_str("</h3>\n<p class=\"facts\">");
    let source: Vec<String> = [&set.standard, &set.edition, &set.clause]
        .iter()
        .zip(["", "edition ", "clause "])
        .filter_map(|(v, prefix)| v.as_ref().map(|v| format!("{prefix}{}", esc(v))))
        .collect();
    if !source.is_empty() {
        let _ = write!(h, "{}. ", source.join(", "));
    }
    let _ = writeln!(
        h,
        "Confidence <b>{}</b>: {}.</p>",
        esc(&set.confidence),
        esc(&set.confidence_meaning)
    );
    h.push_str(&settings_table(&set.settings));
}

/// What the colours and marks of the charts mean.
fn key(h: &mut String) {
    h.push_str(
        "<p class=\"facts key\">In the charts:\
         <span style=\"background:#f3c3c3\"></span>exceedance run (Y/Q above the limit or the wheel unloaded)\
         <span style=\"background:#d6cbed\"></span>wheel unloaded\
         <span style=\"background:#d62728;height:3px\"></span>limit\
         <span style=\"background:#e67800;height:3px\"></span>sliding mean\
         <span style=\"background:#960000;width:8px\"></span>governing peak (triangle). \
         Events shorter than a pixel are widened to 2 px.</p>\n",
    );
}

fn wheel_summary(h: &mut String, w: &WheelData) {
    let mut parts = Vec::new();
    if let Some(p) = w.peak {
        parts.push(format!("highest Y/Q {} at {} s", num(p.value), secs(p.t)));
    }
    if let (Some(run), Some(limit)) = (w.t0_run.map(|i| &w.runs[i]), w.limits.first()) {
        parts.push(format!(
            "t0 = {} (the longest run above {}){}",
            ms(run.span.end_t - run.span.start_t),
            num(*limit),
            if run.censored {
                ", censored by the record's start or end"
            } else {
                ""
            }
        ));
    }
    parts.push(count(w.runs.len(), "exceedance run"));
    let unloaded: f64 = w.unloaded.iter().map(|i| i.end_t - i.start_t).sum();
    parts.push(format!(
        "unloaded {} in {}",
        ms(unloaded),
        count(w.unloaded.len(), "span")
    ));
    let _ = writeln!(h, "<p class=\"facts\">{}.</p>", esc(&parts.join("; ")));
}

/// "1 span", "3 spans".
fn count(n: usize, noun: &str) -> String {
    if n == 1 {
        format!("1 {noun}")
    } else {
        format!("{n} {noun}s")
    }
}

fn figures(h: &mut String, charts: &[RenderedChart], group: &str) {
    for c in charts.iter().filter(|c| c.info.group == group) {
        let _ = writeln!(
            h,
            "<figure class=\"chart{}\" id=\"{id}\" data-chart=\"{id}\" data-points=\"{}\">{}<figcaption>{}</figcaption></figure>",
            if c.info.half { " half" } else { "" },
            c.points,
            inline_svg(&c.svg, &c.info.caption),
            esc(&c.info.caption),
            id = esc(&c.info.id),
        );
    }
}

/// The SVG document as an element of the page: the opening tag rewritten
/// without the XML namespace declaration (HTML puts `<svg>` in the SVG
/// namespace itself) and with an accessible name.
fn inline_svg(svg: &str, caption: &str) -> String {
    let body = svg.find('>').map_or(svg, |i| &svg[i + 1..]);
    let open = &svg[..svg.len() - body.len()];
    let attr = |name: &str| {
        let key = format!("{name}=\"");
        open.find(&key).and_then(|i| {
            let rest = &open[i + key.len()..];
            rest.find('"').map(|j| rest[..j].to_string())
        })
    };
    let (w, h) = (
        attr("width").unwrap_or_default(),
        attr("height").unwrap_or_default(),
    );
    format!(
        "<svg width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" role=\"img\" aria-label=\"{}\">{body}",
        esc(caption)
    )
}
