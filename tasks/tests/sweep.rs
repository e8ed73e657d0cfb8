//! `deft sweep`: 1,000 seeded trials of reach-and-grasp with the box's friction drawn
//! for each, whose CSV and summary are byte-identical on 1 and 2 workers and when four
//! shards, run as separate processes, are merged; and bad sweep files located.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

const SWEEP: &str = "library/sweeps/grasp_friction.sweep.ron";

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("sweep-{name}"));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Runs `deft` with `args` and `DEFT_WORKERS` = `workers`; its exit code and stdout.
fn deft(args: &[&str], workers: &str) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_deft"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .env("DEFT_WORKERS", workers)
        .output()
        .expect("deft runs");
    (
        out.status.code().expect("deft exits"),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// Runs the sweep (a shard of it, if given) into `dir/stem.csv` and
/// `dir/stem.summary.json`.
fn sweep_into(dir: &Path, stem: &str, workers: &str, shard: Option<&str>) -> (Vec<u8>, Vec<u8>) {
    let (csv, summary) = (
        dir.join(format!("{stem}.csv")),
        dir.join(format!("{stem}.json")),
    );
    let mut args = vec![
        "sweep",
        SWEEP,
        "--quiet",
        "--csv",
        csv.to_str().unwrap(),
        "--summary",
        summary.to_str().unwrap(),
    ];
    if let Some(shard) = shard {
        args.extend(["--shard", shard]);
    }
    let (code, stdout, stderr) = deft(&args, workers);
    assert_eq!(code, 0, "{stdout}\n{stderr}");
    (std::fs::read(csv).unwrap(), std::fs::read(summary).unwrap())
}

#[test]
fn a_thousand_trials_give_the_same_csv_and_summary_on_one_and_two_workers_and_in_four_shards() {
    let dir = scratch("thousand");
    let one = sweep_into(&dir, "one", "1", None);
    let two = sweep_into(&dir, "two", "2", None);
    let text = String::from_utf8(one.0.clone()).unwrap();
    assert_eq!(text.lines().count(), 1001, "a header and a row per trial");
    let header = text.lines().next().unwrap();
    assert!(header.starts_with("trial,seed,group,plant.object.friction,outcome,passed,"));
    assert!(header.contains("final_grasp_force_n"), "{header}");
    assert!(header.contains("thesis: Fig 4.7"), "{header}");
    // The friction is drawn per trial: the values differ and stay in their range.
    let frictions: Vec<f64> = (text.lines().skip(1))
        .map(|l| l.split(',').nth(3).unwrap().parse().unwrap())
        .collect();
    assert!(frictions.iter().all(|f| (0.3..=0.7).contains(f)));
    assert!(frictions.windows(2).all(|w| w[0] != w[1]));
    assert!(one == two, "1 and 2 workers differ");

    // Four shards, each its own process, merged.
    let mut shards = Vec::new();
    let children: Vec<_> = (1..=4)
        .map(|k| {
            let csv = dir.join(format!("shard{k}.csv"));
            shards.push(csv.clone());
            Command::new(env!("CARGO_BIN_EXE_deft"))
                .args(["sweep", SWEEP, "--quiet", "--shard", &format!("{k}/4")])
                .arg("--csv")
                .arg(&csv)
                .arg("--summary")
                .arg(dir.join(format!("shard{k}.json")))
                .current_dir(env!("CARGO_MANIFEST_DIR"))
                .env("DEFT_WORKERS", "1")
                .stdout(std::process::Stdio::null())
                .spawn()
                .expect("deft starts")
        })
        .collect();
    for mut child in children {
        assert!(child.wait().unwrap().success());
    }
    let (merged_csv, merged_summary) = (dir.join("merged.csv"), dir.join("merged.json"));
    let mut args = vec!["sweep", "merge"];
    // Given out of order: the merge sorts by trial.
    let shard_args: Vec<&str> = shards.iter().rev().map(|p| p.to_str().unwrap()).collect();
    args.extend(shard_args);
    args.extend([
        "--csv",
        merged_csv.to_str().unwrap(),
        "--summary",
        merged_summary.to_str().unwrap(),
    ]);
    let (code, stdout, stderr) = deft(&args, "1");
    assert_eq!(code, 0, "{stdout}\n{stderr}");
    assert!(
        std::fs::read(&merged_csv).unwrap() == one.0,
        "merged CSV differs"
    );
    assert!(
        std::fs::read(&merged_summary).unwrap() == one.1,
        "merged summary differs"
    );

    // Three shards of four are not the sweep.
    let (code, _, stderr) = deft(
        &[
            "sweep",
            "merge",
            shards[0].to_str().unwrap(),
            shards[1].to_str().unwrap(),
            shards[3].to_str().unwrap(),
            "--csv",
            dir.join("bad.csv").to_str().unwrap(),
            "--summary",
            dir.join("bad.json").to_str().unwrap(),
        ],
        "1",
    );
    assert_eq!(code, 2);
    assert!(stderr.contains("trial 2 is in no shard"), "{stderr}");
}

/// Runs `sweep` on two workers into `dir`; what it printed and its summary.
fn summary_of(sweep: &str, dir: &Path) -> (String, serde_json::Value) {
    let (csv, summary) = (dir.join("s.csv"), dir.join("s.json"));
    let args = [
        "sweep",
        sweep,
        "--quiet",
        "--csv",
        csv.to_str().unwrap(),
        "--summary",
    ];
    let (code, stdout, stderr) = deft(&[&args[..], &[summary.to_str().unwrap()]].concat(), "2");
    assert_eq!(code, 0, "{stdout}\n{stderr}");
    let json = serde_json::from_slice(&std::fs::read(&summary).unwrap()).unwrap();
    (stdout, json)
}

/// The statistic `stat` of a summary group's column `name`.
fn column(group: &serde_json::Value, name: &str, stat: &str) -> f64 {
    let columns = group["columns"].as_array().unwrap();
    let c = columns.iter().find(|c| c["column"] == name).unwrap();
    c[stat].as_f64().unwrap()
}

#[test]
fn the_summary_has_a_group_per_grid_point_with_rates_and_spreads() {
    let (stdout, json) = summary_of("library/sweeps/grasp_mass_grid.sweep.ron", &scratch("grid"));
    assert!(
        stdout.contains("group      plant.object.mass=0.2: 20 trials"),
        "{stdout}"
    );
    assert_eq!(json["trials"], 60);
    let groups = json["groups"].as_array().unwrap();
    assert_eq!(groups.len(), 3);
    let force = |g| column(g, "peak_object_force_n", "median");
    // Lifting a heavier box takes more force: the grid value reaches the physics.
    assert!(force(&groups[0]) < force(&groups[1]) && force(&groups[1]) < force(&groups[2]));
    for g in groups {
        assert_eq!(g["success_rate"], 1.0, "{g}");
    }
}

/// Writes a sweep file beside the library's scenario and runs `deft sweep` on it.
fn bad_sweep(name: &str, text: &str) -> (i32, String) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("library/sweeps")
        .join(format!("test-{name}.sweep.ron"));
    std::fs::write(&path, text).unwrap();
    let (code, _, stderr) = deft(&["sweep", path.to_str().unwrap(), "--quiet"], "1");
    std::fs::remove_file(&path).unwrap();
    (code, stderr)
}

#[test]
fn bad_sweep_files_are_located_errors_with_exit_2() {
    let cases = [
        (
            "unknown_field",
            "Sweep(name: \"x\", scenario: \"../reach_and_grasp.scenario.ron\", seeds: Seeds(), vari: [])",
            ":1:",
            "vari",
        ),
        (
            "path",
            "Sweep(\n  name: \"x\",\n  scenario: \"../reach_and_grasp.scenario.ron\",\n  seeds: Seeds(),\n  vary: [Grid(path: \"plant.object.stiffness\", values: [1.0])],\n)",
            ":5:",
            "does not write a value",
        ),
        (
            "not_a_number",
            "Sweep(\n  name: \"x\",\n  scenario: \"../reach_and_grasp.scenario.ron\",\n  seeds: Seeds(),\n  vary: [Uniform(path: \"plant.object\", low: 0.0, high: 1.0)],\n)",
            ":5:",
            "not a number",
        ),
        (
            "seeds",
            "Sweep(\n  name: \"x\",\n  scenario: \"../reach_and_grasp.scenario.ron\",\n  seeds: Seeds(first: 5, last: 1),\n)",
            ":4:",
            "at least `first`",
        ),
        (
            "scenario",
            "Sweep(\n  name: \"x\",\n  scenario: \"../nothing.scenario.ron\",\n  seeds: Seeds(),\n)",
            ":3:",
            "not found",
        ),
        (
            "range",
            "Sweep(\n  name: \"x\",\n  scenario: \"../reach_and_grasp.scenario.ron\",\n  seeds: Seeds(),\n  vary: [Grid(path: \"plant.object.mass\", values: [-1.0])],\n)",
            "reach_and_grasp.scenario.ron:",
            "mass",
        ),
    ];
    for (name, text, at, says) in cases {
        let (code, stderr) = bad_sweep(name, text);
        assert_eq!(code, 2, "{name}: {stderr}");
        assert!(stderr.contains(at), "{name}: not at {at}:\n{stderr}");
        assert!(stderr.contains(says), "{name}: no `{says}`:\n{stderr}");
        assert!(!stderr.contains("panicked"), "{name}: {stderr}");
    }
    let (code, _, stderr) = deft(&["sweep", SWEEP, "--shard", "5/4"], "1");
    assert_eq!(code, 2);
    assert!(stderr.contains("not a shard"), "{stderr}");
}

/// A sweep varies a scenario's fault settings like any number it writes: the grasp's
/// final force spreads ever wider as the noise on the force sensor it servoes grows.
#[test]
fn a_sweep_varies_a_fault_setting_by_its_path() {
    let dir = scratch("fault");
    let library = Path::new(env!("CARGO_MANIFEST_DIR")).join("library");
    std::fs::copy(
        library.join("reach_and_grasp.task.ron"),
        dir.join("reach_and_grasp.task.ron"),
    )
    .unwrap();
    let scenario = std::fs::read_to_string(library.join("reach_and_grasp.scenario.ron"))
        .unwrap()
        .replacen(
            "    seed: 1,\n",
            "    seed: 1,\n    faults: [Noise(sensor: FingerForce, sd: 0.05)],\n",
            1,
        );
    std::fs::write(dir.join("s.scenario.ron"), scenario).unwrap();
    let sweep = dir.join("noise.sweep.ron");
    std::fs::write(
        &sweep,
        r#"Sweep(
    name: "noise",
    scenario: "s.scenario.ron",
    seeds: Seeds(first: 1, last: 6),
    vary: [Grid(path: "faults[0].sd", values: [0.01, 0.3])],
)"#,
    )
    .unwrap();
    let (_, json) = summary_of(sweep.to_str().unwrap(), &dir);
    let spread = |g| column(g, "final_grasp_force_n", "sd");
    let groups = json["groups"].as_array().unwrap();
    assert_eq!(groups.len(), 2);
    // 0.01 N of noise leaves the 2.2 N grasp within a few mN; 0.3 N spreads it by tens.
    assert!(spread(&groups[0]) < 0.01, "{}", spread(&groups[0]));
    assert!(spread(&groups[1]) > 0.03, "{}", spread(&groups[1]));
}
