//! How a response plot is laid out: on the page, in pixels, or as a figure file of its own
//! sized for a journal's single column (85 mm wide, its text 8-9 pt).

/// A plot's sizes, in the drawing's units: pixels on the page, tenths of a millimetre in a
/// figure file. Font sizes are the SVG's `font-size` (plotters is given 1.24 times them).
#[derive(Clone, Copy, Debug)]
pub struct Style {
    /// The drawing's size.
    pub size: (u32, u32),
    /// The modulus panel's height (the phase panel takes the rest).
    pub modulus_height: i32,
    /// The residual plot's height.
    pub residual_height: u32,
    /// The title's and the damping line's font sizes; `None`: no title (a figure file's
    /// caption is the paper's, and its `<title>` names what it shows).
    pub title: Option<(f64, f64)>,
    /// The tick labels' font size.
    pub tick: f64,
    /// The axis descriptions' font size.
    pub text: f64,
    /// The legend's font size.
    pub legend: f64,
    /// The curves' stroke width.
    pub line: u32,
    /// The measured points' radius.
    pub marker: i32,
    /// An error bar's stroke width.
    pub bar: u32,
    /// Half the width of an error bar's caps.
    pub cap: i32,
    /// The margins: left, right, top and bottom.
    pub margin: (i32, i32, i32, i32),
    /// The space under a panel for the x axis's tick labels, without and with its
    /// description.
    pub x_labels: (u32, u32),
    /// The space left of a panel for the y axis's labels and description.
    pub y_labels: u32,
    /// The length of a legend's sample line.
    pub legend_line: i32,
    /// The height of a row of the legend when it is a strip under the plot (`None`: the
    /// legend is inside the modulus panel).
    pub legend_row: Option<u32>,
    /// Whether the modulus panel has its own frequency labels (else only the phase's).
    pub modulus_x_labels: bool,
    /// The phase axis's description.
    pub phase_desc: &'static str,
    /// The size of one unit in millimetres, for a figure file (`None` on the page).
    pub unit_mm: Option<f64>,
}

/// The page's plots.
pub const SCREEN: Style = Style {
    size: (960, 640),
    modulus_height: 380,
    residual_height: 320,
    title: Some((19.0 / 1.24, 15.0 / 1.24)),
    tick: 15.0 / 1.24,
    text: 16.0 / 1.24,
    legend: 15.0 / 1.24,
    line: 2,
    marker: 4,
    bar: 1,
    cap: 4,
    margin: (12, 24, 8, 8),
    x_labels: (36, 44),
    y_labels: 70,
    legend_line: 22,
    legend_row: None,
    modulus_x_labels: true,
    phase_desc: "phase (degrees)",
    unit_mm: None,
};

/// The width of a journal's single column, mm.
pub const COLUMN_MM: f64 = 85.0;

/// A point (1/72 inch) in tenths of a millimetre.
const PT: f64 = 25.4 / 72.0 * 10.0;

/// A figure file: 85 mm wide in units of 0.1 mm, the modulus (40 mm) above the phase
/// (35 mm), the legend in rows of 4 mm under them; tick labels and legend 8.2 pt, axis
/// descriptions 8.5 pt.
pub const COLUMN: Style = Style {
    size: (850, 750),
    modulus_height: 400,
    residual_height: 450,
    title: None,
    tick: 8.2 * PT,
    text: 8.5 * PT,
    legend: 8.2 * PT,
    line: 4,
    marker: 9,
    bar: 3,
    cap: 11,
    margin: (10, 30, 15, 10),
    x_labels: (15, 105),
    y_labels: 140,
    legend_line: 60,
    legend_row: Some(40),
    modulus_x_labels: false,
    phase_desc: "phase (°)",
    unit_mm: Some(COLUMN_MM / 850.0),
};

impl Style {
    /// A font size as plotters takes it (its SVG backend writes `font-size` as 1/1.24 of it).
    pub fn font(&self, svg_size: f64) -> f64 {
        svg_size * 1.24
    }

    /// The plot `svg` drawn in this style as a file of its own: its size in millimetres
    /// (for a file style) and `title` as its `<title>`.
    pub fn as_file(&self, svg: &str, title: &str) -> String {
        let Some(mm) = self.unit_mm else {
            return svg.to_string();
        };
        // The drawing's size, as plotters wrote it first in the root element.
        let number = |key: &str| -> Option<u32> {
            let at = svg.find(key)? + key.len();
            svg[at..].split('"').next()?.parse().ok()
        };
        let (Some(w), Some(h)) = (number("width=\""), number("height=\"")) else {
            return svg.to_string();
        };
        let pixels = format!("width=\"{w}\" height=\"{h}\"");
        let sized = format!(
            "width=\"{:.1}mm\" height=\"{:.1}mm\"",
            f64::from(w) * mm,
            f64::from(h) * mm
        );
        let mut out = svg.replacen(&pixels, &sized, 1);
        if let Some(end) = out.find('>') {
            out.insert_str(
                end + 1,
                &format!("\n<title>{}</title>", super::super::markup::escape(title)),
            );
        }
        out
    }
}
