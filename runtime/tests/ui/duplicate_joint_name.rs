use humanvib::human_model;

// Two joints named `shoulder` (the second should be `elbow`).
human_model! {
    model Arm2 {
        parameters { m_u = 2 kg; m_f = 1.5 kg; l_u = 30 cm; l_f = 25 cm; }
        gravity 9.81 m/s^2 along -z;
        coordinates { th1: angle, th2: angle }
        supports { frame }
        bodies { upper: point(m_u); fore: point(m_f); }
        joints {
            shoulder: pin(th1) from frame to upper, centre (0 m, -l_u);
            shoulder: pin(th2) from upper at (0 m, -l_u) to fore, centre (0 m, -l_f / 2);
        }
    }
}

fn main() {}
