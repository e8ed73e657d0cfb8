//! The trace: one row per control tick with time, phase, events, command, the percepts
//! and the plant's ground truth, for metrics, plots and replay. Written as CSV or JSON
//! Lines, whose columns each channel declares with its type ([`Percepts::columns`],
//! [`GroundTruth::columns`]).

use std::io::{self, Write};

use crate::command::{AxisVector, ModeKind};
use crate::event_kind::EventSet;
use crate::node::Status;
use crate::percepts::Percepts;
use crate::plant::GroundTruth;
use crate::store::TickWrites;
use crate::time::{Nanos, nanos_to_seconds};

/// One control tick.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TraceRow {
    /// Tick time.
    pub time_ns: Nanos,
    /// Index of the root phase machine's active phase.
    pub phase: Option<u16>,
    /// Events that fired.
    pub events: EventSet,
    /// Values stored this tick.
    pub writes: TickWrites,
    /// What the root node reported.
    pub status: Status,
    /// The command sent to the plant.
    pub command: AxisVector,
    /// Its control mode.
    pub mode: ModeKind,
    /// Everything that was sensed (the CSV and JSON Lines keep [`Percepts::columns`]).
    pub percepts: Percepts,
    /// What was true.
    pub truth: GroundTruth,
}

/// Every tick of one run. Rows are stored in a buffer sized at start-up for the whole
/// run, so recording never allocates.
#[derive(Clone, Debug, Default)]
pub struct Trace {
    /// Names of the root's phases, indexed by [`TraceRow::phase`].
    pub phase_names: Vec<String>,
    /// Names of the task's stored values, indexed by slot.
    pub stored_names: Vec<String>,
    /// The plant's up direction in its base frame ([`crate::PlantSpec::up_in_base`]).
    pub up_in_base: nalgebra::Vector3<f64>,
    /// The kinds of sensor the plant carries ([`crate::PlantSpec::sensor_set`]): a
    /// trace written as the run goes knows from the first tick which per-tick channels
    /// it will carry.
    pub sensors: crate::percepts::SensorSet,
    /// Why the safety layer stopped the run, if it did (the last row carries the
    /// `SafetyStop` event).
    pub safety_stop: Option<crate::safety::SafetyStop>,
    rows: Vec<TraceRow>,
    ticks: usize,
}

impl Trace {
    /// A trace with room for `ticks` rows.
    pub fn with_capacity(phase_names: Vec<String>, ticks: usize) -> Self {
        Trace {
            phase_names,
            stored_names: Vec::new(),
            up_in_base: nalgebra::Vector3::z(),
            sensors: crate::percepts::SensorSet::EMPTY,
            safety_stop: None,
            rows: Vec::with_capacity(ticks),
            ticks: 0,
        }
    }

    /// A trace that keeps no rows, only its names and the count of ticks recorded: the
    /// form of a long run whose rows stream to a [`crate::TraceSink`] as they happen.
    pub fn keeping_no_rows(phase_names: Vec<String>) -> Self {
        Trace::with_capacity(phase_names, 0)
    }

    /// How many ticks were recorded, kept or not.
    pub fn ticks(&self) -> usize {
        self.ticks
    }

    /// What a row stored, as `name=value` items separated by `; ` ("" if nothing).
    pub fn stored_text(&self, row: &TraceRow) -> String {
        (row.writes.iter())
            .map(|(slot, value)| {
                let name = self.stored_names.get(usize::from(slot.0));
                format!("{}={value}", name.map_or("?", String::as_str))
            })
            .collect::<Vec<_>>()
            .join("; ")
    }

    /// Appends a row (dropped, never reallocating, if the buffer is full); the tick is
    /// counted either way.
    pub fn record(&mut self, row: TraceRow) {
        self.ticks += 1;
        if self.rows.len() < self.rows.capacity() {
            self.rows.push(row);
        }
    }

    /// The rows so far.
    pub fn rows(&self) -> &[TraceRow] {
        &self.rows
    }

    /// The name of a row's phase ("" if none).
    pub fn phase_name(&self, row: &TraceRow) -> &str {
        row.phase
            .and_then(|i| self.phase_names.get(i as usize))
            .map_or("", String::as_str)
    }

    /// Writes the trace as CSV with a header row.
    pub fn write_csv(&self, mut out: impl Write) -> io::Result<()> {
        write_csv_header(&mut out)?;
        let mut line = String::new();
        for row in &self.rows {
            self.write_csv_row(row, &mut line, &mut out)?;
        }
        Ok(())
    }

    /// Writes one row as a CSV line (with its newline), formatted in `line` (a buffer
    /// the caller keeps, so that a long run reuses it).
    pub fn write_csv_row(
        &self,
        row: &TraceRow,
        line: &mut String,
        mut out: impl Write,
    ) -> io::Result<()> {
        use std::fmt::Write as _;
        line.clear();
        for (i, f) in self.fields(row).iter().enumerate() {
            if i > 0 {
                line.push(',');
            }
            match f {
                Field::Num(x) if x.is_finite() => {
                    let _ = write!(line, "{x}");
                }
                Field::Num(_) => {}
                Field::Text(t) if t.contains([',', '"']) => {
                    line.push('"');
                    line.push_str(&t.replace('"', "\"\""));
                    line.push('"');
                }
                Field::Text(t) => line.push_str(t),
            }
        }
        line.push('\n');
        out.write_all(line.as_bytes())
    }

    /// Writes the trace as JSON Lines: one object per tick with the CSV's keys
    /// (`events` as an array of names, missing numbers as null).
    pub fn write_jsonl(&self, mut out: impl Write) -> io::Result<()> {
        let header = csv_header();
        for row in &self.rows {
            self.write_jsonl_row(row, &header, &mut out)?;
        }
        Ok(())
    }

    /// Writes one row as a JSON Lines object (with its newline); `header` is
    /// [`csv_header`], computed once by the caller.
    pub fn write_jsonl_row(
        &self,
        row: &TraceRow,
        header: &[String],
        mut out: impl Write,
    ) -> io::Result<()> {
        let mut obj = serde_json::Map::new();
        for (key, f) in header.iter().zip(self.fields(row)) {
            let value = match f {
                Field::Num(x) => serde_json::Number::from_f64(x)
                    .map_or(serde_json::Value::Null, serde_json::Value::Number),
                Field::Text(t) if key == "events" => serde_json::Value::Array(
                    t.split(' ')
                        .filter(|s| !s.is_empty())
                        .map(|s| s.into())
                        .collect(),
                ),
                Field::Text(t) => t.into(),
            };
            obj.insert(key.clone(), value);
        }
        serde_json::to_writer(&mut out, &obj)?;
        writeln!(out)
    }

    /// The values of a numeric column (as [`csv_header`] names it), one per row, NaN
    /// where the row has none; `None` if there is no such numeric column.
    pub fn numeric_column(&self, name: &str) -> Option<Vec<f64>> {
        let index = csv_header().iter().position(|c| c == name)?;
        let mut out = Vec::with_capacity(self.rows.len());
        for row in &self.rows {
            match self.fields(row).into_iter().nth(index)? {
                Field::Num(x) => out.push(x),
                Field::Text(_) => return None,
            }
        }
        Some(out)
    }

    fn fields(&self, row: &TraceRow) -> Vec<Field> {
        let events = row
            .events
            .iter()
            .map(|e| e.name())
            .collect::<Vec<_>>()
            .join(" ");
        let mut f = vec![
            Field::Num(nanos_to_seconds(row.time_ns)),
            Field::Text(self.phase_name(row).to_owned()),
            Field::Text(events),
            Field::Text(self.stored_text(row)),
            Field::Text(row.status.name().to_owned()),
        ];
        f.extend(row.command.iter().map(|&x| Field::Num(x)));
        f.push(Field::Text(row.mode.name().to_owned()));
        row.percepts.columns(&mut |_, x| f.push(Field::Num(x)));
        row.truth.columns(&mut |_, x| f.push(Field::Num(x)));
        f
    }
}

enum Field {
    Num(f64),
    Text(String),
}

/// The columns of the trace before the percepts: time, phase, events, the values
/// stored (`name=value; …`), status, the
/// command (tool frame) and its mode.
const LEADING: [&str; 13] = [
    "t_s", "phase", "events", "stored", "status", "cmd_vx", "cmd_vy", "cmd_vz", "cmd_wx", "cmd_wy",
    "cmd_wz", "cmd_grip", "mode",
];

/// Writes the CSV header line ([`csv_header`]) with its newline.
pub fn write_csv_header(mut out: impl Write) -> io::Result<()> {
    writeln!(out, "{}", csv_header().join(","))
}

/// The names of the trace's numeric columns (time, the command, every percept and
/// ground-truth column), as [`csv_header`] writes them.
pub fn numeric_columns() -> Vec<String> {
    let text = ["phase", "events", "stored", "status", "mode"];
    csv_header()
        .into_iter()
        .filter(|c| !text.contains(&c.as_str()))
        .collect()
}

/// Column names of the CSV trace (and keys of the JSON Lines trace), in order: the
/// leading columns, then every percept channel's and every ground-truth column as their
/// types declare them. Units: seconds, metres, radians, newtons, newton-metres, volts.
pub fn csv_header() -> Vec<String> {
    let mut header: Vec<String> = LEADING.iter().map(|s| (*s).to_owned()).collect();
    Percepts::default().columns(&mut |c, _| header.push(c.to_string()));
    GroundTruth::default().columns(&mut |c, _| header.push(c.to_string()));
    header
}
