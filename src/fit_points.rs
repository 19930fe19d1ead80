//! Each data set's points beside the fitted model, for `fit --json` (`per_point`) and the
//! CSV `fit --report DIR` writes per data set: frequency, measured and fitted modulus and
//! phase, and the residuals, measured minus fitted, not weighted.

use humanvib::fit::{DataSet, SetResidual};
use serde::Serialize;

/// One measured point and the fitted model at its frequency. Keys are an interface: add,
/// never rename.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PointJson {
    /// The frequency, Hz.
    pub frequency_hz: f64,
    /// The measured modulus, in the data's unit.
    pub measured_modulus: f64,
    /// The fitted model's modulus.
    pub fitted_modulus: f64,
    /// The measured phase, degrees as given; `null` when the data have none.
    pub measured_phase_deg: Option<f64>,
    /// The fitted model's phase, degrees in (-180, 180].
    pub fitted_phase_deg: f64,
    /// Measured minus fitted modulus, in the data's unit (not divided by a standard
    /// deviation).
    pub modulus_residual: f64,
    /// Measured minus fitted phase, degrees, folded into (-180, 180]; `null` without a
    /// measured phase.
    pub phase_residual_deg: Option<f64>,
}

/// `d` degrees folded into (-180, 180].
fn folded_deg(d: f64) -> f64 {
    d - 360.0 * ((d - 180.0) / 360.0).ceil()
}

/// The data set's points beside the fit `fitted` of it.
pub fn points(set: &DataSet, fitted: &SetResidual) -> Vec<PointJson> {
    set.measured
        .points
        .iter()
        .zip(fitted.modulus.iter().zip(&fitted.phase_deg))
        .map(|(p, (&modulus, &phase))| PointJson {
            frequency_hz: p.frequency_hz,
            measured_modulus: p.modulus,
            fitted_modulus: modulus,
            measured_phase_deg: p.phase_deg,
            fitted_phase_deg: phase,
            modulus_residual: p.modulus - modulus,
            phase_residual_deg: p.phase_deg.map(|m| folded_deg(m - phase)),
        })
        .collect()
}

/// The points as CSV: a header naming the unit (`UNIT` the data's, `kg`, `1` or `N*s/m`),
/// one row per point, numbers as Rust prints them (the shortest that reads back exactly),
/// an empty field for a phase the data do not have.
pub fn csv(unit: &str, points: &[PointJson]) -> String {
    let mut s = format!(
        "frequency_hz,measured_modulus_{unit},fitted_modulus_{unit},residual_modulus_{unit},\
         measured_phase_deg,fitted_phase_deg,residual_phase_deg\n"
    );
    let field = |v: Option<f64>| v.map_or_else(String::new, |v| v.to_string());
    for p in points {
        s += &format!(
            "{},{},{},{},{},{},{}\n",
            p.frequency_hz,
            p.measured_modulus,
            p.fitted_modulus,
            p.modulus_residual,
            field(p.measured_phase_deg),
            p.fitted_phase_deg,
            field(p.phase_residual_deg)
        );
    }
    s
}

/// The CSV file's name for the data set without `.csv`: its file's name without
/// extension, then `-fit` (`seated-am.csv` gives `seated-am-fit`).
pub fn file_stem(set: &DataSet) -> String {
    let data = set
        .measured
        .path
        .file_stem()
        .map_or_else(|| "data".to_string(), |s| s.to_string_lossy().into_owned());
    crate::html_report::figure_files::stem(&[&data, "fit"])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn phases_fold_into_the_half_open_circle() {
        assert_eq!(folded_deg(180.0), 180.0);
        assert_eq!(folded_deg(-180.0), 180.0);
        assert_eq!(folded_deg(190.0), -170.0);
        assert_eq!(folded_deg(-350.0), 10.0);
        assert_eq!(folded_deg(0.0), 0.0);
        assert_eq!(folded_deg(540.0), 180.0);
    }

    #[test]
    fn a_missing_phase_is_an_empty_field() {
        let p = PointJson {
            frequency_hz: 2.0,
            measured_modulus: 1.5,
            fitted_modulus: 1.25,
            measured_phase_deg: None,
            fitted_phase_deg: -10.0,
            modulus_residual: 0.25,
            phase_residual_deg: None,
        };
        assert_eq!(
            csv("1", &[p]),
            "frequency_hz,measured_modulus_1,fitted_modulus_1,residual_modulus_1,\
             measured_phase_deg,fitted_phase_deg,residual_phase_deg\n2,1.5,1.25,0.25,,-10,\n"
        );
    }
}
