//! Reading input files with a cap on their size: a model file, a recorded signal or a
//! subject's dimensions is read whole, so an endless input (`/dev/zero`, a pipe that never
//! closes) or a mistaken huge file is refused with a clear error once it passes the cap,
//! instead of growing memory without bound.
//!
//! ```
//! use humanvib::input::{read_capped, MODEL_FILE_LIMIT};
//!
//! # #[cfg(unix)] {
//! let e = read_capped("/dev/zero", MODEL_FILE_LIMIT, "a model file").unwrap_err();
//! assert_eq!(e.to_string(), "larger than the 16 MiB a model file may be");
//! # }
//! ```

use std::io::{self, Read};
use std::path::Path;

/// The largest model file read, bytes (16 MiB; the largest built-in is under 10 KiB).
pub const MODEL_FILE_LIMIT: u64 = 16 << 20;
/// The largest recorded-signal CSV read, bytes (512 MiB: about 20 million samples).
pub const RECORD_FILE_LIMIT: u64 = 512 << 20;
/// The largest subject (anthropometric dimensions) file read, bytes (16 MiB).
pub const DATA_FILE_LIMIT: u64 = 16 << 20;

/// The text of the file at `path`, refused with `FileTooLarge` ("larger than the 16 MiB
/// `what` may be") once it passes `limit` bytes, and with `InvalidData` if it is not UTF-8.
/// Reads at most `limit + 1` bytes.
pub fn read_capped(path: impl AsRef<Path>, limit: u64, what: &str) -> io::Result<String> {
    let mut bytes = Vec::new();
    std::fs::File::open(path)?
        .take(limit + 1)
        .read_to_end(&mut bytes)?;
    if bytes.len() as u64 > limit {
        return Err(io::Error::new(
            io::ErrorKind::FileTooLarge,
            format!("larger than the {} {what} may be", size(limit)),
        ));
    }
    String::from_utf8(bytes).map_err(|e| io::Error::new(io::ErrorKind::InvalidData, e))
}

/// [`read_capped`], its error made by `error` from the path and the system's error.
pub fn read_capped_or<E>(
    path: &Path,
    limit: u64,
    what: &str,
    error: impl FnOnce(std::path::PathBuf, io::Error) -> E,
) -> Result<String, E> {
    read_capped(path, limit, what).map_err(|source| error(path.to_path_buf(), source))
}

/// A mistake at a place in an input file: `file:line:column: problem`.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{}:{line}:{column}: {problem}", .path.display())]
pub struct At<P: std::error::Error> {
    /// The file.
    pub path: std::path::PathBuf,
    /// The line, from 1.
    pub line: usize,
    /// The column (character), from 1.
    pub column: usize,
    /// What is wrong.
    pub problem: P,
}

/// `limit` in MiB when it is a whole number of them, else in bytes.
fn size(limit: u64) -> String {
    if limit >= 1 << 20 && limit.is_multiple_of(1 << 20) {
        format!("{} MiB", limit >> 20)
    } else {
        format!("{limit} bytes")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_file_at_the_limit_is_read_and_one_byte_more_is_refused() {
        let dir = std::env::temp_dir().join(format!("humanvib-input-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("ten.txt");
        std::fs::write(&path, "0123456789").unwrap();
        assert_eq!(read_capped(&path, 10, "it").unwrap(), "0123456789");
        let e = read_capped(&path, 9, "a test file").unwrap_err();
        assert_eq!(e.kind(), io::ErrorKind::FileTooLarge);
        assert_eq!(e.to_string(), "larger than the 9 bytes a test file may be");
        std::fs::write(&path, [0xff, 0xfe]).unwrap();
        assert_eq!(
            read_capped(&path, 10, "it").unwrap_err().kind(),
            io::ErrorKind::InvalidData
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
