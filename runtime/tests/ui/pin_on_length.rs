use humanvib::human_model;

// A pin turns through an angle; `th1` is declared a length (the default).
human_model! {
    model Arm {
        parameters { m6 = 2 kg; l1 = 31.2 cm; }
        gravity 9.81 m/s^2 along -z;
        coordinates { th1 }
        supports { frame }
        bodies { arm: point(m6); }
        joints { shoulder: pin(th1) from frame to arm, centre (0 m, -l1 / 2); }
    }
}

fn main() {}
