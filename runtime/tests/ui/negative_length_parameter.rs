use humanvib::human_model;

// A length parameter must be positive: write the offset as `-h` where it is used.
human_model! {
    model Bouncer {
        parameters { m1 = 70 kg; k = 35 kN/m; h = -20 cm; }
        gravity 9.81 m/s^2 along -z;
        coordinates { z1 }
        supports { floor }
        bodies { body: point(m1) at (0 m, h + z1); }
        springs { k: body.z - floor.z; }
    }
}

fn main() {}
