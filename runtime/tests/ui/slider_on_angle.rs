use humanvib::human_model;

// A slider moves through a length; `s` is declared an angle.
human_model! {
    model Rail {
        parameters { m_b = 4 kg; k_b = 1 kN/m; }
        gravity 9.81 m/s^2 along -z;
        coordinates { s: angle }
        supports { seat }
        bodies { b: point(m_b); }
        joints { rail: slider(s) from seat along (0, 1) to b; }
        springs { k_b: b.z - seat.z; }
    }
}

fn main() {}
