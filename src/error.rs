//! What can go wrong in a command, and the exit status it gives.

use std::io::{self, Write};
use std::path::PathBuf;

use humanvib::iso2631::WeightingError;
use humanvib::modal::ModalError;
use humanvib::response::{RecordError, ResponseError};

/// A failed command.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// No model goes by the name given (an unknown name, a refused model file, a missing
    /// or unknown variant).
    #[error("{0}")]
    Lookup(#[from] humanvib_models::lookup::LookupError),
    /// The modes of a model could not be computed.
    #[error("cannot compute the modes of `{model}`: {source}")]
    Modal {
        /// The model's name.
        model: String,
        /// Why.
        source: ModalError,
    },
    /// A response could not be computed (an unknown support or output, a bad grid, ...).
    #[error("`{model}`: {source}")]
    Response {
        /// The model's name.
        model: String,
        /// Why.
        source: ResponseError,
    },
    /// A simulation could not be run or stopped part-way.
    #[error("{0}")]
    Simulate(humanvib::simulate::SimulateError),
    /// A weighting or an evaluation could not be computed.
    #[error("{0}")]
    Weighting(WeightingError),
    /// A record file was refused.
    #[error("{0}")]
    Record(RecordError),
    /// An option value that clap cannot check alone, e.g. a missing `--output`.
    #[error("{0}")]
    Usage(String),
    /// A file could not be read.
    #[error("cannot read `{path}`: {source}")]
    Read {
        /// The file.
        path: PathBuf,
        /// Why.
        source: io::Error,
    },
    /// A file or directory given with `--out` could not be written.
    #[error("cannot write `{path}`: {source}")]
    Write {
        /// The path.
        path: PathBuf,
        /// Why.
        source: io::Error,
    },
    /// An input file was read but refused; the message names the place.
    #[error("{path}: {message}")]
    Invalid {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// A computation of the anthropometric chain or the report failed.
    #[error("{0}")]
    Failed(String),
    /// A fit that did not converge: its result was printed, its files held back unless
    /// asked for (exit 3).
    #[error("{0}")]
    NotConverged(String),
    /// Writing the output failed.
    #[error("cannot write the output: {0}")]
    Io(#[from] io::Error),
    /// Several failures, e.g. of several models in one summary.
    #[error("{}", one_per_line(.0))]
    Several(Vec<CliError>),
}

impl CliError {
    /// The process exit status: 2 for a bad name or a failed analysis, 1 for output errors,
    /// 3 for a fit that did not converge.
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::Lookup(_)
            | CliError::Modal { .. }
            | CliError::Response { .. }
            | CliError::Weighting(_)
            | CliError::Simulate(_)
            | CliError::Record(_)
            | CliError::Usage(_)
            | CliError::Read { .. }
            | CliError::Write { .. }
            | CliError::Invalid { .. }
            | CliError::Failed(_) => 2,
            CliError::Io(_) => 1,
            CliError::NotConverged(_) => 3,
            CliError::Several(errors) => errors.iter().map(CliError::exit_code).max().unwrap_or(1),
        }
    }

    /// Whether this is only a closed output pipe (the reader has gone: not worth a message).
    pub fn is_broken_pipe(&self) -> bool {
        match self {
            CliError::Io(e) => e.kind() == io::ErrorKind::BrokenPipe,
            CliError::Several(errors) => errors.iter().all(CliError::is_broken_pipe),
            _ => false,
        }
    }

    /// Writes `error: ...` lines, one per failure. Errors writing to `err` are ignored:
    /// there is nowhere left to report them.
    pub fn report(&self, err: &mut dyn Write) {
        match self {
            CliError::Several(errors) => errors.iter().for_each(|e| e.report(err)),
            e => {
                let _ = writeln!(err, "error: {e}");
            }
        }
    }
}

/// The messages of `errors`, one per line.
fn one_per_line(errors: &[CliError]) -> String {
    let lines: Vec<String> = errors.iter().map(ToString::to_string).collect();
    lines.join("\n")
}

/// The runtime's error of a response of `model`, as the command's error.
pub fn response_error(model: &str) -> impl Fn(ResponseError) -> CliError {
    move |source| CliError::Response {
        model: model.to_string(),
        source,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unknown_model_names_the_name_and_the_known_ones() {
        let e = CliError::Lookup(humanvib_models::lookup::LookupError::UnknownModel {
            name: "nobody".into(),
            known: vec!["a", "b"],
        });
        assert_eq!(e.exit_code(), 2);
        let text = e.to_string();
        assert!(text.contains("`nobody`") && text.contains("a, b"), "{text}");
    }

    #[test]
    fn several_takes_the_worst_status_and_reports_each() {
        let e = CliError::Several(vec![
            CliError::Io(io::Error::other("disk full")),
            CliError::Modal {
                model: "m".to_string(),
                source: ModalError::Empty,
            },
        ]);
        assert_eq!(e.exit_code(), 2);
        assert!(!e.is_broken_pipe());
        let mut err = Vec::new();
        e.report(&mut err);
        let err = String::from_utf8(err).expect("utf-8");
        assert_eq!(err.lines().count(), 2, "{err}");
        assert!(err.lines().all(|l| l.starts_with("error: ")), "{err}");
    }

    #[test]
    fn an_unwritable_path_exits_2_naming_it() {
        let e = CliError::Write {
            path: PathBuf::from("/nonexistent/dir/x.json"),
            source: io::Error::from(io::ErrorKind::NotFound),
        };
        assert_eq!(e.exit_code(), 2);
        assert!(e.to_string().contains("`/nonexistent/dir/x.json`"), "{e}");
    }

    #[test]
    fn broken_pipe_is_recognized() {
        let e = CliError::Io(io::Error::from(io::ErrorKind::BrokenPipe));
        assert!(e.is_broken_pipe());
    }
}
