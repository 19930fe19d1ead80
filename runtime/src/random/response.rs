//! The response of a linear model to a random support acceleration given by its PSD.

use super::{Psd, RandomError, trapezoid};
use crate::iso2631::Weighting;
use crate::response::{DampedSystem, Excitation, FrequencyGrid, Input, Method, Quantity, Selector};

/// The band and the grid of a random response.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Band {
    /// The lowest frequency, Hz (`None`: the PSD's first).
    pub from_hz: Option<f64>,
    /// The highest frequency, Hz (`None`: the PSD's last).
    pub to_hz: Option<f64>,
    /// The grid has at least this many frequencies: every interval between two of the PSD's
    /// frequencies in the band is cut into equal steps no longer than
    /// `(to - from) / (points - 1)`.
    pub points: usize,
}

impl Default for Band {
    /// The PSD's whole range, at least 4,000 frequencies.
    fn default() -> Self {
        Band {
            from_hz: None,
            to_hz: None,
            points: 4000,
        }
    }
}

/// The response of a linear model to a random support acceleration.
#[derive(Clone, Debug, PartialEq)]
pub struct RandomResponse {
    /// The grid, Hz.
    pub frequency_hz: Vec<f64>,
    /// The weighting, if any.
    pub weighting: Option<Weighting>,
    /// The support acceleration.
    pub input: Series,
    /// Each output's acceleration, in the order asked.
    pub outputs: Vec<Series>,
}

/// The grid of `band` over `psd`: from `from` to `to` (the PSD's range by default; a band
/// outside it is refused, not extrapolated), through every PSD frequency between them,
/// each interval cut into equal steps of at most `(to - from) / (points - 1)`.
pub fn band_grid(psd: &Psd, band: &Band) -> Result<Vec<f64>, RandomError> {
    let from = band.from_hz.unwrap_or(psd.first_hz());
    let to = band.to_hz.unwrap_or(psd.last_hz());
    let outside = |f: f64| !(f >= psd.first_hz() && f <= psd.last_hz());
    if outside(from) || outside(to) || from >= to || band.points < 2 {
        return Err(RandomError::Band {
            from,
            to,
            points: band.points,
            first: psd.first_hz(),
            last: psd.last_hz(),
        });
    }
    let step = (to - from) / (band.points - 1) as f64;
    let mut nodes = vec![from];
    nodes.extend(
        psd.frequency_hz()
            .iter()
            .copied()
            .filter(|&f| f > from && f < to),
    );
    nodes.push(to);
    let mut grid = Vec::with_capacity(band.points + nodes.len());
    for w in nodes.windows(2) {
        let parts = ((w[1] - w[0]) / step * (1.0 - 1e-12)).ceil().max(1.0) as usize;
        for j in 0..parts {
            grid.push(w[0] + (w[1] - w[0]) * j as f64 / parts as f64);
        }
    }
    grid.push(to);
    Ok(grid)
}

/// The response of `system`, moved by `excitation`, to the support acceleration of PSD
/// `psd`, at `outputs`, over `band`, with an optional ISO 2631-1 `weighting`.
///
/// Each output's PSD is `|H(f)|² G(f)`, `H` its transmissibility (acceleration over the
/// supports' acceleration); its mean square is `∫ |H|² G df` by the trapezoidal rule on
/// [`band_grid`], and the weighted one `∫ |H|² W² G df` with `W = |weighting(f)|`. The input's
/// are `∫ G df` and `∫ W² G df` on the same grid (exact for `∫ G df`: `G` is linear between
/// the grid's nodes).
///
/// ```
/// use humanvib::{human_model, Model};
/// use humanvib::random::{random_response, Band, Psd};
/// use humanvib::response::{Axis, DampedSystem, Damping, Excitation};
///
/// human_model! {
///     pub model Cushion {
///         parameters { m = 60 kg; k = 60 kN/m; c = 1.2 kN*s/m; }
///         gravity 9.81 m/s^2 along -z;
///         coordinates { z }
///         supports { seat }
///         bodies { body: point(m) at (0 m, z); }
///         springs { k: body.z - seat.z; }
///         dampers { c: body.z - seat.z; }
///         outputs { body_z: body.z; }
///     }
/// }
///
/// let system = DampedSystem::new(&Cushion.linear_system(), Damping::Model)?;
/// let white = Psd::new(vec![0.5, 80.0], vec![0.01, 0.01])?;
/// let seat = Excitation::new(["seat"], Axis::Z);
/// let r = random_response(&system, &seat, &["body_z".into()], &white, &Band::default(), None)?;
/// // 0.1 m/s^2 r.m.s. on the seat: sqrt(0.01 * 79.5) = 0.89 m/s^2 ...
/// assert!((r.input.rms - (0.01f64 * 79.5).sqrt()).abs() < 1e-12);
/// // ... and on the body about sqrt(G0 pi f0 (1 + 4 zeta^2) / (4 zeta)) = 0.418 m/s^2
/// // (f0 = 5.03 Hz, zeta = 0.316), less what lies outside 0.5 to 80 Hz (about 3 %).
/// assert!((r.outputs[0].rms - 0.418).abs() < 0.02);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn random_response(
    system: &DampedSystem,
    excitation: &Excitation,
    outputs: &[Selector],
    psd: &Psd,
    band: &Band,
    weighting: Option<Weighting>,
) -> Result<RandomResponse, RandomError> {
    let frequency_hz = band_grid(psd, band)?;
    let input_psd: Vec<f64> = frequency_hz
        .iter()
        .map(|&f| psd.value_at(f).unwrap_or(0.0))
        .collect();
    let w2: Option<Vec<f64>> = match weighting {
        Some(w) => Some(
            frequency_hz
                .iter()
                .map(|&f| w.magnitude(f).map(|m| m * m))
                .collect::<Result<_, _>>()?,
        ),
        None => None,
    };
    let series = |name: String, psd: Vec<f64>| {
        let weighted_rms = w2.as_ref().map(|w2| {
            let weighted: Vec<f64> = psd.iter().zip(w2).map(|(g, w)| g * w).collect();
            trapezoid(&frequency_hz, &weighted).sqrt()
        });
        Series {
            name,
            rms: trapezoid(&frequency_hz, &psd).sqrt(),
            weighted_rms,
            psd,
        }
    };
    let grid = FrequencyGrid::from_frequencies(frequency_hz.clone())?;
    let input = Input::Support(excitation.clone());
    let mut responses = Vec::with_capacity(outputs.len());
    for output in outputs {
        let quantity = Quantity::Transmissibility {
            output: output.clone(),
        };
        let h = system.frequency_response(&input, &quantity, &grid, Method::Auto)?;
        let psd = h.values.iter().zip(&input_psd);
        let psd = psd.map(|(h, g)| h.norm_sqr() * g).collect();
        let name = match output {
            Selector::Name(n) => n.clone(),
            Selector::Index(i) => system.system().info.outputs[*i].to_string(),
        };
        responses.push(series(name, psd));
    }
    Ok(RandomResponse {
        input: series("input".to_string(), input_psd),
        weighting,
        outputs: responses,
        frequency_hz,
    })
}

/// An acceleration's spectrum on the grid, and its r.m.s. values: the input's or an
/// output's.
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    /// `input`, or the output's name.
    pub name: String,
    /// The PSD on the grid, (m/s²)²/Hz: `G` for the input, `|H|² G` for an output.
    pub psd: Vec<f64>,
    /// The r.m.s. over the band, `sqrt(∫ psd df)`, m/s².
    pub rms: f64,
    /// With a weighting, the weighted r.m.s. `sqrt(∫ |W|² psd df)`, m/s².
    pub weighted_rms: Option<f64>,
}
