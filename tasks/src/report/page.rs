//! The report's HTML page: a summary of every thesis row, then one section per
//! scenario, in one file with its CSS and its one script inline.

use std::fmt::Write;

use super::chart::SIZE;
use super::{ScenarioRun, escape, figure, motion, tactile, timeline};
use crate::evaluate::ThesisRow;
use crate::format::number;

/// The whole page for `runs`, with the rows of comparison and analysis files
/// (`analysis`) in the summary.
pub fn html(runs: &[ScenarioRun], analysis: &[ThesisRow]) -> String {
    let mut body = String::new();
    summary(&mut body, runs, analysis);
    for (s, run) in runs.iter().enumerate() {
        scenario_section(&mut body, s, run);
    }
    let _ = write!(
        body,
        r#"<footer><p id="render-status">thesis figures not checked (the page's script did not run)</p></footer>"#
    );
    format!(
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>deft report</title>
<style>{STYLE}</style></head>
<body><header><h1>deft report</h1><p>{}</p></header>
{body}
<script>{SCRIPT}</script>
</body></html>
"#,
        escape(&headline(runs, analysis))
    )
}

fn headline(runs: &[ScenarioRun], analysis: &[ThesisRow]) -> String {
    let rows: Vec<&ThesisRow> = (runs.iter())
        .flat_map(|r| r.report.thesis_rows.iter())
        .chain(analysis)
        .collect();
    let count = |what: &str| rows.iter().filter(|r| r.result() == what).count();
    format!(
        "{} scenarios, {} thesis rows: {} pass, {} open, {} FAIL. deft {}.",
        runs.len(),
        rows.len(),
        count("pass"),
        count("open"),
        count("FAIL"),
        env!("CARGO_PKG_VERSION")
    )
}

fn row_id(scenario: usize, row: usize) -> String {
    format!("row-{scenario}-{row}")
}

fn result_cell(row: &ThesisRow) -> String {
    let result = row.result();
    format!(
        r#"<td class="result {}">{result}</td>"#,
        result.to_lowercase()
    )
}

fn summary(body: &mut String, runs: &[ScenarioRun], analysis: &[ThesisRow]) {
    body.push_str(
        r#"<section id="summary"><h2>Thesis rows</h2><table><thead><tr><th>figure</th><th>scenario</th><th>plant</th><th>quantity</th><th>thesis</th><th>deft</th><th>band</th><th>result</th></tr></thead><tbody>"#,
    );
    let mut line = |row: &ThesisRow, link: Option<String>| {
        let figure = match link {
            Some(id) => format!(r##"<a href="#{id}">{}</a>"##, escape(&row.figure)),
            None => escape(&row.figure),
        };
        let _ = write!(
            body,
            "<tr><td>{figure}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>{}</tr>",
            escape(&row.scenario),
            escape(&row.plant),
            escape(&row.quantity),
            escape(&row.thesis),
            number(row.measured),
            escape(&row.band),
            result_cell(row)
        );
    };
    for (s, run) in runs.iter().enumerate() {
        for (r, row) in run.report.thesis_rows.iter().enumerate() {
            line(row, Some(row_id(s, r)));
        }
    }
    for row in analysis {
        line(row, None);
    }
    body.push_str("</tbody></table>");
    if !analysis.is_empty() {
        body.push_str(
            r#"<p class="note">Rows without a link have no figure: statistics over several runs of comparison files (<code>*.comparison.ron</code>), and formulas of analysis files (<code>*.analysis.ron</code>), evaluated without a run.</p>"#,
        );
    }
    body.push_str("</section>");
}

fn scenario_section(body: &mut String, s: usize, run: &ScenarioRun) {
    let report = &run.report;
    let _ = write!(
        body,
        r#"<section class="scenario" id="scenario-{s}"><h2>{}</h2><p class="meta">{} · plant {} · seed {} · {} at {:.3} s simulated · {:.2} s wall</p>"#,
        escape(&report.scenario),
        escape(&run.path.display().to_string()),
        escape(report.plant),
        report.seed,
        escape(&report.outcome.to_string()),
        report.metrics.end_time_s,
        report.wall_time_s
    );
    let _ = write!(
        body,
        "<h3>Phases and events</h3>{}",
        timeline::svg(&report.trace)
    );
    // Every diagram names its arrowhead `arrow`; ids must be unique in one page.
    let diagram = (run.diagram.svg())
        .replace("id=\"arrow\"", &format!("id=\"arrow-{s}\""))
        .replace("url(#arrow)", &format!("url(#arrow-{s})"));
    let _ = write!(body, r#"<h3>Task</h3><div class="diagram">{diagram}</div>"#);
    if !report.thesis_rows.is_empty() {
        body.push_str("<h3>Thesis figures</h3>");
    }
    for (r, row) in report.thesis_rows.iter().enumerate() {
        thesis_figure(body, &row_id(s, r), row, run, r);
    }
    let snapshots = tactile::snapshots(&report.trace);
    if !snapshots.is_empty() {
        body.push_str(r#"<h3>Tactile frames</h3><div class="heatmaps">"#);
        for snap in &snapshots {
            let _ = write!(
                body,
                r#"<figure class="heatmap">{}<figcaption>finger {}, {} at {:.3} s, true force {:.2} N</figcaption></figure>"#,
                tactile::heat_map_svg(snap),
                snap.finger,
                snap.what,
                snap.time_s,
                snap.true_force_n
            );
        }
        body.push_str("</div>");
    }
    let motion = motion::charts(&report.trace);
    if !motion.is_empty() {
        body.push_str("<h3>Command and measured motion</h3>");
        for chart in &motion {
            match chart.svg() {
                Ok(svg) => body.push_str(&format!(r#"<div class="plot">{svg}</div>"#)),
                Err(e) => {
                    let _ = write!(body, r#"<p class="no-plot">{}</p>"#, escape(&e));
                }
            }
        }
    }
    body.push_str("</section>");
}

fn thesis_figure(body: &mut String, id: &str, row: &ThesisRow, run: &ScenarioRun, r: usize) {
    let plotted = match super::plot_for(&run.spec, r) {
        Some(plot) => figure::chart(plot, &run.report.trace).svg(),
        None => Err(format!(
            "the scenario declares no plot of {}: add `plots: [Plot(figure: \"{}\", ...)]`",
            row.figure, row.figure
        )),
    };
    let plot = match plotted {
        Ok(svg) => format!(r#"<div class="plot">{svg}</div>"#),
        Err(why) => format!(
            r#"<div class="plot no-plot" style="width:{}px">no figure: {}</div>"#,
            SIZE.0,
            escape(&why)
        ),
    };
    let open = row.open.as_deref().map_or(String::new(), |why| {
        format!(r#"<p class="open-why">open: {}</p>"#, escape(why))
    });
    let _ = write!(
        body,
        r#"<figure class="thesis-row" id="{id}">{plot}<figcaption><table><tr><th>figure</th><td>{}</td></tr><tr><th>quantity</th><td>{}</td></tr><tr><th>thesis</th><td>{}</td></tr><tr><th>deft</th><td>{}</td></tr><tr><th>band</th><td>{}</td></tr><tr><th>result</th>{}</tr></table>{open}</figcaption></figure>"#,
        escape(&row.figure),
        escape(&row.quantity),
        escape(&row.thesis),
        number(row.measured),
        escape(&row.band),
        result_cell(row)
    );
}

const STYLE: &str = "
body { font-family: sans-serif; margin: 1.5em auto; max-width: 1250px; color: #222; }
h1 { margin-bottom: 0.2em; }
h2 { border-bottom: 1px solid #ccc; padding-bottom: 0.2em; margin-top: 2em; }
h3 { margin: 1.2em 0 0.4em; font-size: 1.05em; }
table { border-collapse: collapse; font-size: 0.85em; }
th, td { border: 1px solid #ddd; padding: 0.2em 0.45em; text-align: left; vertical-align: top; }
thead th { background: #f3f3f3; }
td.result { font-weight: bold; }
td.pass { color: #1a7f37; } td.fail { color: #c0392b; } td.open { color: #9a6700; }
.meta, .note { color: #555; font-size: 0.9em; }
figure.thesis-row { display: flex; gap: 1em; align-items: flex-start; margin: 0 0 1.2em; }
figure.thesis-row figcaption { max-width: 460px; }
.open-why { font-size: 0.8em; color: #9a6700; }
.no-plot { color: #c0392b; border: 1px dashed #c0392b; padding: 1em; }
.diagram { overflow-x: auto; border: 1px solid #eee; }
.heatmaps { display: flex; flex-wrap: wrap; gap: 1.2em; }
figure.heatmap { margin: 0; font-size: 0.8em; }
footer { margin-top: 3em; color: #555; font-size: 0.85em; }
";

/// Checks, in the browser, that every thesis figure drew data with a size, and says so
/// at the foot of the page (`data-rendered` / `data-expected` for tests).
const SCRIPT: &str = "
(function () {
  var figures = document.querySelectorAll('figure.thesis-row');
  var rendered = 0, missing = [];
  figures.forEach(function (f) {
    var svg = f.querySelector('.plot svg');
    var marks = svg ? svg.querySelectorAll('polyline, circle').length : 0;
    var box = svg ? svg.getBoundingClientRect() : null;
    if (svg && marks > 0 && box.width > 0 && box.height > 0) { rendered++; } else { missing.push(f.id); }
  });
  var status = document.getElementById('render-status');
  status.dataset.rendered = rendered;
  status.dataset.expected = figures.length;
  status.textContent = rendered + ' of ' + figures.length + ' thesis figures rendered' +
    (missing.length ? ' (missing: ' + missing.join(', ') + ')' : '');
})();
";
