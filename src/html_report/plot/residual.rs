//! The fit report's residual plot: each point's relative modulus residual over a
//! logarithmic frequency axis.

use plotters::prelude::*;

use super::{Style, format_tick, log_ticks};

/// The points' colour: the fitted curve's.
pub const COLOUR: RGBColor = RGBColor(0x1f, 0x5f, 0xa8);

/// The residuals `points` (Hz, % of measured) over the logarithmic frequency axis
/// `(x0, x1)`, as points, as an SVG document laid out in `style` (its title, "residual",
/// only in a style with titles).
pub fn residual_svg(
    (x0, x1): (f64, f64),
    points: &[(f64, f64)],
    style: &Style,
) -> Result<String, String> {
    let (y0, y1) = points
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
            (a.min(p.1), b.max(p.1))
        });
    let pad = ((y1 - y0) * 0.08).max(1e-9);
    let (y0, y1) = (y0 - pad, y1 + pad);
    let (labelled, light) = log_ticks(x0, x1);
    let e = |e: &dyn std::fmt::Display| e.to_string();
    let mut svg = String::new();
    {
        let size = (style.size.0, style.residual_height);
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        root.fill(&WHITE).map_err(|x| e(&x))?;
        let (left, right, top, bottom) = style.margin;
        let mut builder = ChartBuilder::on(&root);
        if let Some((_, font)) = style.title {
            builder.caption("residual", ("sans-serif", style.font(font)));
        }
        let mut c = builder
            .margin_left(left)
            .margin_right(right)
            .margin_top(top)
            .margin_bottom(bottom)
            .x_label_area_size(style.x_labels.1)
            .y_label_area_size(style.y_labels)
            .build_cartesian_2d(
                (x0..x1)
                    .log_scale()
                    .with_key_points(labelled)
                    .with_light_points(light),
                y0..y1,
            )
            .map_err(|x| e(&x))?;
        let long = "fitted - measured (% of measured)";
        let room = f64::from(style.residual_height) - f64::from(style.x_labels.1);
        let desc = if 0.6 * style.text * long.len() as f64 <= room {
            long
        } else {
            "residual (%)"
        };
        let mut mesh = c.configure_mesh();
        if style.title.is_none() {
            // A figure file's few ticks, labelled as the page's are.
            mesh.y_labels(5);
        }
        mesh.x_desc("frequency (Hz)")
            .y_desc(desc)
            .x_label_formatter(&|v| format_tick(*v))
            .light_line_style(RGBColor(0xe8, 0xe8, 0xe8))
            .bold_line_style(RGBColor(0xc8, 0xc8, 0xc8))
            .label_style(("sans-serif", style.font(style.tick)))
            .axis_desc_style(("sans-serif", style.font(style.text)))
            .draw()
            .map_err(|x| e(&x))?;
        c.draw_series(
            points
                .iter()
                .map(|&p| Circle::new(p, style.marker, COLOUR.filled())),
        )
        .map_err(|x| e(&x))?;
        root.present().map_err(|x| e(&x))?;
    }
    Ok(svg)
}
