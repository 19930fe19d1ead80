//! The pendulums the simulation's tests run, each test binary using some of them.
#![allow(dead_code)]

use humanvib::human_model;

human_model! {
    /// A simple pendulum: 1 kg at 1 m.
    pub model Pendulum {
        parameters { m = 1 kg; l = 1 m; }
        gravity 9.81 m/s^2 along -z;
        coordinates { th: angle }
        supports { pivot }
        bodies { bob: point(m); }
        joints { j: pin(th) from pivot to bob, centre (0 m, -l); }
        outputs { bob_x: bob.x; }
    }
}

human_model! {
    /// A pendulum of 1 kg at 1 m with a rotary damper of 2 N*m*s/rad at the pivot
    /// (damping ratio c / (2 m l^2 sqrt(g / l)) = 0.32 at small swings).
    pub model DampedPendulum {
        parameters { m = 1 kg; l = 1 m; c = 2 N*m*s/rad; }
        gravity 9.81 m/s^2 along -z;
        coordinates { th: angle }
        supports { pivot }
        bodies { bob: point(m); }
        joints { j: pin(th) from pivot to bob, centre (0 m, -l); }
        dampers { c: bob.angle; }
        outputs { bob_x: bob.x; bob_z: bob.z; }
    }
}
