//! The page's fixed text: its head with the style sheet, and the introduction.

/// The page's head: metadata and the style sheet.
pub const HEAD: &str = r##"<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>humanvib report: built-in human-body vibration models</title>
<style>
body { font-family: "DejaVu Sans", "Helvetica Neue", Arial, sans-serif; color: #222; margin: 0; background: #fafafa; line-height: 1.45; }
header { background: #1f3b5a; color: #fff; padding: 1.2em 2em; }
header h1 { margin: 0; font-size: 1.6em; }
header .meta { margin: 0.3em 0 0; opacity: 0.85; font-size: 0.9em; }
header code { background: rgba(255, 255, 255, 0.15); color: #fff; }
main { max-width: 1180px; margin: 0 auto; padding: 0 1.5em 3em; }
section { background: #fff; border: 1px solid #ddd; border-radius: 6px; padding: 0.6em 1.4em 1.2em; margin: 1.2em 0; }
h2 { color: #1f3b5a; border-bottom: 2px solid #1f3b5a; padding-bottom: 0.15em; }
h3 { color: #333; margin-bottom: 0.4em; }
nav#contents { background: #fff; border: 1px solid #ddd; border-radius: 6px; padding: 0.4em 1.4em; }
nav#contents ol { columns: 2; }
code { background: #f0f0f0; padding: 0 0.2em; border-radius: 3px; }
table { border-collapse: collapse; margin: 0.5em 0; font-size: 0.9em; }
th, td { border: 1px solid #ccc; padding: 0.2em 0.6em; text-align: left; vertical-align: top; }
th { background: #eef2f6; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
tr.off td { background: #fff3e0; }
.overview .facts { flex: 1 1 380px; }
.facts { display: grid; grid-template-columns: max-content 1fr; gap: 0.15em 1em; font-size: 0.9em; }
.facts dt { font-weight: bold; }
.facts dd { margin: 0; }
.overview { display: flex; flex-wrap: wrap; gap: 1.5em; align-items: flex-start; }
.tables { display: flex; flex-wrap: wrap; gap: 0 2.5em; align-items: flex-start; }
.tables > div { flex: 0 0 auto; max-width: 100%; overflow-x: auto; }
.tables > div:last-child { flex: 1 1 480px; }
figure { margin: 0.4em 0; }
figcaption { font-size: 0.85em; color: #555; max-width: 640px; }
.modes { display: flex; flex-wrap: wrap; gap: 0.4em; }
.modes figure { border: 1px solid #e4e4e4; border-radius: 4px; padding: 2px; background: #fff; }
.modes figcaption { text-align: center; }
svg { max-width: 100%; height: auto; }
.responses { display: grid; grid-template-columns: repeat(auto-fit, minmax(520px, 1fr)); gap: 1em; }
.responses figcaption { max-width: none; }
svg text { font-family: "DejaVu Sans", Arial, sans-serif; }
svg .mass { fill: #4a78a8; stroke: #1f3b5a; stroke-width: 1.5; }
svg .rest { fill: #ddd; stroke: #bbb; }
svg .moved { fill: #e08070; stroke: #c0392b; stroke-width: 1.2; }
svg .spring { fill: none; stroke: #333; stroke-width: 1.3; }
svg .damper { fill: none; stroke: #8a4b00; stroke-width: 1.5; }
svg .rigid { fill: none; stroke: #666; stroke-width: 1.2; }
svg .ground { stroke: #222; stroke-width: 2; }
svg .hatch { stroke: #555; stroke-width: 1; fill: none; }
svg .body-label { font-size: 11px; fill: #1f3b5a; }
svg .support-label { font-size: 11px; fill: #444; font-style: italic; }
svg .spring-label { font-size: 9.5px; fill: #555; }
.warning { color: #8a4b00; }
ol.contradictions li { margin-bottom: 0.3em; }
</style>
</head>
<body>
"##;

/// The introduction's paragraphs.
pub const INTRODUCTION: &str = "<p>This page describes every model built into humanvib: \
the source thesis's seated human models (a 50th-percentile Indian male, 54 kg; the 9-DOF \
lumped model of its chapter 3 and the 11-DOF multibody model of its chapter 4, with arms \
hanging as a double pendulum) with the family of variants around them (with or without \
backrest, undamped or with stiffness-proportional damping), and Fairley and Griffin's (1989) \
apparent-mass model of the seated body.</p>\n<p>For each model: its description; a diagram \
in the sagittal plane (x forward, z up; masses as circles, springs as zigzags, dampers as \
dashpots, supports as hatched lines; positions are schematic); its parameters (in \
engineering units, 4 significant figures); its natural frequencies, with the thesis's \
printed values beside them where the thesis gives them; its mode shapes (the \
stick figure at rest in grey, displaced by the mode in red: x coordinates move bodies \
horizontally, z vertically, angles rotate the arms; the displacement is scaled for \
visibility); and its frequency responses under vertical motion of its supports, modulus and \
phase: the transmissibility of the head's vertical motion (<code>head_z</code>, or the \
model's vertical output) from the seat (alone, and with the backrest) and from the floor, \
beside the apparent mass at those supports. Each plot's title names the damping it is \
computed with: the model's own dampers, or, for an undamped model, a light modal damping of \
5 % added for the plot (<code>humanvib frf</code> adds none unless asked). The \
last two sections say where the thesis's models stand against measurements of seated people \
(their lowest vertical mode at 17.1 Hz, against a principal resonance near 4-6 Hz), and \
compare the \
anthropometric chain's springs, masses and frequencies with the thesis's tables and lists \
where the thesis contradicts itself.</p>\n";

/// The introduction of a page about the models named on the command line.
pub fn chosen_introduction(models: &[&dyn humanvib::Model]) -> String {
    let names: Vec<String> = models
        .iter()
        .map(|m| format!("<code>{}</code>", super::markup::escape(&m.info().name)))
        .collect();
    format!(
        "<p>This page describes the models named on the command line: {}. For each model: \
         its description; a diagram (masses as circles, springs as zigzags, dampers as \
         dashpots, supports as hatched lines; positions are schematic); its parameters (in \
         engineering units, 4 significant figures); its natural frequencies; its mode shapes (at rest in grey, displaced by the mode in red, the \
         displacement scaled for visibility); and, where it has a support, its frequency \
         responses under vertical support motion.</p>\n",
        names.join(", ")
    )
}
