//! `docs/thesis-bands.md` documents, inside the project, where every band a shipped
//! scenario holds a thesis row to comes from. The page and the scenario files must say
//! the same band for the same row.

use std::path::{Path, PathBuf};

use deft_tasks::load::{load, ron_options};
use deft_tasks::spec::{BandSpec, ScenarioSpec};

const PAGE: &str = include_str!("../../docs/thesis-bands.md");

/// The reproduced-rows tables: (figure, scenario path, quantity, band) per row.
fn documented() -> Vec<(String, String, String, BandSpec)> {
    let reproduced = PAGE
        .split("## Not yet reproduced")
        .next()
        .expect("the page has a reproduced part");
    reproduced
        .lines()
        .filter(|l| l.starts_with("| ") && l.contains(".scenario.ron"))
        .map(|line| {
            let cells: Vec<&str> = line
                .split(" | ")
                .map(|c| c.trim_matches(['|', ' ']))
                .collect();
            let band: BandSpec = ron_options()
                .from_str(cells[4].trim_matches('`'))
                .unwrap_or_else(|e| panic!("band of {line}: {e}"));
            (cells[0].into(), cells[1].into(), cells[2].into(), band)
        })
        .collect()
}

fn scenarios(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap().flatten() {
        let path = entry.path();
        if path.is_dir() {
            scenarios(&path, out);
        } else if path.to_string_lossy().ends_with(".scenario.ron") {
            out.push(path);
        }
    }
}

#[test]
fn every_thesis_row_of_the_library_is_documented_with_its_band() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let page = documented();
    let mut files = Vec::new();
    scenarios(&root.join("tasks/library"), &mut files);
    let mut rows = 0;
    for file in files {
        let spec = load::<ScenarioSpec>(&file)
            .unwrap_or_else(|d| panic!("{d}"))
            .spec;
        let relative = file
            .strip_prefix(&root)
            .unwrap()
            .to_string_lossy()
            .into_owned();
        for row in &spec.reproduces {
            rows += 1;
            let documented = page.iter().find(|(figure, scenario, quantity, _)| {
                *figure == row.figure && *scenario == relative && *quantity == row.quantity
            });
            let Some((.., band)) = documented else {
                panic!(
                    "{relative}: `{} {}` has no row in docs/thesis-bands.md",
                    row.figure, row.quantity
                );
            };
            assert_eq!(
                *band, row.band,
                "{relative}: {} {}",
                row.figure, row.quantity
            );
        }
    }
    assert_eq!(
        rows,
        page.len(),
        "every documented row is a row of the library"
    );
}
