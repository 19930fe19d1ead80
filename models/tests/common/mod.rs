//! Checks shared by the thesis-model tests.

use humanvib::LinearSystem;
use humanvib::modal::Modes;

/// Every mode's reported residual, and the residual recomputed from its definition
/// |K phi - lambda M phi| / max(|K phi|, lambda |M phi|) with the model's own matrices,
/// are below 1e-10.
pub fn assert_residuals_below_1e_10(sys: &LinearSystem, modes: &Modes) {
    for (k, mode) in modes.modes.iter().enumerate() {
        assert!(
            mode.residual < 1e-10,
            "mode {k}: residual {}",
            mode.residual
        );
        let phi = &mode.shape;
        let kphi = &sys.stiffness * phi;
        let mphi = &sys.mass * phi;
        let r = (&kphi - &mphi * mode.eigenvalue).norm()
            / kphi.norm().max(mode.eigenvalue * mphi.norm());
        assert!(r < 1e-10, "mode {k}: recomputed residual {r}");
    }
}
