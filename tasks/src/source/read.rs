//! Reading a source file from disk: size bound, UTF-8 check, errors as diagnostics.
//! (Apart from [`SourceFile`] itself, so that a file need not know its diagnostics.)

use std::io::Read;
use std::path::Path;

use super::diagnostic::Diagnostic;
use super::file::SourceFile;
use super::location::Location;

impl SourceFile {
    /// Reads the file at `path`, refusing files larger than `max_bytes`
    /// (usually [`MAX_SOURCE_BYTES`](super::MAX_SOURCE_BYTES)).
    ///
    /// # Errors
    ///
    /// A [`Diagnostic`] about the whole file if it cannot be read (the
    /// message includes the I/O error) or is larger than `max_bytes`, or one
    /// pointing at the first bad byte if it is not UTF-8.
    pub fn load(path: impl AsRef<Path>, max_bytes: u64) -> Result<SourceFile, Diagnostic> {
        let path = path.as_ref();
        let cannot_read =
            |e: std::io::Error| Diagnostic::whole_file(path, format!("cannot read this file: {e}"));
        let too_large = |size: u64| {
            Diagnostic::whole_file(
                path,
                format!("file is too large: {size} bytes, the limit is {max_bytes} bytes"),
            )
        };
        let file = std::fs::File::open(path).map_err(cannot_read)?;
        let metadata = file.metadata().map_err(cannot_read)?;
        if metadata.is_dir() {
            return Err(Diagnostic::whole_file(
                path,
                "cannot read this file: it is a directory",
            ));
        }
        if metadata.len() > max_bytes {
            return Err(too_large(metadata.len()));
        }
        // The size may change between the check and the read (or be unknown
        // for special files): never read more than one byte past the limit.
        let mut bytes = Vec::new();
        file.take(max_bytes.saturating_add(1))
            .read_to_end(&mut bytes)
            .map_err(cannot_read)?;
        if bytes.len() as u64 > max_bytes {
            return Err(Diagnostic::whole_file(
                path,
                format!("file is too large: more than {max_bytes} bytes"),
            ));
        }
        match String::from_utf8(bytes) {
            Ok(text) => Ok(SourceFile::from_text(path, text)),
            Err(e) => {
                let bad = e.utf8_error().valid_up_to();
                let lossy = SourceFile::from_text(path, String::from_utf8_lossy(e.as_bytes()));
                let loc = Location::from_offset(&lossy.text, bad);
                Err(Diagnostic::at(&lossy, loc, "file is not valid UTF-8")
                    .with_help("task and scenario files must be saved as UTF-8 text"))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::source::MAX_SOURCE_BYTES;
    use std::path::PathBuf;

    fn temp_path(name: &str) -> PathBuf {
        std::env::temp_dir().join(format!("deft-source-{}-{name}", std::process::id()))
    }

    #[test]
    fn loads_a_utf8_file() {
        let path = temp_path("ok.ron");
        std::fs::write(&path, "Task(\n  name: \"é\",\n)\n").unwrap();
        let file = SourceFile::load(&path, MAX_SOURCE_BYTES).unwrap();
        std::fs::remove_file(&path).unwrap();
        assert_eq!(file.path, path);
        assert_eq!(file.line(2), Some("  name: \"é\","));
        assert_eq!(file.line(4), Some(""));
        assert_eq!(file.line(5), None);
        assert_eq!(file.line(0), None);
    }

    #[test]
    fn missing_file_reports_the_io_error() {
        let path = temp_path("does-not-exist.ron");
        let err = SourceFile::load(&path, MAX_SOURCE_BYTES).unwrap_err();
        assert_eq!(err.location, None);
        assert!(err.message.starts_with("cannot read this file: "), "{err}");
        assert!(err.to_string().contains(&format!("--> {}", path.display())));
    }

    #[test]
    fn directory_is_rejected() {
        let err = SourceFile::load(std::env::temp_dir(), MAX_SOURCE_BYTES).unwrap_err();
        assert!(err.message.starts_with("cannot read this file"), "{err}");
    }

    #[test]
    fn too_large_file_is_rejected() {
        let path = temp_path("big.ron");
        std::fs::write(&path, "0123456789").unwrap();
        let err = SourceFile::load(&path, 9).unwrap_err();
        let ok = SourceFile::load(&path, 10);
        std::fs::remove_file(&path).unwrap();
        assert_eq!(
            err.message,
            "file is too large: 10 bytes, the limit is 9 bytes"
        );
        assert_eq!(ok.unwrap().text, "0123456789");
    }

    #[test]
    fn non_utf8_points_at_the_first_bad_byte() {
        let path = temp_path("latin1.ron");
        std::fs::write(&path, b"Task(\n  name: \"caf\xe9\",\n)").unwrap();
        let err = SourceFile::load(&path, MAX_SOURCE_BYTES).unwrap_err();
        std::fs::remove_file(&path).unwrap();
        assert_eq!(err.message, "file is not valid UTF-8");
        assert_eq!(err.location, Some(Location::new(2, 13)));
        assert_eq!(err.source_line(), Some("  name: \"caf\u{fffd}\","));
    }

    #[test]
    fn crlf_lines_are_stripped() {
        let file = SourceFile::from_text("a", "x\r\ny\r\n");
        assert_eq!(file.line(1), Some("x"));
        assert_eq!(file.line(2), Some("y"));
    }
}
