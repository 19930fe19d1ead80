use humanvib::human_model;

// The square root of a length has no unit (m^(1/2)).
human_model! {
    model Bouncer {
        parameters { m1 = 70 kg; k = 35 kN/m; l = 40 cm; }
        gravity 9.81 m/s^2 along -z;
        coordinates { z1 }
        supports { floor }
        bodies { body: point(m1) at (0 m, sqrt(l) * z1); }
        springs { k: body.z - floor.z; }
    }
}

fn main() {}
