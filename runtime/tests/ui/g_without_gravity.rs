use humanvib::human_model;

// `g` is gravity's magnitude, but this model declares no gravity.
human_model! {
    model Bouncer {
        parameters { m1 = 70 kg; }
        coordinates { z1 }
        supports { floor }
        bodies { body: point(m1) at (0 m, z1); }
        springs { k: body.z - floor.z, stiffness m1 * g / (2 cm); }
    }
}

fn main() {}
