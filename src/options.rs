//! What every subcommand may consult besides its own options: quietness, colours, progress
//! bars.

use std::io::IsTerminal;

/// What every subcommand may consult besides its own options.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Options {
    /// `--quiet`: no progress bars, no summary lines.
    pub quiet: bool,
    /// Whether text output may carry ANSI colours (standard output is a terminal and
    /// `NO_COLOR` is not set).
    pub color: bool,
    /// Whether progress bars may be drawn (standard error is a terminal, not `--quiet`).
    pub progress: bool,
}

impl Options {
    /// The options of this process: `quiet` as given, colours and progress bars only on
    /// terminals.
    pub fn detect(quiet: bool) -> Self {
        let no_color = std::env::var_os("NO_COLOR").is_some_and(|v| !v.is_empty());
        Options {
            quiet,
            color: !no_color && std::io::stdout().is_terminal(),
            progress: !quiet && std::io::stderr().is_terminal(),
        }
    }

    /// `text` in bold when colours are on.
    pub fn bold(&self, text: &str) -> String {
        if self.color {
            format!("\x1b[1m{text}\x1b[0m")
        } else {
            text.to_string()
        }
    }
}
