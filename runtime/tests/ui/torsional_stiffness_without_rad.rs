use humanvib::human_model;

// A spring on an angle takes N*m/rad: write the `/rad`.
human_model! {
    model Bouncer {
        parameters { m1 = 70 kg; k = 35 kN/m; }
        gravity 9.81 m/s^2 along -z;
        coordinates { z1, th: angle }
        supports { floor }
        bodies { body: rigid(m1, 2 kg*m^2) at (0 m, z1), angle th; }
        springs { k: body.z - floor.z; kt: body.angle, stiffness 3 kN*m; }
    }
}

fn main() {}
