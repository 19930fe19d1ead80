use humanvib::human_model;

// Two coordinates describe one motion: z1 + z2 places the body, z1 - z2 moves no mass.
human_model! {
    model Bouncer {
        parameters { m1 = 70 kg; k = 35 kN/m; }
        gravity 9.81 m/s^2 along -z;
        coordinates { z1, z2 }
        supports { floor }
        bodies { body: point(m1) at (0 m, z1 + z2); }
        springs { k: body.z - floor.z; }
    }
}

fn main() {}
