//! Why the HTML report could not be written.

use std::io;
use std::path::PathBuf;

use humanvib::modal::ModalError;

/// Why the report could not be written.
#[derive(Debug, thiserror::Error)]
#[error(transparent)]
pub struct ReportError(pub(super) ErrorKind);

/// The cases of [`ReportError`].
#[derive(Debug, thiserror::Error)]
pub(super) enum ErrorKind {
    /// Creating the directory or writing the page failed.
    #[error("cannot write the report to {path}: {source}")]
    Io { path: PathBuf, source: io::Error },
    /// A model's modes could not be computed.
    #[error("the modes of `{model}` could not be computed: {source}")]
    Modal { model: String, source: ModalError },
    /// A figure file could not be made.
    #[error("the report's figures: {message}")]
    Figure { message: String },
    /// A model's frequency responses could not be computed or drawn.
    #[error("the frequency response of `{model}` could not be computed: {message}")]
    Plot { model: String, message: String },
}
