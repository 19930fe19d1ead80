//! A real snapshot test of `humanvib::snapshot::matrices_text`, as a user crate writes one
//! (`docs/tutorial.md`, "Snapshot tests of your matrices"). The snapshot file
//! `tests/snapshots/snapshot__chain_matrices.snap` was written by hand from the matrices
//! derived below, not from the program's output.

use humanvib::snapshot::matrices_text;
use humanvib::{Model, human_model};

human_model! {
    /// Two masses in a vertical chain on a base: k1, c1 from the base to m1, k2, c2 from m1
    /// to m2; no gravity, so no spring carries a load.
    #[name = "chain"]
    pub model Chain {
        parameters {
            m1 = 8 kg; m2 = 3 kg;
            k1 = 60 kN/m; k2 = 20 kN/m;
            c1 = 300 N*s/m; c2 = 80 N*s/m;
        }
        coordinates { z1, z2 }
        supports { base }
        bodies { b1: point(m1) at (0 m, z1); b2: point(m2) at (0 m, z2); }
        springs { k1: b1.z - base.z; k2: b2.z - b1.z; }
        dampers { c1: b1.z - base.z; c2: b2.z - b1.z; }
        outputs { top: b2.z; cushion: b1.z - base.z; }
    }
}

/// By hand, with u = (base.x, base.z): T = 1/2 (m1 z1'^2 + m2 z2'^2), so M = diag(8, 3) and
/// no inertia couples to the base (Mu = Muu = 0). V = 1/2 k1 (z1 - u_z)^2 + 1/2 k2 (z2 -
/// z1)^2: K = [[k1 + k2, -k2], [-k2, k2]] = [[80000, -20000], [-20000, 20000]], Ku = d2V /
/// dq du has -k1 = -60000 at (z1, base.z), Kuu has k1 at (base.z, base.z); the dampers the
/// same with c1 = 300, c2 = 80: C = [[380, -80], [-80, 80]]. Outputs: top = z2 gives
/// Yq = (0, 1), cushion = z1 - u_z gives Yq = (1, 0) and Yu = (0, -1).
#[test]
fn chain_matrices() {
    let text = matrices_text(&Chain.linear_system());
    insta::assert_snapshot!("chain_matrices", text);
}
