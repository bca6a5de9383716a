//! `derail report DIR` on the results of `derail evaluate`: the page read
//! back from the files shows what the in-memory report of the same
//! evaluation shows (charts, verdicts, events), `--plots` writes every chart
//! as SVG and PNG, and a directory without results is refused clearly.

mod common;
use common::derail;

mod report_support;

use derail_io::synth::{SynthPosition, SynthSpec, generate, static_loads};
use derail_io::{ReadOptions, WriteOptions, read_record, write_record};
use report_support::{SETS, report_input};
use std::path::Path;

/// Chart ids and verdict rows (set, criterion, subject, pass) of a page.
fn contents(html: &str) -> (Vec<String>, Vec<String>) {
    let charts = html
        .split("data-chart=\"")
        .skip(1)
        .map(|s| s.split('"').next().unwrap().to_string())
        .collect();
    let rows = html
        .split("<tr class=\"")
        .skip(1)
        .map(|row| {
            let cells: Vec<String> = row
                .split("<td")
                .skip(1)
                .map(|c| {
                    let text = &c[c.find('>').unwrap() + 1..c.find("</td>").unwrap()];
                    // Drop the link around the subject.
                    text.split('>')
                        .filter_map(|p| p.split('<').next())
                        .collect::<String>()
                })
                .collect();
            format!("{} | {} | {} | {}", cells[0], cells[1], cells[2], cells[5])
        })
        .collect();
    (charts, rows)
}

fn evaluate_into(dir: &Path, series: &str) -> std::path::PathBuf {
    let spec = SynthSpec {
        position: SynthPosition::Distance,
        ..SynthSpec::default()
    };
    let (record, truth) = generate(&spec).unwrap();
    let file = dir.join("record.parquet");
    write_record(
        &file,
        &record,
        &WriteOptions {
            static_loads: static_loads(&truth),
            ..WriteOptions::default()
        },
    )
    .unwrap();
    let out = dir.join("results");
    let sets = SETS.join(",");
    let run = derail(&[
        "evaluate",
        file.to_str().unwrap(),
        "--criteria",
        &sets,
        "--out",
        out.to_str().unwrap(),
        "--series",
        series,
        "--report",
    ]);
    assert!(
        run.status.code() == Some(1),
        "the demo record fails some criteria (exit 1): {:?}\n{}",
        run.status,
        String::from_utf8_lossy(&run.stderr)
    );
    out
}

#[test]
fn the_report_of_a_results_directory_matches_the_evaluation_in_memory() {
    for series in ["parquet", "csv"] {
        let dir = tempfile::tempdir().unwrap();
        let out = evaluate_into(dir.path(), series);
        let plots = dir.path().join("plots");
        let from_evaluate =
            std::fs::read_to_string(out.join("report.html")).expect("evaluate --report");
        let page = out.join("from-files.html");
        let run = derail(&[
            "report",
            out.to_str().unwrap(),
            "--out",
            page.to_str().unwrap(),
            "--plots",
            plots.to_str().unwrap(),
        ]);
        assert!(
            run.status.success(),
            "{}",
            String::from_utf8_lossy(&run.stderr)
        );
        let from_files = std::fs::read_to_string(&page).unwrap();
        assert_eq!(
            contents(&from_files),
            contents(&from_evaluate),
            "derail report DIR vs evaluate --report ({series})"
        );

        let loaded =
            read_record(&dir.path().join("record.parquet"), &ReadOptions::default()).unwrap();
        // As `derail evaluate` does: the file's measured static loads for K.
        let config = derail_criteria::EvalConfig {
            series: true,
            measured_static_loads: loaded.static_loads(),
            ..Default::default()
        };
        let evaluations: Vec<_> = SETS
            .iter()
            .map(|s| {
                derail_criteria::evaluate(
                    &loaded.record,
                    &derail_criteria::CriteriaSet::builtin(s).unwrap(),
                    &config,
                )
                .unwrap()
            })
            .collect();
        let input =
            report_input::from_evaluation(&loaded.record, &evaluations, "record.parquet").unwrap();
        let in_memory = derail_report::report_html(&input).unwrap();

        let (charts, rows) = contents(&from_files);
        let (charts_mem, rows_mem) = contents(&in_memory);
        assert_eq!(charts, charts_mem, "charts ({series})");
        assert_eq!(rows, rows_mem, "verdict rows ({series})");
        assert_eq!(
            rows.len(),
            evaluations.iter().map(|e| e.verdicts.len()).sum::<usize>()
        );
        // The events and unloaded spans read back are those of the evaluation.
        for w in &input.wheels {
            let summary = format!("<section id=\"wheel-{}\">", w.id);
            let para = |html: &str| {
                html.split(&summary)
                    .nth(1)
                    .unwrap()
                    .split("</p>")
                    .next()
                    .unwrap()
                    .to_string()
            };
            assert_eq!(
                para(&from_files),
                para(&in_memory),
                "wheel {} summary ({series})",
                w.id
            );
        }
        let mut written: Vec<String> = std::fs::read_dir(&plots)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            // The result-directory manifest (.derail-result.json) is not a chart.
            .filter(|n| !n.starts_with('.'))
            .collect();
        written.sort();
        let mut expected: Vec<String> = charts
            .iter()
            .flat_map(|c| [format!("{c}.png"), format!("{c}.svg")])
            .collect();
        expected.sort();
        assert_eq!(written, expected, "--plots files ({series})");
    }
}

#[test]
fn a_directory_without_results_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let run = derail(&["report", dir.path().to_str().unwrap()]);
    let err = String::from_utf8_lossy(&run.stderr);
    assert_eq!(run.status.code(), Some(2), "{err}");
    assert!(err.contains("summary.json"), "{err}");
    std::fs::write(dir.path().join("summary.json"), "{\"wheels\": []}").unwrap();
    let run = derail(&["report", dir.path().to_str().unwrap()]);
    let err = String::from_utf8_lossy(&run.stderr);
    assert_eq!(run.status.code(), Some(2), "{err}");
    assert!(err.contains("series.parquet or series.csv"), "{err}");
}
