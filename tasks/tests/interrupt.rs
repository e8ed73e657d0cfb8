//! A long run stopped by SIGINT or SIGTERM: the trace file written so far is valid up to
//! the last tick (CSV, JSON Lines, MCAP), the summary says "interrupted", and `deft`
//! exits with 128 + the signal (130 for SIGINT, 143 for SIGTERM).

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// An hour on the finger rig's 3 kHz loop: far longer than the test waits.
const LONG_RUN: &str = "long_runs/finger_rig_hold.scenario.ron";

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("interrupt-{name}"));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// What an interrupted `deft run` gave.
struct Interrupted {
    code: Option<i32>,
    stdout: String,
    trace: Vec<u8>,
}

/// Starts `deft run LONG_RUN --trace trace [extra]`, waits until the trace file has
/// rows in it, sends `signal` (`INT`, `TERM`), and waits for `deft` to end.
fn run_and_signal(trace: &Path, signal: &str, extra: &[&str]) -> Interrupted {
    let _ = std::fs::remove_file(trace);
    let mut child = Command::new(env!("CARGO_BIN_EXE_deft"))
        .args(["run", LONG_RUN, "--trace", trace.to_str().unwrap()])
        .args(extra)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("deft starts");
    let started = Instant::now();
    // Rows reach the file in batches: once some are there, the run is under way (and the
    // signal handlers are installed: they are before the first row).
    while std::fs::metadata(trace).map_or(0, |m| m.len()) < 4096 {
        assert!(
            started.elapsed() < Duration::from_secs(60),
            "no rows written"
        );
        assert!(child.try_wait().unwrap().is_none(), "deft ended early");
        std::thread::sleep(Duration::from_millis(20));
    }
    let sent = Command::new("kill")
        .args([&format!("-{signal}"), &child.id().to_string()])
        .status()
        .expect("kill runs");
    assert!(sent.success());
    let out = child.wait_with_output().expect("deft ends");
    Interrupted {
        code: out.status.code(),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        trace: std::fs::read(trace).unwrap(),
    }
}

/// The tick count the summary gives ("… (… ms wall, N ticks)").
fn ticks_in_summary(stdout: &str) -> usize {
    let line = stdout.lines().find(|l| l.starts_with("outcome")).unwrap();
    let before = line.rsplit_once(" ticks").unwrap().0;
    before.rsplit(' ').next().unwrap().parse().unwrap()
}

#[test]
fn sigint_leaves_a_complete_csv_trace_an_interrupted_summary_and_exit_130() {
    let trace = scratch("csv").join("t.csv");
    let run = run_and_signal(&trace, "INT", &[]);
    assert_eq!(run.code, Some(130), "{}", run.stdout);
    assert!(
        run.stdout.contains("outcome    interrupted at"),
        "{}",
        run.stdout
    );
    let text = String::from_utf8(run.trace).unwrap();
    assert!(text.ends_with('\n'), "the last line is whole");
    let mut lines = text.lines();
    let header = lines.next().unwrap().split(',').count();
    let mut rows = 0;
    let mut last_t = -1.0;
    for line in lines {
        assert_eq!(line.split(',').count(), header, "row {rows}: {line}");
        let t: f64 = line.split(',').next().unwrap().parse().unwrap();
        assert!(t > last_t, "times increase");
        last_t = t;
        rows += 1;
    }
    assert!(rows > 100, "{rows} rows");
    assert_eq!(
        rows,
        ticks_in_summary(&run.stdout),
        "every tick run is in the file"
    );
}

#[test]
fn sigterm_leaves_a_readable_mcap_trace_and_exit_143() {
    let trace = scratch("mcap").join("t.mcap");
    let run = run_and_signal(&trace, "TERM", &["--json"]);
    assert_eq!(run.code, Some(143), "{}", run.stdout);
    let summary: serde_json::Value = serde_json::from_str(&run.stdout).unwrap();
    assert_eq!(summary["outcome"], "interrupted");
    let ticks = summary["ticks"].as_u64().unwrap();
    let file = mcap::read::Summary::read(&run.trace)
        .expect("a readable summary")
        .expect("the file has its summary and footer");
    let command = (file.channels.values())
        .find(|c| c.topic == "/deft/command")
        .expect("a command channel")
        .id;
    let commands = mcap::MessageStream::new(&run.trace)
        .unwrap()
        .map(|m| m.expect("every message reads"))
        .filter(|m| m.channel.id == command)
        .count() as u64;
    assert_eq!(commands, ticks, "one command message per tick run");
}

#[test]
fn sigint_leaves_a_json_lines_trace_whose_every_line_parses() {
    let trace = scratch("jsonl").join("t.jsonl");
    let run = run_and_signal(&trace, "INT", &[]);
    assert_eq!(run.code, Some(130), "{}", run.stdout);
    let text = String::from_utf8(run.trace).unwrap();
    let mut rows = 0;
    for line in text.lines() {
        let row: serde_json::Value = serde_json::from_str(line).expect("a whole JSON object");
        assert!(row["t_s"].is_number());
        rows += 1;
    }
    assert_eq!(rows, ticks_in_summary(&run.stdout));
}

/// A sweep stopped by SIGINT writes the trials that finished: a CSV of whole rows, none
/// of them an interrupted trial, a summary marked `"interrupted": true`, and exit 130.
#[test]
fn sigint_during_a_sweep_writes_the_finished_trials_and_exits_130() {
    let dir = scratch("sweep");
    let (csv, summary) = (dir.join("partial.csv"), dir.join("partial.json"));
    let _ = std::fs::remove_file(&csv);
    let child = Command::new(env!("CARGO_BIN_EXE_deft"))
        .args([
            "sweep",
            "library/sweeps/grasp_friction.sweep.ron",
            "--quiet",
        ])
        .args(["--csv", csv.to_str().unwrap()])
        .args(["--summary", summary.to_str().unwrap()])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .env("DEFT_WORKERS", "2")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("deft starts");
    // The 1,000 trials take tens of seconds; after two, some have finished.
    std::thread::sleep(Duration::from_secs(2));
    let sent = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .expect("kill runs");
    assert!(sent.success());
    let out = child.wait_with_output().expect("deft ends");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(130), "{stdout}");
    assert!(stdout.contains("interrupted by SIGINT after"), "{stdout}");
    // Every row whole (the parser checks each has every column).
    let table = deft_tasks::study::Table::parse_csv(&std::fs::read_to_string(&csv).unwrap())
        .expect("the partial CSV reads as a sweep's");
    let rows = &table.rows;
    assert!(!rows.is_empty() && rows.len() < 1000, "{} rows", rows.len());
    assert!(rows.iter().all(|r| r.outcome != "interrupted"));
    assert!(
        rows.windows(2).all(|w| w[0].trial < w[1].trial),
        "trials in order, each once"
    );
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&summary).unwrap()).unwrap();
    assert_eq!(json["interrupted"], serde_json::Value::Bool(true));
    assert_eq!(json["trials"].as_u64(), Some(rows.len() as u64));
}
