//! The figures a scenario declares for its thesis rows (`plots: [...]`), which
//! `deft report` draws from the run's trace: which signals against which, over which
//! window, with which instants marked. A scenario added later gets its figures from its
//! own file, without new code.

use deft_framework::form::check::{non_empty, non_negative};
use deft_framework::form::{FormError, FormValue};
use deft_framework::trace::numeric_columns;
use serde::Deserialize;

use crate::measure::localization::Method;
use crate::measure::signals::Channel;
use crate::source::suggest::did_you_mean;

use super::node_test::non_negative_if_set;

deft_framework::form! {
    /// A figure drawn from the run for the thesis rows of one figure:
    /// `Plot(figure: "Fig 5.4", x: Column("tracked_x"), y: [Series(of: Column("probe_fx"),
    /// label: "probe force")], y_label: "force (N)")`. Every `Thesis(...)` row of the
    /// scenario whose `figure` is this one is drawn with it: the first such plot, or the
    /// one the row names with `plot:`.
    PlotSpec as "Plot" {
        /// The thesis figure or table it draws, as the rows write it (`Fig 5.4`).
        #[check(non_empty)]
        figure: String,
        /// A name rows pick it by (`plot: "loop"`) when a figure has several plots.
        name: String = String::new(),
        /// The title above it ("" gives the figure's id).
        title: String = String::new(),
        /// The horizontal axis: `Time` (s) or any series source.
        x: Source = Source::Time,
        /// The horizontal axis's label with its unit ("" gives the source's own).
        x_label: String = String::new(),
        /// Multiplies the horizontal values (`1000.0`: m to mm).
        x_scale: f64 = 1.0,
        /// Subtract the first horizontal value in the window (a displacement).
        x_relative: bool = false,
        /// The curves.
        #[check(some_series)]
        y: Vec<SeriesSpec>,
        /// The vertical axis's label with its unit.
        #[check(non_empty)]
        y_label: String,
        /// Curves on a second vertical axis at the right, for a quantity in another unit
        /// (a stress rate in V beside forces in N).
        y_right: Vec<SeriesSpec> = Vec::new(),
        /// The right axis's label with its unit.
        y_right_label: String = String::new(),
        /// Start of the window drawn, s.
        #[check(non_negative)]
        from: f64 = 0.0,
        /// End of the window drawn, s (not set: the run's end).
        #[check(non_negative_if_set)]
        until: Option<f64> = None,
        /// Instants marked by vertical lines: `Event("Contact")`, `Phase("lift")`,
        /// `At(4.0, "probe starts")`.
        markers: Vec<MarkerSpec> = Vec::new(),
        /// `Lines` (a trace over time) or `Points` (a scatter: estimate against truth).
        style: PlotStyle = PlotStyle::Lines,
    }
}

deft_framework::form! {
    /// One curve of a plot: `Series(of: Column("probe_fx"), label: "probe force (N)")`.
    SeriesSpec as "Series" {
        /// What it plots.
        of: Source,
        /// Its name in the legend.
        #[check(non_empty)]
        label: String,
        /// Multiplies every value (`1000.0`: m to mm).
        scale: f64 = 1.0,
        /// Subtract its first value in the window (a displacement from where it began).
        relative: bool = false,
    }
}

/// `#[check(some_series)]`: a plot draws at least one curve.
fn some_series(_: &'static str, y: &[SeriesSpec]) -> Result<(), FormError> {
    if y.is_empty() {
        return Err(FormError::new("a plot needs at least one series in `y`"));
    }
    Ok(())
}

/// What a plot axis or a series shows, one value per trace row.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(rename = "series source", try_from = "SourceForm")]
pub enum Source {
    /// Simulated time, s.
    Time,
    /// A numeric column of the trace, as `deft run --trace` names it:
    /// `Column("probe_fx")`.
    Column(String),
    /// A recorded signal as metrics read it (finger 0): `Signal(StressRate)`,
    /// `Signal(AccelerometerFiltered(30.0))`.
    Signal(Channel),
    /// A localisation method's estimate of finger 0's contact, along its surface from
    /// the array's centre, m (fresh samples only): `Localized(Thresholded)`.
    Localized(Method),
    /// Where finger 0 truly touches, along its surface from the array's centre, m.
    TrueContact,
}

/// How a file writes a [`Source`], before its column is checked. Checked as each
/// source is read, so that an error points at the source itself.
#[derive(Deserialize)]
#[serde(rename = "series source")]
enum SourceForm {
    Time,
    Column(String),
    Signal(Channel),
    Localized(Method),
    TrueContact,
}

impl TryFrom<SourceForm> for Source {
    type Error = FormError;

    fn try_from(form: SourceForm) -> Result<Source, FormError> {
        Ok(match form {
            SourceForm::Time => Source::Time,
            SourceForm::Column(name) => {
                let columns = numeric_columns();
                if !columns.contains(&name) {
                    let names: Vec<&str> = columns.iter().map(String::as_str).collect();
                    let mut e = FormError::new(format!("the trace has no numeric column `{name}`"));
                    e.help = did_you_mean(&name, &names).or_else(|| {
                        Some("`deft run SCENARIO --trace t.csv` writes every column".into())
                    });
                    return Err(e);
                }
                Source::Column(name)
            }
            SourceForm::Signal(channel) => Source::Signal(channel),
            SourceForm::Localized(method) => Source::Localized(method),
            SourceForm::TrueContact => Source::TrueContact,
        })
    }
}

impl FormValue for Source {
    fn syntax() -> String {
        "Time | Column(\"name\") | Signal(signal) | Localized(method) | TrueContact".into()
    }
}

/// An instant a plot marks with a vertical line and its label.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(rename = "marker", try_from = "MarkerForm")]
pub enum MarkerSpec {
    /// Each tick on which an event of this kind began firing (`Event("Contact")`).
    Event(String),
    /// When the named phase was first entered (`Phase("lift")`).
    Phase(String),
    /// A time and its label: `At(4.0, "probe starts")`.
    At(f64, String),
}

/// How a plot's curves are drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename = "plot style")]
pub enum PlotStyle {
    /// Lines through the samples, broken where a value is missing.
    Lines,
    /// One dot per sample.
    Points,
}

/// How a file writes a [`MarkerSpec`], before it is checked (as each marker is read,
/// so that an error points at the marker).
#[derive(Deserialize)]
#[serde(rename = "marker")]
enum MarkerForm {
    Event(String),
    Phase(String),
    At(f64, String),
}

impl TryFrom<MarkerForm> for MarkerSpec {
    type Error = FormError;

    fn try_from(form: MarkerForm) -> Result<MarkerSpec, FormError> {
        Ok(match form {
            MarkerForm::At(t, label) => {
                non_negative("At", &t)?;
                MarkerSpec::At(t, label)
            }
            MarkerForm::Event(kind) => {
                let kinds = crate::spec::EventKindName::NAMES;
                if !kinds.contains(&kind.as_str()) {
                    let mut e = FormError::new(format!("there is no event kind `{kind}`"));
                    e.help = did_you_mean(&kind, kinds);
                    return Err(e);
                }
                MarkerSpec::Event(kind)
            }
            MarkerForm::Phase(phase) => {
                non_empty("Phase", &phase)?;
                MarkerSpec::Phase(phase)
            }
        })
    }
}

impl FormValue for MarkerSpec {
    fn syntax() -> String {
        "Event(\"kind\") | Phase(\"name\") | At(t, \"label\")".into()
    }
}

deft_framework::form_value!(PlotStyle => "Lines | Points");
