use humanvib::human_model;

// A spring constant written as an expression that comes out negative.
human_model! {
    model Bouncer {
        parameters { m1 = 70 kg; k1 = 35 kN/m; k2 = 50 kN/m; }
        gravity 9.81 m/s^2 along -z;
        coordinates { z1 }
        supports { floor }
        bodies { body: point(m1) at (0 m, z1); }
        springs { k: body.z - floor.z, stiffness k1 - k2; }
    }
}

fn main() {}
