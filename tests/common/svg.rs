//! Reading a response plot's SVG (as plotters draws it): its tick labels, its curves and
//! its measured points, and the axes' scales from the labels.

/// The `points` attribute of a polyline as (x, y) pairs.
#[allow(dead_code)]
pub fn polyline_points(points: &str) -> Vec<(f64, f64)> {
    points
        .split_whitespace()
        .map(|p| {
            let (x, y) = p.split_once(',').expect("x,y");
            (x.parse().unwrap(), y.parse().unwrap())
        })
        .collect()
}

/// The y of the polyline `line` (x increasing) at `x`, linearly between its vertices.
#[allow(dead_code)]
pub fn polyline_y(line: &[(f64, f64)], x: f64) -> f64 {
    let i = line.partition_point(|p| p.0 < x).clamp(1, line.len() - 1);
    let ((x0, y0), (x1, y1)) = (line[i - 1], line[i]);
    if x1 > x0 {
        y0 + (x - x0) / (x1 - x0) * (y1 - y0)
    } else {
        y1
    }
}

/// What a response plot shows, read from its SVG.
#[allow(dead_code)]
#[derive(Debug)]
pub struct Plot {
    /// The modulus axis's description.
    pub modulus_words: String,
    /// The modulus axis's tick labels: the text and its y.
    pub modulus_ticks: Vec<(String, f64)>,
    /// The frequency axis's tick labels under the phase panel: the text and its x.
    pub frequency_ticks: Vec<(String, f64)>,
    /// The modulus panel's curves (polylines of more than 50 vertices).
    pub modulus_curves: Vec<Vec<(f64, f64)>>,
    /// The centres of the modulus panel's circles (its measured points; and the legend's
    /// sample on the page, where the legend is inside the panel).
    pub modulus_points: Vec<(f64, f64)>,
}

#[allow(dead_code)]
impl Plot {
    /// Reads the plot `svg`: the modulus panel is what comes before the phase axis's
    /// description.
    pub fn read(svg: &str) -> Plot {
        let doc = roxmltree::Document::parse(svg).expect("the SVG parses");
        let nodes: Vec<roxmltree::Node> = doc.descendants().filter(|n| n.is_element()).collect();
        let text = |n: &roxmltree::Node| n.text().unwrap_or("").trim().to_string();
        let number =
            |n: &roxmltree::Node, a: &str| -> f64 { n.attribute(a).unwrap().parse().unwrap() };
        let texts: Vec<&roxmltree::Node> =
            nodes.iter().filter(|n| n.has_tag_name("text")).collect();
        let split = nodes
            .iter()
            .position(|n| n.has_tag_name("text") && text(n).starts_with("phase"))
            .expect("a phase panel");
        let modulus = &nodes[..split];
        let is_label = |n: &&roxmltree::Node| text(n).parse::<f64>().is_ok();
        let modulus_words = modulus
            .iter()
            .filter(|n| n.has_tag_name("text") && n.attribute("transform").is_some())
            .map(text)
            .next()
            .expect("the modulus axis's description");
        let modulus_ticks = modulus
            .iter()
            .filter(|n| n.has_tag_name("text") && n.attribute("text-anchor") == Some("end"))
            .filter(is_label)
            .map(|n| (text(n), number(n, "y")))
            .collect();
        let frequency_ticks = texts
            .iter()
            .filter(|n| {
                nodes.iter().position(|m| m == **n).unwrap() > split
                    && n.attribute("text-anchor") == Some("middle")
                    && n.attribute("dy") == Some("0.76em")
            })
            .filter(|n| is_label(n))
            .map(|n| (text(n), number(n, "x")))
            .collect();
        let modulus_curves = modulus
            .iter()
            .filter(|n| n.has_tag_name("polyline"))
            .map(|n| polyline_points(n.attribute("points").unwrap()))
            .filter(|l| l.len() > 50)
            .collect();
        let modulus_points = modulus
            .iter()
            .filter(|n| n.has_tag_name("circle"))
            .map(|n| (number(n, "cx"), number(n, "cy")))
            .collect();
        Plot {
            modulus_words,
            modulus_ticks,
            frequency_ticks,
            modulus_curves,
            modulus_points,
        }
    }

    /// The frequency tick labels' texts.
    pub fn frequency_labels(&self) -> Vec<&str> {
        self.frequency_ticks.iter().map(|t| t.0.as_str()).collect()
    }

    /// The modulus tick labels' values.
    pub fn modulus_values(&self) -> Vec<f64> {
        self.modulus_ticks
            .iter()
            .map(|t| t.0.parse().unwrap())
            .collect()
    }

    /// The frequency at x, from the logarithmic axis's first and last labels.
    pub fn frequency_at(&self, x: f64) -> f64 {
        let (first, last) = (
            &self.frequency_ticks[0],
            self.frequency_ticks.last().unwrap(),
        );
        let (f0, f1): (f64, f64) = (first.0.parse().unwrap(), last.0.parse().unwrap());
        (f0.ln() + (x - first.1) / (last.1 - first.1) * (f1.ln() - f0.ln())).exp()
    }

    /// The x of `f` Hz.
    pub fn x_of(&self, f: f64) -> f64 {
        let (first, last) = (
            &self.frequency_ticks[0],
            self.frequency_ticks.last().unwrap(),
        );
        let (f0, f1): (f64, f64) = (first.0.parse().unwrap(), last.0.parse().unwrap());
        first.1 + (f.ln() - f0.ln()) / (f1.ln() - f0.ln()) * (last.1 - first.1)
    }

    /// The modulus at y on a linear axis, from its first and last labels.
    pub fn linear_modulus_at(&self, y: f64) -> f64 {
        let (first, last) = (&self.modulus_ticks[0], self.modulus_ticks.last().unwrap());
        let (v0, v1): (f64, f64) = (first.0.parse().unwrap(), last.0.parse().unwrap());
        v0 + (y - first.1) / (last.1 - first.1) * (v1 - v0)
    }

    /// The modulus at y on a logarithmic axis, from its first and last labels.
    pub fn log_modulus_at(&self, y: f64) -> f64 {
        let (first, last) = (&self.modulus_ticks[0], self.modulus_ticks.last().unwrap());
        let (v0, v1): (f64, f64) = (first.0.parse().unwrap(), last.0.parse().unwrap());
        (v0.ln() + (y - first.1) / (last.1 - first.1) * (v1.ln() - v0.ln())).exp()
    }
}
