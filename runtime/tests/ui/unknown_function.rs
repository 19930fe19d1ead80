use humanvib::human_model;

// The functions are sin, cos, tan and sqrt.
human_model! {
    model Bouncer {
        parameters { m1 = 70 kg; k = 35 kN/m; l = 40 cm; }
        gravity 9.81 m/s^2 along -z;
        coordinates { z1 }
        supports { floor }
        bodies { body: point(m1) at (0 m, l * exp(z1 / l)); }
        springs { k: body.z - floor.z; }
    }
}

fn main() {}
