//! `deft run SCENARIO --trace run.mcap`: the MCAP file read back with the mcap crate
//! against the CSV trace of a second run with the same seed (runs are deterministic).

mod common;

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

use serde_json::Value;

use common::*;

/// A CSV trace: its header and rows of fields.
struct Csv {
    header: Vec<String>,
    rows: Vec<Vec<String>>,
}

impl Csv {
    fn parse(text: &str) -> Csv {
        let mut lines = text.lines().map(split_csv_line);
        let header = lines.next().expect("a header row");
        Csv {
            header,
            rows: lines.collect(),
        }
    }

    /// Every row's field of `column`.
    fn column(&self, column: &str) -> Vec<&str> {
        let i = (self.header.iter())
            .position(|h| h == column)
            .unwrap_or_else(|| panic!("column {column} in the CSV header"));
        self.rows.iter().map(|r| r[i].as_str()).collect()
    }

    /// Whether some row has a value in one of `columns`.
    fn carries(&self, columns: &[&str]) -> bool {
        columns
            .iter()
            .any(|c| self.column(c).iter().any(|f| !f.is_empty()))
    }

    /// Rows with a value in `column`.
    fn non_empty(&self, column: &str) -> usize {
        self.column(column).iter().filter(|f| !f.is_empty()).count()
    }
}

/// One CSV line's fields (a field holding a comma or quote is quoted, quotes doubled).
fn split_csv_line(line: &str) -> Vec<String> {
    let mut fields = vec![String::new()];
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                chars.next();
                fields.last_mut().unwrap().push('"');
            }
            ('"', _) => quoted = !quoted,
            (',', false) => fields.push(String::new()),
            (c, _) => fields.last_mut().unwrap().push(c),
        }
    }
    fields
}

/// One message read back.
struct Message {
    topic: String,
    sequence: u32,
    log_time: u64,
    publish_time: u64,
    value: Value,
}

/// `scenario` run twice, writing `name.mcap` and `name.csv`.
fn run_both(scenario: &str, name: &str) -> (Vec<u8>, Csv) {
    let dir = scratch(name);
    let mut traces = Vec::new();
    for ext in ["mcap", "csv"] {
        let trace = dir.join(format!("{name}.{ext}"));
        let out = deft(&["run", scenario, "--trace", trace.to_str().unwrap()]);
        assert!(out.code < 2, "{scenario} runs; stderr:\n{}", out.stderr);
        traces.push(std::fs::read(&trace).expect("the trace was written"));
    }
    let csv = Csv::parse(std::str::from_utf8(&traces[1]).unwrap());
    (traces.swap_remove(0), csv)
}

/// Whether `value` conforms to the parts of JSON Schema the trace's schemas use: type,
/// properties, required, additionalProperties, items, minItems/maxItems, minimum/maximum.
fn conforms(value: &Value, schema: &Value) -> Result<(), String> {
    let types: Vec<&str> = match &schema["type"] {
        Value::String(t) => vec![t.as_str()],
        Value::Array(ts) => ts.iter().filter_map(Value::as_str).collect(),
        _ => return Err(format!("schema without a type: {schema}")),
    };
    let kind = match value {
        Value::Null => "null",
        Value::Bool(_) => "boolean",
        Value::Number(n) if n.is_u64() || n.is_i64() => "integer",
        Value::Number(_) => "number",
        Value::String(_) => "string",
        Value::Array(_) => "array",
        Value::Object(_) => "object",
    };
    let type_ok = types.contains(&kind) || (kind == "integer" && types.contains(&"number"));
    if !type_ok {
        return Err(format!("{value} is not of type {types:?}"));
    }
    let x = value.as_f64();
    if let (Some(x), Some(min)) = (x, schema["minimum"].as_f64())
        && x < min
    {
        return Err(format!("{x} below {min}"));
    }
    if let (Some(x), Some(max)) = (x, schema["maximum"].as_f64())
        && x > max
    {
        return Err(format!("{x} above {max}"));
    }
    match value {
        Value::Object(fields) => {
            let properties = schema["properties"].as_object();
            for key in schema["required"].as_array().into_iter().flatten() {
                if !fields.contains_key(key.as_str().unwrap()) {
                    return Err(format!("{value} lacks {key}"));
                }
            }
            for (key, field) in fields {
                match properties.and_then(|p| p.get(key)) {
                    Some(s) => conforms(field, s).map_err(|e| format!("{key}: {e}"))?,
                    None if schema["additionalProperties"] == Value::Bool(false) => {
                        return Err(format!("{key} is not in the schema"));
                    }
                    None => {}
                }
            }
        }
        Value::Array(items) => {
            let len = items.len() as u64;
            if schema["minItems"].as_u64().is_some_and(|n| len < n)
                || schema["maxItems"].as_u64().is_some_and(|n| len > n)
            {
                return Err(format!("{len} items outside the schema's bounds"));
            }
            for (i, item) in items.iter().enumerate() {
                conforms(item, &schema["items"]).map_err(|e| format!("[{i}]: {e}"))?;
            }
        }
        _ => {}
    }
    Ok(())
}

/// Nanoseconds of a trace's `t_s` field (the CSV prints the exact quotient of ns by 10⁹).
fn ns(t_s: &str) -> u64 {
    (t_s.parse::<f64>().unwrap() * 1e9).round() as u64
}

/// A message's `timestamp` field, ns (every transform's, for `/tf`, which must agree).
fn stamp_ns(value: &Value) -> u64 {
    let ns = |t: &Value| t["sec"].as_u64().unwrap() * 1_000_000_000 + t["nsec"].as_u64().unwrap();
    match value["transforms"].as_array() {
        Some(transforms) => {
            let stamps: BTreeSet<u64> = transforms.iter().map(|t| ns(&t["timestamp"])).collect();
            assert_eq!(stamps.len(), 1, "one time for all transforms");
            stamps.into_iter().next().unwrap()
        }
        None => ns(&value["timestamp"]),
    }
}

/// A CSV number field against a message's number (empty ↔ null).
fn assert_same(csv: &str, message: &Value, what: &str) {
    match (csv.parse::<f64>().ok(), message.as_f64()) {
        (None, None) => {}
        (Some(a), Some(b)) => assert!((a - b).abs() <= 1e-12, "{what}: CSV {a}, MCAP {b}"),
        (a, b) => panic!("{what}: CSV {a:?}, MCAP {b:?}"),
    }
}

/// Runs `scenario` to MCAP and CSV and checks the MCAP against the CSV; returns the
/// MCAP's topics.
fn check_mcap_against_csv(scenario: &str, name: &str) -> BTreeSet<String> {
    let (mcap, csv) = run_both(scenario, name);
    let n_rows = csv.rows.len();
    assert!(n_rows > 10, "{name}: a real run ({n_rows} rows)");

    // Channels: the topics the plant and task produce, with their schemas.
    let summary = mcap::read::Summary::read(&mcap)
        .expect("a readable summary")
        .expect("the file has a summary");
    let mut schemas = BTreeMap::new();
    for channel in summary.channels.values() {
        assert_eq!(channel.message_encoding, "json", "{}", channel.topic);
        let schema = channel.schema.as_ref().expect("every channel has a schema");
        assert_eq!(schema.encoding, "jsonschema", "{}", channel.topic);
        let parsed: Value = serde_json::from_slice(&schema.data)
            .unwrap_or_else(|e| panic!("{}'s schema is JSON: {e}", channel.topic));
        assert_eq!(parsed["title"], schema.name.as_str(), "{}", channel.topic);
        assert_eq!(parsed["type"], "object", "{}", channel.topic);
        let expected_schema = match channel.topic.as_str() {
            "/deft/tool_pose" | "/deft/object_pose" => "foxglove.PoseInFrame",
            "/tf" => "foxglove.FrameTransforms",
            _ => {
                assert!(schema.name.starts_with("deft."), "{}", schema.name);
                schema.name.as_str()
            }
        };
        assert_eq!(schema.name, expected_schema, "{}", channel.topic);
        assert!(
            channel.metadata.contains_key("written_on"),
            "{}",
            channel.topic
        );
        schemas.insert(channel.topic.clone(), parsed);
    }
    let topics: BTreeSet<String> = schemas.keys().cloned().collect();
    let fingers = |names: &[&str]| -> Vec<String> {
        (0..2)
            .flat_map(|i| names.iter().map(move |n| format!("finger{i}_{n}")))
            .collect()
    };
    let carries =
        |columns: &[String]| csv.carries(&columns.iter().map(String::as_str).collect::<Vec<_>>());
    let mut expected: BTreeSet<&str> = ["/deft/command", "/deft/ground_truth"].into();
    for (topics, carried) in [
        (
            &["/deft/tool_pose", "/deft/tool_state", "/tf"][..],
            csv.carries(&["tool_x"]),
        ),
        (
            &["/deft/object_pose", "/tf"][..],
            csv.carries(&["object_x"]),
        ),
        (
            &["/deft/finger_forces"][..],
            carries(&fingers(&["force", "tactile_force", "tip_fx"])),
        ),
        (
            &["/deft/tactile"][..],
            carries(&fingers(&["tactile_force"])),
        ),
        (
            &["/deft/stress_rate"][..],
            carries(&fingers(&["sr1", "accel"])),
        ),
        (&["/deft/wrist"][..], csv.carries(&["wrist_force"])),
        (&["/deft/events"][..], csv.carries(&["events"])),
        (&["/deft/phase"][..], csv.carries(&["phase"])),
        (&["/deft/stored"][..], csv.carries(&["stored"])),
    ] {
        if carried {
            expected.extend(topics);
        }
    }
    let expected: BTreeSet<String> = expected.into_iter().map(str::to_owned).collect();
    assert_eq!(
        topics, expected,
        "{name}: the topics of what the run carries"
    );

    // Messages: in time order, each stamped with its tick and conforming to its schema.
    let messages: Vec<Message> = mcap::MessageStream::new(&mcap)
        .expect("a readable MCAP")
        .map(|m| {
            let m = m.expect("a readable message");
            Message {
                topic: m.channel.topic.clone(),
                sequence: m.sequence,
                log_time: m.log_time,
                publish_time: m.publish_time,
                value: serde_json::from_slice(&m.data).expect("a JSON message"),
            }
        })
        .collect();
    let stats = summary.stats.expect("statistics");
    assert_eq!(stats.message_count, messages.len() as u64);
    for pair in messages.windows(2) {
        assert!(pair[0].log_time <= pair[1].log_time, "time never runs back");
    }
    for m in &messages {
        assert_eq!(m.publish_time, m.log_time);
        assert_eq!(
            stamp_ns(&m.value),
            m.log_time,
            "{}: body and log time",
            m.topic
        );
        if let Err(e) = conforms(&m.value, &schemas[&m.topic]) {
            panic!(
                "{name}: a {} message does not match its schema: {e}",
                m.topic
            );
        }
    }
    let t_s = csv.column("t_s");
    assert_eq!(messages.first().unwrap().log_time, ns(t_s[0]));
    assert_eq!(messages.last().unwrap().log_time, ns(t_s[n_rows - 1]));
    let on =
        |topic: &str| -> Vec<&Message> { messages.iter().filter(|m| m.topic == topic).collect() };
    for topic in &topics {
        let sequences: Vec<u32> = on(topic).iter().map(|m| m.sequence).collect();
        assert!(!sequences.is_empty(), "{topic} has messages");
        assert!(
            sequences.iter().enumerate().all(|(i, &s)| s as usize == i),
            "{topic} numbers its messages from 0"
        );
    }

    // Per-tick channels: one message per row.
    for topic in [
        "/deft/command",
        "/deft/ground_truth",
        "/deft/finger_forces",
        "/deft/stress_rate",
        "/deft/wrist",
    ] {
        if topics.contains(topic) {
            assert_eq!(
                on(topic).len(),
                n_rows,
                "{name}: {topic} has a message per tick"
            );
        }
    }
    if topics.contains("/deft/tool_pose") {
        assert_eq!(on("/deft/tool_pose").len(), csv.non_empty("tool_x"));
        assert_eq!(on("/deft/tool_state").len(), csv.non_empty("tool_x"));
    }
    if topics.contains("/deft/object_pose") {
        assert_eq!(on("/deft/object_pose").len(), csv.non_empty("object_x"));
    }
    if topics.contains("/tf") {
        let either = (0..n_rows)
            .filter(|&i| {
                !csv.column("tool_x")[i].is_empty() || !csv.column("object_x")[i].is_empty()
            })
            .count();
        assert_eq!(on("/tf").len(), either);
    }

    // Values: the same numbers as the CSV, tick by tick.
    for (i, m) in on("/deft/command").iter().enumerate() {
        assert_eq!(m.log_time, ns(t_s[i]));
        assert_same(csv.column("cmd_vx")[i], &m.value["vx_m_s"], "cmd_vx");
        assert_eq!(m.value["mode"], csv.column("mode")[i]);
        assert_eq!(m.value["status"], csv.column("status")[i]);
    }
    let tool_rows: Vec<usize> = (0..n_rows)
        .filter(|&i| !csv.column("tool_x")[i].is_empty())
        .collect();
    for (m, &i) in on("/deft/tool_pose").iter().zip(&tool_rows) {
        assert_eq!(m.value["frame_id"], "base");
        assert_same(
            csv.column("tool_x")[i],
            &m.value["pose"]["position"]["x"],
            "tool_x",
        );
        assert_same(
            csv.column("tool_z")[i],
            &m.value["pose"]["position"]["z"],
            "tool_z",
        );
    }
    for (m, &i) in on("/deft/tool_state").iter().zip(&tool_rows) {
        assert_same(csv.column("tool_yaw")[i], &m.value["yaw_rad"], "tool_yaw");
        assert_same(csv.column("opening")[i], &m.value["opening_m"], "opening");
    }
    for (i, m) in on("/deft/ground_truth").iter().enumerate() {
        let fingers = &m.value["fingers"];
        assert_same(
            csv.column("true_finger0_force")[i],
            &fingers[0]["force_n"],
            "true force",
        );
        assert_same(
            csv.column("true_finger1_arc")[i],
            &fingers[1]["contact"]["arc_m"],
            "true arc",
        );
        assert_same(
            csv.column("object_x")[i],
            &m.value["object_pose"]["position"]["x"],
            "object_x",
        );
        assert_same(
            csv.column("env_fz")[i],
            &m.value["environment_force_n"]["z"],
            "env_fz",
        );
    }
    for (i, m) in on("/deft/finger_forces").iter().enumerate() {
        let fingers = &m.value["fingers"];
        assert_same(
            csv.column("finger0_force")[i],
            &fingers[0]["contact_force_n"],
            "force",
        );
        assert_same(
            csv.column("finger1_tactile_force")[i],
            &fingers[1]["tactile_force_n"],
            "tactile force",
        );
        assert_same(
            csv.column("finger0_tip_fx")[i],
            &fingers[0]["tip_wrench"]["fx_n"],
            "tip fx",
        );
    }
    for (i, m) in on("/deft/stress_rate").iter().enumerate() {
        let fingers = &m.value["fingers"];
        assert_same(
            csv.column("finger0_sr2")[i],
            &fingers[0]["strips_v"][1],
            "sr2",
        );
        assert_same(
            csv.column("finger1_accel")[i],
            &fingers[1]["skin_acceleration_m_s2"],
            "accel",
        );
    }
    for (i, m) in on("/deft/wrist").iter().enumerate() {
        assert_same(
            csv.column("wrist_force")[i],
            &m.value["force_magnitude_n"],
            "wrist_force",
        );
    }

    // Tactile frames: written when one arrives, and summing to the CSV's tactile force.
    let tactile = on("/deft/tactile");
    assert!(tactile.len() <= n_rows);
    let row_at = |t: u64| {
        t_s.iter()
            .position(|&s| ns(s) == t)
            .expect("a tick's message")
    };
    for m in &tactile {
        let fingers = m.value["fingers"].as_array().unwrap();
        assert!(
            fingers.iter().any(|f| f["fresh"] == true),
            "a frame arrived"
        );
        let i = row_at(m.log_time);
        for (k, f) in fingers.iter().enumerate().filter(|(_, f)| !f.is_null()) {
            let sum: f64 = (f["pressure_pa"].as_array().unwrap().iter())
                .flat_map(|row| row.as_array().unwrap().iter().map(|p| p.as_f64().unwrap()))
                .sum();
            let force = sum * f["taxel_area_m2"].as_f64().unwrap();
            let column = format!("finger{k}_tactile_force");
            assert_same(csv.column(&column)[i], &Value::from(force), &column);
        }
    }

    // Events: one message per tick on which some fired, naming them.
    let event_rows: Vec<usize> = (0..n_rows)
        .filter(|&i| !csv.column("events")[i].is_empty())
        .collect();
    let events = on("/deft/events");
    assert_eq!(
        events.len(),
        event_rows.len(),
        "{name}: a message per tick with events"
    );
    for (m, &i) in events.iter().zip(&event_rows) {
        assert_eq!(m.log_time, ns(t_s[i]));
        let names: Vec<&str> = (m.value["events"].as_array().unwrap().iter())
            .map(|e| e.as_str().unwrap())
            .collect();
        assert_eq!(names.join(" "), csv.column("events")[i]);
    }

    // Phases: a message on the first tick and on every change.
    let phase = csv.column("phase");
    let changes: Vec<(u64, &str)> = (0..n_rows)
        .filter(|&i| i == 0 || phase[i] != phase[i - 1])
        .map(|i| (ns(t_s[i]), phase[i]))
        .collect();
    let phases: Vec<(u64, &str)> = (on("/deft/phase").iter())
        .map(|m| (m.log_time, m.value["name"].as_str().unwrap()))
        .collect();
    if topics.contains("/deft/phase") {
        assert_eq!(phases, changes, "{name}: phase changes");
    }

    // Stored values: on the ticks they were written, with the CSV's names and numbers
    // (which it prints to six decimals).
    let stored_rows: Vec<usize> = (0..n_rows)
        .filter(|&i| !csv.column("stored")[i].is_empty())
        .collect();
    let stored = on("/deft/stored");
    assert_eq!(stored.len(), stored_rows.len());
    for (m, &i) in stored.iter().zip(&stored_rows) {
        assert_eq!(m.log_time, ns(t_s[i]));
        let values = m.value["values"].as_array().unwrap();
        let written: Vec<(&str, &str)> = (csv.column("stored")[i].split("; "))
            .map(|item| item.split_once('=').unwrap())
            .collect();
        assert_eq!(values.len(), written.len());
        for (value, (name, text)) in values.iter().zip(written) {
            assert_eq!(value["name"], name);
            if let (Some(x), Ok(y)) = (value["number"].as_f64(), text.parse::<f64>()) {
                assert!((x - y).abs() <= 5e-7, "{name}: MCAP {x}, CSV {y}");
            }
        }
    }
    topics
}

#[test]
fn reach_and_grasp_mcap_matches_its_csv() {
    let topics = check_mcap_against_csv("library/reach_and_grasp.scenario.ron", "reach");
    for topic in [
        "/tf",
        "/deft/tool_pose",
        "/deft/object_pose",
        "/deft/finger_forces",
        "/deft/events",
        "/deft/phase",
    ] {
        assert!(topics.contains(topic), "{topic} in {topics:?}");
    }
}

#[test]
fn touch_yaw_and_grasp_mcap_carries_its_stored_values() {
    let topics = check_mcap_against_csv("library/touch_yaw_and_grasp.scenario.ron", "touch_yaw");
    assert!(topics.contains("/deft/stored"), "{topics:?}");
}

#[test]
fn hand_peg_tip_touch_mcap_matches_its_csv() {
    let topics = check_mcap_against_csv("library/hand/peg_tip_touch.scenario.ron", "peg_tip");
    for topic in ["/tf", "/deft/tool_pose", "/deft/tactile", "/deft/phase"] {
        assert!(topics.contains(topic), "{topic} in {topics:?}");
    }
}

#[test]
fn sensing_contact_detection_mcap_matches_its_csv() {
    let topics =
        check_mcap_against_csv("library/sensing/contact_detection.scenario.ron", "contact");
    for topic in ["/deft/stress_rate", "/deft/events"] {
        assert!(topics.contains(topic), "{topic} in {topics:?}");
    }
}

#[test]
fn a_node_test_refuses_an_mcap_trace() {
    let node_test = std::fs::read_dir(Path::new(env!("CARGO_MANIFEST_DIR")).join("library/nodes"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .find(|p| p.to_string_lossy().ends_with(".test.ron"))
        .expect("a shipped node test");
    let trace = scratch("node_test").join("t.mcap");
    let out = deft(&[
        "run",
        node_test.to_str().unwrap(),
        "--trace",
        trace.to_str().unwrap(),
    ]);
    assert_eq!(out.code, 2, "{}", out.stderr);
    assert!(
        out.stderr.contains("a node test's trace is CSV"),
        "{}",
        out.stderr
    );
    assert!(!trace.exists(), "nothing written");
}

#[test]
fn an_unwritable_mcap_trace_exits_2_with_its_path() {
    let trace = scratch("unwritable").join("no such folder").join("t.mcap");
    let out = deft(&[
        "run",
        "library/reach_and_grasp.scenario.ron",
        "--trace",
        trace.to_str().unwrap(),
    ]);
    assert_eq!(out.code, 2, "{}", out.stderr);
    assert!(
        out.stderr.contains("cannot write the trace to"),
        "{}",
        out.stderr
    );
    assert!(out.stderr.contains("no such folder"), "{}", out.stderr);
    assert!(!out.stderr.contains("panicked"), "{}", out.stderr);
}
