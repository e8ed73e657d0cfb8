//! Bit-identical replay: one scenario and seed give byte-identical traces run after run,
//! the same results whatever the number of workers `deft test` and `deft reproduce` run
//! scenarios on (`DEFT_WORKERS`), and the same summary with or without `--trace`.

use std::path::{Path, PathBuf};
use std::process::Command;

/// A handful of shipped scenarios, covering all three plants.
const SCENARIOS: &[(&str, &str)] = &[
    (
        "Integrator",
        "library/cross_plant/grasp_integrator.scenario.ron",
    ),
    (
        "PlanarHand",
        "library/cross_plant/grasp_planar_hand.scenario.ron",
    ),
    (
        "FingerRig",
        "library/sensing/contact_detection.scenario.ron",
    ),
];

/// Runs `deft` with `args` (and `workers`, if given, as `DEFT_WORKERS`); its stdout.
fn deft(args: &[&str], workers: Option<&str>) -> Vec<u8> {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_deft"));
    cmd.args(args).current_dir(env!("CARGO_MANIFEST_DIR"));
    match workers {
        Some(w) => cmd.env("DEFT_WORKERS", w),
        None => cmd.env_remove("DEFT_WORKERS"),
    };
    let out = cmd.output().expect("deft runs");
    assert!(
        out.status.code().is_some_and(|c| c <= 1),
        "deft {args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out.stdout
}

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("determinism-{name}"));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn the_same_scenario_and_seed_give_a_byte_identical_csv_trace_on_every_plant() {
    let dir = scratch("csv");
    for (plant, scenario) in SCENARIOS {
        let traces: Vec<Vec<u8>> = (0..2)
            .map(|run| {
                let trace = dir.join(format!("{plant}-{run}.csv"));
                deft(
                    &[
                        "run",
                        scenario,
                        "--seed",
                        "7",
                        "--trace",
                        trace.to_str().unwrap(),
                    ],
                    None,
                );
                std::fs::read(&trace).unwrap()
            })
            .collect();
        assert!(traces[0].len() > 1000, "{plant}: a trace of every tick");
        assert!(traces[0] == traces[1], "{plant}: the two traces differ");
        // The check can fail: another seed gives another trace.
        let other = dir.join(format!("{plant}-other.csv"));
        deft(
            &[
                "run",
                scenario,
                "--seed",
                "8",
                "--trace",
                other.to_str().unwrap(),
            ],
            None,
        );
        assert!(
            std::fs::read(&other).unwrap() != traces[0],
            "{plant}: the seed is used"
        );
    }
}

/// The JSON summary with its wall-clock time taken out.
fn summary_without_wall_time(stdout: &[u8]) -> serde_json::Value {
    let mut v: serde_json::Value = serde_json::from_slice(stdout).expect("JSON summary");
    let wall = v.as_object_mut().and_then(|o| o.remove("wall_time_s"));
    assert!(wall.is_some(), "the summary has a wall time: {v}");
    v
}

#[test]
fn writing_a_trace_does_not_change_the_summary() {
    let dir = scratch("summary");
    for (plant, scenario) in SCENARIOS {
        let plain = summary_without_wall_time(&deft(&["run", scenario, "--json"], None));
        for ext in ["csv", "jsonl", "mcap"] {
            let trace = dir.join(format!("{plant}.{ext}"));
            let traced = deft(
                &[
                    "run",
                    scenario,
                    "--json",
                    "--trace",
                    trace.to_str().unwrap(),
                ],
                None,
            );
            assert_eq!(
                summary_without_wall_time(&traced),
                plain,
                "{plant} with a .{ext} trace"
            );
        }
    }
}

#[test]
fn deft_test_prints_the_same_whatever_the_worker_count() {
    let paths: Vec<&str> = SCENARIOS.iter().map(|(_, p)| *p).collect();
    let args: Vec<&str> = ["test"].into_iter().chain(paths).collect();
    let one = deft(&args, Some("1"));
    let two = deft(&args, Some("2"));
    assert!(String::from_utf8_lossy(&one).contains("passed"));
    assert!(
        one == two,
        "1 worker:\n{}\n2 workers:\n{}",
        String::from_utf8_lossy(&one),
        String::from_utf8_lossy(&two)
    );
}

#[test]
fn deft_reproduce_json_is_byte_identical_for_one_and_two_workers() {
    let one = deft(&["reproduce", "--json"], Some("1"));
    let two = deft(&["reproduce", "--json"], Some("2"));
    let rows: serde_json::Value = serde_json::from_slice(&one).expect("JSON rows");
    assert!(rows.as_array().is_some_and(|r| r.len() > 10), "{rows}");
    assert!(one == two, "the rows differ between 1 and 2 workers");
}
