//! The support acceleration of `random` and `seat` given by its PSD (`--psd FILE.csv`), and
//! the band and grid of the integrals (`--from`, `--to`, `--points`).

use std::path::PathBuf;

use clap::Args;
use clap::builder::RangedU64ValueParser;
use humanvib::random::{Band, Psd};

use crate::cli::values::parse_positive_frequency;
use crate::error::CliError;

/// The support acceleration's spectrum and the band integrated over.
#[derive(Debug, Args)]
pub struct SpectrumArgs {
    /// The support acceleration's one-sided PSD: a CSV file with the header
    /// `frequency_hz,psd_m2_s4_per_hz` ((m/s^2)^2/Hz, linear between its frequencies)
    #[arg(long, value_name = "FILE.csv", required = true)]
    pub psd: Option<PathBuf>,
    /// Lowest frequency of the integrals, Hz [default: the PSD's first]
    #[arg(long, value_name = "F", value_parser = parse_positive_frequency)]
    pub from: Option<f64>,
    /// Highest frequency of the integrals, Hz [default: the PSD's last]
    #[arg(long, value_name = "F", value_parser = parse_positive_frequency)]
    pub to: Option<f64>,
    /// The grid's least number of frequencies: it passes through every frequency of the
    /// PSD in the band, each interval cut into equal steps of at most (to - from)/(N - 1)
    #[arg(long, value_name = "N", default_value = "4000",
          value_parser = RangedU64ValueParser::<usize>::new().range(2..=1_000_000))]
    pub points: usize,
}

/// The spectrum read, and where it came from.
#[derive(Debug)]
pub struct Spectrum {
    /// The PSD.
    pub psd: Psd,
    /// The file it was read from.
    pub path: PathBuf,
}

impl SpectrumArgs {
    /// Reads the PSD; an error names the file, the line and the column.
    pub fn load(&self) -> Result<Spectrum, CliError> {
        let Some(path) = &self.psd else {
            return Err(CliError::Usage("give the spectrum: --psd FILE.csv".into()));
        };
        let psd = Psd::from_path(path).map_err(|e| CliError::Failed(e.to_string()))?;
        Ok(Spectrum {
            psd,
            path: path.clone(),
        })
    }

    /// The band and grid asked for.
    pub fn band(&self) -> Band {
        Band {
            from_hz: self.from,
            to_hz: self.to,
            points: self.points,
        }
    }
}
