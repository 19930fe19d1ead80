//! What a chart shows of its curves and measured points: the measured points inside its
//! frequency range, and for a normalized chart each curve and each set over its modulus at
//! its lowest frequency plotted.

use super::{Chart, Curve, Points};

/// Whether `f` Hz is on the chart's frequency axis (its ends included, to rounding).
fn inside(f: f64, (lo, hi): (f64, f64)) -> bool {
    f >= lo * (1.0 - 1e-9) && f <= hi * (1.0 + 1e-9)
}

/// The chart's curves and measured sets as drawn: the measured points outside its
/// frequency range left out (a set left empty is still a legend's entry), and, when it is
/// normalized, each curve divided by its modulus at its lowest frequency on the axis and
/// each set's moduli and standard deviations by its modulus at its lowest frequency on the
/// axis (a divisor that is 0 or not finite leaves the curve or the set as it is).
pub(super) fn shown(chart: &Chart) -> (Vec<Curve>, Vec<Points>) {
    let range = chart.frequency_hz;
    let usable = |d: f64| d.is_finite() && d > 0.0;
    let curves = chart
        .curves
        .iter()
        .map(|c| {
            let mut c = c.clone();
            let first = c.frequency_hz.iter().position(|f| inside(*f, range));
            if let Some(d) = first
                .map(|i| c.modulus[i])
                .filter(|d| chart.normalize && usable(*d))
            {
                c.modulus.iter_mut().for_each(|m| *m /= d);
            }
            c
        })
        .collect();
    let measured = chart
        .measured
        .iter()
        .map(|set| {
            let mut points: Vec<_> = set
                .points
                .iter()
                .copied()
                .filter(|p| inside(p.0, range))
                .collect();
            let lowest = points
                .iter()
                .min_by(|a, b| a.0.total_cmp(&b.0))
                .map(|p| p.1);
            if let Some(d) = lowest.filter(|d| chart.normalize && usable(*d)) {
                for p in &mut points {
                    p.1 /= d;
                    p.3 = p.3.map(|sd| sd / d);
                }
            }
            Points {
                label: set.label.clone(),
                points,
            }
        })
        .collect();
    (curves, measured)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::html_report::plot::ModulusAxis;
    use plotters::style::RGBColor;

    #[test]
    fn a_normalized_chart_divides_by_the_lowest_frequency_on_its_axis() {
        let curves = [Curve {
            label: "c".into(),
            colour: RGBColor(0, 0, 0),
            frequency_hz: vec![0.5, 1.0, 2.0, 4.0],
            modulus: vec![100.0, 50.0, 80.0, 20.0],
            phase_deg: vec![0.0; 4],
        }];
        let measured = [Points {
            label: "m".into(),
            points: vec![
                (4.0, 30.0, None, Some(3.0)),
                (0.7, 7.0, None, None),
                (1.5, 60.0, Some(-10.0), Some(6.0)),
                (9.0, 1.0, None, None),
            ],
        }];
        let chart = Chart {
            title: "",
            damping: "",
            modulus: "",
            curves: &curves,
            measured: &measured,
            frequency_hz: (1.0, 4.0),
            modulus_axis: ModulusAxis::Log,
            normalize: true,
        };
        let (c, m) = shown(&chart);
        // The curve over its value at 1 Hz, 50; the set without 0.7 and 9 Hz, over its
        // value at 1.5 Hz, 60.
        assert_eq!(c[0].modulus, [2.0, 1.0, 1.6, 0.4]);
        assert_eq!(
            m[0].points,
            [
                (4.0, 0.5, None, Some(0.05)),
                (1.5, 1.0, Some(-10.0), Some(0.1))
            ]
        );
        let (c, m) = shown(&Chart {
            normalize: false,
            ..chart
        });
        assert_eq!(c[0].modulus, curves[0].modulus);
        assert_eq!(m[0].points.len(), 2);
        assert_eq!(m[0].points[0], (4.0, 30.0, None, Some(3.0)));
    }
}
