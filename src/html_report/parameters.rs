//! A model's parameters as a table of the page: each value in engineering units with 4
//! significant figures (`39.70 kN/m`, [`crate::text::engineering`]); the JSON outputs keep
//! SI.

use std::fmt::Write as _;

use humanvib::model_file::Parameter;

use super::markup::escape;
use crate::text::engineering;

/// The parameters' table, or a note when there are none.
pub fn table_html(parameters: &[Parameter]) -> String {
    let mut s = String::from("<h3>Parameters</h3>\n");
    if parameters.is_empty() {
        s.push_str("<p class=\"note\">The model declares no parameters.</p>\n");
        return s;
    }
    s.push_str(
        "<table class=\"parameters\"><thead><tr><th>parameter</th><th>value</th></tr></thead>\
         <tbody>\n",
    );
    for p in parameters {
        let _ = writeln!(
            s,
            "<tr><td><code>{}</code></td><td class=\"num\">{}</td></tr>",
            escape(&p.name),
            escape(&engineering(p.value, &p.unit))
        );
    }
    s.push_str("</tbody></table>\n");
    s
}
