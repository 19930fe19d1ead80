//! Where a model's bodies, springs and supports are drawn: one layout per kind of picture.
//! Each layout recognizes the models it knows from their coordinates, springs and supports
//! and places them; the first that recognizes a model draws it, the generic one draws the
//! rest.

mod fairley_griffin;
mod generic;
mod shared;
mod standing;
mod thesis_seated;

use humanvib::LinearSystem;

use super::parts::Figure;

pub(super) use shared::support_shape;

/// The layouts that recognize particular models, tried in turn.
const KNOWN: [fn(&LinearSystem) -> Option<Figure>; 3] = [
    thesis_seated::layout,
    fairley_griffin::layout,
    standing::layout,
];

/// The picture of `system` as the first layout that recognizes it draws it, else the
/// generic one: bodies, links, springs and, where the layout places them itself, supports
/// (the dampers are for [`Figure::new`] to find).
pub(super) fn layout(system: &LinearSystem) -> Figure {
    KNOWN
        .iter()
        .find_map(|layout| layout(system))
        .unwrap_or_else(|| generic::layout(system))
}
