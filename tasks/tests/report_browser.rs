//! The HTML report of the whole shipped library, opened in a real browser (headless
//! Chromium, as `.ci/install-chromium` installs it): the page is not blank, every
//! thesis row's figure rendered with data, and the console stayed silent.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::atomic::{AtomicUsize, Ordering};

fn library() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("library")
}

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("report_browser");
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// Runs headless Chromium on a local page with `args`; its standard output and error.
fn chromium(page: &Path, args: &[&str]) -> (String, String) {
    // A fresh profile per start: tests run Chromium side by side.
    static STARTS: AtomicUsize = AtomicUsize::new(0);
    let start = STARTS.fetch_add(1, Ordering::Relaxed);
    let profile = scratch(&format!("profile-{}-{start}", std::process::id()));
    let out = Command::new("chromium")
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--enable-logging=stderr",
            "--v=0",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .args(args)
        .arg(format!("file://{}", page.display()))
        .output()
        .expect("headless Chromium is needed for this test: run .ci/install-chromium");
    assert!(out.status.success(), "chromium failed: {out:?}");
    (
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// The page's console messages, as Chromium logs them (every level is logged as
/// `INFO:CONSOLE`).
fn console_lines(stderr: &str) -> Vec<&str> {
    stderr.lines().filter(|l| l.contains(":CONSOLE")).collect()
}

/// The number after `name="` in `dom`.
fn attribute(dom: &str, name: &str) -> usize {
    let key = format!("{name}=\"");
    let start = dom
        .find(&key)
        .unwrap_or_else(|| panic!("no {name} in the page"))
        + key.len();
    dom[start..].split('"').next().unwrap().parse().unwrap()
}

#[test]
fn the_console_check_sees_errors() {
    // The check below must be able to fail: a page that logs and throws is caught.
    let page = scratch("noisy.html");
    std::fs::write(
        &page,
        "<html><body><script>console.error('boom'); notAFunction();</script></body></html>",
    )
    .unwrap();
    let (_, stderr) = chromium(&page, &["--dump-dom"]);
    assert_eq!(console_lines(&stderr).len(), 2, "{stderr}");
}

#[test]
fn the_library_report_renders_every_thesis_figure_in_a_browser() {
    let report = scratch("library.html");
    let out = Command::new(env!("CARGO_BIN_EXE_deft"))
        .arg("report")
        .arg(library())
        .arg("-o")
        .arg(&report)
        .output()
        .unwrap();
    assert!(out.status.success(), "{out:?}");
    let html = std::fs::read_to_string(&report).unwrap();
    // Self-contained: nothing is fetched.
    for external in ["src=\"http", "href=\"http", "<link", "@import"] {
        assert!(!html.contains(external), "the report refers to {external}");
    }
    let rows = html.matches(r#"<figure class="thesis-row""#).count();
    assert!(rows >= 57, "only {rows} thesis figures in the page");

    let (dom, stderr) = chromium(&report, &["--dump-dom"]);
    assert!(console_lines(&stderr).is_empty(), "{stderr}");
    assert_eq!(attribute(&dom, "data-expected"), rows);
    assert_eq!(
        attribute(&dom, "data-rendered"),
        rows,
        "figures that did not render: {}",
        dom.split("id=\"render-status\"").nth(1).unwrap_or("")
    );

    let shot = scratch("library.png");
    chromium(
        &report,
        &[
            &format!("--screenshot={}", shot.display()),
            "--window-size=1280,1600",
        ],
    );
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(&shot).unwrap()));
    let mut reader = decoder.read_info().unwrap();
    let mut pixels = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut pixels).unwrap();
    let channels = info.color_type.samples();
    let inked = pixels[..info.buffer_size()]
        .chunks(channels)
        .filter(|px| px.iter().take(3).any(|&c| c < 200))
        .count();
    let total = (info.width * info.height) as usize;
    assert!(
        inked * 100 > total,
        "the screenshot is nearly blank: {inked} of {total} pixels inked"
    );
}
